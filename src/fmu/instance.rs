//! Loading an FMU's binary and driving one Co-Simulation instance of it.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use fmi_sys::fmi3 as sys;

use super::archive::{unzip_into, TempDir};
use super::elf;
use super::model_description::{ModelDescription, VarType};
use super::python_env;
use super::value::Value;
use crate::error::{Error, Result};

/// The platform directory below `binaries/` for this build of the master.
pub fn platform_tuple() -> &'static str {
    if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        "x86_64-linux"
    } else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
        "aarch64-linux"
    } else if cfg!(all(target_arch = "x86_64", target_os = "macos")) {
        "x86_64-darwin"
    } else if cfg!(all(target_arch = "aarch64", target_os = "macos")) {
        "aarch64-darwin"
    } else {
        "unknown"
    }
}

fn library_suffix() -> &'static str {
    if cfg!(target_os = "macos") {
        "dylib"
    } else {
        "so"
    }
}

/// An unpacked (or unpacked-directory) FMU with its parsed model description.
pub struct Unpacked {
    pub source: PathBuf,
    pub root: PathBuf,
    pub md: ModelDescription,
    _tmp: Option<TempDir>,
}

impl Unpacked {
    /// Unpack `path` (an `.fmu` zip, or a directory holding an unpacked FMU) and read its
    /// model description.
    pub fn open(path: &Path) -> Result<Self> {
        let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
        let (root, tmp) = if meta.is_dir() {
            (path.to_path_buf(), None)
        } else {
            let tmp = TempDir::new("aab-fmu")?;
            unzip_into(path, tmp.path())?;
            (tmp.path().to_path_buf(), Some(tmp))
        };
        let md_path = root.join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(Error::NoModelDescription {
                path: path.to_path_buf(),
            });
        }
        let bytes = std::fs::read(&md_path).map_err(|e| Error::io(&md_path, e))?;
        let xml = String::from_utf8(bytes).map_err(|_| Error::MalformedXml {
            path: path.to_path_buf(),
            reason: "modelDescription.xml is not UTF-8".into(),
        })?;
        let md = ModelDescription::parse(&xml, path)?;
        Ok(Unpacked {
            source: path.to_path_buf(),
            root,
            md,
            _tmp: tmp,
        })
    }

    /// `binaries/<platform>/<modelIdentifier>.so`, relative to the FMU root.
    pub fn binary_relative(&self) -> String {
        format!(
            "binaries/{}/{}.{}",
            platform_tuple(),
            self.md.co_simulation.model_identifier,
            library_suffix()
        )
    }

    /// The platforms the FMU carries binaries for.
    pub fn platforms(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(self.root.join("binaries"))
            .map(|rd| {
                rd.filter_map(|e| e.ok())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        v.sort();
        v
    }
}

/// A loaded FMU: the model description and the resolved FMI 3.0 functions.
pub struct Fmu {
    pub unpacked: Unpacked,
    binding: sys::Fmi3Binding,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("source", &self.unpacked.source)
            .finish()
    }
}

macro_rules! check_symbols {
    ($b:expr, $missing:ident, $($name:ident),* $(,)?) => {
        $( if $b.$name.is_err() { $missing.push(stringify!($name).to_string()); } )*
    };
}

impl Fmu {
    pub fn md(&self) -> &ModelDescription {
        &self.unpacked.md
    }
    pub fn path(&self) -> &Path {
        &self.unpacked.source
    }

    /// Unpack, read and load the FMU at `path`.
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
        let unpacked = Unpacked::open(path)?;
        let rel = unpacked.binary_relative();
        let lib_path = unpacked.root.join(&rel);
        if !lib_path.is_file() {
            let have = unpacked.platforms();
            return Err(Error::NoBinary {
                path: path.to_path_buf(),
                expected: if have.is_empty() {
                    format!("{rel} (the FMU has no binaries at all)")
                } else {
                    format!("{rel} (the FMU has binaries for: {})", have.join(", "))
                },
            });
        }
        let bytes = std::fs::read(&lib_path).map_err(|e| Error::io(&lib_path, e))?;
        if elf::needs_host_libpython(&bytes) {
            preload_libpython().map_err(|reason| Error::LoadFailed {
                path: path.to_path_buf(),
                reason: format!("the binary needs libpython from the host: {reason}"),
            })?;
        }
        // SAFETY: loading a library runs its initialisers; that is what importing an FMU means.
        let binding =
            unsafe { sys::Fmi3Binding::new(&lib_path) }.map_err(|e| Error::LoadFailed {
                path: path.to_path_buf(),
                reason: e.to_string(),
            })?;
        let mut missing = Vec::new();
        check_symbols!(
            binding,
            missing,
            fmi3GetVersion,
            fmi3InstantiateCoSimulation,
            fmi3FreeInstance,
            fmi3EnterInitializationMode,
            fmi3ExitInitializationMode,
            fmi3Terminate,
            fmi3DoStep,
        );
        let md = &unpacked.md;
        let used: std::collections::HashSet<VarType> = md.variables.iter().map(|v| v.ty).collect();
        macro_rules! need_type {
            ($ty:expr, $get:ident, $set:ident) => {
                if used.contains(&$ty) {
                    check_symbols!(binding, missing, $get, $set);
                }
            };
        }
        need_type!(VarType::Float64, fmi3GetFloat64, fmi3SetFloat64);
        need_type!(VarType::Float32, fmi3GetFloat32, fmi3SetFloat32);
        need_type!(VarType::Int8, fmi3GetInt8, fmi3SetInt8);
        need_type!(VarType::UInt8, fmi3GetUInt8, fmi3SetUInt8);
        need_type!(VarType::Int16, fmi3GetInt16, fmi3SetInt16);
        need_type!(VarType::UInt16, fmi3GetUInt16, fmi3SetUInt16);
        need_type!(VarType::Int32, fmi3GetInt32, fmi3SetInt32);
        need_type!(VarType::UInt32, fmi3GetUInt32, fmi3SetUInt32);
        need_type!(VarType::Int64, fmi3GetInt64, fmi3SetInt64);
        need_type!(VarType::Enumeration, fmi3GetInt64, fmi3SetInt64);
        need_type!(VarType::UInt64, fmi3GetUInt64, fmi3SetUInt64);
        need_type!(VarType::Boolean, fmi3GetBoolean, fmi3SetBoolean);
        need_type!(VarType::String, fmi3GetString, fmi3SetString);
        if md.co_simulation.can_get_and_set_fmu_state {
            check_symbols!(
                binding,
                missing,
                fmi3GetFMUState,
                fmi3SetFMUState,
                fmi3FreeFMUState
            );
        }
        if !missing.is_empty() {
            return Err(Error::MissingSymbols {
                path: path.to_path_buf(),
                missing,
            });
        }
        // SAFETY: fmi3GetVersion takes no arguments and returns a static string.
        let version = unsafe { CStr::from_ptr(binding.fmi3GetVersion()) }
            .to_string_lossy()
            .into_owned();
        if !version.starts_with("3.") {
            return Err(Error::UnsupportedVersion {
                path: path.to_path_buf(),
                version: format!("{version} (reported by fmi3GetVersion)"),
            });
        }
        Ok(Arc::new(Fmu { unpacked, binding }))
    }

    /// Whether this FMU can save and restore its state (and so be rolled back).
    pub fn can_roll_back(&self) -> bool {
        self.md().co_simulation.can_get_and_set_fmu_state
    }

    /// The `resourcePath` argument: the FMU's `resources/` directory with a trailing slash.
    fn resource_path(&self) -> String {
        let mut s = self
            .unpacked
            .root
            .join("resources")
            .to_string_lossy()
            .into_owned();
        if !s.ends_with('/') {
            s.push('/');
        }
        s
    }
}

/// Find and load libpython with RTLD_GLOBAL, once per process.
///
/// Looks at `AAB_LIBPYTHON` (a path to libpython), else asks the Python interpreters of
/// [`python_env::interpreters`]. The embedded interpreter finds the packages the FMU imports
/// (pythonfmu3) through `PYTHONPATH`, which this library leaves alone: see [`python_env`].
fn preload_libpython() -> std::result::Result<(), String> {
    static DONE: OnceLock<std::result::Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let lib = locate_libpython()?;
        let c = CString::new(lib.clone()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen with a valid C string; the handle is kept for the life of the process.
        let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_GLOBAL) };
        if h.is_null() {
            // SAFETY: dlerror returns a thread-local C string or null.
            let err = unsafe { libc::dlerror() };
            let msg = if err.is_null() {
                "unknown error".to_string()
            } else {
                unsafe { CStr::from_ptr(err) }
                    .to_string_lossy()
                    .into_owned()
            };
            return Err(format!("dlopen({lib}) failed: {msg}"));
        }
        Ok(())
    })
    .clone()
}

fn locate_libpython() -> std::result::Result<String, String> {
    if let Ok(p) = std::env::var("AAB_LIBPYTHON") {
        return Ok(p);
    }
    let candidates = python_env::interpreters();
    let script = "import sysconfig,os\n\
        d=sysconfig.get_config_var('LIBDIR') or ''\n\
        n=sysconfig.get_config_var('INSTSONAME') or sysconfig.get_config_var('LDLIBRARY') or ''\n\
        p=os.path.join(d,n)\n\
        print(p if os.path.exists(p) else n)";
    let mut errors = Vec::new();
    for py in candidates {
        match std::process::Command::new(&py)
            .arg("-c")
            .arg(script)
            .output()
        {
            Ok(out) if out.status.success() => {
                let text = String::from_utf8_lossy(&out.stdout).into_owned();
                let mut lines = text.lines();
                let lib = lines.next().unwrap_or("").trim().to_string();
                if lib.is_empty() || !lib.contains(".so") {
                    errors.push(format!("{py} has no shared libpython"));
                    continue;
                }
                return Ok(lib);
            }
            Ok(out) => errors.push(format!(
                "{py}: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            )),
            Err(e) => errors.push(format!("{py}: {e}")),
        }
    }
    Err(format!(
        "no libpython found ({}); set AAB_LIBPYTHON or AAB_PYTHON",
        errors.join("; ")
    ))
}

/// What the logger callback knows about its instance.
struct LogEnv {
    name: String,
    verbose: bool,
    last_error: Mutex<Option<String>>,
}

fn status_name(s: sys::fmi3Status) -> &'static str {
    match s {
        sys::fmi3Status_fmi3OK => "fmi3OK",
        sys::fmi3Status_fmi3Warning => "fmi3Warning",
        sys::fmi3Status_fmi3Discard => "fmi3Discard",
        sys::fmi3Status_fmi3Error => "fmi3Error",
        sys::fmi3Status_fmi3Fatal => "fmi3Fatal",
        _ => "an unknown status",
    }
}

unsafe extern "C" fn log_message(
    env: sys::fmi3InstanceEnvironment,
    status: sys::fmi3Status,
    category: sys::fmi3String,
    message: sys::fmi3String,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv we passed to fmi3InstantiateCoSimulation, alive until
        // after fmi3FreeInstance.
        let env = unsafe { &*(env as *const LogEnv) };
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: FMI passes NUL-terminated strings valid during the call.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let msg = text(message);
        let cat = text(category);
        if status >= sys::fmi3Status_fmi3Discard {
            if let Ok(mut last) = env.last_error.lock() {
                *last = Some(msg.clone());
            }
        }
        if env.verbose || status >= sys::fmi3Status_fmi3Warning {
            eprintln!("[{}] {} {}: {}", env.name, status_name(status), cat, msg);
        }
    });
}

/// Life-cycle state of an instance, to call only what FMI 3.0 allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Failed,
    Broken,
}

/// The outcome of one `fmi3DoStep`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// Reached the end of the step.
    Done,
    /// fmi3Discard: the FMU refused this step; it may be retried from a saved state.
    Discard,
    /// The FMU asked to end the simulation (terminateSimulation) at `time`.
    Terminate { time: f64 },
}

/// One Co-Simulation instance of an FMU.
pub struct Instance {
    pub name: String,
    fmu: Arc<Fmu>,
    ptr: sys::fmi3Instance,
    env: Box<LogEnv>,
    phase: Phase,
    states: Vec<sys::fmi3FMUState>,
    /// Reused by `get`/`set` of Float64, the type of every coupling signal: a step of the
    /// master allocates nothing.
    f64buf: Vec<f64>,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .finish()
    }
}

impl Instance {
    /// `fmi3InstantiateCoSimulation` with the FMU's instantiationToken.
    pub fn new(fmu: Arc<Fmu>, name: &str, verbose: bool) -> Result<Instance> {
        let env = Box::new(LogEnv {
            name: name.to_string(),
            verbose,
            last_error: Mutex::new(None),
        });
        let cname = CString::new(name).map_err(|_| Error::system("instance name contains NUL"))?;
        let token = &fmu.md().instantiation_token;
        let ctoken = CString::new(token.as_str())
            .map_err(|_| Error::system("instantiationToken contains NUL"))?;
        let cres = CString::new(fmu.resource_path())
            .map_err(|_| Error::system("resource path contains NUL"))?;
        // SAFETY: all strings are valid for the call; env outlives the instance (freed after
        // fmi3FreeInstance in Drop); the symbol was checked at load.
        let ptr = unsafe {
            fmu.binding.fmi3InstantiateCoSimulation(
                cname.as_ptr(),
                ctoken.as_ptr(),
                cres.as_ptr(),
                false,
                verbose,
                false,
                false,
                std::ptr::null(),
                0,
                &*env as *const LogEnv as *mut c_void,
                Some(log_message),
                None,
            )
        };
        if ptr.is_null() {
            let log = env.last_error.lock().ok().and_then(|l| l.clone());
            return Err(Error::InstantiationFailed {
                instance: name.to_string(),
                token: token.clone(),
                log,
            });
        }
        Ok(Instance {
            name: name.to_string(),
            fmu,
            ptr,
            env,
            phase: Phase::Instantiated,
            states: Vec::new(),
            f64buf: Vec::new(),
        })
    }

    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }
    pub fn md(&self) -> &ModelDescription {
        self.fmu.md()
    }

    fn check(&mut self, function: &'static str, status: sys::fmi3Status) -> Result<()> {
        match status {
            sys::fmi3Status_fmi3OK | sys::fmi3Status_fmi3Warning => Ok(()),
            s => {
                if s == sys::fmi3Status_fmi3Fatal {
                    self.phase = Phase::Broken;
                } else if s == sys::fmi3Status_fmi3Error {
                    self.phase = Phase::Failed;
                }
                Err(self.call_error(function, s))
            }
        }
    }

    fn call_error(&self, function: &'static str, status: sys::fmi3Status) -> Error {
        Error::FmiCall {
            instance: self.name.clone(),
            function,
            status: status_name(status),
            log: self.env.last_error.lock().ok().and_then(|mut l| l.take()),
        }
    }

    pub fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        // SAFETY: valid instance, symbol checked at load.
        let s = unsafe {
            self.fmu.binding.fmi3EnterInitializationMode(
                self.ptr,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", s)?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid instance, symbol checked at load.
        let s = unsafe { self.fmu.binding.fmi3ExitInitializationMode(self.ptr) };
        self.check("fmi3ExitInitializationMode", s)?;
        self.phase = Phase::Step;
        Ok(())
    }

    /// `fmi3DoStep` from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_state_prior: bool) -> Result<StepOutcome> {
        let mut event = false;
        let mut terminate = false;
        let mut early = false;
        let mut last = t;
        // SAFETY: valid instance, out-pointers to locals.
        let s = unsafe {
            self.fmu.binding.fmi3DoStep(
                self.ptr,
                t,
                h,
                no_set_state_prior,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if s == sys::fmi3Status_fmi3Discard {
            if terminate {
                return Ok(StepOutcome::Terminate { time: last });
            }
            return Ok(StepOutcome::Discard);
        }
        self.check("fmi3DoStep", s)?;
        if terminate {
            return Ok(StepOutcome::Terminate { time: last });
        }
        Ok(StepOutcome::Done)
    }

    /// The text of the last error the FMU logged, if any (consumed).
    pub fn take_last_log(&self) -> Option<String> {
        self.env.last_error.lock().ok().and_then(|mut l| l.take())
    }

    /// Save the FMU state into slot `slot` (reusing the buffer of an earlier save).
    pub fn save_state(&mut self, slot: usize) -> Result<()> {
        while self.states.len() <= slot {
            self.states.push(std::ptr::null_mut());
        }
        let mut st = self.states[slot];
        // SAFETY: valid instance; st is null or a state this instance returned before.
        let s = unsafe { self.fmu.binding.fmi3GetFMUState(self.ptr, &mut st) };
        self.states[slot] = st;
        self.check("fmi3GetFMUState", s)
    }

    /// Restore the FMU state saved in slot `slot`.
    pub fn restore_state(&mut self, slot: usize) -> Result<()> {
        let st = *self
            .states
            .get(slot)
            .filter(|p| !p.is_null())
            .ok_or_else(|| Error::system(format!("{}: no saved FMU state", self.name)))?;
        // SAFETY: st was returned by fmi3GetFMUState of this instance.
        let s = unsafe { self.fmu.binding.fmi3SetFMUState(self.ptr, st) };
        self.check("fmi3SetFMUState", s)
    }

    /// Get the values of variables of one type.
    pub fn get(&mut self, ty: VarType, vrs: &[u32], out: &mut Vec<Value>) -> Result<()> {
        out.clear();
        if vrs.is_empty() {
            return Ok(());
        }
        let n = vrs.len();
        let b = &self.fmu.binding;
        macro_rules! get_num {
            ($f:ident, $t:ty, $wrap:expr) => {{
                let mut buf: Vec<$t> = vec![Default::default(); n];
                // SAFETY: buffers of length n; symbol checked at load for types in use.
                let s = unsafe { b.$f(self.ptr, vrs.as_ptr(), n, buf.as_mut_ptr(), n) };
                out.extend(buf.into_iter().map($wrap));
                (stringify!($f), s)
            }};
        }
        let (f, s) = match ty {
            VarType::Float64 => {
                let buf = &mut self.f64buf;
                buf.clear();
                buf.resize(n, 0.0);
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi3GetFloat64(self.ptr, vrs.as_ptr(), n, buf.as_mut_ptr(), n) };
                out.extend(buf.iter().map(|&v| Value::Float(v)));
                ("fmi3GetFloat64", s)
            }
            VarType::Float32 => get_num!(fmi3GetFloat32, f32, |v| Value::Float(v as f64)),
            VarType::Int8 => get_num!(fmi3GetInt8, i8, |v| Value::Int(v as i64)),
            VarType::Int16 => get_num!(fmi3GetInt16, i16, |v| Value::Int(v as i64)),
            VarType::Int32 => get_num!(fmi3GetInt32, i32, |v| Value::Int(v as i64)),
            VarType::Int64 | VarType::Enumeration => get_num!(fmi3GetInt64, i64, Value::Int),
            VarType::UInt8 => get_num!(fmi3GetUInt8, u8, |v| Value::UInt(v as u64)),
            VarType::UInt16 => get_num!(fmi3GetUInt16, u16, |v| Value::UInt(v as u64)),
            VarType::UInt32 => get_num!(fmi3GetUInt32, u32, |v| Value::UInt(v as u64)),
            VarType::UInt64 => get_num!(fmi3GetUInt64, u64, Value::UInt),
            VarType::Boolean => get_num!(fmi3GetBoolean, bool, Value::Bool),
            VarType::String => {
                let mut buf: Vec<sys::fmi3String> = vec![std::ptr::null(); n];
                // SAFETY: buffer of n pointers; strings copied before any further call.
                let s = unsafe { b.fmi3GetString(self.ptr, vrs.as_ptr(), n, buf.as_mut_ptr(), n) };
                if s <= sys::fmi3Status_fmi3Warning {
                    out.extend(buf.into_iter().map(|p| {
                        Value::Str(if p.is_null() {
                            String::new()
                        } else {
                            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                        })
                    }));
                }
                ("fmi3GetString", s)
            }
            VarType::Binary | VarType::Clock => {
                return Err(Error::system(format!(
                    "{}: {ty} variables cannot be read by this master",
                    self.name
                )))
            }
        };
        self.check(f, s)
    }

    /// Set the values of variables of one type.
    pub fn set(&mut self, ty: VarType, vrs: &[u32], values: &[Value]) -> Result<()> {
        if vrs.is_empty() {
            return Ok(());
        }
        let n = vrs.len();
        if values.len() != n {
            // The FMU would read n values from a shorter buffer.
            return Err(Error::system(format!(
                "{}: {} values for {n} value references",
                self.name,
                values.len()
            )));
        }
        let b = &self.fmu.binding;
        macro_rules! set_num {
            ($f:ident, $t:ty, $conv:expr) => {{
                let buf: Vec<$t> = values.iter().map($conv).collect();
                // SAFETY: buffers of length n; symbol checked at load for types in use.
                let s = unsafe { b.$f(self.ptr, vrs.as_ptr(), n, buf.as_ptr(), n) };
                (stringify!($f), s)
            }};
        }
        let (f, s) = match ty {
            VarType::Float64 => {
                let buf = &mut self.f64buf;
                buf.clear();
                buf.extend(values.iter().map(Value::as_f64));
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi3SetFloat64(self.ptr, vrs.as_ptr(), n, buf.as_ptr(), n) };
                ("fmi3SetFloat64", s)
            }
            VarType::Float32 => set_num!(fmi3SetFloat32, f32, |v| v.as_f64() as f32),
            VarType::Int8 => set_num!(fmi3SetInt8, i8, |v| as_i64(v) as i8),
            VarType::Int16 => set_num!(fmi3SetInt16, i16, |v| as_i64(v) as i16),
            VarType::Int32 => set_num!(fmi3SetInt32, i32, |v| as_i64(v) as i32),
            VarType::Int64 | VarType::Enumeration => set_num!(fmi3SetInt64, i64, as_i64),
            VarType::UInt8 => set_num!(fmi3SetUInt8, u8, |v| as_u64(v) as u8),
            VarType::UInt16 => set_num!(fmi3SetUInt16, u16, |v| as_u64(v) as u16),
            VarType::UInt32 => set_num!(fmi3SetUInt32, u32, |v| as_u64(v) as u32),
            VarType::UInt64 => set_num!(fmi3SetUInt64, u64, as_u64),
            VarType::Boolean => set_num!(fmi3SetBoolean, bool, |v| v.as_f64() != 0.0),
            VarType::String => {
                let owned: Vec<CString> = values
                    .iter()
                    .map(|v| match v {
                        Value::Str(s) => CString::new(s.replace('\0', "")).unwrap_or_default(),
                        other => CString::new(other.to_string()).unwrap_or_default(),
                    })
                    .collect();
                let ptrs: Vec<sys::fmi3String> = owned.iter().map(|c| c.as_ptr()).collect();
                // SAFETY: n valid C strings alive for the call.
                let s = unsafe { b.fmi3SetString(self.ptr, vrs.as_ptr(), n, ptrs.as_ptr(), n) };
                ("fmi3SetString", s)
            }
            VarType::Binary | VarType::Clock => {
                return Err(Error::system(format!(
                    "{}: {ty} variables cannot be set by this master",
                    self.name
                )))
            }
        };
        self.check(f, s)
    }

    /// `fmi3Terminate` (if the instance is in a state that allows it).
    pub fn terminate(&mut self) -> Result<()> {
        if matches!(self.phase, Phase::Initialization | Phase::Step) {
            // SAFETY: valid instance.
            let s = unsafe { self.fmu.binding.fmi3Terminate(self.ptr) };
            self.check("fmi3Terminate", s)?;
            self.phase = Phase::Terminated;
        }
        Ok(())
    }
}

fn as_i64(v: &Value) -> i64 {
    match v {
        Value::Int(i) => *i,
        Value::UInt(u) => *u as i64,
        other => other.as_f64() as i64,
    }
}
fn as_u64(v: &Value) -> u64 {
    match v {
        Value::UInt(u) => *u,
        Value::Int(i) => *i as u64,
        other => other.as_f64() as u64,
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.phase == Phase::Broken {
            // After fmi3Fatal no function may be called.
            return;
        }
        if matches!(self.phase, Phase::Initialization | Phase::Step) {
            // SAFETY: valid instance.
            unsafe { self.fmu.binding.fmi3Terminate(self.ptr) };
        }
        if self.phase != Phase::Failed && self.fmu.can_roll_back() {
            for st in self.states.drain(..) {
                if !st.is_null() {
                    let mut st = st;
                    // SAFETY: st was returned by fmi3GetFMUState of this instance.
                    unsafe { self.fmu.binding.fmi3FreeFMUState(self.ptr, &mut st) };
                }
            }
        }
        // SAFETY: valid instance, freed once.
        unsafe { self.fmu.binding.fmi3FreeInstance(self.ptr) };
    }
}
