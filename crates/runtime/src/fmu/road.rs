//! The road unit: the road elevation and its time derivative under the four wheels of a car
//! driving at `vehicle.speed` (interface in `shared/spec/fmu-interface.md`, section "Road").
//! The profile itself is [`ridefmu_core::road`]; this module is its variable table and running unit.
//!
//! The distance driven is the unit's one continuous state (`der(distance) = vehicle.speed`), so
//! the unit runs in Model Exchange too. Its parameters are fixed: the profile is built once, at
//! the end of initialization, from them.

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::state::{Reader, Writer};
use super::{Capabilities, Known, Role, Start, Table, Type, Unit, Unknown, Usage, Variable};
use ridefmu_core::analysis::ride::ROAD_CLASSES;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Bound;
use ridefmu_core::road::iso8608::{Spectrum, Synthesis};
use ridefmu_core::road::measured::Measured;
use ridefmu_core::road::{Point, Profile, Side, Tracks};
use ridefmu_core::si::Unit as SiUnit;

/// What the road unit's resource file says.
pub const RESOURCE: &str = "# The road unit of ridefmu: elevation and vertical velocity under four wheels.\nunit = \"Road\"\n";

/// How to use the road FMU, for its documentation page ({exit} and {error} name the FMI
/// version's functions).
pub const USE: &str = "<li>Choose the profile with <code>profile</code> and its parameters before
<code>{exit}</code> (they are fixed); the road is built then. A refused value, a missing or
malformed file (reported with its line) or parameters that do not fit together make the call return
<code>{error}</code> with a logged reason and change nothing.</li>
<li>The ISO 8608 road is a sample of the Gaussian process of its class, synthesized from <code>seed</code> on a
grid of <code>iso8608.spacing</code> and linear in between; stepping from sample to sample (a step of
spacing / speed) keeps the road linear over every step, which a car's first-order hold follows exactly.</li>
<li>Connect <code>front.left.*</code> to a quarter car's <code>road.*</code>; <code>front.left.*</code> and
<code>rear.left.*</code> to a bicycle car's <code>front.road.*</code> and <code>rear.road.*</code> (with
<code>wheelbase</code> = front.distance + rear.distance); <code>front.left.*</code> and <code>front.right.*</code>
to a half car's <code>left.road.*</code> and <code>right.road.*</code>.</li>
<li><code>vehicle.speed</code> may vary (with its derivative, the distance follows exactly); it must stay ≥ 0.</li>";

/// The speed at which a default road is driven: 50 km/h.
pub const DEFAULT_SPEED: f64 = 50.0 / 3.6;

/// Velocities and accelerations of the profile at the current speed are exact to order 2.
const CAPABILITIES: Capabilities =
    Capabilities { can_interpolate_inputs: true, max_output_derivative_order: 2, provides_directional_derivative: true };

/// A Real parameter: name, unit, default, bound, description.
type RealParameter = (&'static str, SiUnit, f64, Bound, &'static str);

const WHEELBASE: usize = 0;
const TRACK: usize = 1;
const AMPLITUDE: usize = 2;
const WAVELENGTH: usize = 3;
const GD0: usize = 4;
const WAVINESS: usize = 5;
const N_MIN: usize = 6;
const N_MAX: usize = 7;
const SPACING: usize = 8;
const LENGTH: usize = 9;
const BUMP_HEIGHT: usize = 10;
const BUMP_LENGTH: usize = 11;
const BUMP_DISTANCE: usize = 12;

const REALS: [RealParameter; 13] = [
    (
        "wheelbase",
        SiUnit::M,
        2.87,
        Bound::NonNegative,
        "Distance from the front to the rear axle: the rear wheels see the front's profile that much later",
    ),
    ("track", SiUnit::M, ridefmu_core::road::DEFAULT_TRACK_WIDTH, Bound::Positive, "Distance from the left to the right wheel track"),
    ("harmonic.amplitude", SiUnit::M, 0.01, Bound::Finite, "Amplitude of the harmonic profile (profile = 1)"),
    ("harmonic.wavelength", SiUnit::M, 6.0, Bound::Positive, "Wavelength of the harmonic profile"),
    ("iso8608.Gd0", SiUnit::M3, 0.0, Bound::NonNegative, "Gd(n0) of the ISO 8608 road at n0 = 0.1 cycles/m; > 0 overrides the class"),
    ("iso8608.waviness", SiUnit::One, 2.0, Bound::Positive, "Waviness w of Gd(n) = Gd(n0) (n/n0)^-w"),
    ("iso8608.nMin", SiUnit::PerM, 0.011, Bound::Positive, "Lowest spatial frequency of the random road, cycles/m"),
    (
        "iso8608.nMax",
        SiUnit::PerM,
        2.83,
        Bound::Positive,
        "Highest spatial frequency of the random road, cycles/m (below 1/(2 iso8608.spacing))",
    ),
    ("iso8608.spacing", SiUnit::M, 0.01, Bound::Positive, "Distance between the random road's samples; it is linear in between"),
    (
        "iso8608.length",
        SiUnit::M,
        10000.0,
        Bound::Positive,
        "Least length of the random road: it repeats after the next power of two of length/spacing samples",
    ),
    ("bump.height", SiUnit::M, 0.08, Bound::Finite, "Height of the half-sine bump (profile = 3)"),
    ("bump.length", SiUnit::M, 0.5, Bound::Positive, "Length of the bump along the road"),
    ("bump.distance", SiUnit::M, 10.0, Bound::Finite, "Distance along the road where the bump starts"),
];

const PROFILE: usize = 0;
const CLASS: usize = 1;
const SEED: usize = 2;
const TRACKS: usize = 3;

/// An Integer parameter: name, default, admissible range, description.
type IntegerParameter = (&'static str, i32, Option<(i32, i32)>, &'static str);

const INTEGERS: [IntegerParameter; 4] = [
    ("profile", 2, Some((0, 4)), "Road profile: 0 flat, 1 harmonic, 2 ISO 8608 random, 3 half-sine bump, 4 measured (file)"),
    ("iso8608.class", 3, Some((1, 8)), "ISO 8608 road class 1..8 = A..H (used while iso8608.Gd0 = 0)"),
    ("seed", 1, None, "Seed of the random road: the same seed gives the same road"),
    ("tracks", 3, Some((1, 3)), "Left and right tracks of the random road: 1 identical, 2 independent, 3 isotropic surface"),
];

/// Wheel positions in output order, with the distance behind the front axle (in wheelbases).
const WHEELS: [(&str, Side, f64); 4] =
    [("front.left", Side::Left, 0.0), ("front.right", Side::Right, 0.0), ("rear.left", Side::Left, 1.0), ("rear.right", Side::Right, 1.0)];
const DISTANCE_OUTPUT: usize = 8;

/// The variable table: the input, parameters, outputs, then `der(distance)`.
pub fn table(resource: String) -> Table {
    let mut vars = vec![Variable {
        start: Some(Start::Real(DEFAULT_SPEED)),
        min: Some(0.0),
        ..Variable::new(
            "vehicle.speed",
            "Speed of the car along the road (>= 0)",
            Type::Real,
            Usage::INPUT,
            Some(SiUnit::MPerS),
            Role::Input(0),
        )
    }];
    vars.extend(parameters());
    vars.extend(outputs());
    let distance = vars.len() - 1;
    vars.push(Variable {
        derivative: Some(distance),
        ..Variable::new(
            "der(distance)",
            "Time derivative of distance: the speed",
            Type::Real,
            Usage::CALCULATED_LOCAL,
            Some(SiUnit::MPerS),
            Role::Derivative(0),
        )
    });
    Table::new(
        "Road".into(),
        "Road profile under the four wheels of a car: flat, harmonic, ISO 8608 random, a bump or a measured profile".into(),
        vars,
        CAPABILITIES,
        resource,
    )
}

/// The parameters, in the order of the interface table.
fn parameters() -> Vec<Variable> {
    let parameter = |name: &str, ty, description: &str, role, unit, start| Variable {
        start: Some(start),
        ..Variable::new(name, description, ty, Usage::FIXED_PARAMETER, unit, role)
    };
    let real = |i: usize| {
        let (name, unit, default, bound, description) = REALS[i];
        let description = if bound == Bound::Positive { format!("{description} (> 0)") } else { description.to_string() };
        Variable {
            min: (bound == Bound::NonNegative).then_some(0.0),
            ..parameter(name, Type::Real, &description, Role::Parameter(i), Some(unit), Start::Real(default))
        }
    };
    let integer = |i: usize| {
        let (name, default, range, description) = INTEGERS[i];
        Variable {
            min: range.map(|r| r.0 as f64),
            max: range.map(|r| r.1 as f64),
            ..parameter(name, Type::Integer, description, Role::Parameter(i), None, Start::Integer(default))
        }
    };
    let mut vars = vec![
        real(WHEELBASE),
        real(TRACK),
        parameter(
            "start.distance",
            Type::Real,
            "Distance of the front axle along the road at the start",
            Role::Start(0),
            Some(SiUnit::M),
            Start::Real(0.0),
        ),
        integer(PROFILE),
    ];
    vars.extend([AMPLITUDE, WAVELENGTH].map(real));
    vars.push(integer(CLASS));
    vars.extend([GD0, WAVINESS, N_MIN, N_MAX, SPACING, LENGTH].map(real));
    vars.push(integer(SEED));
    vars.push(integer(TRACKS));
    vars.extend([BUMP_HEIGHT, BUMP_LENGTH, BUMP_DISTANCE].map(real));
    vars.push(parameter(
        "file",
        Type::String,
        "Measured profile (profile = 4): CSV distance,left[,right] in m, or an OpenCRG file (LRFI/LDFI text); relative paths from the FMU's resources folder",
        Role::Parameter(0),
        None,
        Start::String(String::new()),
    ));
    vars
}

/// Elevation and velocity under each wheel, then the distance.
fn outputs() -> Vec<Variable> {
    let output = |name: String, description: String, unit, o| {
        Variable::new(name, description, Type::Real, Usage::OUTPUT, Some(unit), Role::Output(o))
    };
    let mut vars = Vec::new();
    for (w, (wheel, _, behind)) in WHEELS.iter().enumerate() {
        let axle = if *behind > 0.0 { "rear axle, wheelbase behind the front" } else { "front axle" };
        vars.push(output(format!("{wheel}.z"), format!("Road elevation under the {wheel} wheel ({axle}), positive up"), SiUnit::M, 2 * w));
        vars.push(output(
            format!("{wheel}.v"),
            format!("Vertical velocity of the road under the {wheel} wheel: the time derivative of {wheel}.z"),
            SiUnit::MPerS,
            2 * w + 1,
        ));
    }
    vars.push(output("distance".into(), "Distance of the front axle along the road".into(), SiUnit::M, DISTANCE_OUTPUT));
    vars
}

/// The road running behind an FMU instance.
#[derive(Clone)]
pub struct Road {
    table: Arc<Table>,
    /// The FMU's resources folder, where relative file names are looked up.
    resources: Option<Arc<PathBuf>>,
    reals: [f64; REALS.len()],
    integers: [i32; INTEGERS.len()],
    file: CString,
    /// The file's content, read when the name is set.
    measured: Option<Arc<Measured>>,
    start: f64,
    distance: f64,
    speed: f64,
    /// The speed's slope over the coming step.
    acceleration: f64,
    time: f64,
    /// Built from the parameters when first needed; dropped when they change.
    profile: Option<Arc<Profile>>,
}

impl Road {
    pub fn new(table: Arc<Table>, resources: Option<PathBuf>) -> Road {
        Road {
            table,
            resources: resources.map(Arc::new),
            reals: REALS.map(|p| p.2),
            integers: INTEGERS.map(|p| p.1),
            file: CString::default(),
            measured: None,
            start: 0.0,
            distance: 0.0,
            speed: DEFAULT_SPEED,
            acceleration: 0.0,
            time: 0.0,
            profile: None,
        }
    }

    /// `Gd(n0)`: the explicit value, else the class's.
    fn gd0(&self) -> f64 {
        let gd0 = self.reals[GD0];
        if gd0 > 0.0 { gd0 } else { ROAD_CLASSES[(self.integers[CLASS] - 1) as usize].1 }
    }

    fn synthesis(&self) -> Synthesis {
        let tracks = match self.integers[TRACKS] {
            1 => Tracks::Identical,
            2 => Tracks::Independent,
            _ => Tracks::Isotropic { width: self.reals[TRACK] },
        };
        let r = &self.reals;
        Synthesis {
            spectrum: Spectrum { gd0: self.gd0(), waviness: r[WAVINESS], n_min: r[N_MIN], n_max: r[N_MAX] },
            tracks,
            seed: self.integers[SEED],
            spacing: r[SPACING],
            length: r[LENGTH],
        }
    }

    /// The profile the parameters describe. Parameters that do not fit together yet (checked
    /// at the end of initialization) give an empty band or a missing file, hence a flat road.
    fn profile(&mut self) -> &Profile {
        if self.profile.is_none() {
            let r = &self.reals;
            let profile = match self.integers[PROFILE] {
                1 => Profile::Harmonic { amplitude: r[AMPLITUDE], wavelength: r[WAVELENGTH] },
                2 if self.random_misfit().is_none() => {
                    let (left, right) = self.synthesis().profiles();
                    Profile::Sampled { left, right }
                }
                3 => Profile::Bump { height: r[BUMP_HEIGHT], length: r[BUMP_LENGTH], start: r[BUMP_DISTANCE] },
                4 => match &self.measured {
                    Some(m) => {
                        let (left, right) = m.profiles(r[TRACK]);
                        Profile::Sampled { left, right }
                    }
                    None => Profile::Flat,
                },
                _ => Profile::Flat,
            };
            self.profile = Some(Arc::new(profile));
        }
        self.profile.as_ref().expect("built")
    }

    /// The profile under wheel `w` now.
    fn wheel(&mut self, w: usize) -> Point {
        let (_, side, behind) = WHEELS[w];
        let s = self.distance - behind * self.reals[WHEELBASE];
        self.profile().at(side, s)
    }

    fn name(&self, role: Role, ty: Type) -> &str {
        &self.table.variables[self.table.with_role_and_type(role, ty).expect("a role of the table")].name
    }

    /// Where a file name points: absolute, or relative to the resources folder.
    fn locate(&self, name: &str) -> PathBuf {
        let path = Path::new(name);
        match &self.resources {
            Some(folder) if path.is_relative() => folder.join(path),
            _ => path.to_path_buf(),
        }
    }

    /// The largest grid the random road may have: 2^24 samples, 128 MiB per track.
    const MAX_POINTS: usize = 1 << 24;

    /// Why the random road's parameters do not fit together, if they do not.
    fn random_misfit(&self) -> Option<String> {
        let r = &self.reals;
        if r[N_MIN] >= r[N_MAX] {
            return Some(format!("iso8608.nMin = {} must be below iso8608.nMax = {}", r[N_MIN], r[N_MAX]));
        }
        if r[N_MAX] * r[SPACING] >= 0.5 {
            return Some(format!(
                "iso8608.nMax = {} cycles/m needs iso8608.spacing below {} m (two samples per wavelength), not {}",
                r[N_MAX],
                0.5 / r[N_MAX],
                r[SPACING]
            ));
        }
        let points = (r[LENGTH] / r[SPACING]).ceil();
        (points > Self::MAX_POINTS as f64).then(|| {
            format!(
                "iso8608.length / iso8608.spacing = {points} samples exceeds {}: shorten the road or widen the spacing",
                Self::MAX_POINTS
            )
        })
    }
}

impl Unit for Road {
    fn table(&self) -> &Arc<Table> {
        &self.table
    }

    fn reset(&mut self) {
        *self = Road::new(self.table.clone(), self.resources.as_deref().cloned());
    }

    fn real(&mut self, role: Role) -> f64 {
        match role {
            Role::Parameter(i) => self.reals[i],
            Role::Start(_) => self.start,
            Role::Input(_) => self.speed,
            Role::Output(o) => self.output(o),
            Role::Derivative(_) => self.speed,
            Role::Calculated(_) | Role::EventIndicator(_) => unreachable!("the road has no calculated parameters or event indicators"),
        }
    }

    fn output(&mut self, o: usize) -> f64 {
        if o == DISTANCE_OUTPUT {
            return self.distance;
        }
        let p = self.wheel(o / 2);
        if o.is_multiple_of(2) { p.z } else { p.slope * self.speed }
    }

    fn set_reals(&mut self, changes: &[(Role, f64)]) -> Result<()> {
        for &(role, value) in changes {
            let bound = match role {
                Role::Parameter(i) => REALS[i].3,
                Role::Input(_) => Bound::NonNegative,
                _ => Bound::Finite,
            };
            if !bound.admits(value) {
                return Err(Error::NotPhysical { name: self.name(role, Type::Real).to_string(), value, bound: bound.describe() });
            }
        }
        for &(role, value) in changes {
            match role {
                Role::Parameter(i) => {
                    self.reals[i] = value;
                    self.profile = None;
                }
                Role::Start(_) => {
                    self.start = value;
                    self.distance = value;
                }
                Role::Input(_) => self.speed = value,
                _ => unreachable!("the FMI layer sets parameters, start values and inputs only"),
            }
        }
        Ok(())
    }

    fn inputs_mut(&mut self) -> &mut [f64] {
        std::slice::from_mut(&mut self.speed)
    }

    fn integer(&self, role: Role) -> i32 {
        let Role::Parameter(i) = role else { unreachable!("Integer variables are parameters") };
        self.integers[i]
    }

    fn set_integers(&mut self, changes: &[(Role, i32)]) -> Result<()> {
        for &(role, value) in changes {
            let Role::Parameter(i) = role else { unreachable!("Integer variables are parameters") };
            let (name, _, range, description) = INTEGERS[i];
            if let Some((lo, hi)) = range
                && !(lo..=hi).contains(&value)
            {
                return Err(Error::Invalid(format!("{name} = {value} is not one of {lo} to {hi} ({description})")));
            }
        }
        for &(role, value) in changes {
            let Role::Parameter(i) = role else { unreachable!("checked") };
            self.integers[i] = value;
        }
        self.profile = None;
        Ok(())
    }

    fn string(&self, _role: Role) -> &std::ffi::CStr {
        &self.file
    }

    fn set_strings(&mut self, changes: &[(Role, &str)]) -> Result<()> {
        // The last value given is the one that counts; it is read now, so that a missing or
        // malformed file is an error of this call.
        let Some(&(_, name)) = changes.last() else { return Ok(()) };
        let file = CString::new(name).map_err(|_| Error::Invalid("file contains a NUL character".into()))?;
        let measured = if name.is_empty() { None } else { Some(Arc::new(Measured::read(&self.locate(name))?)) };
        self.file = file;
        self.measured = measured;
        self.profile = None;
        Ok(())
    }

    /// The checks that involve several parameters, then the profile is built.
    fn initialize(&mut self) -> Result<()> {
        if self.integers[PROFILE] == 2
            && let Some(why) = self.random_misfit()
        {
            return Err(Error::Invalid(why));
        }
        if self.integers[PROFILE] == 4 && self.measured.is_none() {
            return Err(Error::Invalid("profile = 4 (measured) needs a file: set file to a CSV or OpenCRG file".into()));
        }
        self.profile();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    fn step(&mut self, start: f64, h: f64) -> Result<()> {
        let end_speed = self.speed + self.acceleration * h;
        if end_speed < 0.0 {
            return Err(Error::Step(format!("vehicle.speed would fall to {end_speed} m/s over the step: the speed must stay >= 0")));
        }
        self.distance += h * (self.speed + 0.5 * self.acceleration * h);
        self.speed = end_speed;
        self.acceleration = 0.0;
        self.time = start + h;
        Ok(())
    }

    fn set_input_slopes(&mut self, slopes: &[(usize, f64)]) {
        if let Some(&(_, slope)) = slopes.last() {
            self.acceleration = slope;
        }
    }

    /// With primes for distance derivatives, `V` the speed and `a` its slope (held over the
    /// step): `ż = z' V`, `z̈ = z'' V² + z' a`, `z⃛ = z''' V³ + 3 z'' V a`; the velocity output
    /// `v = ż` has `v̇ = z̈` and `v̈ = z⃛`.
    fn output_derivative(&mut self, o: usize, order: u32) -> f64 {
        let (v, a) = (self.speed, self.acceleration);
        if o == DISTANCE_OUTPUT {
            return if order == 1 { v } else { a };
        }
        let p = self.wheel(o / 2);
        let first = p.slope * v;
        let second = p.curvature * v * v + p.slope * a;
        let third = p.third * v.powi(3) + 3.0 * p.curvature * v * a;
        match (o % 2, order) {
            (0, 1) => first,
            (0, _) | (1, 1) => second,
            _ => third,
        }
    }

    fn states(&self) -> &[f64] {
        std::slice::from_ref(&self.distance)
    }

    fn set_states(&mut self, x: &[f64]) -> Result<()> {
        if !x[0].is_finite() {
            return Err(Error::NotFinite { what: "distance".into(), value: x[0] });
        }
        self.distance = x[0];
        Ok(())
    }

    fn derivative(&mut self, _j: usize) -> f64 {
        self.speed
    }

    fn partial(&mut self, unknown: Unknown, known: Known) -> f64 {
        let v = self.speed;
        match (unknown, known) {
            (Unknown::Derivative(_), Known::Input(_)) => 1.0,
            (Unknown::Derivative(_), Known::State(_)) => 0.0,
            (Unknown::Output(DISTANCE_OUTPUT), Known::State(_)) => 1.0,
            (Unknown::Output(DISTANCE_OUTPUT), Known::Input(_)) => 0.0,
            (Unknown::Output(o), known) => {
                let p = self.wheel(o / 2);
                match (o % 2, known) {
                    (0, Known::State(_)) => p.slope,
                    (0, Known::Input(_)) => 0.0,
                    (_, Known::State(_)) => p.curvature * v,
                    (_, Known::Input(_)) => p.slope,
                }
            }
        }
    }

    /// Generic values near the defaults, so that the band, the spacing and the grid stay
    /// admissible and small. `Gd0` is 0 (the class decides) below `g = 1` and its own value
    /// above, so that perturbing it shows both; the bump spans the generic start distance.
    fn generic(&self, role: Role, g: f64) -> f64 {
        match role {
            Role::Parameter(LENGTH) => 100.0 * g,
            Role::Parameter(GD0) => 256e-6 * (g - 1.0).max(0.0),
            Role::Parameter(BUMP_LENGTH) => 1000.0 * g,
            Role::Parameter(BUMP_DISTANCE) => -10.0 * g,
            Role::Parameter(i) => REALS[i].2 * g,
            Role::Input(_) => DEFAULT_SPEED * g,
            _ => 10.0 * g,
        }
    }

    fn save(&self, out: &mut Writer) {
        out.f64s(&self.reals);
        for k in self.integers {
            out.i32(k);
        }
        out.text(self.file.to_str().expect("set from a str"));
        out.f64s(&[self.start, self.distance, self.speed, self.acceleration, self.time]);
    }

    fn load(&self, r: &mut Reader) -> Result<Road> {
        let reals = r.f64s()?;
        let integers = [r.i32()?, r.i32()?, r.i32()?, r.i32()?];
        let file = r.text()?;
        let run = r.f64s()?;
        if reals.len() != REALS.len() || run.len() != 5 {
            return Err(Error::Invalid("the saved sizes do not fit the road".into()));
        }
        let mut road = Road::new(self.table.clone(), self.resources.as_deref().cloned());
        // The same checks as the setters, so that a doctored state cannot hold what a call
        // could not set; the file is read again.
        let reals: Vec<(Role, f64)> = reals.iter().enumerate().map(|(i, &v)| (Role::Parameter(i), v)).collect();
        road.set_reals(&reals)?;
        road.set_integers(&integers.iter().enumerate().map(|(i, &k)| (Role::Parameter(i), k)).collect::<Vec<_>>())?;
        road.set_strings(&[(Role::Parameter(0), file.as_str())])?;
        road.set_reals(&[(Role::Start(0), run[0]), (Role::Input(0), run[2])])?;
        if !run.iter().all(|x| x.is_finite()) {
            return Err(Error::Invalid("the saved state holds a value that is not finite".into()));
        }
        road.distance = run[1];
        road.acceleration = run[3];
        road.time = run[4];
        Ok(road)
    }
}
