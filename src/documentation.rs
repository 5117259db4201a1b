//! The `documentation/index.html` of an FMU: for a car its equations, elements, default
//! matrices and natural frequencies; for every unit the full variable table, capabilities and
//! log categories.

use std::fmt::Write;

use nalgebra::DMatrix;

use ridefmu_core::assembly::{Mechanics, Modes};
use ridefmu_core::model::Model;
use ridefmu_runtime::fmu::{Causality, Definition, Edition, Start};
use ridefmu_runtime::{fmi2, fmi3};

/// Text for HTML content and attribute values.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn matrix(title: &str, m: &DMatrix<f64>) -> String {
    let mut html = format!("<figure><figcaption>{title}</figcaption><table class=\"matrix\">");
    for r in 0..m.nrows() {
        html += "<tr>";
        for c in 0..m.ncols() {
            let _ = write!(html, "<td>{}</td>", m[(r, c)]);
        }
        html += "</tr>";
    }
    html + "</table></figure>"
}

/// `g` of an element in words, e.g. `body.z - front.distance·body.pitch - front.wheel.z`.
fn geometry(model: &Model, element: usize) -> String {
    let e = &model.elements[element];
    let name_of = |p: usize| model.parameters[p].name.clone();
    let mut terms = Vec::new();
    for (i, coefficient) in &e.geometry {
        let name = &model.states[*i].0;
        terms.push(match coefficient {
            ridefmu_core::model::Expr::Number(c) if *c == 1.0 => format!("+ {name}"),
            ridefmu_core::model::Expr::Number(c) if *c == -1.0 => format!("- {name}"),
            ridefmu_core::model::Expr::Number(c) => format!("{c:+} {name}"),
            other => format!("+ ({})·{name}", other.display(&name_of)),
        });
    }
    if let Some(r) = e.road {
        terms.push(format!("- {}.z", model.roads[r].name));
    }
    let text = terms.join(" ");
    text.strip_prefix("+ ").unwrap_or(&text).to_string()
}

/// The function names and capability flags a page speaks of, per FMI version.
struct Api {
    version: &'static str,
    do_step: &'static str,
    error: &'static str,
    exit_initialization: &'static str,
    set_real: &'static str,
    /// How a master makes inputs linear over a step.
    slopes: &'static str,
    /// The capability table: flag, value.
    flags: Vec<(&'static str, String)>,
    categories: &'static [(&'static str, &'static str)],
}

fn api(definition: &Definition, edition: Edition) -> Api {
    let own = &definition.table.capabilities;
    match edition {
        Edition::Fmi2 => {
            let c = &fmi2::CAPABILITIES;
            Api {
                version: "2.0",
                do_step: "fmi2DoStep",
                error: "fmi2Error",
                exit_initialization: "fmi2ExitInitializationMode",
                set_real: "fmi2SetReal",
                slopes: "when their first derivatives <code>u̇</code> are set with <code>fmi2SetRealInputDerivatives</code>",
                flags: vec![
                    ("canHandleVariableCommunicationStepSize", c.can_handle_variable_communication_step_size.to_string()),
                    ("canInterpolateInputs", own.can_interpolate_inputs.to_string()),
                    ("maxOutputDerivativeOrder", own.max_output_derivative_order.to_string()),
                    ("canGetAndSetFMUstate", c.can_get_and_set_fmu_state.to_string()),
                    ("canSerializeFMUstate", c.can_serialize_fmu_state.to_string()),
                    ("providesDirectionalDerivative", own.provides_directional_derivative.to_string()),
                    ("Model Exchange", c.model_exchange.to_string()),
                ],
                categories: &fmi2::LOG_CATEGORIES,
            }
        }
        Edition::Fmi3 => {
            let c = &fmi3::CAPABILITIES;
            Api {
                version: "3.0",
                do_step: "fmi3DoStep",
                error: "fmi3Error",
                exit_initialization: "fmi3ExitInitializationMode",
                set_real: "fmi3SetFloat64",
                slopes: "when the importer sets their values at the step's end in the intermediate update that <code>fmi3DoStep</code> calls back for (inputs registered as <code>requiredIntermediateVariables</code>)",
                flags: vec![
                    ("canHandleVariableCommunicationStepSize", c.can_handle_variable_communication_step_size.to_string()),
                    ("providesIntermediateUpdate", own.can_interpolate_inputs.to_string()),
                    ("recommendedIntermediateInputSmoothness", fmi3::description::INTERMEDIATE_INPUT_SMOOTHNESS.to_string()),
                    ("maxOutputDerivativeOrder", own.max_output_derivative_order.to_string()),
                    ("canGetAndSetFMUState", c.can_get_and_set_fmu_state.to_string()),
                    ("canSerializeFMUState", c.can_serialize_fmu_state.to_string()),
                    ("providesDirectionalDerivatives", own.provides_directional_derivative.to_string()),
                    ("providesAdjointDerivatives", own.provides_directional_derivative.to_string()),
                    ("hasEventMode", c.has_event_mode.to_string()),
                    ("Model Exchange", "true".to_string()),
                ],
                categories: &fmi3::LOG_CATEGORIES,
            }
        }
    }
}

pub fn documentation(definition: &Definition, edition: Edition) -> String {
    let api = api(definition, edition);
    let table = &definition.table;
    let mut html = String::new();
    let _ = write!(
        html,
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>
body {{ font-family: system-ui, sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; line-height: 1.45; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; }}
td, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
th {{ background: #eee; }}
table.matrix td {{ border: none; text-align: right; font-family: monospace; }}
figure {{ display: inline-block; margin: 0 2em 1em 0; }}
code {{ background: #f4f4f4; padding: 0 0.2em; }}
</style></head><body>
<h1>{name}</h1>
<p>{description}. FMI {version} FMU for Co-Simulation and Model Exchange.</p>
"#,
        name = table.name,
        description = escape(&table.description),
        version = api.version,
    );
    if let Some(model) = definition.model() {
        html += &car(model, &api);
    }
    html += &common(definition, &api);
    html
}

/// Equations, elements, matrices and modes of a ride model at its defaults.
fn car(model: &Model, api: &Api) -> String {
    let parameters = model.defaults();
    let mech = Mechanics::assemble(model, &parameters);
    let modes = Modes::new(&mech);
    let mut html = String::new();
    let _ = write!(
        html,
        r#"<h2>Equations</h2>
<p>Coordinates <code>q = [{coords}]</code> are vertical displacements (m) and angles (rad) from static
equilibrium, positive up, so gravity does not appear. Each element is a linear spring <code>k</code>
with a parallel damper <code>c</code>; its extension is <code>e = g·q</code> (minus the road elevation
for an element that rests on the road) and its force on the system is <code>-(k e + c_eff ė)</code>
along <code>g</code>, with <code>c_eff = c + rayleigh.beta · k</code>. Assembly:</p>
<p><code>M q̈ + C q̇ + K q = K_r z_road + C_r v_road</code>,
<code>K = Σ k g gᵀ</code>, <code>C = Σ c_eff g gᵀ + rayleigh.alpha · M</code>,
<code>K_r = Σ k g</code> and <code>C_r = Σ c_eff g</code> over the elements on each road.</p>
<p>In state space, <code>x = [q, q̇]</code>, <code>u = [{inputs}]</code>:
<code>ẋ = A x + B u</code>, outputs <code>y = C x + D u</code>. In Co-Simulation
<code>{do_step}</code> advances <code>x⁺ = Φ(h) x + Γ(h) u + S(h) u̇</code>, the three matrices
read off the exponential of the generator of <code>[x, u, u̇]</code>: exact for inputs held over
the step, or linear over it {slopes}, at any step size, variable steps included. They are
computed once per step size and parameter set. In Model Exchange the same <code>x</code> are the
continuous states (the displacement and velocity outputs) and <code>der(...)</code> their
derivatives.</p>
<h2>Elements</h2>
<table><tr><th>element</th><th>kind</th><th>extension e</th><th>stiffness</th><th>damping</th></tr>
"#,
        do_step = api.do_step,
        slopes = api.slopes,
        coords = model.states[..model.dof()].iter().map(|s| s.0.as_str()).collect::<Vec<_>>().join(", "),
        inputs = model.inputs.iter().map(|i| i.name.as_str()).collect::<Vec<_>>().join(", "),
    );
    for (i, e) in model.elements.iter().enumerate() {
        let damping = e.damping.as_ref().map_or("(Rayleigh only)".to_string(), |d| d.names(&model.parameters));
        let _ = writeln!(
            html,
            "<tr><td>{}</td><td>{:?}</td><td><code>{}</code></td><td>{}</td><td>{}</td></tr>",
            escape(&e.label),
            e.kind,
            escape(&geometry(model, i)),
            e.stiffness.names(&model.parameters),
            damping
        );
    }
    html += "</table>\n<h2>Matrices at the default parameters</h2>\n";
    html += &matrix("M", &DMatrix::from_diagonal(&mech.mass));
    html += &matrix("K", &mech.stiffness);
    html += &matrix("C", &mech.damping);
    html += &matrix("K_r", &mech.road_stiffness);
    html += &matrix("C_r", &mech.road_damping);
    html += "\n<h2>Modes at the default parameters</h2>\n<table><tr><th>mode</th><th>ω (rad/s)</th><th>f (Hz)</th><th>ζ</th></tr>\n";
    for (k, (w, z)) in modes.omega.iter().zip(&modes.zeta).enumerate() {
        let _ = writeln!(html, "<tr><td>{}</td><td>{w:.4}</td><td>{:.4}</td><td>{z:.4}</td></tr>", k + 1, w / std::f64::consts::TAU);
    }
    html += "</table>\n";
    html
}

/// How to use a car FMU, beyond what every unit shares ({exit} and {error} name the FMI
/// version's functions).
const CAR_USE: &str = "<li>Physical parameters are tunable: a change between steps takes effect from the next step, the
state stays continuous. Values must be finite; masses, inertias and distances &gt; 0; stiffnesses,
dampings and Rayleigh coefficients ≥ 0. A refused value changes nothing and the call returns
<code>{error}</code> with a logged reason.</li>
<li>Start from a displaced state by setting <code>start.*</code> parameters before
<code>{exit}</code>; <code>modal.omega[k]</code> and <code>modal.zeta[k]</code> give the
modes to compare a free vibration with.</li>
<li>An importer that does not connect <code>…road.v</code> leaves it at 0.</li>";

/// The variable table, use, capabilities and logging of any unit.
fn common(definition: &Definition, api: &Api) -> String {
    let table = &definition.table;
    let mut html = String::from(
        "<h2>Variables</h2>\n<table><tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>unit</th><th>default</th><th>description</th></tr>\n",
    );
    for (vr, v) in table.variables.iter().enumerate() {
        let start = match &v.start {
            None => String::new(),
            Some(Start::Real(x)) => x.to_string(),
            Some(Start::Integer(k)) => k.to_string(),
            Some(Start::String(s)) => format!("\"{s}\""),
        };
        let _ = writeln!(
            html,
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{start}</td><td>{}</td></tr>",
            escape(&v.name),
            v.causality,
            v.variability,
            escape(v.unit.map_or("", |u| u.name())),
            escape(&v.description)
        );
    }
    let logging = if api.version == "2.0" {
        "Every rejected call logs a message naming the function, the variable and the value (errors are logged whatever the importer switched on)."
    } else {
        "Every rejected call logs a message naming the function, the variable and the value, while logging is on (loggingOn, or fmi3SetDebugLogging: FMI 3.0 forbids logging otherwise); the instance is then Terminated, its values readable, and an FMU state or fmi3Reset takes it back."
    };
    let derivatives = if api.version == "2.0" {
        "Input derivatives (order 1) apply to the coming step only: afterwards the inputs stand at\ntheir values at the new time and the derivatives are 0."
    } else {
        "Input values set in the intermediate update at a step's end make the inputs linear over that step; afterwards they stand at those values."
    };
    let _ = write!(
        html,
        r#"</table>
<h2>Use</h2>
<ul>
{own_use}
<li>{derivatives} Output derivatives up to order {mo} and
directional derivatives (with respect to states and inputs) are exact.</li>
<li>FMU states hold the whole instance and serialize to versioned, checksummed bytes that only
an instance of the same model, interface and FMI version accepts.</li>
<li>{calc} calculated parameters; outputs read after <code>{set}</code> of inputs reflect those inputs.</li>
</ul>
<h2>Capabilities</h2>
<table>
"#,
        set = api.set_real,
        mo = definition.table.capabilities.max_output_derivative_order,
        calc = table.count(Causality::CalculatedParameter),
        own_use = definition.usage().unwrap_or(CAR_USE).replace("{exit}", api.exit_initialization).replace("{error}", api.error),
    );
    for (flag, value) in &api.flags {
        let _ = writeln!(html, "<tr><td>{flag}</td><td>{value}</td></tr>");
    }
    let _ = write!(html, "</table>\n<h2>Logging</h2>\n<p>{logging} Categories:</p>\n<ul>\n");
    for (name, description) in api.categories {
        let _ = writeln!(html, "<li><code>{name}</code>: {}</li>", escape(description));
    }
    let _ = write!(html, "</ul>\n<p>GUID <code>{}</code>.</p>\n</body></html>\n", table.guid);
    html
}
