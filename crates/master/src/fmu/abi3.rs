//! The FMI 3.0 C ABI: resolving the binary's functions and each call the master makes, with
//! fmi-sys's FMI 3.0 types. The life cycle and its checks live in `instance.rs`, shared with
//! FMI 2.0.

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;

use fmi_sys::fmi3 as sys;

use super::log::{LogEnv, Status};
use super::model_description::{ModelDescription, VarType};
use super::value::Value;
use crate::error::{Error, Result};

/// A function name and what it returned.
pub(super) type Call = (&'static str, Status);

/// The resolved FMI 3.0 functions of one loaded binary.
pub(crate) struct Abi3 {
    pub(super) b: sys::Fmi3Binding,
}

macro_rules! check_symbols {
    ($b:expr, $missing:ident, $($name:ident),* $(,)?) => {
        $( if $b.$name.is_err() { $missing.push(stringify!($name).to_string()); } )*
    };
}

pub(super) fn status(s: sys::fmi3Status) -> Status {
    Status::from_code(s)
}

/// The logger callback: `instanceEnvironment` is the instance's `LogEnv`.
pub(super) unsafe extern "C" fn log_message(
    env: sys::fmi3InstanceEnvironment,
    st: sys::fmi3Status,
    category: sys::fmi3String,
    message: sys::fmi3String,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env is the LogEnv passed to fmi3InstantiateCoSimulation, alive until after
        // fmi3FreeInstance.
        let env = unsafe { &*(env as *const LogEnv) };
        // SAFETY: FMI passes NUL-terminated strings valid during the call (or null).
        let (cat, msg) = unsafe { (text(category), text(message)) };
        env.record(status(st), &cat, &msg);
    });
}

/// # Safety
/// `p` is null or a NUL-terminated string valid for the call.
pub(super) unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: per the contract above.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

impl Abi3 {
    /// Load the library and check that every function the master will call for this model is
    /// there, and that `fmi3GetVersion` says 3.x.
    pub(super) fn load(lib_path: &Path, md: &ModelDescription, fmu: &Path) -> Result<Self> {
        // SAFETY: loading a library runs its initialisers; that is what importing an FMU means.
        let b = unsafe { sys::Fmi3Binding::new(lib_path) }.map_err(|e| Error::LoadFailed {
            path: fmu.to_path_buf(),
            reason: e.to_string(),
        })?;
        let mut missing = Vec::new();
        check_symbols!(
            b,
            missing,
            fmi3GetVersion,
            fmi3FreeInstance,
            fmi3EnterInitializationMode,
            fmi3ExitInitializationMode,
            fmi3Terminate,
        );
        // The Model Exchange functions are checked when an instance of that interface is made
        // (`check_me_symbols`): an FMU used for Co-Simulation needs none of them.
        if md.has_co_simulation {
            check_symbols!(b, missing, fmi3InstantiateCoSimulation, fmi3DoStep);
        }
        let used: std::collections::HashSet<VarType> = md.variables.iter().map(|v| v.ty).collect();
        macro_rules! need_type {
            ($ty:expr, $get:ident, $set:ident) => {
                if used.contains(&$ty) {
                    check_symbols!(b, missing, $get, $set);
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
        if md.co_simulation.can_get_and_set_fmu_state
            || md
                .model_exchange
                .as_ref()
                .is_some_and(|m| m.can_get_and_set_fmu_state)
        {
            check_symbols!(
                b,
                missing,
                fmi3GetFMUState,
                fmi3SetFMUState,
                fmi3FreeFMUState
            );
        }
        if !missing.is_empty() {
            return Err(Error::MissingSymbols {
                path: fmu.to_path_buf(),
                version: md.version,
                missing,
            });
        }
        // SAFETY: fmi3GetVersion takes no arguments and returns a static string.
        let version = unsafe { text(b.fmi3GetVersion()) };
        if !version.starts_with("3.") {
            return Err(Error::UnsupportedVersion {
                path: fmu.to_path_buf(),
                version: format!("{version} (reported by fmi3GetVersion)"),
            });
        }
        Ok(Abi3 { b })
    }

    /// `fmi3InstantiateCoSimulation`; null when the FMU refuses.
    ///
    /// # Safety
    /// `env` must stay where it is until after `free_instance` of the returned instance: the
    /// FMU calls the logger with it.
    pub(super) unsafe fn instantiate(
        &self,
        name: &CStr,
        token: &CStr,
        resource_dir: &Path,
        env: &LogEnv,
    ) -> Result<*mut c_void> {
        let res = super::abi_me::resource_path(resource_dir)?;
        // SAFETY: all strings are valid for the call; env outlives the instance (the caller
        // frees it after fmi3FreeInstance); the symbol was checked at load.
        Ok(unsafe {
            self.b.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                env.verbose,
                false,
                false,
                std::ptr::null(),
                0,
                env as *const LogEnv as *mut c_void,
                Some(log_message),
                None,
            )
        })
    }

    /// `fmi3SetDebugLogging(on, categories)`, where the FMU exports it (None otherwise).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn set_debug_logging(
        &self,
        c: *mut c_void,
        categories: &[CString],
    ) -> Option<Call> {
        self.b.fmi3SetDebugLogging.as_ref().ok()?;
        let ptrs: Vec<*const c_char> = categories.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: the caller's contract; the strings outlive the call; the symbol is there.
        let s = unsafe {
            self.b
                .fmi3SetDebugLogging(c, true, ptrs.len(), ptrs.as_ptr())
        };
        Some(("fmi3SetDebugLogging", status(s)))
    }

    /// # Safety
    /// `c` is a live instance of this binary (so for every method below).
    pub(super) unsafe fn enter_initialization_mode(
        &self,
        c: *mut c_void,
        start: f64,
        stop: Option<f64>,
    ) -> Call {
        // SAFETY: the caller's contract; symbol checked at load.
        let s = unsafe {
            self.b.fmi3EnterInitializationMode(
                c,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        ("fmi3EnterInitializationMode", status(s))
    }

    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn exit_initialization_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract; symbol checked at load.
        let s = unsafe { self.b.fmi3ExitInitializationMode(c) };
        ("fmi3ExitInitializationMode", status(s))
    }

    /// `fmi3DoStep`: the call, whether the FMU asks to terminate, and the time it reached.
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
        let mut event = false;
        let mut terminate = false;
        let mut early = false;
        let mut last = t;
        // SAFETY: the caller's contract; out-pointers to locals.
        let s = unsafe {
            self.b.fmi3DoStep(
                c,
                t,
                h,
                no_set_state_prior,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        (("fmi3DoStep", status(s)), terminate, last)
    }

    /// # Safety
    /// `c` is a live instance; `st` null or a state of this instance.
    pub(super) unsafe fn get_state(&self, c: *mut c_void, st: &mut *mut c_void) -> Call {
        // SAFETY: the caller's contract; symbol checked at load when the FMU declares states.
        let s = unsafe { self.b.fmi3GetFMUState(c, st) };
        ("fmi3GetFMUState", status(s))
    }

    /// # Safety
    /// `c` is a live instance; `st` a state of this instance.
    pub(super) unsafe fn set_state(&self, c: *mut c_void, st: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3SetFMUState(c, st) };
        ("fmi3SetFMUState", status(s))
    }

    /// # Safety
    /// `c` is a live instance; `st` a state of this instance.
    pub(super) unsafe fn free_state(&self, c: *mut c_void, st: &mut *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3FreeFMUState(c, st) };
        ("fmi3FreeFMUState", status(s))
    }

    /// Get Float64 values into `out` (as many as `vrs`).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn get_f64(&self, c: *mut c_void, vrs: &[u32], out: &mut [f64]) -> Call {
        let n = vrs.len().min(out.len());
        // SAFETY: both buffers hold n; symbol checked at load for types in use.
        let s = unsafe {
            self.b
                .fmi3GetFloat64(c, vrs.as_ptr(), n, out.as_mut_ptr(), n)
        };
        ("fmi3GetFloat64", status(s))
    }

    /// Set Float64 values (as many as `vrs`).
    ///
    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn set_f64(&self, c: *mut c_void, vrs: &[u32], values: &[f64]) -> Call {
        let n = vrs.len().min(values.len());
        // SAFETY: both buffers hold n; symbol checked at load for types in use.
        let s = unsafe {
            self.b
                .fmi3SetFloat64(c, vrs.as_ptr(), n, values.as_ptr(), n)
        };
        ("fmi3SetFloat64", status(s))
    }

    /// Get the values of variables of one type into `out`.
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
        macro_rules! get_num {
            ($f:ident, $t:ty, $wrap:expr) => {{
                let mut buf: Vec<$t> = vec![Default::default(); n];
                // SAFETY: buffers of length n; symbol checked at load for types in use.
                let s = unsafe { b.$f(c, vrs.as_ptr(), n, buf.as_mut_ptr(), n) };
                out.extend(buf.into_iter().map($wrap));
                (stringify!($f), status(s))
            }};
        }
        Some(match ty {
            VarType::Float64 => {
                f64buf.clear();
                f64buf.resize(n, 0.0);
                // SAFETY: the caller's contract.
                let call = unsafe { self.get_f64(c, vrs, f64buf) };
                out.extend(f64buf.iter().map(|&v| Value::Float(v)));
                call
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
                let s = unsafe { b.fmi3GetString(c, vrs.as_ptr(), n, buf.as_mut_ptr(), n) };
                if status(s).is_ok() {
                    // SAFETY: the FMU returned n strings (or nulls) valid until the next call.
                    out.extend(buf.into_iter().map(|p| Value::Str(unsafe { text(p) })));
                }
                ("fmi3GetString", status(s))
            }
            VarType::Binary | VarType::Clock => return None,
        })
    }

    /// Set the values of variables of one type (`values.len() == vrs.len()`).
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
        macro_rules! set_num {
            ($f:ident, $t:ty, $conv:expr) => {{
                let buf: Vec<$t> = values.iter().map($conv).collect();
                // SAFETY: buffers of length n; symbol checked at load for types in use.
                let s = unsafe { b.$f(c, vrs.as_ptr(), n, buf.as_ptr(), n) };
                (stringify!($f), status(s))
            }};
        }
        Some(match ty {
            VarType::Float64 => {
                f64buf.clear();
                f64buf.extend(values.iter().map(Value::as_f64));
                // SAFETY: the caller's contract.
                unsafe { self.set_f64(c, vrs, f64buf) }
            }
            VarType::Float32 => set_num!(fmi3SetFloat32, f32, |v| v.as_f64() as f32),
            VarType::Int8 => set_num!(fmi3SetInt8, i8, |v| v.as_i64() as i8),
            VarType::Int16 => set_num!(fmi3SetInt16, i16, |v| v.as_i64() as i16),
            VarType::Int32 => set_num!(fmi3SetInt32, i32, |v| v.as_i64() as i32),
            VarType::Int64 | VarType::Enumeration => set_num!(fmi3SetInt64, i64, Value::as_i64),
            VarType::UInt8 => set_num!(fmi3SetUInt8, u8, |v| v.as_u64() as u8),
            VarType::UInt16 => set_num!(fmi3SetUInt16, u16, |v| v.as_u64() as u16),
            VarType::UInt32 => set_num!(fmi3SetUInt32, u32, |v| v.as_u64() as u32),
            VarType::UInt64 => set_num!(fmi3SetUInt64, u64, Value::as_u64),
            VarType::Boolean => set_num!(fmi3SetBoolean, bool, |v| v.as_f64() != 0.0),
            VarType::String => {
                let owned = Value::c_strings(values);
                let ptrs: Vec<sys::fmi3String> = owned.iter().map(|c| c.as_ptr()).collect();
                // SAFETY: n valid C strings alive for the call.
                let s = unsafe { b.fmi3SetString(c, vrs.as_ptr(), n, ptrs.as_ptr(), n) };
                ("fmi3SetString", status(s))
            }
            VarType::Binary | VarType::Clock => return None,
        })
    }

    /// # Safety
    /// `c` is a live instance of this binary.
    pub(super) unsafe fn terminate(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3Terminate(c) };
        ("fmi3Terminate", status(s))
    }

    /// # Safety
    /// `c` is a live instance of this binary; it is freed and must not be used again.
    pub(super) unsafe fn free_instance(&self, c: *mut c_void) {
        // SAFETY: the caller's contract.
        unsafe { self.b.fmi3FreeInstance(c) }
    }
}
