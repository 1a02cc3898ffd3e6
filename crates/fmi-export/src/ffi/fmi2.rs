//! The FMI 2.0 C ABI (`fmi2Functions.h`, Co-Simulation and Model Exchange): thin `extern "C"`
//! twins of the same core methods that [`super::fmi3`] calls, with FMI 2.0's types and its few
//! differences:
//!
//! - `fmi2SetupExperiment` stores tolerance, start and stop time until
//!   `fmi2EnterInitializationMode` hands them to the core;
//! - Integer access reaches Int32 and Enumeration variables alike; `fmi2Boolean` is a C `int`;
//! - the logger is C-variadic and takes its message as a printf format, so every message is
//!   passed as the argument of a `"%s"` format (a `%` in a message is never interpreted);
//! - `fmi2GetStatus` and its typed twins answer what a synchronous FMU knows (the last step's
//!   status, its end time, no termination request) and `fmi2Discard` for a status that is not
//!   available (FMI 2.0.5 §4.2.3).
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmi_sys::fmi2::*;

use super::{c_message, c_str, guard, slice, slice_mut, warned, FfiInstance, Outcome};
use crate::instance::{FmiError, Instance};
use crate::logging::{LogCategory, LogSink};
use crate::mode::{Interface, Mode};
use crate::Model;

/// Marks a live FMI 2.0 instance ("AABFMI20"); see [`super::FfiInstance`].
const MAGIC: u64 = 0x4141_4246_4d49_3230;

/// What FMI 2.0 keeps beside the core.
#[derive(Default)]
pub struct Fmi2Extra {
    /// Tolerance, start and stop time from `fmi2SetupExperiment`.
    experiment: Option<(Option<f64>, f64, Option<f64>)>,
    /// The status the last `fmi2DoStep` returned, for `fmi2GetStatus(fmi2DoStepStatus)`.
    last_step: Option<Outcome>,
}

pub type Fmi2Instance<M> = FfiInstance<M, Fmi2Extra>;

fn status(outcome: Outcome) -> fmi2Status {
    match outcome {
        Outcome::Ok => fmi2Status_fmi2OK,
        Outcome::Warning => fmi2Status_fmi2Warning,
        Outcome::Discard => fmi2Status_fmi2Discard,
        Outcome::Error => fmi2Status_fmi2Error,
    }
}

fn boolean(b: bool) -> fmi2Boolean {
    if b {
        fmi2True as fmi2Boolean
    } else {
        fmi2False as fmi2Boolean
    }
}

unsafe fn call<M: Model>(
    c: fmi2Component,
    function: &'static str,
    body: impl FnOnce(&mut Fmi2Instance<M>) -> Result<Outcome, FmiError>,
) -> fmi2Status {
    // SAFETY: the importer passes what fmi2Instantiate returned; `guard` checks it.
    status(unsafe { guard::<M, Fmi2Extra>(c, MAGIC, function, body) })
}

type LoggerFn = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

/// The importer's logger with its environment and the instance name it expects back.
struct Logger {
    callback: LoggerFn,
    env: fmi2ComponentEnvironment,
    name: CString,
}
// SAFETY: an instance is used from one thread at a time (FMI 2.0 §2.1.4); the environment is
// only passed back to the importer's own callback.
unsafe impl Send for Logger {}

impl Logger {
    fn sink(self) -> LogSink {
        let logger = self;
        Box::new(move |category: LogCategory, message: &str| {
            let logger = &logger;
            let s = status(match category {
                LogCategory::Events => Outcome::Ok,
                LogCategory::Warning => Outcome::Warning,
                LogCategory::Discard => Outcome::Discard,
                LogCategory::Error => Outcome::Error,
            });
            let cat = c_message(category.name());
            let msg = c_message(message);
            // SAFETY: callback and environment come from the importer and are valid while the
            // instance lives; the message goes through "%s", so the logger never reads it as
            // a format.
            unsafe {
                (logger.callback)(
                    logger.env,
                    logger.name.as_ptr(),
                    s,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            }
        })
    }
}

pub unsafe fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub unsafe fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    _fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-NULL callback structure from the importer (FMI 2.0 §2.1.5).
        let functions = (!functions.is_null()).then(|| unsafe { *functions });
        // SAFETY: NUL-terminated or NULL.
        let name = unsafe { c_str(instance_name, "instanceName") }
            .map(str::to_owned)
            .ok();
        let mut sink = functions.and_then(|f| {
            f.logger.map(|callback| {
                Logger {
                    callback,
                    env: f.componentEnvironment,
                    name: c_message(name.as_deref().unwrap_or("")),
                }
                .sink()
            })
        });
        let fail = |sink: &mut Option<LogSink>, msg: String| {
            if let Some(s) = sink.as_mut() {
                s(LogCategory::Error, &format!("fmi2Instantiate: {msg}"));
            }
            std::ptr::null_mut::<c_void>()
        };
        if functions.is_none() {
            return fail(&mut sink, "functions must not be NULL".into());
        }
        let Some(name) = name else {
            return fail(
                &mut sink,
                "instanceName must be a UTF-8 string, not NULL".into(),
            );
        };
        #[allow(non_upper_case_globals)]
        let interface = match fmu_type {
            fmi2Type_fmi2CoSimulation => Interface::CoSimulation,
            fmi2Type_fmi2ModelExchange => Interface::ModelExchange,
            other => {
                return fail(
                    &mut sink,
                    format!("fmuType {other} is neither fmi2ModelExchange nor fmi2CoSimulation"),
                )
            }
        };
        // SAFETY: NUL-terminated or NULL.
        let guid = match unsafe { c_str(fmu_guid, "fmuGUID") } {
            Ok(g) => g.to_owned(),
            Err(e) => return fail(&mut sink, e.to_string()),
        };
        match Instance::<M>::with_interface(interface, &name, &guid, logging_on != 0, sink.take()) {
            Ok(inner) => FfiInstance::into_raw(inner, Fmi2Extra::default(), MAGIC),
            Err((err, s)) => {
                sink = s;
                fail(
                    &mut sink,
                    err.to_string().replace("instantiation token", "GUID"),
                )
            }
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: see `super::free`.
    unsafe { super::free::<M, Fmi2Extra>(c, MAGIC) }
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetDebugLogging", |inst| {
            let ptrs = slice(categories, n_categories, "categories")?;
            let mut names = Vec::with_capacity(ptrs.len());
            for &p in ptrs {
                names.push(c_str(p, "categories[i]")?);
            }
            inst.inner.set_debug_logging(logging_on != 0, &names)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetupExperiment", |inst| {
            if inst.inner.mode() != Mode::Instantiated {
                return Err(FmiError::IllegalCall {
                    function: "SetupExperiment",
                    mode: inst.inner.mode(),
                });
            }
            let experiment = (
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            );
            Instance::<M>::check_experiment(experiment.0, experiment.1, experiment.2)?;
            inst.extra.experiment = Some(experiment);
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2EnterInitializationMode", |inst| {
            // Without fmi2SetupExperiment (which the standard requires first) the experiment
            // starts at 0 with no tolerance and no stop time, as the variables' defaults imply.
            let (tol, start, stop) = inst.extra.experiment.unwrap_or((None, 0.0, None));
            inst.inner.enter_initialization_mode(tol, start, stop)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2ExitInitializationMode", |inst| {
            inst.inner.exit_initialization_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2Terminate", |inst| {
            inst.inner.terminate()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2Reset", |inst| {
            inst.inner.reset();
            inst.extra = Fmi2Extra::default();
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetReal", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            inst.inner.get_float64(vrs, out)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetReal", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals = slice(value, nvr, "value")?;
            inst.inner.set_float64(vrs, vals)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetInteger", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            inst.inner.get_integer(vrs, out)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetInteger", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals = slice(value, nvr, "value")?;
            inst.inner.set_integer(vrs, vals)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetBoolean", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let mut b = vec![false; nvr];
            inst.inner.get_boolean(vrs, &mut b)?;
            for (o, x) in out.iter_mut().zip(b) {
                *o = boolean(x);
            }
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetBoolean", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals: Vec<bool> = slice(value, nvr, "value")?
                .iter()
                .map(|b| *b != 0)
                .collect();
            inst.inner.set_boolean(vrs, &vals)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetString", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            super::get_strings(inst, vrs, out)
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetString", |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let ptrs = slice(value, nvr, "value")?;
            super::set_strings(inst, vrs, ptrs)
        })
    }
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2DoStep", |inst| {
            // FMI 2.0 §4.2.3: fmi2Discard "if the slave computed successfully only a
            // subinterval of the communication step", whose end fmi2GetRealStatus
            // (fmi2LastSuccessfulTime) answers: a step beyond the model's bound on the work of
            // one call ends there.
            let r = inst.inner.do_step_bounded(
                current_communication_point,
                communication_step_size,
                true,
            );
            let outcome = match &r {
                Ok(s) if s.early.is_some() => {
                    if let Some(w) = &s.warning {
                        inst.inner
                            .log(LogCategory::Warning, &format!("fmi2DoStep {w}"));
                    }
                    let why = s.early.as_deref().unwrap_or_default();
                    inst.inner.log(
                        LogCategory::Discard,
                        &format!(
                            "fmi2DoStep: the step ended at t = {} (fmi2LastSuccessfulTime), short \
                             of t = {}: {why}",
                            s.last_successful_time,
                            current_communication_point + communication_step_size
                        ),
                    );
                    Outcome::Discard
                }
                Ok(s) => match &s.warning {
                    Some(w) => {
                        inst.inner
                            .log(LogCategory::Warning, &format!("fmi2DoStep {w}"));
                        Outcome::Warning
                    }
                    None => Outcome::Ok,
                },
                Err(e) => Outcome::from(e),
            };
            inst.extra.last_step = Some(outcome);
            r.map(|_| outcome)
        })
    }
}

/// `fmi2CancelStep` is for a step running asynchronously (`fmi2Pending`), which this FMU never
/// starts (`canRunAsynchronuously = false`).
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2CancelStep", |_| {
            Err(FmiError::Unsupported {
                function: "fmi2CancelStep",
                reason: "no step runs asynchronously: fmi2DoStep never returns fmi2Pending",
            })
        })
    }
}

fn not_available(function: &'static str, kind: fmi2StatusKind) -> Result<Outcome, FmiError> {
    Err(FmiError::Model(crate::ModelError::Discard(format!(
        "{function}: status kind {kind} is not available from this FMU (steps are synchronous)"
    ))))
}

pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetStatus", |inst| {
            if value.is_null() {
                return Err(FmiError::NullPointer("value"));
            }
            match inst.extra.last_step {
                Some(last) if kind == fmi2StatusKind_fmi2DoStepStatus => {
                    *value = status(last);
                    Ok(Outcome::Ok)
                }
                _ => not_available("fmi2GetStatus", kind),
            }
        })
    }
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetRealStatus", |inst| {
            if value.is_null() {
                return Err(FmiError::NullPointer("value"));
            }
            if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
                // The FMU's time: the end of the last step, of the part of it that a step ended
                // early covered, or the start of a step refused (rolled back).
                *value = inst.inner.time();
                return Ok(Outcome::Ok);
            }
            not_available("fmi2GetRealStatus", kind)
        })
    }
}

pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetIntegerStatus", |_| {
            not_available("fmi2GetIntegerStatus", kind)
        })
    }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetBooleanStatus", |_| {
            if value.is_null() {
                return Err(FmiError::NullPointer("value"));
            }
            if kind == fmi2StatusKind_fmi2Terminated {
                // The model never asks to end the simulation.
                *value = boolean(false);
                return Ok(Outcome::Ok);
            }
            not_available("fmi2GetBooleanStatus", kind)
        })
    }
}

pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetStringStatus", |_| {
            not_available("fmi2GetStringStatus", kind)
        })
    }
}

pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2EnterEventMode", |inst| {
            inst.inner.enter_event_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2NewDiscreteStates", |inst| {
            if event_info.is_null() {
                return Err(FmiError::NullPointer("eventInfo"));
            }
            let u = inst.inner.update_discrete_states()?;
            *event_info = fmi2EventInfo {
                newDiscreteStatesNeeded: boolean(u.discrete_states_need_update),
                terminateSimulation: boolean(u.terminate_simulation),
                // The nominals are declared constants.
                nominalsOfContinuousStatesChanged: boolean(false),
                valuesOfContinuousStatesChanged: boolean(u.values_of_continuous_states_changed),
                nextEventTimeDefined: boolean(u.next_event_time.is_some()),
                nextEventTime: u.next_event_time.unwrap_or(0.0),
            };
            Ok(warned(
                inst.inner.log_model_warning("fmi2NewDiscreteStates"),
            ))
        })
    }
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2EnterContinuousTimeMode", |inst| {
            inst.inner.enter_continuous_time_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2CompletedIntegratorStep", |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err(FmiError::NullPointer(
                    "enterEventMode or terminateSimulation",
                ));
            }
            let event = inst.inner.completed_integrator_step()?;
            *enter_event_mode = boolean(event);
            *terminate_simulation = boolean(false);
            Ok(warned(
                inst.inner.log_model_warning("fmi2CompletedIntegratorStep"),
            ))
        })
    }
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetTime", |inst| {
            inst.inner.set_time(time)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetContinuousStates", |inst| {
            let x = slice(x, nx, "x")?;
            inst.inner.set_continuous_states(x)?;
            Ok(Outcome::Ok)
        })
    }
}

/// fmi2GetDirectionalDerivative: `nKnown` seeds in `dvKnown`, `nUnknown` sensitivities into
/// `dvUnknown` (the core refuses it where the model does not provide it).
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknown: usize,
    knowns: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
            let unknowns = slice(unknowns, n_unknown, "vUnknown_ref")?;
            let knowns = slice(knowns, n_known, "vKnown_ref")?;
            let seed = slice(dv_known, n_known, "dvKnown")?;
            let out = slice_mut(dv_unknown, n_unknown, "dvUnknown")?;
            inst.inner
                .get_directional_derivative(unknowns, knowns, seed, out)?;
            Ok(Outcome::Ok)
        })
    }
}

/// The four Model Exchange array getters: one shape, one core method each.
pub unsafe fn get_me_array<M: Model>(
    c: fmi2Component,
    function: &'static str,
    values: *mut fmi2Real,
    n: usize,
    get: fn(&Instance<M>, &mut [f64]) -> Result<(), FmiError>,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |inst| {
            let out = slice_mut(values, n, "values")?;
            get(&inst.inner, out)?;
            Ok(Outcome::Ok)
        })
    }
}

/// Functions of capabilities this FMU does not declare: `fmi2Error` with the reason.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    function: &'static str,
    reason: &'static str,
) -> fmi2Status {
    unsafe {
        call::<M>(c, function, |_| {
            Err(FmiError::Unsupported { function, reason })
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2GetFMUstate", |inst| {
            super::get_fmu_state(inst, state)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SetFMUstate", |inst| {
            super::set_fmu_state(inst, state)
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2FreeFMUstate", |inst| {
            super::free_fmu_state(inst, state)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
            super::serialized_fmu_state_size(inst, state, size)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2SerializeFMUstate", |inst| {
            super::serialize_fmu_state(inst, state, buffer as *mut u8, size)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        call::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
            super::deserialize_fmu_state(inst, buffer as *const u8, size, state)
        })
    }
}

/// Exports the whole of `fmi2Functions.h` for one model type under the standard's names, each
/// signature checked at compile time against the `fmi2*TYPE` of the FMI 2.0 headers.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use super::*;
            use $crate::ffi::fmi2::*;
            use ::std::ffi::c_char;
            type M = $model;

            macro_rules! check_type {
                ($f:ident, $t:ident) => {
                    const _: $t = Some($f);
                };
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                unsafe { get_types_platform() }
            }
            check_type!(fmi2GetTypesPlatform, fmi2GetTypesPlatformTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                unsafe { get_version() }
            }
            check_type!(fmi2GetVersion, fmi2GetVersionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status {
                unsafe { set_debug_logging::<M>(c, loggingOn, nCategories, categories) }
            }
            check_type!(fmi2SetDebugLogging, fmi2SetDebugLoggingTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component {
                unsafe { instantiate::<M>(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn) }
            }
            check_type!(fmi2Instantiate, fmi2InstantiateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { free_instance::<M>(c) }
            }
            check_type!(fmi2FreeInstance, fmi2FreeInstanceTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> fmi2Status {
                unsafe { setup_experiment::<M>(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime) }
            }
            check_type!(fmi2SetupExperiment, fmi2SetupExperimentTYPE);

            $crate::__fmi2_plain! {
                fmi2EnterInitializationMode enter_initialization_mode fmi2EnterInitializationModeTYPE;
                fmi2ExitInitializationMode exit_initialization_mode fmi2ExitInitializationModeTYPE;
                fmi2Terminate terminate fmi2TerminateTYPE;
                fmi2Reset reset fmi2ResetTYPE;
                fmi2CancelStep cancel_step fmi2CancelStepTYPE;
            }

            $crate::__fmi2_accessors! {
                fmi2GetReal get_real *mut fmi2Real fmi2GetRealTYPE;
                fmi2GetInteger get_integer *mut fmi2Integer fmi2GetIntegerTYPE;
                fmi2GetBoolean get_boolean *mut fmi2Boolean fmi2GetBooleanTYPE;
                fmi2GetString get_string *mut fmi2String fmi2GetStringTYPE;
                fmi2SetReal set_real *const fmi2Real fmi2SetRealTYPE;
                fmi2SetInteger set_integer *const fmi2Integer fmi2SetIntegerTYPE;
                fmi2SetBoolean set_boolean *const fmi2Boolean fmi2SetBooleanTYPE;
                fmi2SetString set_string *const fmi2String fmi2SetStringTYPE;
            }

            $crate::__fmi2_status! {
                fmi2GetStatus get_status fmi2Status fmi2GetStatusTYPE;
                fmi2GetRealStatus get_real_status fmi2Real fmi2GetRealStatusTYPE;
                fmi2GetIntegerStatus get_integer_status fmi2Integer fmi2GetIntegerStatusTYPE;
                fmi2GetBooleanStatus get_boolean_status fmi2Boolean fmi2GetBooleanStatusTYPE;
                fmi2GetStringStatus get_string_status fmi2String fmi2GetStringStatusTYPE;
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status {
                unsafe { do_step::<M>(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint) }
            }
            check_type!(fmi2DoStep, fmi2DoStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { get_fmu_state::<M>(c, FMUstate) }
            }
            check_type!(fmi2GetFMUstate, fmi2GetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
                unsafe { set_fmu_state::<M>(c, FMUstate) }
            }
            check_type!(fmi2SetFMUstate, fmi2SetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { free_fmu_state::<M>(c, FMUstate) }
            }
            check_type!(fmi2FreeFMUstate, fmi2FreeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                unsafe { serialized_fmu_state_size::<M>(c, FMUstate, size) }
            }
            check_type!(fmi2SerializedFMUstateSize, fmi2SerializedFMUstateSizeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status {
                unsafe { serialize_fmu_state::<M>(c, FMUstate, serializedState, size) }
            }
            check_type!(fmi2SerializeFMUstate, fmi2SerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { deserialize_fmu_state::<M>(c, serializedState, size, FMUstate) }
            }
            check_type!(fmi2DeSerializeFMUstate, fmi2DeSerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize, vKnown_ref: *const fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) -> fmi2Status {
                unsafe { get_directional_derivative::<M>(c, vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown) }
            }
            check_type!(fmi2GetDirectionalDerivative, fmi2GetDirectionalDerivativeTYPE);

            // Capabilities this FMU does not declare: fmi2Error with the reason.
            $crate::__fmi2_unsupported! {
                fmi2SetRealInputDerivatives fmi2SetRealInputDerivativesTYPE "canInterpolateInputs is false" (_vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *const fmi2Real);
                fmi2GetRealOutputDerivatives fmi2GetRealOutputDerivativesTYPE "maxOutputDerivativeOrder is 0" (_vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *mut fmi2Real);
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { enter_event_mode::<M>(c) }
            }
            check_type!(fmi2EnterEventMode, fmi2EnterEventModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status {
                unsafe { new_discrete_states::<M>(c, eventInfo) }
            }
            check_type!(fmi2NewDiscreteStates, fmi2NewDiscreteStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { enter_continuous_time_mode::<M>(c) }
            }
            check_type!(fmi2EnterContinuousTimeMode, fmi2EnterContinuousTimeModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe {
                    completed_integrator_step::<M>(c, noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation)
                }
            }
            check_type!(fmi2CompletedIntegratorStep, fmi2CompletedIntegratorStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                unsafe { set_time::<M>(c, time) }
            }
            check_type!(fmi2SetTime, fmi2SetTimeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
                unsafe { set_continuous_states::<M>(c, x, nx) }
            }
            check_type!(fmi2SetContinuousStates, fmi2SetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
                unsafe { get_me_array::<M>(c, "fmi2GetDerivatives", derivatives, nx, $crate::Instance::<M>::get_derivatives) }
            }
            check_type!(fmi2GetDerivatives, fmi2GetDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
                unsafe { get_me_array::<M>(c, "fmi2GetEventIndicators", eventIndicators, ni, $crate::Instance::<M>::get_event_indicators) }
            }
            check_type!(fmi2GetEventIndicators, fmi2GetEventIndicatorsTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
                unsafe { get_me_array::<M>(c, "fmi2GetContinuousStates", x, nx, $crate::Instance::<M>::get_continuous_states) }
            }
            check_type!(fmi2GetContinuousStates, fmi2GetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
                unsafe { get_me_array::<M>(c, "fmi2GetNominalsOfContinuousStates", x_nominal, nx, $crate::Instance::<M>::get_nominals) }
            }
            check_type!(fmi2GetNominalsOfContinuousStates, fmi2GetNominalsOfContinuousStatesTYPE);
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_plain {
    ($($fmi:ident $inner:ident $ty:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(c: fmi2Component) -> fmi2Status {
                unsafe { $inner::<M>(c) }
            }
            check_type!($fmi, $ty);
        )*
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_accessors {
    ($($fmi:ident $inner:ident *$m:tt $t:ident $ty:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *$m $t) -> fmi2Status {
                unsafe { $inner::<M>(c, vr, nvr, value) }
            }
            check_type!($fmi, $ty);
        )*
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_status {
    ($($fmi:ident $inner:ident $t:ident $ty:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(c: fmi2Component, s: fmi2StatusKind, value: *mut $t) -> fmi2Status {
                unsafe { $inner::<M>(c, s, value) }
            }
            check_type!($fmi, $ty);
        )*
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_unsupported {
    ($($fmi:ident $ty:ident $reason:literal ($($arg:ident : $t:ty),*);)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(c: fmi2Component, $($arg: $t),*) -> fmi2Status {
                unsafe { unsupported::<M>(c, stringify!($fmi), $reason) }
            }
            check_type!($fmi, $ty);
        )*
    };
}
