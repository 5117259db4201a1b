//! What the core's tests of nonlinear models share.

/// The masses and the road of a quarter car (300 kg body over a 40 kg wheel), for a test to
/// add its elements to, under `name`.
pub fn quarter_car(name: &str) -> String {
    format!(
        r#"
name = "{name}"
[[coordinates]]
body = "body"
motion = "bounce"
inertia = {{ name = "body.mass", default = 300 }}
[[coordinates]]
body = "wheel"
motion = "bounce"
inertia = {{ name = "wheel.mass", default = 40 }}
[[roads]]
name = "road"
"#
    )
}
