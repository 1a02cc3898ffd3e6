//! Loading an FMU's binary and driving one instance of it, FMI 2.0 or 3.0, through its
//! Co-Simulation interface (here) or its Model Exchange one (the calls in `me.rs`).
//!
//! One life cycle for both versions: the phase, the checks of every status, the saved states
//! and the log routing live here; `abi2.rs` and `abi3.rs` hold the calls where the two C ABIs
//! differ, behind the same method names, so that the master sees one `Instance`.

use std::ffi::{c_void, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use super::abi2::{Abi2, Callbacks};
use super::abi3::{Abi3, Call};
use super::archive::{unzip_into, TempDir};
use super::elf;
use super::log::{LogEnv, Status};
use super::model_description::{FmiVersion, ModelDescription, VarType};
use super::python_env;
use super::unpack_cache::UnpackCache;
use super::value::Value;
use crate::error::{Error, Result};

/// The FMI 3.0 platform directory below `binaries/` for this build of the master (FMI 3.0,
/// §2.5.1.1: `<arch>-<os>`).
pub(crate) fn platform_tuple() -> &'static str {
    if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        "x86_64-linux"
    } else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
        "aarch64-linux"
    } else if cfg!(all(target_arch = "x86_64", target_os = "windows")) {
        "x86_64-windows"
    } else if cfg!(all(target_arch = "aarch64", target_os = "windows")) {
        "aarch64-windows"
    } else if cfg!(all(target_arch = "x86_64", target_os = "macos")) {
        "x86_64-darwin"
    } else if cfg!(all(target_arch = "aarch64", target_os = "macos")) {
        "aarch64-darwin"
    } else {
        "unknown"
    }
}

/// The FMI 2.0 platform directory (FMI 2.0, 2.4: `linux64`, `win64`, `darwin64`, ...). The
/// standard names no ARM platform; `aarch64-linux` is what FMI 2.0 exporters use there, and
/// `darwin64` what they (and fmpy) use on every 64-bit Mac, with a universal binary inside.
pub(crate) fn fmi2_platform() -> &'static str {
    if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        "linux64"
    } else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
        "aarch64-linux"
    } else if cfg!(all(target_arch = "x86_64", target_os = "windows")) {
        "win64"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        "unknown"
    }
}

/// The file extension of a shared library on this platform.
fn library_suffix() -> &'static str {
    if cfg!(target_os = "macos") {
        "dylib"
    } else if cfg!(target_os = "windows") {
        "dll"
    } else {
        "so"
    }
}

/// An unpacked (or unpacked-directory) FMU with its parsed model description.
pub struct Unpacked {
    pub source: PathBuf,
    pub root: PathBuf,
    pub md: ModelDescription,
    /// Whether `root` is a tree kept in the [`UnpackCache`].
    pub kept: bool,
    _tmp: Option<TempDir>,
}

impl Unpacked {
    /// Unpack `path` (an `.fmu` zip, or a directory holding an unpacked FMU) and read its
    /// model description.
    /// An archive is unpacked once into the user's [`UnpackCache`] and read from there by
    /// later loads and runs.
    pub fn open(path: &Path) -> Result<Self> {
        Self::open_with(path, UnpackCache::from_env())
    }

    /// [`Self::open`] into a private temporary directory, never a kept one: a second copy of
    /// an FMU whose binary may be loaded only once per process needs a file of its own.
    pub fn open_private(path: &Path) -> Result<Self> {
        Self::open_with(path, None)
    }

    fn open_with(path: &Path, cache: Option<UnpackCache>) -> Result<Self> {
        let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
        let kept = match (&cache, meta.is_dir()) {
            (Some(c), false) => c.unpacked(path)?,
            _ => None,
        };
        let is_kept = kept.is_some();
        let (root, tmp) = if meta.is_dir() {
            (path.to_path_buf(), None)
        } else if let Some(kept) = kept {
            (kept, None)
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
            kept: is_kept,
            _tmp: tmp,
        })
    }

    /// The same FMU in a private temporary directory where its tree is a kept one (the
    /// description already read is kept too); anything else as it is.
    pub(crate) fn into_private(self) -> Result<Self> {
        if !self.kept {
            return Ok(self);
        }
        let tmp = TempDir::new("aab-fmu")?;
        unzip_into(&self.source, tmp.path())?;
        Ok(Unpacked {
            root: tmp.path().to_path_buf(),
            kept: false,
            _tmp: Some(tmp),
            ..self
        })
    }

    /// `binaries/<platform>/<modelIdentifier>.so`, relative to the FMU root, with the
    /// platform directory of the FMU's FMI version.
    pub fn binary_relative(&self) -> String {
        let platform = match self.md.version {
            FmiVersion::V2 => fmi2_platform(),
            FmiVersion::V3 => platform_tuple(),
        };
        format!(
            "binaries/{}/{}.{}",
            platform,
            self.md.model_identifier(),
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

/// The binary's functions, per FMI version (boxed: the tables are kilobytes of pointers).
pub(super) enum Abi {
    V2(Box<Abi2>),
    V3(Box<Abi3>),
}

/// Run `$e` with `$a` bound to the version's ABI: both have the same method names and
/// signatures, so one expression serves both.
macro_rules! abi {
    ($fmu:expr, $a:ident => $e:expr) => {
        match &$fmu.abi {
            Abi::V2($a) => $e,
            Abi::V3($a) => $e,
        }
    };
}

/// A loaded FMU: the model description and the resolved functions of its FMI version.
pub struct Fmu {
    pub unpacked: Unpacked,
    pub(super) abi: Abi,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("source", &self.unpacked.source)
            .finish()
    }
}

impl Fmu {
    pub fn md(&self) -> &ModelDescription {
        &self.unpacked.md
    }
    pub fn path(&self) -> &Path {
        &self.unpacked.source
    }
    pub fn version(&self) -> FmiVersion {
        self.md().version
    }

    /// Unpack, read and load the FMU at `path`.
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
        let unpacked = Unpacked::open(path)?;
        // A kept tree is one file for every load of the same content, and the loader hands
        // out one library per file: an FMU that may be instantiated only once per process
        // gets a private copy even on its first load.
        let once = unpacked
            .md
            .co_simulation
            .can_be_instantiated_only_once_per_process;
        let unpacked = if once {
            unpacked.into_private()?
        } else {
            unpacked
        };
        Self::load_unpacked(path, unpacked)
    }

    /// [`Self::load`] from a private unpacked copy ([`Unpacked::open_private`]), so that the
    /// binary is loaded anew even where this process has loaded the same FMU before.
    pub(crate) fn load_private(path: &Path) -> Result<Arc<Fmu>> {
        Self::load_unpacked(path, Unpacked::open_private(path)?)
    }

    fn load_unpacked(path: &Path, unpacked: Unpacked) -> Result<Arc<Fmu>> {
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
        let undefined = elf::undefined_dynamic_symbols_of_file(&lib_path)
            .map_err(|e| Error::io(&lib_path, e))?;
        if elf::needs_host_libpython(&undefined) {
            preload_libpython().map_err(|reason| Error::LoadFailed {
                path: path.to_path_buf(),
                reason: format!("the binary needs libpython from the host: {reason}"),
            })?;
        }
        let abi = match unpacked.md.version {
            FmiVersion::V2 => Abi::V2(Box::new(Abi2::load(&lib_path, &unpacked.md, path)?)),
            FmiVersion::V3 => Abi::V3(Box::new(Abi3::load(&lib_path, &unpacked.md, path)?)),
        };
        Ok(Arc::new(Fmu { unpacked, abi }))
    }

    /// Whether this FMU can save and restore its state (and so be rolled back).
    pub(crate) fn can_roll_back(&self) -> bool {
        self.md().co_simulation.can_get_and_set_fmu_state
    }
}

/// Find and load libpython with RTLD_GLOBAL, once per process.
///
/// Looks at `AAB_LIBPYTHON` (a path to libpython), else asks the Python interpreters of
/// [`python_env::interpreters`]. The embedded interpreter finds the packages the FMU imports
/// (pythonfmu3) through `PYTHONPATH`, which this library leaves alone: see [`python_env`].
/// Only ELF libraries leave libpython to the host ([`elf::needs_host_libpython`]), so only Unix
/// preloads it; a Windows FMU links its python DLL by name.
fn preload_libpython() -> std::result::Result<(), String> {
    static DONE: OnceLock<std::result::Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let lib = locate_libpython()?;
        open_global(&lib).map_err(|e| format!("loading {lib} failed: {e}"))
    })
    .clone()
}

/// Loads `lib` with its symbols global (RTLD_GLOBAL), for the libraries loaded after it, and
/// keeps it for the life of the process.
#[cfg(unix)]
fn open_global(lib: &str) -> std::result::Result<(), String> {
    use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: loading libpython runs its initialisers, which is what embedding Python means.
    let handle = unsafe { Library::open(Some(lib), RTLD_NOW | RTLD_GLOBAL) };
    // Never unloaded: the FMUs loaded after it resolve their Python symbols against it.
    let _kept_for_the_process = handle.map_err(|e| e.to_string())?.into_raw();
    Ok(())
}

#[cfg(not(unix))]
fn open_global(_lib: &str) -> std::result::Result<(), String> {
    Err("a host-provided libpython is an ELF convention; this platform links it by name".into())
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
                if lib.is_empty() || !lib.contains(&format!(".{}", library_suffix())) {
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

/// Life-cycle state of an instance, to call only what the standard allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Phase {
    Instantiated,
    Initialization,
    /// Co-Simulation: Step Mode.
    Step,
    /// Model Exchange: Event Mode.
    Event,
    /// Model Exchange: Continuous-Time Mode.
    ContinuousTime,
    Terminated,
    Failed,
    Broken,
}

/// The outcome of one `fmi3DoStep` / `fmi2DoStep`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// Reached the end of the step.
    Done,
    /// Discard: the FMU refused this step; it may be retried from a saved state.
    Discard,
    /// The FMU asked to end the simulation (terminateSimulation, FMI 2.0's fmi2Terminated)
    /// at `time`.
    Terminate { time: f64 },
}

/// Which interface of an FMU an instance is made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    /// The command-line name: `cs`, `me`.
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "cs",
            Interface::ModelExchange => "me",
        }
    }
}

impl std::str::FromStr for Interface {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.trim() {
            "cs" => Ok(Interface::CoSimulation),
            "me" => Ok(Interface::ModelExchange),
            other => Err(format!("unknown interface `{other}` (cs, me)")),
        }
    }
}

/// One instance of an FMU, Co-Simulation or Model Exchange (`me.rs` holds the ME calls).
pub struct Instance {
    pub name: String,
    pub(super) fmu: Arc<Fmu>,
    pub(super) ptr: *mut c_void,
    pub(super) env: Box<LogEnv>,
    /// FMI 2.0 only: the callbacks struct the FMU may keep a pointer to.
    _callbacks: Option<Box<Callbacks>>,
    pub(super) phase: Phase,
    pub(super) interface: Interface,
    states: Vec<*mut c_void>,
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
    /// Instantiate for Co-Simulation with the FMU's instantiationToken (FMI 2.0: guid).
    pub fn new(fmu: Arc<Fmu>, name: &str, verbose: bool) -> Result<Instance> {
        Self::with_interface(fmu, name, verbose, Interface::CoSimulation)
    }

    /// Instantiate for `interface`, which the FMU must offer.
    pub fn with_interface(
        fmu: Arc<Fmu>,
        name: &str,
        verbose: bool,
        interface: Interface,
    ) -> Result<Instance> {
        let version = fmu.version();
        let offered = match interface {
            Interface::CoSimulation => fmu.md().has_co_simulation,
            Interface::ModelExchange => fmu.md().has_model_exchange,
        };
        if !offered {
            return Err(Error::system(format!(
                "{name}: {} does not offer {} (its model description has no <{}> element)",
                fmu.path().display(),
                match interface {
                    Interface::CoSimulation => "Co-Simulation",
                    Interface::ModelExchange => "Model Exchange",
                },
                match interface {
                    Interface::CoSimulation => "CoSimulation",
                    Interface::ModelExchange => "ModelExchange",
                }
            )));
        }
        if interface == Interface::ModelExchange {
            abi!(fmu, a => a.check_me_symbols(fmu.md(), fmu.path()))?;
        }
        let env = Box::new(LogEnv::new(name, verbose, version));
        let cname = CString::new(name).map_err(|_| Error::system("instance name contains NUL"))?;
        let token = &fmu.md().instantiation_token;
        let ctoken = CString::new(token.as_str())
            .map_err(|_| Error::system("instantiationToken contains NUL"))?;
        let resources = fmu.unpacked.root.join("resources");
        // SAFETY: env (boxed) and the callbacks are kept in the Instance and dropped only
        // after fmi*FreeInstance (Drop).
        let (ptr, callbacks) = match (&fmu.abi, interface) {
            (Abi::V2(a), Interface::CoSimulation) => {
                let (p, cb) = unsafe { a.instantiate(&cname, &ctoken, &resources, &env)? };
                (p, Some(cb))
            }
            (Abi::V2(a), Interface::ModelExchange) => {
                let (p, cb) = unsafe { a.instantiate_me(&cname, &ctoken, &resources, &env)? };
                (p, Some(cb))
            }
            (Abi::V3(a), Interface::CoSimulation) => (
                unsafe { a.instantiate(&cname, &ctoken, &resources, &env)? },
                None,
            ),
            (Abi::V3(a), Interface::ModelExchange) => (
                unsafe { a.instantiate_me(&cname, &ctoken, &resources, &env)? },
                None,
            ),
        };
        if ptr.is_null() {
            return Err(Error::InstantiationFailed {
                instance: name.to_string(),
                function: match (version, interface) {
                    (FmiVersion::V2, _) => "fmi2Instantiate",
                    (FmiVersion::V3, Interface::CoSimulation) => "fmi3InstantiateCoSimulation",
                    (FmiVersion::V3, Interface::ModelExchange) => "fmi3InstantiateModelExchange",
                },
                version,
                token: token.clone(),
                log: env.take_last(),
            });
        }
        let mut inst = Instance {
            name: name.to_string(),
            fmu,
            ptr,
            env,
            _callbacks: callbacks,
            phase: Phase::Instantiated,
            interface,
            states: Vec::new(),
            f64buf: Vec::new(),
        };
        if !verbose {
            inst.ask_for_warnings()?;
        }
        Ok(inst)
    }

    /// Without `--log` the instance is made with `loggingOn = false`, under which an FMU may
    /// keep its warnings to itself (ours do): it is asked for its status categories
    /// (`logStatus*` of its `<LogCategories>`: warnings, discards, errors) alone, so that the
    /// warnings reach the log and the run's report, and the chatter of the other categories
    /// does not. An FMU that declares none, or lacks SetDebugLogging, is left as it is.
    fn ask_for_warnings(&mut self) -> Result<()> {
        let categories: Vec<CString> = self
            .md()
            .log_categories
            .iter()
            .filter(|c| c.starts_with("logStatus"))
            .filter_map(|c| CString::new(c.as_str()).ok())
            .collect();
        if categories.is_empty() {
            return Ok(());
        }
        // SAFETY: a live instance of this FMU's binary.
        let call = abi!(self.fmu, a => unsafe { a.set_debug_logging(self.ptr, &categories) });
        match call {
            Some(call) => self.check(call),
            None => Ok(()),
        }
    }

    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }
    pub fn md(&self) -> &ModelDescription {
        self.fmu.md()
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// The Warning messages the FMU logged so far (the first
    /// hundred) and how many there were.
    pub fn warnings(&self) -> (Vec<String>, usize) {
        self.env.warnings()
    }

    /// Every call of a step passes here: the OK answer inline, the refusal apart.
    #[inline]
    pub(super) fn check(&mut self, call: Call) -> Result<()> {
        if call.1.is_ok() {
            return Ok(());
        }
        self.refused(call)
    }

    #[cold]
    #[inline(never)]
    fn refused(&mut self, (function, status): Call) -> Result<()> {
        match status {
            Status::Fatal => self.phase = Phase::Broken,
            Status::Discard => {}
            _ => self.phase = Phase::Failed,
        }
        Err(Error::FmiCall {
            instance: self.name.clone(),
            function,
            status: status.name(self.fmu.version()),
            log: self.env.take_last(),
        })
    }

    pub fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        // SAFETY: a live instance of this FMU's binary (freed only in Drop).
        let call =
            abi!(self.fmu, a => unsafe { a.enter_initialization_mode(self.ptr, start, stop) });
        self.check(call)?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        let call = abi!(self.fmu, a => unsafe { a.exit_initialization_mode(self.ptr) });
        self.check(call)?;
        // Model Exchange leaves initialization into Event Mode (FMI 3.0 3.2.2, FMI 2.0 3.2.3).
        self.phase = match self.interface {
            Interface::CoSimulation => Phase::Step,
            Interface::ModelExchange => Phase::Event,
        };
        Ok(())
    }

    /// One step from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_state_prior: bool) -> Result<StepOutcome> {
        if self.interface != Interface::CoSimulation {
            return Err(Error::system(format!(
                "{}: a Model Exchange instance cannot take a Co-Simulation step",
                self.name
            )));
        }
        // SAFETY: a live instance.
        let (call, terminate, last) =
            abi!(self.fmu, a => unsafe { a.do_step(self.ptr, t, h, no_set_state_prior) });
        if call.1 == Status::Discard {
            if terminate {
                return Ok(StepOutcome::Terminate { time: last });
            }
            return Ok(StepOutcome::Discard);
        }
        self.check(call)?;
        if terminate {
            return Ok(StepOutcome::Terminate { time: last });
        }
        Ok(StepOutcome::Done)
    }

    /// The text of the last error the FMU logged, if any (consumed).
    pub(crate) fn take_last_log(&self) -> Option<String> {
        self.env.take_last()
    }

    /// Save the FMU state into slot `slot` (reusing the buffer of an earlier save).
    pub fn save_state(&mut self, slot: usize) -> Result<()> {
        while self.states.len() <= slot {
            self.states.push(std::ptr::null_mut());
        }
        let mut st = self.states[slot];
        // SAFETY: a live instance; st is null or a state this instance returned before.
        let call = abi!(self.fmu, a => unsafe { a.get_state(self.ptr, &mut st) });
        self.states[slot] = st;
        self.check(call)
    }

    /// Restore the FMU state saved in slot `slot`.
    pub fn restore_state(&mut self, slot: usize) -> Result<()> {
        let st = *self
            .states
            .get(slot)
            .filter(|p| !p.is_null())
            .ok_or_else(|| Error::system(format!("{}: no saved FMU state", self.name)))?;
        // SAFETY: a live instance; st was returned by its GetFMUState.
        let call = abi!(self.fmu, a => unsafe { a.set_state(self.ptr, st) });
        self.check(call)
    }

    /// Get the values of variables of one type.
    pub fn get(&mut self, ty: VarType, vrs: &[u32], out: &mut Vec<Value>) -> Result<()> {
        out.clear();
        if vrs.is_empty() {
            return Ok(());
        }
        let buf = &mut self.f64buf;
        // SAFETY: a live instance.
        let call = abi!(self.fmu, a => unsafe { a.get(self.ptr, ty, vrs, out, buf) });
        match call {
            Some(call) => self.check(call),
            None => Err(Error::system(format!(
                "{}: {} variables cannot be read by this master",
                self.name,
                ty.name_in(self.fmu.version())
            ))),
        }
    }

    /// Read Float64 variables into `out` (one per reference), without the [`Value`]s of
    /// [`Self::get`]: the master's per-step path.
    pub(crate) fn get_f64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        self.check_len(vrs.len(), out.len())?;
        if vrs.is_empty() {
            return Ok(());
        }
        // SAFETY: a live instance; out has vrs.len() entries.
        let call = abi!(self.fmu, a => unsafe { a.get_f64(self.ptr, vrs, out) });
        self.check(call)
    }

    /// Set Float64 variables from `values` (one per reference), as [`Self::get_f64`].
    pub(crate) fn set_f64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.check_len(vrs.len(), values.len())?;
        if vrs.is_empty() {
            return Ok(());
        }
        // SAFETY: a live instance; values has vrs.len() entries.
        let call = abi!(self.fmu, a => unsafe { a.set_f64(self.ptr, vrs, values) });
        self.check(call)
    }

    fn check_len(&self, n: usize, values: usize) -> Result<()> {
        if values == n {
            return Ok(());
        }
        // The FMU would read or write n values in a shorter buffer.
        Err(Error::system(format!(
            "{}: {values} values for {n} value references",
            self.name
        )))
    }

    /// Set the values of variables of one type.
    pub fn set(&mut self, ty: VarType, vrs: &[u32], values: &[Value]) -> Result<()> {
        if vrs.is_empty() {
            return Ok(());
        }
        self.check_len(vrs.len(), values.len())?;
        let buf = &mut self.f64buf;
        // SAFETY: a live instance; values has n entries.
        let call = abi!(self.fmu, a => unsafe { a.set(self.ptr, ty, vrs, values, buf) });
        match call {
            Some(call) => self.check(call),
            None => Err(Error::system(format!(
                "{}: {} variables cannot be set by this master",
                self.name,
                ty.name_in(self.fmu.version())
            ))),
        }
    }

    /// Terminate (if the instance is in a state that allows it).
    pub fn terminate(&mut self) -> Result<()> {
        if matches!(
            self.phase,
            Phase::Initialization | Phase::Step | Phase::Event | Phase::ContinuousTime
        ) {
            // SAFETY: a live instance.
            let call = abi!(self.fmu, a => unsafe { a.terminate(self.ptr) });
            self.check(call)?;
            self.phase = Phase::Terminated;
        }
        Ok(())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.phase == Phase::Broken {
            // After a Fatal status no function may be called.
            return;
        }
        let ptr = self.ptr;
        if matches!(
            self.phase,
            Phase::Initialization | Phase::Step | Phase::Event | Phase::ContinuousTime
        ) {
            // SAFETY: a live instance.
            let _ = abi!(self.fmu, a => unsafe { a.terminate(ptr) });
        }
        if self.phase != Phase::Failed && self.fmu.can_roll_back() {
            for mut st in self.states.drain(..) {
                if !st.is_null() {
                    // SAFETY: st was returned by GetFMUState of this live instance.
                    let _ = abi!(self.fmu, a => unsafe { a.free_state(ptr, &mut st) });
                }
            }
        }
        // SAFETY: a live instance, freed once; the log context and the FMI 2.0 callbacks are
        // dropped after this.
        abi!(self.fmu, a => unsafe { a.free_instance(ptr) });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// An FMU read from a kept tree moves to a private copy of its own with the description
    /// already read (what a once-per-process FMU's load does); the kept tree stays as it was.
    #[test]
    fn a_kept_tree_moves_to_a_private_copy() {
        let d = std::env::temp_dir().join(format!("aab-into-private-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        let archive = d.join("m.fmu");
        let md = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" canBeInstantiatedOnlyOncePerProcess="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
        let mut z = zip::ZipWriter::new(std::fs::File::create(&archive).unwrap());
        for (name, data) in [
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x/M.so", b"lib"),
        ] {
            z.start_file(name, zip::write::SimpleFileOptions::default())
                .unwrap();
            z.write_all(data).unwrap();
        }
        z.finish().unwrap();
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        let kept = Unpacked::open_with(&archive, Some(cache)).unwrap();
        assert!(kept.kept);
        let kept_root = kept.root.clone();
        assert!(
            kept.md
                .co_simulation
                .can_be_instantiated_only_once_per_process
        );
        let private = kept.into_private().unwrap();
        assert!(!private.kept);
        assert_ne!(private.root, kept_root);
        assert_eq!(
            std::fs::read(private.root.join("binaries/x/M.so")).unwrap(),
            b"lib"
        );
        assert!(kept_root.join("binaries/x/M.so").is_file());
        let root = private.root.clone();
        drop(private);
        assert!(!root.exists(), "the private copy goes with its FMU");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
