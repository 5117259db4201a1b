//! The FMI 3.0 editions of the packaged units, driven raw through fmi-sys's FMI 3 bindings, and
//! capture of what they log.

use std::cell::{Cell, RefCell};
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::PathBuf;
use std::sync::Mutex;

pub use fmi_sys::fmi3 as sys3;

use super::{fmu_dir, table};

pub const OK3: sys3::fmi3Status = sys3::fmi3Status_fmi3OK;
pub const ERROR3: sys3::fmi3Status = sys3::fmi3Status_fmi3Error;

/// The FMI 3.0 platform tuple of this machine.
pub fn platform() -> String {
    let os = if std::env::consts::OS == "macos" { "darwin" } else { std::env::consts::OS };
    format!("{}-{os}", std::env::consts::ARCH)
}

pub fn fmu3(model: &str) -> PathBuf {
    fmu_dir().join("fmi3").join(format!("{model}.fmu"))
}

/// Reads one entry of a packaged FMI 3.0 FMU.
pub fn fmu3_entry(model: &str, entry: &str) -> Vec<u8> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu3(model)).unwrap()).unwrap();
    let mut file = archive.by_name(entry).unwrap_or_else(|_| panic!("fmi3/{model}.fmu has no {entry}"));
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut file, &mut bytes).unwrap();
    bytes
}

/// The folder a packaged FMI 3.0 FMU is extracted to, once.
fn extracted3(model: &str) -> PathBuf {
    static LOCK: Mutex<()> = Mutex::new(());
    let _guard = LOCK.lock().unwrap();
    let folder = fmu_dir().join("fmi3").join(model);
    if !folder.join("resources").exists() {
        let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu3(model)).unwrap()).unwrap();
        archive.extract(&folder).unwrap();
    }
    folder
}

pub fn binary3(model: &str) -> PathBuf {
    extracted3(model).join("binaries").join(platform()).join(format!("{model}{}", std::env::consts::DLL_SUFFIX))
}

/// `resourcePath`: the extracted resources folder, with the trailing separator FMI 3.0 asks for.
pub fn resource_path(model: &str) -> CString {
    CString::new(format!("{}/", extracted3(model).join("resources").display())).unwrap()
}

/// The instantiation token in a packaged FMI 3.0 modelDescription.xml.
pub fn token(model: &str) -> String {
    let xml = String::from_utf8(fmu3_entry(model, "modelDescription.xml")).unwrap();
    let start = xml.find("instantiationToken=\"").unwrap() + 20;
    xml[start..start + xml[start..].find('"').unwrap()].to_string()
}

/// Everything FMI 3.0 instances logged: (instance environment's name, status, message).
static LOG3: Mutex<Vec<(String, u32, String)>> = Mutex::new(Vec::new());

/// What a test instance's environment points to: its name, for the logger, and whatever an
/// intermediate-update callback needs.
#[repr(C)]
pub struct Env {
    pub name: CString,
    pub feed: *mut c_void,
}

/// The log-message callback; the environment is an [`Env`], so that messages can be told apart.
pub unsafe extern "C" fn logger(environment: *mut c_void, status: sys3::fmi3Status, _category: *const c_char, message: *const c_char) {
    let name =
        if environment.is_null() { String::new() } else { unsafe { &*environment.cast::<Env>() }.name.to_string_lossy().into_owned() };
    let message = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    LOG3.lock().unwrap().push((name, status, message));
}

/// An instance environment naming `name`; [`Raw3`] frees its own, others live to the end.
pub fn environment(name: &str, feed: *mut c_void) -> *mut c_void {
    Box::into_raw(Box::new(Env { name: CString::new(name).unwrap(), feed })).cast()
}

pub fn messages3(instance: &str) -> Vec<String> {
    LOG3.lock().unwrap().iter().filter(|(i, _, _)| i == instance).map(|(_, _, m)| m.clone()).collect()
}

pub fn last_message3(instance: &str) -> String {
    messages3(instance).pop().unwrap_or_else(|| panic!("{instance} logged nothing"))
}

/// Direct access to an FMI 3.0 instance's C API, arguments unchecked.
pub struct Raw3 {
    pub lib: sys3::Fmi3Binding,
    pub c: sys3::fmi3Instance,
    pub name: String,
    pub model: &'static str,
    pub cs: bool,
    /// The instance environment, freed with the instance.
    env: *mut c_void,
}

impl Raw3 {
    /// A Co-Simulation instance with logging on but for the call log.
    pub fn new(model: &'static str, name: &str) -> Raw3 {
        Raw3::instantiate(model, name, true, &[], None)
    }

    pub fn new_model_exchange(model: &'static str, name: &str) -> Raw3 {
        Raw3::instantiate(model, name, false, &[], None)
    }

    /// An instance; for Co-Simulation with an intermediate-update callback for `required`
    /// inputs, which receives `feed` in its [`Env`].
    pub fn instantiate(
        model: &'static str,
        name: &str,
        cs: bool,
        required: &[u32],
        update: Option<(sys3::fmi3IntermediateUpdateCallback, *mut c_void)>,
    ) -> Raw3 {
        let lib = unsafe { sys3::Fmi3Binding::new(binary3(model)) }.expect("the FMI 3.0 binary loads");
        let (cname, ctoken, path) = (CString::new(name).unwrap(), CString::new(token(model)).unwrap(), resource_path(model));
        let (callback, feed) = update.unwrap_or((None, std::ptr::null_mut()));
        let env = environment(name, feed);
        let c = unsafe {
            if cs {
                lib.fmi3InstantiateCoSimulation(
                    cname.as_ptr(),
                    ctoken.as_ptr(),
                    path.as_ptr(),
                    false,
                    true,
                    false,
                    false,
                    required.as_ptr(),
                    required.len(),
                    env,
                    Some(logger),
                    callback,
                )
            } else {
                lib.fmi3InstantiateModelExchange(cname.as_ptr(), ctoken.as_ptr(), path.as_ptr(), false, true, env, Some(logger))
            }
        };
        assert!(!c.is_null(), "instantiation of {model} failed: {:?}", messages3(name));
        let raw = Raw3 { lib, c, name: name.into(), model, cs, env };
        let calls = [c"logCalls".as_ptr()];
        assert_eq!(unsafe { raw.lib.fmi3SetDebugLogging(raw.c, false, 1, calls.as_ptr()) }, OK3);
        raw
    }

    pub fn vr(&self, name: &str) -> u32 {
        table(self.model).variable(name).unwrap_or_else(|| panic!("{} has no variable {name}", self.model)) as u32
    }

    /// The value reference of the independent variable `time`.
    pub fn time_vr(&self) -> u32 {
        table(self.model).variables.len() as u32
    }

    pub fn enter_init(&self, stop: Option<f64>) {
        let s = unsafe { self.lib.fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, stop.is_some(), stop.unwrap_or(0.0)) };
        assert_eq!(s, OK3, "{:?}", messages3(&self.name));
    }

    pub fn exit_init(&self) {
        assert_eq!(unsafe { self.lib.fmi3ExitInitializationMode(self.c) }, OK3, "{:?}", messages3(&self.name));
    }

    pub fn initialize(&self) {
        self.enter_init(None);
        self.exit_init();
    }

    pub fn set(&self, names: &[&str], values: &[f64]) -> sys3::fmi3Status {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        unsafe { self.lib.fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    }

    pub fn get_vrs(&self, vrs: &[u32]) -> Vec<f64> {
        let mut values = vec![f64::NAN; vrs.len()];
        let s = unsafe { self.lib.fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()) };
        assert_eq!(s, OK3, "fmi3GetFloat64 failed: {:?}", messages3(&self.name));
        values
    }

    pub fn get(&self, names: &[&str]) -> Vec<f64> {
        self.get_vrs(&names.iter().map(|n| self.vr(n)).collect::<Vec<_>>())
    }

    /// Every Float64 variable's value, `time` included, as bits.
    pub fn everything(&self) -> Vec<u64> {
        let table = table(self.model);
        let vrs: Vec<u32> = (0..=table.variables.len() as u32)
            .filter(|&v| v == self.time_vr() || table.slots[v as usize].ty == ridefmu_runtime::fmu::Type::Real)
            .collect();
        self.get_vrs(&vrs).iter().map(|v| v.to_bits()).collect()
    }

    pub fn outputs(&self) -> Vec<f64> {
        let table = table(self.model);
        let names: Vec<&str> =
            table.variables.iter().filter(|v| v.causality == ridefmu_runtime::fmu::Causality::Output).map(|v| v.name.as_str()).collect();
        self.get(&names)
    }

    /// `fmi3DoStep`, returning its status and lastSuccessfulTime.
    pub fn step(&self, t: f64, h: f64) -> (sys3::fmi3Status, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe { self.lib.fmi3DoStep(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) };
        if s == OK3 {
            assert!(!event && !terminate && !early, "a step of a car needs no event, termination or early return");
        }
        (s, last)
    }

    pub fn get_state(&self) -> sys3::fmi3FMUState {
        let mut state: sys3::fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { self.lib.fmi3GetFMUState(self.c, &mut state) }, OK3, "{:?}", messages3(&self.name));
        state
    }

    pub fn serialize(&self, state: sys3::fmi3FMUState) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(unsafe { self.lib.fmi3SerializedFMUStateSize(self.c, state, &mut size) }, OK3);
        let mut bytes = vec![0u8; size];
        assert_eq!(unsafe { self.lib.fmi3SerializeFMUState(self.c, state, bytes.as_mut_ptr(), size) }, OK3);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (sys3::fmi3Status, sys3::fmi3FMUState) {
        let mut state: sys3::fmi3FMUState = std::ptr::null_mut();
        let status = unsafe { self.lib.fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut state) };
        (status, state)
    }

    pub fn free_state(&self, mut state: sys3::fmi3FMUState) {
        assert_eq!(unsafe { self.lib.fmi3FreeFMUState(self.c, &mut state) }, OK3);
        assert!(state.is_null());
    }
}

impl Drop for Raw3 {
    fn drop(&mut self) {
        unsafe { self.lib.fmi3FreeInstance(self.c) };
        // SAFETY: made by `environment` for this instance alone, which is freed now.
        drop(unsafe { Box::from_raw(self.env.cast::<Env>()) });
    }
}

/// What the intermediate-update callback of a test sets: the input end values of the coming
/// step, and what it saw.
pub type Call = (f64, bool, bool, bool, bool);

pub type SetFloat64 = unsafe extern "C" fn(sys3::fmi3Instance, *const u32, usize, *const f64, usize) -> sys3::fmi3Status;

pub struct Feed {
    pub set: Cell<Option<SetFloat64>>,
    pub instance: Cell<sys3::fmi3Instance>,
    pub vrs: RefCell<Vec<u32>>,
    pub ends: RefCell<Vec<f64>>,
    /// Time, intermediateVariableSetRequested, GetAllowed, intermediateStepFinished, canReturnEarly.
    pub calls: RefCell<Vec<Call>>,
    pub status: Cell<sys3::fmi3Status>,
}

pub unsafe extern "C" fn feed_inputs(
    environment: *mut c_void,
    time: f64,
    set: bool,
    get: bool,
    finished: bool,
    early: bool,
    _requested: *mut bool,
    _at: *mut f64,
) {
    let env = unsafe { &*environment.cast::<Env>() };
    if env.feed.is_null() {
        return;
    }
    let feed = unsafe { &*env.feed.cast::<Feed>() };
    feed.calls.borrow_mut().push((time, set, get, finished, early));
    let ends = feed.ends.borrow();
    let set = feed.set.get().expect("the feed knows fmi3SetFloat64");
    let vrs = feed.vrs.borrow();
    let status = unsafe { set(feed.instance.get(), vrs.as_ptr(), vrs.len(), ends.as_ptr(), ends.len()) };
    feed.status.set(status);
}

/// An FMI 3.0 Co-Simulation instance fed by [`feed_inputs`] with every input.
pub fn fed(model: &'static str, name: &str) -> (Raw3, Box<Feed>) {
    let vrs: Vec<u32> = table(model)
        .slots
        .iter()
        .enumerate()
        .filter(|(_, s)| matches!(s.role, ridefmu_runtime::fmu::Role::Input(_)))
        .map(|(v, _)| v as u32)
        .collect();
    let mut feed = Box::new(Feed {
        set: Cell::new(None),
        instance: Cell::new(std::ptr::null_mut()),
        vrs: RefCell::new(vrs.clone()),
        ends: RefCell::new(vec![0.0; vrs.len()]),
        calls: RefCell::new(Vec::new()),
        status: Cell::new(OK3),
    });
    let r = Raw3::instantiate(model, name, true, &vrs, Some((Some(feed_inputs), (&mut *feed as *mut Feed).cast())));
    feed.set.set(Some(*r.lib.fmi3SetFloat64.as_ref().expect("exported")));
    feed.instance.set(r.c);
    (r, feed)
}
