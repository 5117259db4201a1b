//! Suspension control laws for one corner: the force an actuator in parallel with the
//! suspension should apply (positive extending it: body up, wheel down), from what is measured
//! there. The ideal laws are linear feedbacks; the semi-active ones command a damper that can
//! only dissipate, `F = −c ė` with `c` in `[c_min, c_max]`.

use crate::error::{Error, Result};
use crate::model::{Bound, ElementKind, Expr, Feedback, Geometry, Model, Parameter, Quantity};
use crate::si::Unit;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// No force.
    Off = 0,
    /// Ideal skyhook: a damper from the body to an inertial "sky", `F = −c_sky v_body`.
    Skyhook = 1,
    /// Semi-active skyhook, clipped (Karnopp): the damper gives the skyhook force where it
    /// can (`v_body ė > 0`), clamped to its range, and its least damping elsewhere.
    SemiSkyhook = 2,
    /// Ideal groundhook: a damper from the wheel to the ground, force on the wheel
    /// `−c_ground v_wheel`, so `F = c_ground v_wheel`.
    Groundhook = 3,
    /// Savaresi's acceleration-driven damper: most damping when the body accelerates in the
    /// direction the suspension extends (`a_body ė > 0`), least otherwise.
    AccelerationDriven = 4,
}

impl Law {
    pub const ALL: [Law; 5] = [Law::Off, Law::Skyhook, Law::SemiSkyhook, Law::Groundhook, Law::AccelerationDriven];

    pub fn from_code(code: i32) -> Result<Law> {
        Law::ALL.into_iter().find(|l| *l as i32 == code).ok_or_else(|| {
            Error::Invalid(format!(
                "law = {code} is unknown: 0 off, 1 ideal skyhook, 2 semi-active skyhook, 3 groundhook, 4 acceleration-driven damper"
            ))
        })
    }

    /// The law a command-line name stands for: off, skyhook, semi-skyhook, groundhook, add.
    pub fn from_name(name: &str) -> Result<Law> {
        Law::ALL.into_iter().find(|l| l.short_name() == name).ok_or_else(|| {
            Error::Invalid(format!(
                "unknown controller {name:?}: off, skyhook, semi-skyhook, groundhook or add (acceleration-driven damper)"
            ))
        })
    }

    pub fn short_name(self) -> &'static str {
        match self {
            Law::Off => "off",
            Law::Skyhook => "skyhook",
            Law::SemiSkyhook => "semi-skyhook",
            Law::Groundhook => "groundhook",
            Law::AccelerationDriven => "add",
        }
    }

    /// Whether the law drives a damper (and so only dissipates).
    pub fn semi_active(self) -> bool {
        matches!(self, Law::SemiSkyhook | Law::AccelerationDriven)
    }

    pub fn name(self) -> &'static str {
        match self {
            Law::Off => "off",
            Law::Skyhook => "ideal skyhook",
            Law::SemiSkyhook => "semi-active skyhook",
            Law::Groundhook => "groundhook",
            Law::AccelerationDriven => "acceleration-driven damper",
        }
    }
}

/// The law's coefficients, N·s/m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    pub skyhook: f64,
    pub groundhook: f64,
    pub damper_min: f64,
    pub damper_max: f64,
}

impl Gains {
    /// Refuses coefficients no damper has: negative, or a range upside down.
    pub fn check(&self) -> Result<()> {
        for (name, value) in [
            ("skyhook.damping", self.skyhook),
            ("groundhook.damping", self.groundhook),
            ("damper.min", self.damper_min),
            ("damper.max", self.damper_max),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(Error::NotPhysical { name: name.into(), value, bound: ">= 0" });
            }
        }
        if self.damper_min > self.damper_max {
            return Err(Error::Invalid(format!(
                "damper.min = {} exceeds damper.max = {}: the damper's range is empty",
                self.damper_min, self.damper_max
            )));
        }
        Ok(())
    }
}

/// What is measured at the corner.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    /// Velocity and acceleration of the body point above the corner.
    pub body_v: f64,
    pub body_a: f64,
    pub wheel_v: f64,
    /// Extension rate of the suspension (the damper's velocity), positive extending.
    pub suspension_v: f64,
}

/// The command: the force, and for a semi-active law the damper coefficient (0 otherwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    pub force: f64,
    pub damping: f64,
}

/// The damper coefficient a semi-active law asks for.
fn coefficient(law: Law, g: &Gains, m: &Measured) -> f64 {
    let e = m.suspension_v;
    match law {
        Law::SemiSkyhook if m.body_v * e > 0.0 => (g.skyhook * m.body_v / e).clamp(g.damper_min, g.damper_max),
        Law::AccelerationDriven if m.body_a * e > 0.0 => g.damper_max,
        _ => g.damper_min,
    }
}

pub fn command(law: Law, g: &Gains, m: &Measured) -> Command {
    match law {
        Law::Off => Command { force: 0.0, damping: 0.0 },
        Law::Skyhook => Command { force: -g.skyhook * m.body_v, damping: 0.0 },
        Law::Groundhook => Command { force: g.groundhook * m.wheel_v, damping: 0.0 },
        Law::SemiSkyhook | Law::AccelerationDriven => {
            let c = coefficient(law, g, m);
            Command { force: -c * m.suspension_v, damping: c }
        }
    }
}

/// `∂F/∂(body_v, body_a, wheel_v, suspension_v)` where the law is smooth (inside a region of
/// its switching; at a switch, the side the present measurement falls on).
pub fn partials(law: Law, g: &Gains, m: &Measured) -> [f64; 4] {
    match law {
        Law::Off => [0.0; 4],
        Law::Skyhook => [-g.skyhook, 0.0, 0.0, 0.0],
        Law::Groundhook => [0.0, 0.0, g.groundhook, 0.0],
        Law::SemiSkyhook => {
            let e = m.suspension_v;
            let unclamped = m.body_v * e > 0.0 && (g.damper_min..=g.damper_max).contains(&(g.skyhook * m.body_v / e));
            // Within the range the damper gives exactly −c_sky v_body; at a bound, −c ė.
            if unclamped { [-g.skyhook, 0.0, 0.0, 0.0] } else { [0.0, 0.0, 0.0, -coefficient(law, g, m)] }
        }
        Law::AccelerationDriven => [0.0, 0.0, 0.0, -coefficient(law, g, m)],
    }
}

/// One corner of a car: its actuated suspension (element index and name prefix) and the car
/// outputs a controller there measures, `(controller input, car output)`.
pub struct Corner {
    pub element: usize,
    pub prefix: String,
    pub measured: Vec<(&'static str, String)>,
}

/// The corners of a car: one per actuated suspension `<prefix>suspension`, measured by the body
/// point above it (`<prefix>body.*`, a quarter car's own `body.*`), its wheel (`<prefix>wheel.v`,
/// where the suspension rests on one) and the suspension's own velocity.
pub fn corners(model: &Model) -> Result<Vec<Corner>> {
    let has = |name: &str| model.output(name).is_some();
    let mut corners = Vec::new();
    for (element, e) in model.elements.iter().enumerate().filter(|(_, e)| e.kind == ElementKind::Suspension && e.kind.has_actuator()) {
        let prefix = e.name.strip_suffix("suspension").unwrap_or_default().to_string();
        let measured: Vec<(&'static str, String)> = ["body.v", "body.a", "wheel.v", "suspension.velocity"]
            .into_iter()
            .map(|m| (m, format!("{prefix}{m}")))
            .filter(|(_, output)| has(output))
            .collect();
        if measured.iter().filter(|(input, _)| *input != "wheel.v").count() < 3 {
            return Err(Error::Invalid(format!(
                "{}: the suspension {} has no {prefix}body.v/a outputs above it to control",
                model.name, e.name
            )));
        }
        corners.push(Corner { element, prefix, measured });
    }
    Ok(corners)
}

/// What the controllers could not measure on this model, for a note when it is packaged: the
/// suspensions without the body point their corner is measured at.
pub fn unmeasured(model: &Model) -> Option<String> {
    let missing: Vec<String> = model
        .elements
        .iter()
        .filter(|e| e.kind == ElementKind::Suspension && e.kind.has_actuator())
        .map(|e| e.name.strip_suffix("suspension").unwrap_or_default())
        .filter(|prefix| model.output(&format!("{prefix}body.v")).is_none())
        .map(|prefix| format!("{prefix}body"))
        .collect();
    (!missing.is_empty()).then(|| {
        format!(
            "{}: the controllers (ride --controller, compare, simulate --controller) measure each suspension <corner>suspension at a point <corner>body above it; add [[points]] named {} to control this car",
            model.name,
            missing.join(", ")
        )
    })
}

/// The model with an ideal linear law closing every corner's actuator: skyhook
/// `F = -c_sky v_body`, groundhook `F = c_ground v_wheel`, as [`Feedback`] of the velocity the
/// controller measures, with the gain the new parameter `controller.skyhook.damping` or
/// `controller.groundhook.damping` (the controller's default). The actuator acts on both ends
/// of its suspension, so neither law is a damper to the ground alone: the wheel (skyhook) or
/// the body (groundhook) takes the reaction.
pub fn closed_loop(model: &Model, law: Law) -> Result<Model> {
    let (name, default, measured, sign) = match law {
        Law::Skyhook => ("skyhook", 2500.0, "body.v", 1.0),
        Law::Groundhook => ("groundhook", 1000.0, "wheel.v", -1.0),
        _ => {
            return Err(Error::Invalid(format!(
                "the {} is not a linear law: only skyhook and groundhook close the loop exactly",
                law.name()
            )));
        }
    };
    let parameter = format!("controller.{name}.damping");
    if model.parameter(&parameter).is_some() {
        return Err(Error::Invalid(format!("{} already has {parameter}", model.name)));
    }
    let mut closed = model.clone();
    closed.parameters.push(Parameter {
        name: parameter,
        unit: Unit::NSPerM,
        default,
        bound: Bound::NonNegative,
        description: format!("Gain of the ideal {name} law at every corner"),
    });
    let gain = closed.parameters.len() - 1;
    for corner in corners(model)? {
        let output = corner.measured.iter().find(|(m, _)| *m == measured).map(|(_, o)| o.as_str());
        let output = output.ok_or_else(|| {
            Error::Invalid(format!("{}: the suspension {}suspension has no {measured} to feed back", model.name, corner.prefix))
        })?;
        let quantity = model.output(output).map(|o| model.outputs[o].quantity);
        let geometry: Geometry = match quantity {
            Some(Quantity::Velocity(i)) => vec![(i, Expr::Number(sign))],
            // A point's velocity (a body point for the skyhook, a beam axle's wheel point for
            // the groundhook): its geometry, over the parameters, with the law's sign.
            Some(Quantity::Point(k, 1)) if sign > 0.0 => model.points[k].geometry.clone(),
            Some(Quantity::Point(k, 1)) => model.points[k].geometry.iter().map(|(i, e)| (*i, Expr::Negate(Box::new(e.clone())))).collect(),
            _ => return Err(Error::Invalid(format!("{}: {output} is not a velocity, so the {name} law cannot feed it back", model.name))),
        };
        closed.feedback.push(Feedback { element: corner.element, gain, geometry });
    }
    Ok(closed)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAINS: Gains = Gains { skyhook: 2500.0, groundhook: 1000.0, damper_min: 200.0, damper_max: 4000.0 };

    #[test]
    fn semi_active_laws_only_dissipate_and_stay_in_range() {
        let mut seed = 1u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..100_000 {
            let m = Measured { body_v: next(), body_a: 10.0 * next(), wheel_v: next(), suspension_v: next() };
            for law in [Law::SemiSkyhook, Law::AccelerationDriven] {
                let c = command(law, &GAINS, &m);
                assert!(c.force * m.suspension_v <= 0.0, "{law:?} injects power at {m:?}");
                assert!((GAINS.damper_min..=GAINS.damper_max).contains(&c.damping), "{law:?}: c = {}", c.damping);
            }
        }
    }

    #[test]
    fn the_clipped_skyhook_gives_the_skyhook_force_where_a_damper_can() {
        // v_body ė > 0 and c_sky v_b / ė = 2500 · 0.2 / 0.4 = 1250 within [200, 4000].
        let m = Measured { body_v: 0.2, suspension_v: 0.4, ..Measured::default() };
        assert_eq!(command(Law::SemiSkyhook, &GAINS, &m).force, command(Law::Skyhook, &GAINS, &m).force);
        // Opposite signs: the damper would have to push; it gives its least damping.
        let m = Measured { body_v: 0.2, suspension_v: -0.4, ..Measured::default() };
        assert_eq!(command(Law::SemiSkyhook, &GAINS, &m), Command { force: 200.0 * 0.4, damping: 200.0 });
    }

    #[test]
    fn bad_gains_and_laws_are_refused() {
        assert!(Law::from_code(5).is_err() && Law::from_code(-1).is_err());
        assert!(Gains { damper_min: 5000.0, ..GAINS }.check().unwrap_err().to_string().contains("exceeds damper.max"));
        assert!(Gains { skyhook: -1.0, ..GAINS }.check().unwrap_err().to_string().contains("skyhook.damping = -1"));
    }

    /// A wheel that is a point of an axle (a beam axle's) is fed back as the same velocity as
    /// a wheel that is a coordinate: the groundhook's closed loops are one system.
    #[test]
    fn the_groundhook_feeds_back_a_wheel_point_as_a_wheel_coordinate() {
        let text = BEAM_CORNER;
        let as_point =
            closed_loop(&crate::models::parse("BeamCorner.toml", text).expect("a valid model"), Law::Groundhook).expect("a closed loop");
        let plain = text.replace("body = \"axle\"", "body = \"wheel\"").replace("axle.", "wheel.");
        let plain =
            plain[..plain.find("[[points]]").expect("a point")].to_owned() + &plain[plain.find("[[elements]]").expect("elements")..];
        let as_coordinate =
            closed_loop(&crate::models::parse("plain.toml", &plain).expect("a valid model"), Law::Groundhook).expect("a closed loop");
        let a = |m: &Model| crate::assembly::StateSpace::new(m, &m.defaults()).a;
        assert_eq!(a(&as_point), a(&as_coordinate));
    }

    const BEAM_CORNER: &str = r#"name = "BeamCorner"
description = "A quarter car whose wheel is a point of its axle"

[[coordinates]]
body = "body"
motion = "bounce"
inertia = { name = "body.mass", default = 250 }

[[coordinates]]
body = "axle"
motion = "bounce"
inertia = { name = "axle.mass", default = 40 }

[[roads]]
name = "road"
label = "wheel"

[[points]]
name = "wheel"
label = "the wheel on the axle"
geometry = { "axle.z" = 1 }

[[elements]]
name = "suspension"
kind = "suspension"
geometry = { "body.z" = 1, "axle.z" = -1 }
stiffness = 25000
damping = 1500

[[elements]]
name = "tire"
kind = "tire"
geometry = { "axle.z" = 1 }
road = "road"
stiffness = 150000
"#;
}
