//! The win64 binary run under wine and the aarch64-linux binary run under qemu-aarch64, each
//! against the linux64 binary run natively: one C driver (tests/driver/fmi2_driver.c), built
//! with gcc, with mingw-w64 and with Debian's aarch64 cross gcc, makes the same FMI calls on
//! each (Co-Simulation and Model Exchange, tunable parameters, input and output derivatives,
//! directional derivatives, FMU states and their serialization, and error paths: a wrong GUID,
//! non-physical and non-finite values, unknown references, NULL arrays, calls out of order or
//! of the other interface, a corrupted state), and the transcripts — every status, every real
//! as its bits, every log message — must be byte for byte the same.
//!
//! The aarch64 library is the FMI 3.0 edition's `binaries/aarch64-linux/` (FMI 2.0 names no
//! arm64 platform); it is the same library as every platform's, with the `fmi2*` functions the
//! driver calls, so it runs here with the FMI 2.0 edition's resources and GUID.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;

use common::*;
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};

fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).parent().unwrap().to_path_buf()
}

fn run(command: &mut Command) -> Vec<u8> {
    let output = command.output().unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    assert!(output.status.success(), "{command:?} failed: {}", String::from_utf8_lossy(&output.stderr));
    output.stdout
}

/// Where a library runs, and how its driver is built and started.
#[derive(Clone, Copy, PartialEq)]
enum Host {
    Native,
    Wine,
    Qemu,
}

impl Host {
    fn name(self) -> &'static str {
        match self {
            Host::Native => "linux64",
            Host::Wine => "win64 under wine",
            Host::Qemu => "aarch64-linux under qemu",
        }
    }

    /// The communication steps of the call sequence: fewer under qemu, which emulates floating
    /// point in software (15 to 30 times slower here; the nonlinear full car's 240 steps, a
    /// discretization for each new region and step size, take 40 s natively).
    fn steps(self) -> usize {
        if self == Host::Qemu { 48 } else { 240 }
    }

    /// The C compiler and the driver's file name.
    fn compiler(self) -> (&'static str, &'static str) {
        match self {
            Host::Native => ("gcc", "fmi2_driver"),
            Host::Wine => ("x86_64-w64-mingw32-gcc", "fmi2_driver.exe"),
            Host::Qemu => ("aarch64-linux-gnu-gcc", "fmi2_driver-aarch64"),
        }
    }
}

/// Debian's aarch64 C library, which qemu-aarch64 loads the driver's dependencies from.
const AARCH64_SYSROOT: &str = "/usr/aarch64-linux-gnu";

/// The driver built for `host` (and, for wine, the wine prefix made), once per test binary.
fn driver(host: Host) -> PathBuf {
    static BUILT: Mutex<Vec<u8>> = Mutex::new(Vec::new());
    let mut built = BUILT.lock().unwrap();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmi2_driver");
    let (compiler, file) = host.compiler();
    let path = dir.join(file);
    if !built.contains(&(host as u8)) {
        let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/driver/fmi2_driver.c");
        std::fs::create_dir_all(&dir).unwrap();
        let mut command = Command::new(compiler);
        command.args(["-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-o"]).arg(&path).arg(&source);
        if host != Host::Wine {
            command.arg("-ldl");
        }
        run(&mut command);
        if host == Host::Wine {
            run(Command::new(Path::new(env!("CARGO_MANIFEST_DIR")).join("tools/wine-prefix.sh")).env("WINEPREFIX", wine_prefix()));
        }
        built.push(host as u8);
    }
    path
}

fn wine_prefix() -> PathBuf {
    target_dir().join("wine")
}

/// `Z:` is the Unix root in a wine prefix.
fn windows_path(path: &Path) -> String {
    format!("Z:{}", path.display()).replace('/', "\\")
}

/// The variables a call sequence needs, from the FMU's modelDescription.xml.
struct Variables {
    guid: String,
    tunable: Vec<(u32, f64)>,
    starts: Vec<u32>,
    /// Road elevation and velocity, wheel by wheel.
    road: Vec<u32>,
    /// Every input: the road's and the actuators' forces.
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    modal: Vec<u32>,
    derivatives: Vec<u32>,
    /// The state each derivative is the derivative of.
    states: Vec<u32>,
}

fn variables(model: &str) -> Variables {
    let xml = String::from_utf8(fmu_entry(model, "modelDescription.xml")).unwrap();
    let md: Fmi2ModelDescription = fmi::schema::deserialize(&xml).unwrap();
    let all: Vec<_> = md.get_model_variables().collect();
    let pick = |f: &dyn Fn(&fmi::fmi2::schema::ScalarVariable) -> bool| -> Vec<u32> {
        all.iter().filter(|v| f(v)).map(|v| v.value_reference).collect()
    };
    let real = |v: &fmi::fmi2::schema::ScalarVariable| match &v.elem {
        ScalarVariableElement::Real(r) => (r.start, r.derivative),
        _ => panic!("{model}: {} is not Real", v.name),
    };
    let derivatives: Vec<&&fmi::fmi2::schema::ScalarVariable> = all.iter().filter(|v| real(v).1.is_some()).collect();
    Variables {
        guid: md.guid.clone(),
        tunable: all
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.variability == Some(Variability::Tunable))
            .map(|v| (v.value_reference, real(v).0.expect("a parameter has a start value")))
            .collect(),
        starts: pick(&|v| v.causality == Causality::Parameter && v.variability == Some(Variability::Fixed)),
        road: pick(&|v| v.causality == Causality::Input && v.name.contains(".road.")),
        inputs: pick(&|v| v.causality == Causality::Input),
        outputs: pick(&|v| v.causality == Causality::Output),
        modal: pick(&|v| v.causality == Causality::CalculatedParameter),
        states: derivatives.iter().map(|v| all[real(v).1.unwrap() as usize - 1].value_reference).collect(),
        derivatives: derivatives.iter().map(|v| v.value_reference).collect(),
    }
}

fn hex(x: f64) -> String {
    format!("{:016x}", x.to_bits())
}

/// The driver's commands, word by word.
#[derive(Default)]
struct Script(Vec<String>);

impl Script {
    fn call<S: ToString>(&mut self, command: &str, args: impl IntoIterator<Item = S>) {
        self.0.push(command.into());
        self.0.extend(args.into_iter().map(|a| a.to_string()));
    }

    fn simple(&mut self, command: &str) {
        self.call::<&str>(command, []);
    }

    fn list<T: ToString>(items: &[T]) -> Vec<String> {
        std::iter::once(items.len().to_string()).chain(items.iter().map(T::to_string)).collect()
    }

    fn get(&mut self, vrs: &[u32]) {
        self.call("getreal", Script::list(vrs));
    }

    fn set(&mut self, vrs: &[u32], values: &[f64]) {
        assert_eq!(vrs.len(), values.len());
        let mut args = Script::list(vrs);
        args.extend(values.iter().map(|&v| hex(v)));
        self.call("setreal", args);
    }

    fn step(&mut self, t: f64, h: f64) {
        self.call("step", [hex(t), hex(h), "1".into()]);
    }

    /// From instantiated to Continuous-Time Mode, with no stop time.
    fn initialize_model_exchange(&mut self) {
        self.call("setup", ["0".into(), hex(0.0), hex(0.0), "0".into(), hex(0.0)]);
        self.simple("enter");
        self.simple("exit");
        self.simple("newdiscrete");
        self.simple("ctmode");
    }

    fn directional(&mut self, unknowns: &[u32], knowns: &[u32]) {
        let mut args = Script::list(unknowns);
        args.extend(Script::list(knowns));
        args.extend(knowns.iter().enumerate().map(|(i, _)| hex(1.0 + i as f64 / 8.0)));
        self.call("dirder", args);
    }
}

/// Road elevation and velocity under every wheel at time t: a sinusoid with a phase per wheel.
fn road(v: &Variables, t: f64) -> Vec<f64> {
    let (amplitude, omega) = (0.02, 9.0);
    (0..v.road.len() / 2)
        .flat_map(|w| {
            let phase = omega * t - w as f64;
            [amplitude * phase.sin(), amplitude * omega * phase.cos()]
        })
        .collect()
}

/// `steps` communication steps, with the directional derivatives, the FMU state and a change
/// of parameter at the same fractions of them for any number.
fn co_simulation(s: &mut Script, model: &str, v: &Variables, uri: &str, lcg: &mut Lcg, steps: usize) {
    s.simple("version");
    s.call("instantiate", ["wrong-guid", "cs", "{00000000-0000-0000-0000-000000000000}", uri, "1"]);
    s.call("instantiate", [format!("{model}-cs").as_str(), "cs", &v.guid, uri, "0"]);
    s.call("debug", ["1", "1", "logAll"]);
    s.get(&v.outputs);
    let (tunable, defaults): (Vec<u32>, Vec<f64>) = v.tunable.iter().copied().unzip();
    let mut values: Vec<f64> = defaults.iter().map(|&d| if d == 0.0 { 40.0 } else { 1.25 * d }).collect();
    s.set(&tunable, &values);
    s.set(&tunable[..1], &[-1.0]);
    s.set(&[v.starts[0]], &[f64::NAN]);
    s.set(&[99_999], &[1.0]);
    s.call("nullreal", ["2"]);
    s.call("setinteger", ["1", "0", "1"]);
    s.call("getstring", ["1", "0"]);
    s.call("setup", ["0".into(), hex(0.0), hex(0.0), "1".into(), hex(3.0)]);
    s.simple("enter");
    let starts: Vec<f64> = v.starts.iter().map(|_| lcg.between(-0.05, 0.05)).collect();
    s.set(&v.starts, &starts);
    s.simple("exit");
    s.get(&v.modal);
    let z_inputs: Vec<u32> = v.road.iter().step_by(2).copied().collect();
    let forces: Vec<u32> = v.inputs.iter().filter(|vr| !v.road.contains(vr)).copied().collect();
    let (mut t, mut saved_t) = (0.0, 0.0);
    let at = |twelfths: usize| steps * twelfths / 12;
    for k in 0..steps {
        // A few step sizes over and over: cached discretizations are reused.
        let h = [0.01, 0.005, 0.0125, 0.001][k % 4];
        s.set(&v.road, &road(v, t));
        s.set(&forces, &forces.iter().map(|_| 50.0 * (3.0 * t).cos()).collect::<Vec<_>>());
        if k % 3 == 0 {
            let slopes: Vec<f64> = road(v, t).chunks(2).map(|zv| zv[1]).collect();
            let mut args = Script::list(&z_inputs);
            args.extend(z_inputs.iter().map(|_| "1".to_string()));
            args.extend(slopes.iter().map(|&x| hex(x)));
            s.call("setinputder", args);
        }
        s.step(t, h);
        t += h;
        s.get(&v.outputs);
        if k % 40 == 7 {
            let mut args = Script::list(&v.outputs[..3]);
            args.extend(["1", "2", "3"].map(String::from));
            s.call("getoutputder", args);
            s.call("getoutputder", ["1", &v.outputs[0].to_string(), "4"]);
        }
        match k {
            _ if k == at(3) => s.directional(&v.outputs, &v.inputs),
            _ if k == at(4) => {
                s.call("getstate", ["0"]);
                s.call("serialize", ["0"]);
                saved_t = t;
            }
            _ if k == at(5) => {
                values[0] *= 1.1;
                s.set(&tunable[..1], &values[..1]);
                s.get(&v.modal);
            }
            _ if k == at(6) => {
                s.call("setstate", ["0"]);
                t = saved_t;
                s.get(&v.outputs);
                s.call("deserialize", ["1", "-1"]);
                s.call("setstate", ["1"]);
                s.get(&v.outputs);
                // A flipped bit in the GUID, then in the payload (caught by the CRC).
                s.call("deserialize", ["2", "20"]);
                s.call("deserialize", ["2", "100"]);
                s.call("freestate", ["0"]);
                s.call("freestate", ["1"]);
            }
            _ => {}
        }
    }
    s.step(t, -0.01);
    s.step(t + 1.0, 0.01);
    s.step(t, 100.0);
    s.simple("cancel");
    s.call("status", ["0"]);
    s.call("status", ["2"]);
    s.call("settime", [hex(t)]);
    s.simple("terminate");
    s.get(&v.outputs);
    s.simple("reset");
    s.call("setup", ["0".into(), hex(0.0), hex(0.0), "0".into(), hex(0.0)]);
    s.simple("enter");
    s.simple("exit");
    s.step(0.0, 0.01);
    s.get(&v.outputs);
    s.simple("free");
}

fn model_exchange(s: &mut Script, model: &str, v: &Variables, uri: &str, lcg: &mut Lcg) {
    let n = v.derivatives.len();
    s.call("instantiate", [format!("{model}-me").as_str(), "me", &v.guid, uri, "1"]);
    s.initialize_model_exchange();
    for k in 0..20 {
        let t = 0.05 * k as f64;
        s.call("settime", [hex(t)]);
        let mut states = vec![n.to_string()];
        states.extend((0..n).map(|_| hex(lcg.between(-0.1, 0.1))));
        s.call("setstates", states);
        s.set(&v.road, &road(v, t));
        s.call("getderivatives", [n]);
        s.get(&v.derivatives);
        s.call("completed", ["1"]);
    }
    s.call("getstates", [n]);
    s.call("getnominals", [n]);
    s.call("geteventindicators", [0]);
    s.directional(&v.derivatives, &v.states);
    s.directional(&v.outputs, &v.inputs);
    s.step(0.0, 0.01);
    let mut states = vec![n.to_string()];
    states.extend((0..n).map(|j| hex(if j + 1 == n { f64::INFINITY } else { 0.0 })));
    s.call("setstates", states);
    s.simple("eventmode");
    s.simple("newdiscrete");
    s.simple("ctmode");
    s.simple("terminate");
    s.simple("free");
}

fn transcript(host: Host, library: &Path, script: &[u8]) -> String {
    let driver = driver(host);
    let mut command = match host {
        Host::Native => Command::new(&driver),
        Host::Wine => {
            let mut c = Command::new("wine");
            c.arg(&driver);
            c.env("WINEPREFIX", wine_prefix()).env("WINEDEBUG", "-all").env("WINEDLLOVERRIDES", "mscoree=;mshtml=");
            c
        }
        Host::Qemu => {
            let mut c = Command::new("qemu-aarch64");
            c.args(["-L", AARCH64_SYSROOT]).arg(&driver);
            c
        }
    };
    command.arg(if host == Host::Wine { windows_path(library) } else { library.display().to_string() });
    let mut child = command.stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    child.stdin.take().unwrap().write_all(script).unwrap();
    let output = child.wait_with_output().unwrap();
    let side = host.name();
    assert!(output.status.success(), "{side}: the driver failed: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap_or_else(|e| panic!("{side}: transcript is not UTF-8: {e}"))
}

fn count(text: &str, pattern: &str) -> usize {
    text.matches(pattern).count()
}

/// A car's linux64 transcript did what its sequence was written for, so that an empty or
/// broken run cannot pass.
fn check_car_transcript(linux: &str, steps: usize) {
    assert_eq!(count(linux, "fmi2Instantiate NULL"), 1, "{linux}");
    assert_eq!(count(linux, "fmi2Instantiate instance"), 2);
    assert!(count(linux, "fmi2DoStep 0\n") >= steps, "{linux}");
    assert!(count(linux, " 3 logStatusError: ") >= 15, "{linux}");
    assert!(count(linux, "logCalls: fmi2DoStep(") >= steps);
    assert!(count(linux, "fmi2SerializeFMUstate 0 ") == 1 && count(linux, "fmi2DeSerializeFMUstate 0") == 1);
    assert_eq!(count(linux, "fmi2DeSerializeFMUstate 3"), 2);
    let values: std::collections::BTreeSet<&str> = linux.lines().filter(|l| l.starts_with("fmi2GetReal 0 ")).collect();
    assert!(values.len() > steps * 5 / 6, "outputs should change from step to step");
}

fn assert_same(model: &str, host: Host, linux: &str, other: &str, dir: &Path) {
    if let Some((line, (l, o))) = linux.lines().zip(other.lines()).enumerate().find(|(_, (l, o))| l != o) {
        panic!("{model}: line {} differs (both transcripts are in {})\n linux64: {l}\n {}: {o}", line + 1, dir.display(), host.name());
    }
    assert_eq!(linux.len(), other.len(), "{model}: one transcript is longer");
}

/// Runs the call sequence of `model` on linux64 and on `host`, and compares: a car's
/// ([`co_simulation`], [`model_exchange`]), or another unit's ([`unit_sequence`]).
fn matches_linux64(model: &str, host: Host) {
    // The whole FMU unpacked, as an importer does: the resource location is its resources/.
    let dir = common::scratch_dir(&format!("platforms-{model}-{}", host.compiler().1));
    zip::ZipArchive::new(std::fs::File::open(fmu(model)).unwrap()).unwrap().extract(&dir).unwrap();
    let resources = dir.join("resources");
    let car = models().contains(&model);
    let script = |uri: &str| {
        let mut s = Script::default();
        if car {
            let v = variables(model);
            co_simulation(&mut s, model, &v, uri, &mut Lcg(7), host.steps());
            model_exchange(&mut s, model, &v, uri, &mut Lcg(11));
        } else {
            unit_sequence(&mut s, model, uri, &mut Lcg(13), host);
        }
        s.0.join("\n").into_bytes()
    };
    if !car {
        std::fs::write(resources.join(MEASURED_ROAD), measured_road()).unwrap();
    }
    let native_uri = format!("file://{}", resources.display());
    let linux = transcript(Host::Native, &dir.join(format!("binaries/linux64/{model}.so")), &script(&native_uri));
    if car {
        check_car_transcript(&linux, host.steps());
    } else {
        check_unit_transcript(model, &linux, host);
    }
    let other = if host == Host::Wine {
        // The resource location is the one input that differs by construction; a message that
        // quotes it, or the resource file in it, is compared with the native location put back.
        let wine_uri = format!("file:///{}", windows_path(&resources).replace('\\', "/"));
        let windows = transcript(host, &dir.join(format!("binaries/win64/{model}.dll")), &script(&wine_uri));
        let resource_file = resources.join("model.toml");
        windows.replace(&wine_uri, &native_uri).replace(&windows_path(&resource_file), &resource_file.display().to_string())
    } else {
        let entry = format!("binaries/aarch64-linux/{model}.so");
        let library = dir.join(&entry);
        std::fs::create_dir_all(library.parent().unwrap()).unwrap();
        std::fs::write(&library, fmi3_entry(model, &entry)).unwrap();
        transcript(host, &library, &script(&native_uri))
    };
    // Kept where a comparison fails, to be read side by side.
    std::fs::write(dir.join("linux64.txt"), &linux).unwrap();
    std::fs::write(dir.join("other.txt"), &other).unwrap();
    assert_same(model, host, &linux, &other, &dir);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The units that are not cars, each with the settings of its discrete parameters to run on
/// `host`. The random roads (profile 2) are left out on win64: their inverse FFT's twiddle
/// factors come from the platform's C library (rustfft calls `f64::sin` and `cos`), whose last
/// bits differ on Windows, so a few samples of the profile differ by an ulp or so there.
fn other_units(host: Host) -> Vec<(&'static str, Vec<Settings>)> {
    use Setting::*;
    let mut road = vec![
        vec![("profile", Integer(1))],
        vec![("profile", Integer(3)), ("bump.distance", Real(1.0))],
        vec![("profile", Integer(4)), ("file", Text(MEASURED_ROAD))],
    ];
    if host != Host::Wine {
        road.push(vec![("profile", Integer(2)), ("iso8608.class", Integer(5)), ("seed", Integer(7)), ("tracks", Integer(3))]);
        road.push(vec![("profile", Integer(2)), ("seed", Integer(3)), ("tracks", Integer(2))]);
    }
    let controller = (0..=4).map(|law| vec![("law", Integer(law))]).collect();
    vec![("Road", road), ("SuspensionController", controller)]
}

/// The settings `model`, a unit that is not a car, runs with on `host`.
fn unit_runs(model: &str, host: Host) -> Vec<Settings> {
    other_units(host).into_iter().find(|u| u.0 == model).unwrap_or_else(|| panic!("{model} is not among the other units")).1
}

/// Parameters set by name before a run.
type Settings = Vec<(&'static str, Setting)>;

#[derive(Clone, Copy)]
enum Setting {
    Integer(i32),
    Real(f64),
    Text(&'static str),
}

/// A measured road for the Road unit, in its resources folder: left and right tracks.
const MEASURED_ROAD: &str = "measured-road.csv";

fn measured_road() -> String {
    let mut csv = String::from("distance,left,right\n");
    for i in 0..=400 {
        let x = 0.25 * i as f64;
        csv += &format!("{x},{:.6},{:.6}\n", 0.01 * (0.7 * x).sin(), 0.008 * (0.9 * x + 1.0).sin());
    }
    csv
}

/// A variable's name, value reference, causality and, if it is a Real, which variable it is
/// the derivative of.
type UnitVariable = (String, u32, Causality, Option<Option<u32>>);

/// Every variable of a unit, and its GUID.
fn unit_variables(model: &str) -> (String, Vec<UnitVariable>) {
    let xml = String::from_utf8(fmu_entry(model, "modelDescription.xml")).unwrap();
    let md: Fmi2ModelDescription = fmi::schema::deserialize(&xml).unwrap();
    let all = md.get_model_variables().map(|v| {
        let real = match &v.elem {
            ScalarVariableElement::Real(r) => Some(r.derivative),
            _ => None,
        };
        (v.name.clone(), v.value_reference, v.causality.clone(), real)
    });
    (md.guid.clone(), all.collect())
}

/// A unit that is not a car: for each setting of its discrete parameters, a Co-Simulation run
/// with inputs (and their derivatives) moving, outputs and their derivatives read, directional
/// derivatives, and an FMU state taken, serialized, restored and deserialized; then a Model
/// Exchange run that sets its states and reads its derivatives.
fn unit_sequence(s: &mut Script, model: &str, uri: &str, lcg: &mut Lcg, host: Host) {
    let (guid, variables) = unit_variables(model);
    let vr = |name: &str| variables.iter().find(|v| v.0 == name).unwrap_or_else(|| panic!("{model} has no {name}")).1;
    let reals =
        |causality: Causality| -> Vec<u32> { variables.iter().filter(|v| v.2 == causality && v.3.is_some()).map(|v| v.1).collect() };
    let (inputs, outputs) = (reals(Causality::Input), reals(Causality::Output));
    let input_values = |lcg: &mut Lcg| -> Vec<f64> { inputs.iter().map(|_| lcg.between(0.5, 30.0)).collect() };
    let runs = unit_runs(model, host);
    let apply = |s: &mut Script, settings: &[(&str, Setting)]| {
        for (name, setting) in settings {
            match setting {
                Setting::Integer(i) => s.call("setinteger", ["1".to_string(), vr(name).to_string(), i.to_string()]),
                Setting::Real(x) => s.set(&[vr(name)], &[*x]),
                Setting::Text(text) => s.call("setstring", ["1".to_string(), vr(name).to_string(), text.to_string()]),
            }
        }
    };
    for (k, settings) in runs.iter().enumerate() {
        s.call("instantiate", [format!("{model}-cs-{k}").as_str(), "cs", &guid, uri, "1"]);
        s.call("debug", ["1", "1", "logAll"]);
        apply(s, settings);
        s.call("setup", ["0".into(), hex(0.0), hex(0.0), "0".into(), hex(0.0)]);
        s.simple("enter");
        s.simple("exit");
        s.get(&outputs);
        let (mut t, mut saved_t) = (0.0, 0.0);
        for step in 0..40 {
            let h = [0.01, 0.02, 0.005][step % 3];
            s.set(&inputs, &input_values(lcg));
            if step % 4 == 1 {
                let mut args = Script::list(&inputs);
                args.extend(inputs.iter().map(|_| "1".to_string()));
                args.extend(inputs.iter().map(|_| hex(lcg.between(-2.0, 2.0))));
                s.call("setinputder", args);
            }
            s.step(t, h);
            t += h;
            s.get(&outputs);
            match step {
                7 => {
                    let mut args = Script::list(&outputs);
                    args.extend(outputs.iter().map(|_| "1".to_string()));
                    s.call("getoutputder", args);
                    s.directional(&outputs, &inputs);
                }
                15 => {
                    s.call("getstate", ["0"]);
                    s.call("serialize", ["0"]);
                    saved_t = t;
                }
                25 => {
                    s.call("setstate", ["0"]);
                    t = saved_t;
                    s.get(&outputs);
                    s.call("deserialize", ["1", "-1"]);
                    s.call("setstate", ["1"]);
                    s.get(&outputs);
                    s.call("freestate", ["0"]);
                    s.call("freestate", ["1"]);
                }
                _ => {}
            }
        }
        s.simple("terminate");
        s.simple("free");
    }
    let derivatives: Vec<u32> = variables.iter().filter(|v| matches!(v.3, Some(Some(_)))).map(|v| v.1).collect();
    let n = derivatives.len();
    // Model Exchange with the first setting (the unit's defaults may be a random road).
    s.call("instantiate", [format!("{model}-me").as_str(), "me", &guid, uri, "1"]);
    apply(s, &runs[0]);
    s.initialize_model_exchange();
    for k in 0..10 {
        s.call("settime", [hex(0.1 * k as f64)]);
        let mut states = vec![n.to_string()];
        states.extend((0..n).map(|_| hex(lcg.between(0.0, 50.0))));
        s.call("setstates", states);
        s.set(&inputs, &input_values(lcg));
        s.call("getderivatives", [n]);
        s.get(&outputs);
        s.call("completed", ["1"]);
    }
    s.simple("terminate");
    s.simple("free");
}

/// A unit's linux64 transcript did what its sequence was written for.
fn check_unit_transcript(model: &str, linux: &str, host: Host) {
    let runs = unit_runs(model, host).len();
    assert_eq!(count(linux, "fmi2Instantiate instance"), runs + 1, "{linux}");
    assert_eq!(count(linux, "fmi2DoStep 0\n"), 40 * runs, "{linux}");
    assert_eq!(count(linux, "fmi2SetFMUstate 0\n"), 2 * runs, "{linux}");
    assert_eq!(count(linux, " 3 logStatusError: "), 0, "{linux}");
    let values: std::collections::BTreeSet<&str> = linux.lines().filter(|l| l.starts_with("fmi2GetReal 0 ")).collect();
    assert!(values.len() > 30 * runs, "{model}: outputs should change from step to step");
}

#[test]
fn every_model_on_win64_matches_linux64_bit_for_bit() {
    for model in models().into_iter().chain(other_units(Host::Wine).into_iter().map(|u| u.0)) {
        matches_linux64(model, Host::Wine);
    }
}

#[test]
fn every_model_on_aarch64_linux_matches_linux64_bit_for_bit() {
    for model in models().into_iter().chain(other_units(Host::Qemu).into_iter().map(|u| u.0)) {
        matches_linux64(model, Host::Qemu);
    }
}
