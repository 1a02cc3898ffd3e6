//! The C ABIs of the export layer: the only module with `unsafe`.
//!
//! One core ([`crate::Instance`]) serves two thin ABIs, [`fmi3`] (`fmi3Functions.h`) and [`fmi2`]
//! (`fmi2Functions.h`). What both need lives here: the boxed instance that a C pointer stands for,
//! the guard that every entry point runs in (pointer check, `catch_unwind`, logging of a
//! refusal), C arrays and strings as slices, and the FMU-state bookkeeping. Each ABI maps the
//! version-neutral [`Outcome`] to its own status type. [`crate::export_fmu!`] exports both
//! symbol sets from one shared library.
#![allow(clippy::missing_safety_doc)]

pub mod fmi2;
pub mod fmi3;

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{ErrorStatus, FmiError, Instance};
use crate::snapshot::Snapshot;
use crate::Model;

/// What a call answers, before an ABI turns it into `fmi2Status` or `fmi3Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    Warning,
    Discard,
    Error,
}

/// Warning if the model had something to say (logged by the instance), else OK.
pub(crate) fn warned(said: bool) -> Outcome {
    if said {
        Outcome::Warning
    } else {
        Outcome::Ok
    }
}

impl From<&FmiError> for Outcome {
    fn from(err: &FmiError) -> Self {
        match err.status() {
            ErrorStatus::Discard => Outcome::Discard,
            ErrorStatus::Error => Outcome::Error,
        }
    }
}

/// The heap object behind an instance pointer. `repr(C)` puts `magic` first, so the check
/// reads the same bytes whichever ABI (and so whichever `X`) a pointer is passed to.
///
/// The magic number is a debugging aid, not a safety guarantee: it refuses a pointer of the
/// other FMI version and most pointers that are plainly not ours, but reading it through a
/// dangling pointer (an instance already freed) is undefined behaviour that no check inside the
/// FMU can make safe. Telling live instances from freed ones would take a process-wide registry,
/// which is global mutable state shared by every instance and every thread of the host; the
/// standard makes passing a freed instance the importer's error, and we leave it there.
#[repr(C)]
pub struct FfiInstance<M: Model, X> {
    magic: u64,
    pub inner: Instance<M>,
    /// Keeps the strings handed out by GetString alive until the next call.
    pub strings: Vec<CString>,
    /// FMU states created by this instance; any other pointer is refused.
    pub states: Vec<*mut Snapshot<M>>,
    /// What one ABI keeps besides the core (FMI 2.0: the experiment set up, the last step).
    pub extra: X,
}

impl<M: Model, X> FfiInstance<M, X> {
    /// Boxes a new instance for the C side.
    pub fn into_raw(inner: Instance<M>, extra: X, magic: u64) -> *mut c_void {
        Box::into_raw(Box::new(FfiInstance {
            magic,
            inner,
            strings: Vec::new(),
            states: Vec::new(),
            extra,
        })) as *mut c_void
    }
}

pub(crate) fn panic_message(payload: &Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

/// The instance behind `ptr` if it carries `magic` (see [`FfiInstance`] for what that proves).
unsafe fn live<'a, M: Model, X>(ptr: *mut c_void, magic: u64) -> Option<&'a mut FfiInstance<M, X>> {
    if ptr.is_null() {
        return None;
    }
    let p = ptr as *mut FfiInstance<M, X>;
    // SAFETY: non-null; an importer passes back what instantiation returned, and `magic` is
    // the first field of every FfiInstance (repr(C)).
    if unsafe { std::ptr::addr_of!((*p).magic).read() } != magic {
        return None;
    }
    // SAFETY: as above; the importer calls one function of an instance at a time.
    Some(unsafe { &mut *p })
}

/// Runs `body` on a live instance of ours, catching panics and logging refusals.
pub unsafe fn guard<M: Model, X>(
    ptr: *mut c_void,
    magic: u64,
    function: &'static str,
    body: impl FnOnce(&mut FfiInstance<M, X>) -> Result<Outcome, FmiError>,
) -> Outcome {
    // SAFETY: see `live`.
    let Some(inst) = (unsafe { live::<M, X>(ptr, magic) }) else {
        return Outcome::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| body(&mut *inst)));
    let err = match result {
        Ok(Ok(outcome)) => return outcome,
        Ok(Err(err)) => err,
        Err(payload) => FmiError::Panic(panic_message(&payload)),
    };
    let outcome = Outcome::from(&err);
    let _ = catch_unwind(AssertUnwindSafe(|| inst.inner.report(function, &err)));
    outcome
}

/// Frees an instance and every FMU state it made; a pointer that is not ours is ignored.
pub unsafe fn free<M: Model, X>(ptr: *mut c_void, magic: u64) {
    // SAFETY: see `live`.
    if unsafe { live::<M, X>(ptr, magic) }.is_none() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a live instance of ours; the importer does not use it after this call.
        let mut boxed = unsafe { Box::from_raw(ptr as *mut FfiInstance<M, X>) };
        boxed.magic = 0;
        for s in boxed.states.drain(..) {
            // SAFETY: every registered state came from Box::into_raw and was not freed.
            drop(unsafe { Box::from_raw(s) });
        }
    }));
}

/// A C array as a slice; `n == 0` accepts NULL, otherwise NULL is refused.
pub unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], FmiError> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(FmiError::NullPointer(what))
    } else {
        // SAFETY: the importer guarantees n readable elements at a non-null pointer.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

pub unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(FmiError::NullPointer(what))
    } else {
        // SAFETY: the importer guarantees n writable elements at a non-null pointer.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

pub unsafe fn c_str<'a>(ptr: *const c_char, what: &'static str) -> Result<&'a str, FmiError> {
    if ptr.is_null() {
        return Err(FmiError::NullPointer(what));
    }
    // SAFETY: the importer passes NUL-terminated strings.
    unsafe { CStr::from_ptr(ptr) }
        .to_str()
        .map_err(|_| FmiError::BadArgument(format!("{what} is not valid UTF-8")))
}

pub unsafe fn write_out<T>(ptr: *mut T, value: T) {
    if !ptr.is_null() {
        // SAFETY: non-null out-parameter supplied by the importer.
        unsafe { ptr.write(value) }
    }
}

/// A message as a C string for a logger: interior NULs become spaces.
pub(crate) fn c_message(message: &str) -> CString {
    CString::new(message.replace('\0', " ")).unwrap_or_default()
}

/// GetString: the strings stay owned by the instance until its next GetString.
pub fn get_strings<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    vrs: &[u32],
    out: &mut [*const c_char],
) -> Result<Outcome, FmiError> {
    let strings = inst.inner.get_string(vrs, out.len())?;
    inst.strings = strings.into_iter().map(|s| c_message(&s)).collect();
    for (o, s) in out.iter_mut().zip(&inst.strings) {
        *o = s.as_ptr();
    }
    Ok(Outcome::Ok)
}

/// SetString from an array of C strings.
pub unsafe fn set_strings<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    vrs: &[u32],
    ptrs: &[*const c_char],
) -> Result<Outcome, FmiError> {
    let mut vals = Vec::with_capacity(ptrs.len());
    for &p in ptrs {
        // SAFETY: strings from the importer, NUL-terminated or NULL (refused).
        vals.push(unsafe { c_str(p, "values[i]") }?);
    }
    inst.inner.set_string(vrs, &vals)?;
    Ok(Outcome::Ok)
}

/// Get/Set of a type that has no variables in this FMU: an empty call succeeds, any value
/// reference is reported unknown or of another type.
pub fn no_such_type<M: Model, X>(
    _inst: &mut FfiInstance<M, X>,
    function: &'static str,
    vrs: &[u32],
) -> Result<Outcome, FmiError> {
    match vrs.first() {
        None => Ok(Outcome::Ok),
        Some(&vr) if vr == crate::variables::TIME_VR => Err(FmiError::BadArgument(format!(
            "value reference 0 is the independent variable time (Float64); {function} does not apply"
        ))),
        Some(&vr) => match crate::variables::find(M::variables(), vr) {
            None => match crate::me::name_of::<M>(vr) {
                Some(name) => Err(FmiError::BadArgument(format!(
                    "value reference {vr} ({name}) is a Float64; {function} does not apply"
                ))),
                None => Err(FmiError::UnknownValueReference(vr)),
            },
            Some(v) => Err(FmiError::BadArgument(format!(
                "value reference {vr} ({}) is a {}; {function} does not apply",
                v.name,
                v.base_type()
            ))),
        },
    }
}

fn owns<M: Model, X>(inst: &FfiInstance<M, X>, state: *mut c_void) -> Result<usize, FmiError> {
    inst.states
        .iter()
        .position(|s| *s as *mut c_void == state)
        .ok_or_else(|| {
            FmiError::BadState(
                "pointer is not an FMU state of this instance (or was freed)".to_owned(),
            )
        })
}

/// GetFMUState: a new state where `*state` is NULL, else overwrites one of ours in place
/// (`clone_from`, so a master that saves every step allocates nothing).
pub unsafe fn get_fmu_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut *mut c_void,
) -> Result<Outcome, FmiError> {
    if state.is_null() {
        return Err(FmiError::NullPointer("FMUState"));
    }
    // SAFETY: non-null out-parameter from the importer.
    let current = unsafe { *state };
    if current.is_null() {
        let snap = inst.inner.get_state()?;
        // SAFETY: as above.
        return unsafe { store_state(inst, state, snap) };
    }
    let i = owns(inst, current)?;
    // SAFETY: registered, hence live; overwritten in place.
    inst.inner.get_state_into(unsafe { &mut *inst.states[i] })?;
    Ok(Outcome::Ok)
}

/// Puts `snap` where `*state` points: overwrites one of ours, or allocates a new one.
unsafe fn store_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut *mut c_void,
    snap: Snapshot<M>,
) -> Result<Outcome, FmiError> {
    // SAFETY: non-null (checked by the callers) out-parameter from the importer.
    let current = unsafe { *state };
    if !current.is_null() {
        let i = owns(inst, current)?;
        // SAFETY: registered, hence live.
        unsafe { *inst.states[i] = snap };
    } else {
        let p = Box::into_raw(Box::new(snap));
        inst.states.push(p);
        // SAFETY: as above.
        unsafe { *state = p as *mut c_void };
    }
    Ok(Outcome::Ok)
}

pub unsafe fn set_fmu_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut c_void,
) -> Result<Outcome, FmiError> {
    if state.is_null() {
        return Err(FmiError::NullPointer("FMUState"));
    }
    let i = owns(inst, state)?;
    // SAFETY: registered, hence live.
    let snap = unsafe { &*inst.states[i] };
    inst.inner.set_state(snap)?;
    Ok(Outcome::Ok)
}

pub unsafe fn free_fmu_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut *mut c_void,
) -> Result<Outcome, FmiError> {
    // SAFETY: checked for NULL before the read.
    if state.is_null() || unsafe { *state }.is_null() {
        return Ok(Outcome::Ok);
    }
    // SAFETY: as above.
    let i = owns(inst, unsafe { *state })?;
    let p = inst.states.swap_remove(i);
    // SAFETY: registered states come from Box::into_raw and are freed once (removed above).
    drop(unsafe { Box::from_raw(p) });
    // SAFETY: as above.
    unsafe { *state = std::ptr::null_mut() };
    Ok(Outcome::Ok)
}

pub unsafe fn serialized_fmu_state_size<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut c_void,
    size: *mut usize,
) -> Result<Outcome, FmiError> {
    if size.is_null() {
        return Err(FmiError::NullPointer("size"));
    }
    let i = owns(inst, state)?;
    // SAFETY: registered, hence live; `size` checked above.
    unsafe { *size = (*inst.states[i]).to_bytes().len() };
    Ok(Outcome::Ok)
}

/// Serializes into the importer's buffer (bytes, whatever the C type of the ABI's byte).
pub unsafe fn serialize_fmu_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    state: *mut c_void,
    buffer: *mut u8,
    size: usize,
) -> Result<Outcome, FmiError> {
    let i = owns(inst, state)?;
    // SAFETY: registered, hence live.
    let bytes = unsafe { (*inst.states[i]).to_bytes() };
    if size < bytes.len() {
        return Err(FmiError::BadArgument(format!(
            "buffer of {size} bytes is smaller than the {} bytes the state needs",
            bytes.len()
        )));
    }
    // SAFETY: the importer guarantees `size` writable bytes.
    let out = unsafe { slice_mut(buffer, size, "serializedState") }?;
    out[..bytes.len()].copy_from_slice(&bytes);
    out[bytes.len()..].fill(0);
    Ok(Outcome::Ok)
}

pub unsafe fn deserialize_fmu_state<M: Model, X>(
    inst: &mut FfiInstance<M, X>,
    buffer: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Result<Outcome, FmiError> {
    if state.is_null() {
        return Err(FmiError::NullPointer("FMUState"));
    }
    // SAFETY: the importer guarantees `size` readable bytes.
    let bytes = unsafe { slice(buffer, size, "serializedState") }?;
    let snap = Snapshot::<M>::from_bytes(bytes).map_err(|e| FmiError::BadState(e.to_string()))?;
    // SAFETY: `state` checked above.
    unsafe { store_state(inst, state, snap) }
}

/// Exports the FMI 3.0 and the FMI 2.0 C ABI of one model from the FMU crate's shared library:
/// the symbol sets do not overlap (`fmi3*`, `fmi2*`), so one binary serves both archives.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__export_fmi3!($model);
        $crate::__export_fmi2!($model);
    };
}
