//! The FMI 2.0 C ABI: resolving the binary's functions and each call the master makes, with
//! fmi-sys's FMI 2.0 types. The life cycle and its checks live in `instance.rs`, shared with
//! FMI 3.0; this file holds only what the FMI 2.0 ABI does differently: `fmi2SetupExperiment`
//! before initialization, `fmi2Boolean` as int, Get/Set without value-array lengths, the
//! status functions that tell a discard from a termination, the resource location as a URI,
//! and the C-variadic logger, formatted by a C shim (`fmi2_logger.c`).

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;

use fmi_sys::fmi2 as sys;

use super::abi3::{text, Call};
use super::log::{LogEnv, Status};
use super::model_description::{ModelDescription, VarType};
use super::value::Value;
use crate::error::{Error, Result};

/// The resolved FMI 2.0 functions of one loaded binary.
pub(crate) struct Abi2 {
    pub(super) b: sys::Fmi2Binding,
}

macro_rules! check_symbols {
    ($b:expr, $missing:ident, $($name:ident),* $(,)?) => {
        $( if $b.$name.is_err() { $missing.push(stringify!($name).to_string()); } )*
    };
}

pub(super) fn status(s: sys::fmi2Status) -> Status {
    Status::from_code(s)
}

extern "C" {
    /// The variadic `fmi2CallbackLogger` of `fmi2_logger.c`: formats the message and calls
    /// the `LogTarget` passed as component environment.
    fn aab_fmi2_logger(
        component_environment: sys::fmi2ComponentEnvironment,
        instance_name: sys::fmi2String,
        status: sys::fmi2Status,
        category: sys::fmi2String,
        message: sys::fmi2String,
        ...
    );
}

/// `aab_fmi2_log_target` of `fmi2_logger.c`: the non-variadic sink and its context.
#[repr(C)]
struct LogTarget {
    sink: unsafe extern "C" fn(*const c_void, c_int, *const c_char, *const c_char),
    context: *const LogEnv,
}

/// The formatted message of one log call, from the C shim.
unsafe extern "C" fn log_sink(
    context: *const c_void,
    st: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if context.is_null() {
            return;
        }
        // SAFETY: context is the instance's LogEnv, alive until after fmi2FreeInstance.
        let env = unsafe { &*(context as *const LogEnv) };
        // SAFETY: the shim passes NUL-terminated strings valid during the call (or null).
        let (cat, msg) = unsafe { (text(category), text(message)) };
        env.record(Status::from_code(st as u32), &cat, &msg);
    });
}

/// What `fmi2Instantiate` receives by pointer: the FMU may keep the pointer (FMI 2.0, 2.1.5),
/// so the instance owns this box until after `fmi2FreeInstance`.
pub(crate) struct Callbacks {
    pub(super) functions: sys::fmi2CallbackFunctions,
    target: LogTarget,
}

impl Callbacks {
    pub(super) fn new(env: &LogEnv) -> Box<Callbacks> {
        let mut cb = Box::new(Callbacks {
            functions: sys::fmi2CallbackFunctions {
                logger: Some(aab_fmi2_logger),
                allocateMemory: Some(libc::calloc),
                freeMemory: Some(libc::free),
                stepFinished: None,
                componentEnvironment: std::ptr::null_mut(),
            },
            target: LogTarget {
                sink: log_sink,
                context: env,
            },
        });
        cb.functions.componentEnvironment = &cb.target as *const LogTarget as *mut c_void;
        cb
    }
}

/// `file:///abs/path/resources`, the `fmuResourceLocation` URI (RFC 3986: bytes other than
/// unreserved characters and `/` percent-encoded; on Windows RFC 8089's
/// `file:///C:/abs/path/resources`).
pub(super) fn file_uri(dir: &Path) -> String {
    let abs = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
    let path = abs.to_string_lossy();
    // Windows: canonicalize gives the verbatim `\\?\C:\...`; the URI's path is `/C:/...`.
    let path = if cfg!(windows) {
        let plain = path.strip_prefix(r"\\?\").unwrap_or(&path);
        format!("/{}", plain.replace('\\', "/"))
    } else {
        path.into_owned()
    };
    let keep: &[u8] = if cfg!(windows) { b"/-._~:" } else { b"/-._~" };
    let mut s = String::from("file://");
    for &b in path.as_bytes() {
        if b.is_ascii_alphanumeric() || keep.contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

impl Abi2 {
    /// Load the library and check that every function the master will call for this model is
    /// there, that `fmi2GetVersion` says 2.0 (or 2.0.x) and `fmi2GetTypesPlatform` "default".
    pub(super) fn load(lib_path: &Path, md: &ModelDescription, fmu: &Path) -> Result<Self> {
        // SAFETY: loading a library runs its initialisers; that is what importing an FMU means.
        let b = unsafe { sys::Fmi2Binding::new(lib_path) }.map_err(|e| Error::LoadFailed {
            path: fmu.to_path_buf(),
            reason: e.to_string(),
        })?;
        let mut missing = Vec::new();
        check_symbols!(
            b,
            missing,
            fmi2GetVersion,
            fmi2GetTypesPlatform,
            fmi2Instantiate,
            fmi2FreeInstance,
            fmi2SetupExperiment,
            fmi2EnterInitializationMode,
            fmi2ExitInitializationMode,
            fmi2Terminate,
        );
        // The Model Exchange functions are checked when an instance of that interface is made
        // (`check_me_symbols`): an FMU used for Co-Simulation needs none of them.
        if md.has_co_simulation {
            check_symbols!(b, missing, fmi2DoStep);
        }
        let used: std::collections::HashSet<VarType> = md.variables.iter().map(|v| v.ty).collect();
        if used.contains(&VarType::Float64) {
            check_symbols!(b, missing, fmi2GetReal, fmi2SetReal);
        }
        if used.contains(&VarType::Int32) || used.contains(&VarType::Enumeration) {
            check_symbols!(b, missing, fmi2GetInteger, fmi2SetInteger);
        }
        if used.contains(&VarType::Boolean) {
            check_symbols!(b, missing, fmi2GetBoolean, fmi2SetBoolean);
        }
        if used.contains(&VarType::String) {
            check_symbols!(b, missing, fmi2GetString, fmi2SetString);
        }
        if md.co_simulation.can_get_and_set_fmu_state
            || md
                .model_exchange
                .as_ref()
                .is_some_and(|m| m.can_get_and_set_fmu_state)
        {
            check_symbols!(
                b,
                missing,
                fmi2GetFMUstate,
                fmi2SetFMUstate,
                fmi2FreeFMUstate
            );
        }
        if !missing.is_empty() {
            return Err(Error::MissingSymbols {
                path: fmu.to_path_buf(),
                version: md.version,
                missing,
            });
        }
        // SAFETY: both take no arguments and return static strings.
        let (version, platform) =
            unsafe { (text(b.fmi2GetVersion()), text(b.fmi2GetTypesPlatform())) };
        // The FMI 2.0 header defines fmi2Version as "2.0"; a maintenance release's number
        // (2.0.x) is the same ABI.
        if !version.trim().starts_with("2.0") {
            return Err(Error::UnsupportedVersion {
                path: fmu.to_path_buf(),
                version: format!("{version} (reported by fmi2GetVersion)"),
            });
        }
        if platform.trim() != "default" {
            return Err(Error::LoadFailed {
                path: fmu.to_path_buf(),
                reason: format!(
                    "fmi2GetTypesPlatform says `{platform}`; this master passes the standard's \
                     \"default\" types"
                ),
            });
        }
        Ok(Abi2 { b })
    }

    /// `fmi2Instantiate` as Co-Simulation; null when the FMU refuses.
    ///
    /// # Safety
    /// `env` and the returned callbacks must stay where they are until after `free_instance`
    /// of the returned instance: the FMU keeps the callbacks' pointer and logs with `env`.
    pub(super) unsafe fn instantiate(
        &self,
        name: &CStr,
        guid: &CStr,
        resource_dir: &Path,
        env: &LogEnv,
    ) -> Result<(*mut c_void, Box<Callbacks>)> {
        let res = CString::new(file_uri(resource_dir))
            .map_err(|_| Error::system("resource path contains NUL"))?;
        let callbacks = Callbacks::new(env);
        // SAFETY: all strings are valid for the call; callbacks and env outlive the instance
        // (the caller keeps them until after fmi2FreeInstance); the symbol was checked at load.
        let c = unsafe {
            self.b.fmi2Instantiate(
                name.as_ptr(),
                sys::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &callbacks.functions,
                0,
                c_int::from(env.verbose),
            )
        };
        Ok((c, callbacks))
    }

    /// `fmi2SetDebugLogging(on, categories)`, where the FMU exports it (None otherwise).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn set_debug_logging(
        &self,
        c: *mut c_void,
        categories: &[CString],
    ) -> Option<Call> {
        self.b.fmi2SetDebugLogging.as_ref().ok()?;
        let ptrs: Vec<*const c_char> = categories.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: the caller's contract; the strings outlive the call; the symbol is there.
        let s = unsafe { self.b.fmi2SetDebugLogging(c, 1, ptrs.len(), ptrs.as_ptr()) };
        Some(("fmi2SetDebugLogging", status(s)))
    }

    /// `fmi2SetupExperiment` then `fmi2EnterInitializationMode`: FMI 2.0 takes the start and
    /// stop time in a call of its own.
    ///
    /// # Safety
    /// `c` is a live instance of this binary (so for every method below).
    pub(super) unsafe fn enter_initialization_mode(
        &self,
        c: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> Call {
        // SAFETY: the caller's contract; symbols checked at load.
        let s = unsafe {
            self.b.fmi2SetupExperiment(
                c,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        if !status(s).is_ok() {
            return ("fmi2SetupExperiment", status(s));
        }
        // SAFETY: as above.
        let s = unsafe { self.b.fmi2EnterInitializationMode(c) };
        ("fmi2EnterInitializationMode", status(s))
    }

    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn exit_initialization_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract; symbol checked at load.
        let s = unsafe { self.b.fmi2ExitInitializationMode(c) };
        ("fmi2ExitInitializationMode", status(s))
    }

    /// `fmi2DoStep`: the call, whether the FMU asks to terminate, and the time it reached.
    /// After fmi2Discard, FMI 2.0 (4.2.3) tells a termination from a refused step by
    /// `fmi2GetBooleanStatus(fmi2Terminated)`, and the time by
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn do_step(
        &self,
        c: *mut c_void,
        t: f64,
        h: f64,
        no_set_state_prior: bool,
    ) -> (Call, bool, f64) {
        // SAFETY: the caller's contract.
        let s = status(unsafe { self.b.fmi2DoStep(c, t, h, c_int::from(no_set_state_prior)) });
        let mut terminated = false;
        let mut last = t + h;
        if s == Status::Discard {
            last = t;
            if self.b.fmi2GetBooleanStatus.is_ok() {
                let mut flag: sys::fmi2Boolean = 0;
                // SAFETY: the caller's contract; out-pointer to a local; symbol present.
                let q = unsafe {
                    self.b
                        .fmi2GetBooleanStatus(c, sys::fmi2StatusKind_fmi2Terminated, &mut flag)
                };
                terminated = status(q).is_ok() && flag != 0;
            }
            if terminated && self.b.fmi2GetRealStatus.is_ok() {
                let mut time = t;
                // SAFETY: as above.
                let q = unsafe {
                    self.b.fmi2GetRealStatus(
                        c,
                        sys::fmi2StatusKind_fmi2LastSuccessfulTime,
                        &mut time,
                    )
                };
                if status(q).is_ok() {
                    last = time;
                }
            }
        }
        (("fmi2DoStep", s), terminated, last)
    }

    /// # Safety
    /// `c` is a live instance; `st` null or a state of this instance.
    pub(super) unsafe fn get_state(&self, c: *mut c_void, st: &mut *mut c_void) -> Call {
        // SAFETY: the caller's contract; symbol checked at load when the FMU declares states.
        let s = unsafe { self.b.fmi2GetFMUstate(c, st) };
        ("fmi2GetFMUstate", status(s))
    }

    /// # Safety
    /// `c` is a live instance; `st` a state of this instance.
    pub(super) unsafe fn set_state(&self, c: *mut c_void, st: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2SetFMUstate(c, st) };
        ("fmi2SetFMUstate", status(s))
    }

    /// # Safety
    /// `c` is a live instance; `st` a state of this instance.
    pub(super) unsafe fn free_state(&self, c: *mut c_void, st: &mut *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2FreeFMUstate(c, st) };
        ("fmi2FreeFMUstate", status(s))
    }

    /// Get Real values into `out` (as many as `vrs`).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn get_f64(&self, c: *mut c_void, vrs: &[u32], out: &mut [f64]) -> Call {
        let n = vrs.len().min(out.len());
        // SAFETY: both buffers hold n; symbol checked at load for types in use.
        let s = unsafe { self.b.fmi2GetReal(c, vrs.as_ptr(), n, out.as_mut_ptr()) };
        ("fmi2GetReal", status(s))
    }

    /// Set Real values (as many as `vrs`).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn set_f64(&self, c: *mut c_void, vrs: &[u32], values: &[f64]) -> Call {
        let n = vrs.len().min(values.len());
        // SAFETY: both buffers hold n; symbol checked at load for types in use.
        let s = unsafe { self.b.fmi2SetReal(c, vrs.as_ptr(), n, values.as_ptr()) };
        ("fmi2SetReal", status(s))
    }

    /// Get the values of variables of one type into `out`; `None` for a type FMI 2.0 lacks.
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn get(
        &self,
        c: *mut c_void,
        ty: VarType,
        vrs: &[u32],
        out: &mut Vec<Value>,
        f64buf: &mut Vec<f64>,
    ) -> Option<Call> {
        let n = vrs.len();
        let b = &self.b;
        Some(match ty {
            VarType::Float64 => {
                f64buf.clear();
                f64buf.resize(n, 0.0);
                // SAFETY: the caller's contract.
                let call = unsafe { self.get_f64(c, vrs, f64buf) };
                out.extend(f64buf.iter().map(|&v| Value::Float(v)));
                call
            }
            VarType::Int32 | VarType::Enumeration => {
                let mut buf: Vec<sys::fmi2Integer> = vec![0; n];
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi2GetInteger(c, vrs.as_ptr(), n, buf.as_mut_ptr()) };
                out.extend(buf.into_iter().map(|v| Value::Int(v as i64)));
                ("fmi2GetInteger", status(s))
            }
            VarType::Boolean => {
                let mut buf: Vec<sys::fmi2Boolean> = vec![0; n];
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi2GetBoolean(c, vrs.as_ptr(), n, buf.as_mut_ptr()) };
                out.extend(buf.into_iter().map(|v| Value::Bool(v != 0)));
                ("fmi2GetBoolean", status(s))
            }
            VarType::String => {
                let mut buf: Vec<sys::fmi2String> = vec![std::ptr::null(); n];
                // SAFETY: buffer of n pointers; strings copied before any further call.
                let s = unsafe { b.fmi2GetString(c, vrs.as_ptr(), n, buf.as_mut_ptr()) };
                if status(s).is_ok() {
                    // SAFETY: the FMU returned n strings (or nulls) valid until the next call.
                    out.extend(buf.into_iter().map(|p| Value::Str(unsafe { text(p) })));
                }
                ("fmi2GetString", status(s))
            }
            _ => return None,
        })
    }

    /// Set the values of variables of one type (`values.len() == vrs.len()`); `None` for a
    /// type FMI 2.0 lacks.
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn set(
        &self,
        c: *mut c_void,
        ty: VarType,
        vrs: &[u32],
        values: &[Value],
        f64buf: &mut Vec<f64>,
    ) -> Option<Call> {
        let n = vrs.len();
        let b = &self.b;
        Some(match ty {
            VarType::Float64 => {
                f64buf.clear();
                f64buf.extend(values.iter().map(Value::as_f64));
                // SAFETY: the caller's contract.
                unsafe { self.set_f64(c, vrs, f64buf) }
            }
            VarType::Int32 | VarType::Enumeration => {
                let buf: Vec<sys::fmi2Integer> = values
                    .iter()
                    .map(|v| v.as_i64() as sys::fmi2Integer)
                    .collect();
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi2SetInteger(c, vrs.as_ptr(), n, buf.as_ptr()) };
                ("fmi2SetInteger", status(s))
            }
            VarType::Boolean => {
                let buf: Vec<sys::fmi2Boolean> = values
                    .iter()
                    .map(|v| sys::fmi2Boolean::from(v.as_f64() != 0.0))
                    .collect();
                // SAFETY: buffer of length n; symbol checked at load for types in use.
                let s = unsafe { b.fmi2SetBoolean(c, vrs.as_ptr(), n, buf.as_ptr()) };
                ("fmi2SetBoolean", status(s))
            }
            VarType::String => {
                let owned = Value::c_strings(values);
                let ptrs: Vec<sys::fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
                // SAFETY: n valid C strings alive for the call.
                let s = unsafe { b.fmi2SetString(c, vrs.as_ptr(), n, ptrs.as_ptr()) };
                ("fmi2SetString", status(s))
            }
            _ => return None,
        })
    }

    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn terminate(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2Terminate(c) };
        ("fmi2Terminate", status(s))
    }

    /// # Safety
    /// `c` is a live instance of this binary; it is freed and must not be used again.
    pub(super) unsafe fn free_instance(&self, c: *mut c_void) {
        // SAFETY: the caller's contract.
        unsafe { self.b.fmi2FreeInstance(c) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_location_is_a_percent_encoded_file_uri() {
        let dir = std::env::temp_dir().join("aab uri test ä");
        std::fs::create_dir_all(&dir).unwrap();
        let uri = file_uri(&dir);
        assert!(uri.starts_with("file:///"), "{uri}");
        assert!(uri.ends_with("/aab%20uri%20test%20%C3%A4"), "{uri}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
