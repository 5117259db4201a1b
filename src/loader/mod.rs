//! Loads a packaged `.fmu` and drives it through its C API, so that the command-line results
//! and the benchmarks are evidence about the shipped artifact: the binary comes out of the
//! archive, and names, value references and the GUID out of its modelDescription.xml.

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use quick_xml::events::Event;

use ridefmu_core::error::{Error, FailedCall, Result};
use ridefmu_runtime::fmi2::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2CoSimulation, fmi2Component, fmi2ComponentEnvironment, fmi2False, fmi2Integer, fmi2Real,
    fmi2Status, fmi2String, fmi2True, fmi2Type, fmi2ValueReference, fmi2Warning,
};

/// A ScalarVariable as the packaged modelDescription.xml declares it.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: fmi2ValueReference,
    pub causality: String,
    /// `Real`, `Integer`, `Boolean`, `String` or `Enumeration`.
    pub ty: String,
}

/// The FMI functions the loader calls.
#[derive(Clone, Copy)]
pub struct Functions {
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub free_instance: unsafe extern "C" fn(fmi2Component),
    pub setup_experiment: unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    pub enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status,
    pub set_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub get_integer: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status,
    pub set_integer: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status,
    pub set_string: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status,
    /// Does nothing but return a static string: the cost of a bare call into the library.
    pub get_version: unsafe extern "C" fn() -> *const c_char,
}

pub struct Fmu {
    pub model_name: String,
    pub guid: String,
    pub variables: Vec<Variable>,
    functions: Functions,
    _library: libloading::Library,
    folder: PathBuf,
    /// `fmuResourceLocation`: the URI of the unpacked `resources/` folder.
    resource_location: CString,
}

unsafe extern "C" {
    /// The C-variadic logger of `logger.c`; it formats and calls the environment's sink.
    fn ridefmu_logger(
        environment: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// The largest modelDescription.xml read, in bytes: a 1000-mass model's is a few MB.
const MAX_DESCRIPTION: u64 = 64 << 20;
/// The largest binary unpacked, in bytes: ridefmu's are a few MB.
const MAX_BINARY: u64 = 256 << 20;

impl Fmu {
    /// Opens `path`, unpacks its linux64 binary and its resources into a private temporary
    /// folder and loads the binary.
    pub fn open(path: &Path) -> Result<Fmu> {
        let fail = |what: &str, e: &dyn std::fmt::Display| Error::Invalid(format!("{}: {what}: {e}", path.display()));
        let file = std::fs::File::open(path).map_err(|e| fail("cannot open", &e))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| fail("not an FMU archive", &e))?;
        let mut xml = String::new();
        archive
            .by_name("modelDescription.xml")
            .map_err(|e| fail("no modelDescription.xml", &e))?
            .take(MAX_DESCRIPTION + 1)
            .read_to_string(&mut xml)
            .map_err(|e| fail("unreadable modelDescription.xml", &e))?;
        if xml.len() as u64 > MAX_DESCRIPTION {
            return Err(fail(
                "modelDescription.xml",
                &format!("larger than {MAX_DESCRIPTION} bytes, more than any FMU of this tool writes"),
            ));
        }
        let (model_name, guid, identifier, variables) = parse(&xml).map_err(|e| fail("modelDescription.xml", &e))?;
        let folder = private_folder().map_err(|e| fail("cannot create a temporary folder", &e))?;
        let binary = folder.join(format!("{identifier}.so"));
        let mut bytes = Vec::new();
        archive
            .by_name(&format!("binaries/linux64/{identifier}.so"))
            .map_err(|e| fail("no linux64 binary", &e))?
            .take(MAX_BINARY + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| fail("unreadable binary", &e))?;
        if bytes.len() as u64 > MAX_BINARY {
            return Err(fail(
                "binaries/linux64",
                &format!("{identifier}.so is larger than {MAX_BINARY} bytes, more than any FMU of this tool holds"),
            ));
        }
        std::fs::write(&binary, bytes).map_err(|e| fail("cannot unpack the binary", &e))?;
        let resources = folder.join("resources");
        std::fs::create_dir(&resources).map_err(|e| fail("cannot unpack the resources", &e))?;
        for i in 0..archive.len() {
            let mut entry = archive.by_index(i).map_err(|e| fail("unreadable archive", &e))?;
            let Some(relative) = entry.enclosed_name().and_then(|p| p.strip_prefix("resources").ok().map(Path::to_path_buf)) else {
                continue;
            };
            if entry.is_dir() || relative.as_os_str().is_empty() {
                continue;
            }
            let target = resources.join(relative);
            if let Some(parent) = target.parent() {
                std::fs::create_dir_all(parent).map_err(|e| fail("cannot unpack the resources", &e))?;
            }
            // Streamed: a resource (a measured road) may be larger than is worth holding in memory.
            let mut unpacked = std::fs::File::create(&target).map_err(|e| fail("cannot unpack the resources", &e))?;
            std::io::copy(&mut entry, &mut unpacked).map_err(|e| fail("unreadable resource", &e))?;
        }
        let uri = url::Url::from_directory_path(&resources).map_err(|()| fail("resources", &"not an absolute folder"))?;
        let resource_location = CString::new(uri.as_str()).map_err(|e| fail("resources", &e))?;
        // SAFETY: loading runs the library's initializers; ours has none beyond Rust's.
        let library = unsafe { libloading::Library::new(&binary) }.map_err(|e| fail("cannot load the binary", &e))?;
        let functions = unsafe {
            macro_rules! symbol {
                ($name:literal) => {
                    *library.get($name.as_bytes()).map_err(|e| fail(concat!("missing ", $name), &e))?
                };
            }
            Functions {
                instantiate: symbol!("fmi2Instantiate"),
                free_instance: symbol!("fmi2FreeInstance"),
                setup_experiment: symbol!("fmi2SetupExperiment"),
                enter_initialization_mode: symbol!("fmi2EnterInitializationMode"),
                exit_initialization_mode: symbol!("fmi2ExitInitializationMode"),
                terminate: symbol!("fmi2Terminate"),
                get_real: symbol!("fmi2GetReal"),
                set_real: symbol!("fmi2SetReal"),
                do_step: symbol!("fmi2DoStep"),
                get_integer: symbol!("fmi2GetInteger"),
                set_integer: symbol!("fmi2SetInteger"),
                set_string: symbol!("fmi2SetString"),
                set_real_input_derivatives: symbol!("fmi2SetRealInputDerivatives"),
                get_version: symbol!("fmi2GetVersion"),
            }
        };
        Ok(Fmu { model_name, guid, variables, functions, _library: library, folder, resource_location })
    }

    pub fn value_reference(&self, name: &str) -> Result<fmi2ValueReference> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
            .ok_or_else(|| Error::Invalid(format!("{} has no variable {name:?}", self.model_name)))
    }

    /// The `fmuResourceLocation` to instantiate with.
    pub fn resource_location(&self) -> &CString {
        &self.resource_location
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn names_with_causality(&self, causality: &str) -> Vec<String> {
        self.variables.iter().filter(|v| v.causality == causality).map(|v| v.name.clone()).collect()
    }

    /// The text of a file in the FMU's `resources/` folder.
    pub fn resource(&self, name: &str) -> Result<String> {
        let path = self.folder.join("resources").join(name);
        std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))
    }

    /// The raw functions, for callers that time the C API itself.
    pub fn functions(&self) -> &Functions {
        &self.functions
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // The mapped library stays valid after its file is unlinked.
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

/// A new folder only this user can enter: the binary loaded from it must be the one unpacked,
/// so an existing folder of that name (someone else's) is never reused.
fn private_folder() -> std::io::Result<PathBuf> {
    static OPENED: AtomicUsize = AtomicUsize::new(0);
    loop {
        let k = OPENED.fetch_add(1, Ordering::Relaxed);
        let folder = std::env::temp_dir().join(format!("ridefmu-{}-{k}", std::process::id()));
        // On Windows the per-user temporary folder's access rights already keep others out.
        #[cfg_attr(not(unix), expect(unused_mut))]
        let mut builder = std::fs::DirBuilder::new();
        #[cfg(unix)]
        std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
        match builder.create(&folder) {
            Ok(()) => return Ok(folder),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

type Attributes = Vec<(String, String)>;

fn attributes(e: &quick_xml::events::BytesStart) -> std::result::Result<Attributes, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| e.to_string())?;
            let value = a.normalized_value(quick_xml::XmlVersion::Explicit1_0).map_err(|e| e.to_string())?;
            Ok((a.key.as_ref().to_string(), value.into_owned()))
        })
        .collect()
}

fn attribute<'a>(attributes: &'a Attributes, key: &str) -> std::result::Result<&'a str, String> {
    attributes.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str()).ok_or_else(|| format!("missing attribute {key}"))
}

/// Model name, GUID, Co-Simulation model identifier and variables of a modelDescription.
fn parse(xml: &str) -> std::result::Result<(String, String, String, Vec<Variable>), String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut name, mut guid, mut identifier, mut variables) = (None, None, None, Vec::new());
    loop {
        match reader.read_event().map_err(|e| e.to_string())? {
            Event::Start(e) | Event::Empty(e) => {
                let a = attributes(&e)?;
                match e.name().as_ref() {
                    "fmiModelDescription" => {
                        name = Some(attribute(&a, "modelName")?.to_string());
                        guid = Some(attribute(&a, "guid")?.to_string());
                    }
                    "CoSimulation" => identifier = Some(attribute(&a, "modelIdentifier")?.to_string()),
                    "ScalarVariable" => variables.push(Variable {
                        name: attribute(&a, "name")?.to_string(),
                        value_reference: attribute(&a, "valueReference")?.parse().map_err(|_| "bad valueReference")?,
                        causality: attribute(&a, "causality").unwrap_or("local").to_string(),
                        ty: String::new(),
                    }),
                    ty @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                        if let Some(v) = variables.last_mut().filter(|v: &&mut Variable| v.ty.is_empty()) {
                            v.ty = ty.to_string();
                        }
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok((name.ok_or("no fmiModelDescription")?, guid.ok_or("no guid")?, identifier.ok_or("no CoSimulation element")?, variables))
}

/// What the loader's logger sink collects; `sink` must stay the first field (see logger.c).
#[repr(C)]
struct Environment {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char),
    messages: RefCell<Vec<String>>,
}

unsafe extern "C" fn collect(
    environment: *mut c_void,
    _instance: *const c_char,
    _status: fmi2Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: logger.c passes the Environment this instance was created with.
    let environment = unsafe { &*(environment as *const Environment) };
    let message = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    environment.messages.borrow_mut().push(message);
}

/// A Co-Simulation instance of a loaded FMU.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    component: fmi2Component,
    environment: Box<Environment>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl<'a> Instance<'a> {
    pub fn new(fmu: &'a Fmu, name: &str) -> Result<Instance<'a>> {
        let environment = Box::new(Environment { sink: collect, messages: RefCell::new(Vec::new()) });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(ridefmu_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*environment as *const Environment as *mut c_void,
        });
        let name = CString::new(name).map_err(|_| Error::Invalid("instance name with NUL".into()))?;
        let guid = CString::new(fmu.guid.as_str()).map_err(|_| Error::Invalid("GUID with NUL".into()))?;
        let component = unsafe {
            (fmu.functions.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                fmu.resource_location.as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        if component.is_null() {
            return Err(Error::Call(Box::new(FailedCall {
                unit: fmu.model_name.clone(),
                function: "fmi2Instantiate".into(),
                status: None,
                message: environment.messages.borrow().join("; "),
            })));
        }
        Ok(Instance { fmu, component, environment, _callbacks: callbacks })
    }

    pub fn component(&self) -> fmi2Component {
        self.component
    }

    fn check(&self, function: &str, status: fmi2Status) -> Result<()> {
        if status <= fmi2Warning {
            return Ok(());
        }
        let last = self.environment.messages.borrow().last().cloned().unwrap_or_default();
        Err(Error::Call(Box::new(FailedCall {
            unit: self.fmu.model_name.clone(),
            function: function.into(),
            status: Some(status),
            message: last,
        })))
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Result<()> {
        let s = unsafe {
            (self.fmu.functions.setup_experiment)(self.component, fmi2False, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0))
        };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&self) -> Result<()> {
        self.check("fmi2EnterInitializationMode", unsafe { (self.fmu.functions.enter_initialization_mode)(self.component) })
    }

    pub fn exit_initialization_mode(&self) -> Result<()> {
        self.check("fmi2ExitInitializationMode", unsafe { (self.fmu.functions.exit_initialization_mode)(self.component) })
    }

    pub fn set_real(&self, vrs: &[fmi2ValueReference], values: &[f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        self.check("fmi2SetReal", unsafe { (self.fmu.functions.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    pub fn get_real(&self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        self.check("fmi2GetReal", unsafe { (self.fmu.functions.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) })
    }

    pub fn get_integer(&self, vrs: &[fmi2ValueReference], values: &mut [i32]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        self.check("fmi2GetInteger", unsafe {
            (self.fmu.functions.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    pub fn set_integer(&self, vrs: &[fmi2ValueReference], values: &[i32]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        self.check("fmi2SetInteger", unsafe { (self.fmu.functions.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    pub fn set_string(&self, vrs: &[fmi2ValueReference], values: &[&str]) -> Result<()> {
        assert_eq!(vrs.len(), values.len());
        let owned = values
            .iter()
            .map(|s| CString::new(*s))
            .collect::<std::result::Result<Vec<_>, _>>()
            .map_err(|_| Error::Invalid("a string with NUL".into()))?;
        let pointers: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        self.check("fmi2SetString", unsafe { (self.fmu.functions.set_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_ptr()) })
    }

    /// First derivatives of inputs over the coming step.
    pub fn set_input_slopes(&self, vrs: &[fmi2ValueReference], slopes: &[f64]) -> Result<()> {
        assert_eq!(vrs.len(), slopes.len());
        let orders = vec![1; vrs.len()];
        let f = self.fmu.functions.set_real_input_derivatives;
        self.check("fmi2SetRealInputDerivatives", unsafe { f(self.component, vrs.as_ptr(), vrs.len(), orders.as_ptr(), slopes.as_ptr()) })
    }

    pub fn do_step(&self, t: f64, h: f64) -> Result<()> {
        self.check("fmi2DoStep", unsafe { (self.fmu.functions.do_step)(self.component, t, h, fmi2True) })
    }

    pub fn terminate(&self) -> Result<()> {
        self.check("fmi2Terminate", unsafe { (self.fmu.functions.terminate)(self.component) })
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.functions.free_instance)(self.component) };
    }
}
