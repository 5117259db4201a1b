//! The suspension controller unit: one corner's control law ([`ridefmu_core::control`]) as an FMU
//! (interface in `shared/spec/fmu-interface.md`, section "SuspensionController"). It has no
//! state: its outputs are functions of the inputs now, so it steps by keeping the time and
//! follows the inputs' slopes for the output derivatives.

use std::sync::Arc;

use super::state::{Reader, Writer};
use super::{Capabilities, Known, Role, Start, Table, Type, Unit, Unknown, Usage, Variable};
use ridefmu_core::control::{self, Command, Gains, Law, Measured};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::si::Unit as SiUnit;

/// What the controller unit's resource file says.
pub const RESOURCE: &str =
    "# The suspension controller of ridefmu: one corner's active or semi-active control law.\nunit = \"SuspensionController\"\n";

/// How to use the controller FMU, for its documentation page ({exit} and {error} name the FMI
/// version's functions).
pub const USE: &str = "<li>One instance per corner. Connect the car's body point above the corner (<code>body.v</code>,
<code>body.a</code>; a quarter car's own <code>body.*</code>), its <code>wheel.v</code> and its
<code>suspension.velocity</code> to the inputs of the same names, and <code>force</code> to the car's
<code>suspension.force</code>.</li>
<li>Choose the law with <code>law</code>: 0 off, 1 ideal skyhook, 2 semi-active skyhook (clipped, Karnopp),
3 groundhook, 4 acceleration-driven damper (Savaresi). The semi-active laws command a damper
(<code>damping</code>, within [<code>damper.min</code>, <code>damper.max</code>]) that only dissipates: set the car's
own <code>suspension.damping</code> to 0.</li>
<li>A negative or non-finite coefficient, an unknown law, or a change that puts <code>damper.min</code> above
<code>damper.max</code> (set both in one call to move the range past itself) make the call return
<code>{error}</code> with a logged reason and change nothing.</li>";

/// The inputs are linear over a step (first-order hold); the output derivative of order 1 is
/// the Jacobian times the input slopes where the law is smooth.
const CAPABILITIES: Capabilities =
    Capabilities { can_interpolate_inputs: true, max_output_derivative_order: 1, provides_directional_derivative: true };

const INPUTS: [(&str, SiUnit, &str); 4] = [
    ("body.v", SiUnit::MPerS, "Vertical velocity of the body point above the corner"),
    ("body.a", SiUnit::MPerS2, "Vertical acceleration of the body point above the corner"),
    ("wheel.v", SiUnit::MPerS, "Vertical velocity of the corner's wheel"),
    ("suspension.velocity", SiUnit::MPerS, "Extension rate of the corner's suspension (the damper's velocity), positive extending"),
];

/// Real parameters: name, default (the interface's), description; all in N.s/m, all >= 0.
const REALS: [(&str, f64, &str); 4] = [
    ("skyhook.damping", 2500.0, "Skyhook damping c_sky: the ideal law's force is -c_sky body.v"),
    ("groundhook.damping", 1000.0, "Groundhook damping c_ground: the ideal law's force on the wheel is -c_ground wheel.v"),
    ("damper.min", 200.0, "Least damping of the semi-active damper"),
    ("damper.max", 4000.0, "Most damping of the semi-active damper"),
];

const DEFAULT_LAW: Law = Law::SemiSkyhook;

const FORCE: usize = 0;
const DAMPING: usize = 1;

/// The variable table, in the order of the interface table: inputs, parameters, outputs.
pub fn table(resource: String) -> Table {
    let mut vars: Vec<Variable> = INPUTS
        .iter()
        .enumerate()
        .map(|(i, (name, unit, description))| Variable {
            start: Some(Start::Real(0.0)),
            ..Variable::new(*name, *description, Type::Real, Usage::INPUT, Some(*unit), Role::Input(i))
        })
        .collect();
    let codes: Vec<String> = Law::ALL.iter().map(|l| format!("{} {}", *l as i32, l.name())).collect();
    vars.push(Variable {
        start: Some(Start::Integer(DEFAULT_LAW as i32)),
        min: Some(0.0),
        max: Some((Law::ALL.len() - 1) as f64),
        ..Variable::new(
            "law",
            format!("Control law: {}", codes.join(", ")),
            Type::Integer,
            Usage::TUNABLE_PARAMETER,
            None,
            Role::Parameter(0),
        )
    });
    for (i, (name, default, description)) in REALS.iter().enumerate() {
        vars.push(Variable {
            start: Some(Start::Real(*default)),
            min: Some(0.0),
            ..Variable::new(*name, *description, Type::Real, Usage::TUNABLE_PARAMETER, Some(SiUnit::NSPerM), Role::Parameter(i))
        });
    }
    let output =
        |name: &str, description: &str, unit, o| Variable::new(name, description, Type::Real, Usage::OUTPUT, Some(unit), Role::Output(o));
    vars.push(output(
        "force",
        "Actuator force, positive extending the suspension: wire it to the car's suspension.force",
        SiUnit::N,
        FORCE,
    ));
    vars.push(output(
        "damping",
        "Damping the semi-active laws command (within damper.min to damper.max); 0 for the other laws",
        SiUnit::NSPerM,
        DAMPING,
    ));
    Table::new(
        "SuspensionController".into(),
        "Suspension controller for one corner: off, ideal skyhook, semi-active skyhook, groundhook or acceleration-driven damper".into(),
        vars,
        CAPABILITIES,
        resource,
    )
}

/// The controller running behind an FMU instance.
#[derive(Clone)]
pub struct Controller {
    table: Arc<Table>,
    law: Law,
    gains: Gains,
    /// The measured values, in input order.
    inputs: [f64; 4],
    /// The inputs' slopes over the coming step, in input order.
    slopes: [f64; 4],
    time: f64,
}

fn gains(values: [f64; 4]) -> Gains {
    Gains { skyhook: values[0], groundhook: values[1], damper_min: values[2], damper_max: values[3] }
}

fn gain_values(g: &Gains) -> [f64; 4] {
    [g.skyhook, g.groundhook, g.damper_min, g.damper_max]
}

fn measured(values: [f64; 4]) -> Measured {
    Measured { body_v: values[0], body_a: values[1], wheel_v: values[2], suspension_v: values[3] }
}

impl Controller {
    pub fn new(table: Arc<Table>) -> Controller {
        Controller { table, law: DEFAULT_LAW, gains: gains(REALS.map(|r| r.1)), inputs: [0.0; 4], slopes: [0.0; 4], time: 0.0 }
    }

    fn command(&self) -> Command {
        control::command(self.law, &self.gains, &measured(self.inputs))
    }

    /// `∂(damping)/∂inputs`: nonzero only for the clipped skyhook inside its range, where
    /// `c = c_sky v_body / ė`.
    fn damping_partials(&self) -> [f64; 4] {
        let m = &measured(self.inputs);
        let partials = control::partials(self.law, &self.gains, m);
        if self.law == Law::SemiSkyhook && partials[0] != 0.0 {
            let e = m.suspension_v;
            [self.gains.skyhook / e, 0.0, 0.0, -self.gains.skyhook * m.body_v / (e * e)]
        } else {
            [0.0; 4]
        }
    }

    fn partials(&self, o: usize) -> [f64; 4] {
        if o == FORCE { control::partials(self.law, &self.gains, &measured(self.inputs)) } else { self.damping_partials() }
    }
}

impl Unit for Controller {
    fn table(&self) -> &Arc<Table> {
        &self.table
    }

    fn reset(&mut self) {
        *self = Controller::new(self.table.clone());
    }

    fn real(&mut self, role: Role) -> f64 {
        match role {
            Role::Parameter(i) => gain_values(&self.gains)[i],
            Role::Input(i) => self.inputs[i],
            Role::Output(o) => self.output(o),
            _ => unreachable!("the controller has no states or calculated parameters"),
        }
    }

    fn output(&mut self, o: usize) -> f64 {
        let c = self.command();
        if o == FORCE { c.force } else { c.damping }
    }

    fn set_reals(&mut self, changes: &[(Role, f64)]) -> Result<()> {
        let (mut coefficients, mut inputs) = (gain_values(&self.gains), self.inputs);
        for &(role, value) in changes {
            match role {
                Role::Parameter(i) => coefficients[i] = value,
                Role::Input(i) if value.is_finite() => inputs[i] = value,
                Role::Input(i) => return Err(Error::NotFinite { what: INPUTS[i].0.into(), value }),
                _ => unreachable!("the FMI layer sets parameters and inputs only"),
            }
        }
        // The range too, on every call: the law needs it whenever an output is read.
        let gains = gains(coefficients);
        gains.check()?;
        self.gains = gains;
        self.inputs = inputs;
        Ok(())
    }

    fn inputs_mut(&mut self) -> &mut [f64] {
        &mut self.inputs
    }

    fn integer(&self, _role: Role) -> i32 {
        self.law as i32
    }

    fn set_integers(&mut self, changes: &[(Role, i32)]) -> Result<()> {
        if let Some(&(_, code)) = changes.last() {
            // Every value given is checked; the last one counts.
            for &(_, k) in changes {
                Law::from_code(k)?;
            }
            self.law = Law::from_code(code)?;
        }
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// Without a state, a step moves the inputs along their slopes to the step's end (where a
    /// master sets them next anyway) and the time.
    fn step(&mut self, start: f64, h: f64) -> Result<()> {
        for (x, s) in self.inputs.iter_mut().zip(&mut self.slopes) {
            *x += *s * h;
            *s = 0.0;
        }
        self.time = start + h;
        Ok(())
    }

    fn set_input_slopes(&mut self, slopes: &[(usize, f64)]) {
        for &(i, s) in slopes {
            self.slopes[i] = s;
        }
    }

    /// `dy/dt = ∂y/∂u · u̇` where the law is smooth; inputs linear over the step have no
    /// higher derivatives.
    fn output_derivative(&mut self, o: usize, order: u32) -> f64 {
        if order > 1 {
            return 0.0;
        }
        self.partials(o).iter().zip(&self.slopes).map(|(p, s)| p * s).sum()
    }

    fn states(&self) -> &[f64] {
        &[]
    }

    fn set_states(&mut self, _x: &[f64]) -> Result<()> {
        Ok(())
    }

    fn derivative(&mut self, _j: usize) -> f64 {
        unreachable!("the controller has no states")
    }

    fn partial(&mut self, unknown: Unknown, known: Known) -> f64 {
        match (unknown, known) {
            (Unknown::Output(o), Known::Input(i)) => self.partials(o)[i],
            _ => unreachable!("the controller has no states"),
        }
    }

    /// Coefficients and measurements at which the generic analysis of the dependencies
    /// ([`super::structure`]) meets every side of every switch: its value sets 3 and 4, and
    /// its set 2 and that value times 1.25, put the suspension's velocity or the body
    /// acceleration on opposite signs (the acceleration's sign alternates in `g` for that),
    /// and the clipped skyhook at its most damping at one and inside its range or at its least
    /// at the other.
    fn generic(&self, role: Role, g: f64) -> f64 {
        match role {
            Role::Parameter(i) => [1250.0, 1000.0, 200.0, 4000.0][i] * g,
            Role::Input(0) => g - 0.5,
            Role::Input(1) => (g - 0.64) * (g - 1.2),
            Role::Input(2) => g,
            Role::Input(_) => g - 1.0,
            _ => g,
        }
    }

    fn save(&self, out: &mut Writer) {
        out.i32(self.law as i32);
        out.f64s(&gain_values(&self.gains));
        out.f64s(&self.inputs);
        out.f64s(&self.slopes);
        out.f64(self.time);
    }

    fn load(&self, r: &mut Reader) -> Result<Controller> {
        let law = r.i32()?;
        let (gains, inputs, slopes, time) = (r.f64s()?, r.f64s()?, r.f64s()?, r.f64()?);
        if gains.len() != 4 || inputs.len() != 4 || slopes.len() != 4 {
            return Err(Error::Invalid("the saved sizes do not fit the controller".into()));
        }
        // The same checks as the setters, so that a doctored state cannot hold what a call
        // could not set.
        let mut controller = Controller::new(self.table.clone());
        controller.set_integers(&[(Role::Parameter(0), law)])?;
        let changes: Vec<(Role, f64)> =
            (0..4).map(|i| (Role::Parameter(i), gains[i])).chain((0..4).map(|i| (Role::Input(i), inputs[i]))).collect();
        controller.set_reals(&changes)?;
        if !slopes.iter().chain([&time]).all(|x| x.is_finite()) {
            return Err(Error::Invalid("the saved state holds a value that is not finite".into()));
        }
        controller.slopes.copy_from_slice(&slopes);
        controller.time = time;
        Ok(controller)
    }
}
