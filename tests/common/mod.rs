//! Shared test support: FMUs packaged by the real `ridefmu` executable, raw access to their
//! binaries through the fmi-sys bindings, and capture of what the FMUs log.

#![allow(dead_code)]

pub mod fmi3;
pub mod fuzz;

use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use fmi_sys::fmi2 as sys;

/// The example model files, `examples/models/*.toml`.
pub fn example_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/models"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
}

/// Every car the FMU tests run: the shipped models, from the library's own list, and the
/// examples (packaged from their files like a user's).
pub fn models() -> Vec<&'static str> {
    static NAMES: OnceLock<Vec<&'static str>> = OnceLock::new();
    NAMES
        .get_or_init(|| {
            let shipped = ridefmu_core::models::FILES.iter().map(|(name, _)| *name);
            let examples = example_files().into_iter().map(|f| &*f.file_stem().unwrap().to_string_lossy().into_owned().leak());
            shipped.chain(examples).collect()
        })
        .clone()
}

/// Every car model the suites check: the shipped ones and the examples, as (name, model).
pub fn all_models() -> Vec<(String, ridefmu_core::model::Model)> {
    let mut all: Vec<(String, ridefmu_core::model::Model)> = ridefmu_core::models::all().into_iter().map(|m| (m.name.clone(), m)).collect();
    for path in example_files() {
        let text = std::fs::read_to_string(&path).unwrap();
        let model = ridefmu_core::models::parse(&path.display().to_string(), &text).unwrap_or_else(|e| panic!("{e}"));
        all.push((model.name.clone(), model));
    }
    all
}

/// A unit's independent reference data, `tests/reference/<name>.toml`.
pub fn reference(name: &str) -> toml::Table {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference").join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{name} has no reference data: write {} (its oracle entry)", path.display()));
    text.parse().unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The table of a shipped unit, built once per test binary.
pub fn table(model: &str) -> std::sync::Arc<ridefmu_runtime::fmu::Table> {
    static TABLES: Mutex<Vec<std::sync::Arc<ridefmu_runtime::fmu::Table>>> = Mutex::new(Vec::new());
    let mut tables = TABLES.lock().unwrap();
    if let Some(t) = tables.iter().find(|t| t.name == model) {
        return t.clone();
    }
    let t = ridefmu_runtime::fmu::Definition::find(model)
        .or_else(|| {
            let path = example_files().into_iter().find(|f| f.file_stem().is_some_and(|s| s == model))?;
            let text = std::fs::read_to_string(&path).unwrap();
            Some(ridefmu_runtime::fmu::Definition::from_resource(&path.display().to_string(), &text).unwrap())
        })
        .unwrap_or_else(|| panic!("no unit {model}"))
        .table;
    tables.push(t.clone());
    t
}

/// Every function of the FMI 2.0 C API (Co-Simulation and Model Exchange).
pub const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// Every function of the FMI 3.0 C API (all three interfaces).
pub const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// A small deterministic generator: tests must be repeatable.
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 11
    }

    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    pub fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }

    /// Uniform in `[lo, hi)`.
    pub fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() as f64 / (1u64 << 53) as f64)
    }
}

/// The elevation input of a model's first road.
pub fn first_road(model: &str) -> String {
    let table = table(model);
    let first = table.variables.iter().find(|v| v.causality == ridefmu_runtime::fmu::Causality::Input).expect("a car has road inputs");
    assert!(first.name.ends_with("road.z"), "{model}: the first input is {}", first.name);
    first.name.clone()
}

/// A fresh folder `name` of this test process, under the target's temporary folder in
/// `run-{pid}`. The folders of earlier runs whose processes are gone are removed first (on
/// Linux, where `/proc` tells), so that repeated runs do not fill the disk.
pub fn scratch_dir(name: &str) -> PathBuf {
    static RUN: OnceLock<PathBuf> = OnceLock::new();
    let run = RUN.get_or_init(|| {
        let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
        if cfg!(target_os = "linux") {
            for entry in std::fs::read_dir(tmp).into_iter().flatten().flatten() {
                let name = entry.file_name();
                let ended = name.to_str().and_then(|n| n.strip_prefix("run-")).is_some_and(|pid| !Path::new("/proc").join(pid).exists());
                if ended {
                    // Another process may be removing it too.
                    let _ = std::fs::remove_dir_all(entry.path());
                }
            }
        }
        tmp.join(format!("run-{}", std::process::id()))
    });
    let dir = run.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The folder with every model packaged, made once per test binary by `ridefmu package`
/// (or handed down by a parent test process in `RIDEFMU_TEST_FMU_DIR`).
pub fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        if let Some(dir) = std::env::var_os("RIDEFMU_TEST_FMU_DIR") {
            return PathBuf::from(dir);
        }
        let dir = scratch_dir("fmus");
        // Every shipped unit, then the examples from their files.
        let examples = example_files().into_iter().flat_map(|f| ["--model".into(), f.into_os_string()]).collect::<Vec<_>>();
        for extra in [Vec::new(), examples] {
            let output = Command::new(env!("CARGO_BIN_EXE_ridefmu"))
                .arg("package")
                .arg("--out")
                .arg(&dir)
                .args(extra)
                .output()
                .expect("ridefmu runs");
            assert!(output.status.success(), "ridefmu package failed: {}", String::from_utf8_lossy(&output.stderr));
        }
        dir
    })
}

pub fn fmu(model: &str) -> PathBuf {
    fmu_dir().join(format!("{model}.fmu"))
}

/// The FMI 3.0 edition of a packaged FMU.
pub fn fmu3(model: &str) -> PathBuf {
    fmu_dir().join("fmi3").join(format!("{model}.fmu"))
}

/// Reads one entry of a packaged FMU.
pub fn fmu_entry(model: &str, entry: &str) -> Vec<u8> {
    archive_entry(&fmu(model), entry)
}

/// Reads one entry of the FMI 3.0 edition of a packaged FMU.
pub fn fmi3_entry(model: &str, entry: &str) -> Vec<u8> {
    archive_entry(&fmu3(model), entry)
}

fn archive_entry(path: &Path, entry: &str) -> Vec<u8> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut file = archive.by_name(entry).unwrap_or_else(|_| panic!("{} has no {entry}", path.display()));
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut file, &mut bytes).unwrap();
    bytes
}

/// The folder a packaged FMU is extracted to, once: its linux64 binary and its resources.
fn extracted(model: &str) -> PathBuf {
    static LOCK: Mutex<()> = Mutex::new(());
    let _guard = LOCK.lock().unwrap();
    let folder = fmu_dir().join(model);
    if !folder.join("resources").exists() {
        let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu(model)).unwrap()).unwrap();
        archive.extract(&folder).unwrap();
    }
    folder
}

/// The shared library of a packaged FMU.
pub fn binary(model: &str) -> PathBuf {
    extracted(model).join("binaries/linux64").join(format!("{model}.so"))
}

/// The `fmuResourceLocation` of a packaged FMU: the URI of its extracted resources folder.
pub fn resource_location(model: &str) -> CString {
    let uri = url::Url::from_directory_path(extracted(model).join("resources")).unwrap();
    CString::new(uri.as_str()).unwrap()
}

/// The GUID written in a packaged FMU's modelDescription.xml.
pub fn guid(model: &str) -> String {
    let xml = String::from_utf8(fmu_entry(model, "modelDescription.xml")).unwrap();
    let start = xml.find("guid=\"").unwrap() + 6;
    xml[start..start + xml[start..].find('"').unwrap()].to_string()
}

/// Everything the FMUs logged through the fmi-sys logger: (instance name, message).
static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        // fmi-sys forwards FMU messages with module path "logger" and the instance as target.
        if record.module_path() == Some("logger") {
            LOG.lock().unwrap().push((record.target().to_string(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

pub fn capture_logs() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        log::set_logger(&Capture).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance of that name.
pub fn messages(instance: &str) -> Vec<String> {
    LOG.lock().unwrap().iter().filter(|(i, _)| i == instance).map(|(_, m)| m.clone()).collect()
}

/// The last message the instance logged.
pub fn last_message(instance: &str) -> String {
    messages(instance).pop().unwrap_or_else(|| panic!("{instance} logged nothing"))
}

/// Direct access to an FMU's C API, arguments unchecked, for exercising error paths.
pub struct Raw {
    pub lib: sys::Fmi2Binding,
    pub c: sys::fmi2Component,
    pub name: String,
    pub model: &'static str,
    _callbacks: Box<sys::fmi2CallbackFunctions>,
}

pub fn callbacks() -> Box<sys::fmi2CallbackFunctions> {
    Box::new(sys::fmi2CallbackFunctions {
        logger: Some(sys::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

impl Raw {
    /// Instantiates a Co-Simulation instance of `model` named `name`.
    pub fn new(model: &'static str, name: &str) -> Raw {
        Raw::of_type(model, name, sys::fmi2Type_fmi2CoSimulation)
    }

    /// Instantiates a Model Exchange instance.
    pub fn new_model_exchange(model: &'static str, name: &str) -> Raw {
        Raw::of_type(model, name, sys::fmi2Type_fmi2ModelExchange)
    }

    fn of_type(model: &'static str, name: &str, kind: sys::fmi2Type) -> Raw {
        capture_logs();
        let lib = unsafe { sys::Fmi2Binding::new(binary(model)) }.expect("the FMU binary loads");
        let callbacks = callbacks();
        let cname = CString::new(name).unwrap();
        let cguid = CString::new(guid(model)).unwrap();
        let location = resource_location(model);
        let c = unsafe { lib.fmi2Instantiate(cname.as_ptr(), kind, cguid.as_ptr(), location.as_ptr(), &*callbacks, 0, 0) };
        assert!(!c.is_null(), "instantiation of {model} failed: {:?}", messages(name));
        Raw { lib, c, name: name.into(), model, _callbacks: callbacks }
    }

    pub fn vr(&self, name: &str) -> u32 {
        table(self.model).variable(name).unwrap_or_else(|| panic!("{} has no variable {name}", self.model)) as u32
    }

    pub fn setup(&self, stop: Option<f64>) {
        let s = unsafe { self.lib.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)) };
        assert_eq!(s, sys::fmi2Status_fmi2OK);
    }

    pub fn enter_init(&self) {
        assert_eq!(unsafe { self.lib.fmi2EnterInitializationMode(self.c) }, sys::fmi2Status_fmi2OK);
    }

    pub fn exit_init(&self) {
        assert_eq!(unsafe { self.lib.fmi2ExitInitializationMode(self.c) }, sys::fmi2Status_fmi2OK);
    }

    /// Setup, enter and exit initialization with no stop time.
    pub fn initialize(&self) {
        self.setup(None);
        self.enter_init();
        self.exit_init();
    }

    pub fn set(&self, names: &[&str], values: &[f64]) -> sys::fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { self.lib.fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let mut values = vec![f64::NAN; vrs.len()];
        let s = unsafe { self.lib.fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(s, sys::fmi2Status_fmi2OK, "fmi2GetReal failed: {:?}", messages(&self.name));
        values
    }

    /// Every output variable's value.
    pub fn outputs(&self) -> Vec<f64> {
        let table = table(self.model);
        let names: Vec<&str> =
            table.variables.iter().filter(|v| v.causality == ridefmu_runtime::fmu::Causality::Output).map(|v| v.name.as_str()).collect();
        self.get(&names)
    }

    pub fn step(&self, t: f64, h: f64) -> sys::fmi2Status {
        unsafe { self.lib.fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn version(&self) -> String {
        unsafe { CStr::from_ptr(self.lib.fmi2GetVersion()) }.to_string_lossy().into_owned()
    }
}

impl Drop for Raw {
    fn drop(&mut self) {
        unsafe { self.lib.fmi2FreeInstance(self.c) };
    }
}

pub const OK: sys::fmi2Status = sys::fmi2Status_fmi2OK;
pub const ERROR: sys::fmi2Status = sys::fmi2Status_fmi2Error;
pub const DISCARD: sys::fmi2Status = sys::fmi2Status_fmi2Discard;
