//! The FMI 3.0 C ABI (`fmi3Functions.h`, Co-Simulation and Model Exchange): thin `extern "C"`
//! twins of the core's methods.
//!
//! Each function checks pointers, turns C arrays into slices and runs the safe method inside
//! [`super::guard`] (`catch_unwind`, refusal logged through the importer's logger), then maps the
//! [`Outcome`] to `fmi3Status`. [`crate::export_fmu!`] instantiates them for one model under the
//! standard's symbol names, each signature checked at compile time against the `fmi3*TYPE` of
//! the FMI 3.0 headers.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use fmi_sys::fmi3::*;

use super::{c_message, c_str, guard, slice, slice_mut, warned, write_out, FfiInstance, Outcome};
use crate::instance::{FmiError, Instance};
use crate::logging::{LogCategory, LogSink};
use crate::mode::Interface;
use crate::Model;

/// Marks a live FMI 3.0 instance ("AABFMI30"); an FMI 2.0 instance carries another number, so
/// a pointer handed to the wrong ABI is refused.
const MAGIC: u64 = 0x4141_4246_4d49_3330;

/// What FMI 3.0 keeps beside the core.
#[derive(Default)]
pub struct Fmi3Extra {
    /// `earlyReturnAllowed` of `fmi3InstantiateCoSimulation`: a step beyond the model's bound
    /// on the work of one call then returns early instead of `fmi3Discard`.
    early_return_allowed: bool,
}

pub type Fmi3Instance<M> = FfiInstance<M, Fmi3Extra>;

fn status(outcome: Outcome) -> fmi3Status {
    match outcome {
        Outcome::Ok => fmi3Status_fmi3OK,
        Outcome::Warning => fmi3Status_fmi3Warning,
        Outcome::Discard => fmi3Status_fmi3Discard,
        Outcome::Error => fmi3Status_fmi3Error,
    }
}

unsafe fn call<M: Model>(
    instance: fmi3Instance,
    function: &'static str,
    body: impl FnOnce(&mut Fmi3Instance<M>) -> Result<Outcome, FmiError>,
) -> fmi3Status {
    // SAFETY: the importer passes what instantiation returned; `guard` checks it.
    status(unsafe { guard::<M, Fmi3Extra>(instance, MAGIC, function, body) })
}

/// The importer's logger callback and environment. The environment pointer is the
/// importer's to keep valid for the life of the instance (FMI 3.0, 2.3.1).
struct Logger {
    callback: unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String),
    env: fmi3InstanceEnvironment,
}
// SAFETY: the standard lets an instance be used from any one thread at a time; the
// environment pointer is only passed back to the importer's own callback.
unsafe impl Send for Logger {}

impl Logger {
    fn sink(self) -> LogSink {
        // Whole-struct capture (not the fields, which edition 2021 would split out) keeps Send.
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
            // SAFETY: callback and env come from the importer, which guarantees them valid
            // while the instance lives; the strings outlive the call.
            unsafe { (logger.callback)(logger.env, s, cat.as_ptr(), msg.as_ptr()) }
        })
    }
}

pub unsafe fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// Makes the instance for `interface` (both instantiation functions end here).
unsafe fn instantiate<M: Model>(
    interface: Interface,
    function: &'static str,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: bool,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let mut sink = log_message.map(|callback| {
            Logger {
                callback,
                env: instance_environment,
            }
            .sink()
        });
        let fail = |sink: &mut Option<LogSink>, msg: String| {
            if let Some(s) = sink.as_mut() {
                s(LogCategory::Error, &format!("{function}: {msg}"));
            }
            std::ptr::null_mut::<c_void>()
        };
        // SAFETY: strings from the importer, NUL-terminated or NULL.
        let name = match unsafe { c_str(instance_name, "instanceName") } {
            Ok(n) => n.to_owned(),
            Err(e) => return fail(&mut sink, e.to_string()),
        };
        let token = match unsafe { c_str(instantiation_token, "instantiationToken") } {
            Ok(t) => t.to_owned(),
            Err(e) => return fail(&mut sink, e.to_string()),
        };
        // FMI 3.0 §4.3.1: eventModeUsed "may only be fmi3True if hasEventMode = true,
        // otherwise the FMU must raise an error". earlyReturnAllowed permits the early return
        // of a step beyond the model's bound on the work of one call.
        if event_mode_used {
            return fail(
                &mut sink,
                "eventModeUsed = true, but this FMU declares hasEventMode = false".into(),
            );
        }
        match Instance::<M>::with_interface(interface, &name, &token, logging_on, sink.take()) {
            Ok(inner) => FfiInstance::into_raw(
                inner,
                Fmi3Extra {
                    early_return_allowed,
                },
                MAGIC,
            ),
            Err((err, s)) => {
                sink = s;
                fail(&mut sink, err.to_string())
            }
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    unsafe {
        instantiate::<M>(
            Interface::ModelExchange,
            "fmi3InstantiateModelExchange",
            instance_name,
            instantiation_token,
            logging_on,
            false,
            false,
            instance_environment,
            log_message,
        )
    }
}

pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    unsafe {
        instantiate::<M>(
            Interface::CoSimulation,
            "fmi3InstantiateCoSimulation",
            instance_name,
            instantiation_token,
            logging_on,
            event_mode_used,
            early_return_allowed,
            instance_environment,
            log_message,
        )
    }
}

/// Scheduled Execution is not provided: NULL, with a message.
pub unsafe fn instantiate_unsupported(
    interface: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(callback) = log_message {
            let mut sink = Logger {
                callback,
                env: instance_environment,
            }
            .sink();
            sink(
                LogCategory::Error,
                &format!("{interface} is not supported by this FMU"),
            );
        }
    }));
    std::ptr::null_mut()
}

pub unsafe fn free_instance<M: Model>(instance: fmi3Instance) {
    // SAFETY: see `super::free`.
    unsafe { super::free::<M, Fmi3Extra>(instance, MAGIC) }
}

pub unsafe fn set_debug_logging<M: Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetDebugLogging", |inst| {
            let ptrs = slice(categories, n_categories, "categories")?;
            let mut names = Vec::with_capacity(ptrs.len());
            for &p in ptrs {
                names.push(c_str(p, "categories[i]")?);
            }
            inst.inner.set_debug_logging(logging_on, &names)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Model>(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3EnterInitializationMode", |inst| {
            inst.inner.enter_initialization_mode(
                tolerance_defined.then_some(tolerance),
                start_time,
                stop_time_defined.then_some(stop_time),
            )?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3ExitInitializationMode", |inst| {
            inst.inner.exit_initialization_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn enter_step_mode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3EnterStepMode", |inst| {
            inst.inner.enter_step_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn terminate<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3Terminate", |inst| {
            inst.inner.terminate()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn reset<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3Reset", |inst| {
            inst.inner.reset();
            Ok(Outcome::Ok)
        })
    }
}

macro_rules! getter {
    ($name:ident, $fmi:literal, $t:ty, $method:ident) => {
        pub unsafe fn $name<M: Model>(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe {
                call::<M>(instance, $fmi, |inst| {
                    let vrs = slice(vrs, n_vrs, "valueReferences")?;
                    let out = slice_mut(values, n_values, "values")?;
                    inst.inner.$method(vrs, out)?;
                    Ok(Outcome::Ok)
                })
            }
        }
    };
}

macro_rules! setter {
    ($name:ident, $fmi:literal, $t:ty, $method:ident) => {
        pub unsafe fn $name<M: Model>(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe {
                call::<M>(instance, $fmi, |inst| {
                    let vrs = slice(vrs, n_vrs, "valueReferences")?;
                    let vals = slice(values, n_values, "values")?;
                    inst.inner.$method(vrs, vals)?;
                    Ok(Outcome::Ok)
                })
            }
        }
    };
}

getter!(get_float64, "fmi3GetFloat64", fmi3Float64, get_float64);
getter!(get_int32, "fmi3GetInt32", fmi3Int32, get_int32);
getter!(get_int64, "fmi3GetInt64", fmi3Int64, get_int64);
getter!(get_boolean, "fmi3GetBoolean", fmi3Boolean, get_boolean);
setter!(set_float64, "fmi3SetFloat64", fmi3Float64, set_float64);
setter!(set_int32, "fmi3SetInt32", fmi3Int32, set_int32);
setter!(set_int64, "fmi3SetInt64", fmi3Int64, set_int64);

/// `fmi3SetBoolean`: C `bool` may hold bit patterns other than 0 and 1 when the importer
/// is careless; read them as bytes so no invalid `bool` is ever formed.
pub unsafe fn set_boolean<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetBoolean", |inst| {
            let vrs = slice(vrs, n_vrs, "valueReferences")?;
            let bytes = slice(values as *const u8, n_values, "values")?;
            let vals: Vec<bool> = bytes.iter().map(|b| *b != 0).collect();
            inst.inner.set_boolean(vrs, &vals)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_string<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3GetString", |inst| {
            let vrs = slice(vrs, n_vrs, "valueReferences")?;
            let out = slice_mut(values, n_values, "values")?;
            super::get_strings(inst, vrs, out)
        })
    }
}

pub unsafe fn set_string<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetString", |inst| {
            let vrs = slice(vrs, n_vrs, "valueReferences")?;
            let ptrs = slice(values, n_values, "values")?;
            super::set_strings(inst, vrs, ptrs)
        })
    }
}

/// Get/Set of a type this FMU has no variables of (Float32, Int8..UInt64, Binary, Clock).
pub unsafe fn no_such_type<M: Model>(
    instance: fmi3Instance,
    function: &'static str,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, function, |inst| {
            let vrs = slice(vrs, n_vrs, "valueReferences")?;
            super::no_such_type(inst, function, vrs)
        })
    }
}

/// Functions of capabilities this FMU does not declare: `fmi3Error` with the reason.
pub unsafe fn unsupported<M: Model>(
    instance: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, function, |_| {
            Err(FmiError::Unsupported { function, reason })
        })
    }
}

pub unsafe fn do_step<M: Model>(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        write_out(event_handling_needed, false);
        write_out(terminate_simulation, false);
        write_out(early_return, false);
        call::<M>(instance, "fmi3DoStep", |inst| {
            // On refusal lastSuccessfulTime stays at the communication point: nothing moved.
            write_out(last_successful_time, inst.inner.time());
            let r = inst.inner.do_step_bounded(
                current_communication_point,
                communication_step_size,
                inst.extra.early_return_allowed,
            )?;
            write_out(last_successful_time, r.last_successful_time);
            if let Some(why) = &r.early {
                // FMI 3.0 §4.2.1: an early return "for any other reason" is the FMU's request
                // for a communication point at lastSuccessfulTime; fmi3OK, not an error.
                write_out(early_return, true);
                inst.inner.log(
                    LogCategory::Events,
                    &format!(
                        "fmi3DoStep returned early at t = {}: {why}",
                        r.last_successful_time
                    ),
                );
            }
            Ok(match r.warning {
                Some(w) => {
                    inst.inner
                        .log(LogCategory::Warning, &format!("fmi3DoStep {w}"));
                    Outcome::Warning
                }
                None => Outcome::Ok,
            })
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3GetFMUState", |inst| {
            super::get_fmu_state(inst, state)
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetFMUState", |inst| {
            super::set_fmu_state(inst, state)
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3FreeFMUState", |inst| {
            super::free_fmu_state(inst, state)
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SerializedFMUStateSize", |inst| {
            super::serialized_fmu_state_size(inst, state, size)
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    buffer: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SerializeFMUState", |inst| {
            super::serialize_fmu_state(inst, state, buffer, size)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    buffer: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3DeserializeFMUState", |inst| {
            super::deserialize_fmu_state(inst, buffer, size, state)
        })
    }
}

pub unsafe fn enter_event_mode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3EnterEventMode", |inst| {
            inst.inner.enter_event_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn update_discrete_states<M: Model>(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3UpdateDiscreteStates", |inst| {
            for p in [
                discrete_states_need_update,
                terminate_simulation,
                nominals_of_continuous_states_changed,
                values_of_continuous_states_changed,
                next_event_time_defined,
            ] {
                if p.is_null() {
                    return Err(FmiError::NullPointer("an output argument"));
                }
            }
            if next_event_time.is_null() {
                return Err(FmiError::NullPointer("nextEventTime"));
            }
            let u = inst.inner.update_discrete_states()?;
            write_out(discrete_states_need_update, u.discrete_states_need_update);
            write_out(terminate_simulation, u.terminate_simulation);
            // The nominals are declared constants.
            write_out(nominals_of_continuous_states_changed, false);
            write_out(
                values_of_continuous_states_changed,
                u.values_of_continuous_states_changed,
            );
            write_out(next_event_time_defined, u.next_event_time.is_some());
            write_out(next_event_time, u.next_event_time.unwrap_or(0.0));
            Ok(warned(
                inst.inner.log_model_warning("fmi3UpdateDiscreteStates"),
            ))
        })
    }
}

pub unsafe fn enter_continuous_time_mode<M: Model>(instance: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3EnterContinuousTimeMode", |inst| {
            inst.inner.enter_continuous_time_mode()?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    instance: fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3CompletedIntegratorStep", |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err(FmiError::NullPointer(
                    "enterEventMode or terminateSimulation",
                ));
            }
            let event = inst.inner.completed_integrator_step()?;
            write_out(enter_event_mode, event);
            write_out(terminate_simulation, false);
            Ok(warned(
                inst.inner.log_model_warning("fmi3CompletedIntegratorStep"),
            ))
        })
    }
}

pub unsafe fn set_time<M: Model>(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetTime", |inst| {
            inst.inner.set_time(time)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn set_continuous_states<M: Model>(
    instance: fmi3Instance,
    values: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3SetContinuousStates", |inst| {
            let x = slice(values, n, "continuousStates")?;
            inst.inner.set_continuous_states(x)?;
            Ok(Outcome::Ok)
        })
    }
}

/// fmi3GetDirectionalDerivative (the core refuses it where the model does not provide it).
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: Model>(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, "fmi3GetDirectionalDerivative", |inst| {
            let unknowns = slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = slice(knowns, n_knowns, "knowns")?;
            let seed = slice(seed, n_seed, "seed")?;
            let out = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
            inst.inner
                .get_directional_derivative(unknowns, knowns, seed, out)?;
            Ok(Outcome::Ok)
        })
    }
}

/// The four Model Exchange array getters: one shape, one core method each.
pub unsafe fn get_me_array<M: Model>(
    instance: fmi3Instance,
    function: &'static str,
    values: *mut fmi3Float64,
    n: usize,
    get: fn(&Instance<M>, &mut [f64]) -> Result<(), FmiError>,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, function, |inst| {
            let out = slice_mut(values, n, "values")?;
            get(&inst.inner, out)?;
            Ok(Outcome::Ok)
        })
    }
}

pub unsafe fn get_number<M: Model>(
    instance: fmi3Instance,
    function: &'static str,
    n: *mut usize,
    get: fn(&Instance<M>) -> Result<usize, FmiError>,
) -> fmi3Status {
    unsafe {
        call::<M>(instance, function, |inst| {
            if n.is_null() {
                return Err(FmiError::NullPointer("nEventIndicators/nContinuousStates"));
            }
            write_out(n, get(&inst.inner)?);
            Ok(Outcome::Ok)
        })
    }
}

/// Exports the whole of `fmi3Functions.h` for one model type under the standard's names.
/// Each signature is checked at compile time against the `fmi3*TYPE` of the FMI headers.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3 {
    ($model:ty) => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use super::*;
            use $crate::ffi::fmi3::*;
            use ::std::ffi::c_char;
            type M = $model;

            macro_rules! check_type {
                ($f:ident, $t:ident) => {
                    const _: $t = Some($f);
                };
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                unsafe { get_version() }
            }
            check_type!(fmi3GetVersion, fmi3GetVersionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                loggingOn: fmi3Boolean,
                nCategories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe { set_debug_logging::<M>(instance, loggingOn, nCategories, categories) }
            }
            check_type!(fmi3SetDebugLogging, fmi3SetDebugLoggingTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe {
                    instantiate_model_exchange::<M>(
                        instanceName,
                        instantiationToken,
                        resourcePath,
                        visible,
                        loggingOn,
                        instanceEnvironment,
                        logMessage,
                    )
                }
            }
            check_type!(fmi3InstantiateModelExchange, fmi3InstantiateModelExchangeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean,
                earlyReturnAllowed: fmi3Boolean,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    instantiate_co_simulation::<M>(
                        instanceName,
                        instantiationToken,
                        resourcePath,
                        visible,
                        loggingOn,
                        eventModeUsed,
                        earlyReturnAllowed,
                        requiredIntermediateVariables,
                        nRequiredIntermediateVariables,
                        instanceEnvironment,
                        logMessage,
                        intermediateUpdate,
                    )
                }
            }
            check_type!(fmi3InstantiateCoSimulation, fmi3InstantiateCoSimulationTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instanceName: fmi3String,
                _instantiationToken: fmi3String,
                _resourcePath: fmi3String,
                _visible: fmi3Boolean,
                _loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                _clockUpdate: fmi3ClockUpdateCallback,
                _lockPreemption: fmi3LockPreemptionCallback,
                _unlockPreemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                unsafe {
                    instantiate_unsupported("Scheduled Execution", instanceEnvironment, logMessage)
                }
            }
            check_type!(fmi3InstantiateScheduledExecution, fmi3InstantiateScheduledExecutionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { free_instance::<M>(instance) }
            }
            check_type!(fmi3FreeInstance, fmi3FreeInstanceTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                toleranceDefined: fmi3Boolean,
                tolerance: fmi3Float64,
                startTime: fmi3Float64,
                stopTimeDefined: fmi3Boolean,
                stopTime: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    enter_initialization_mode::<M>(
                        instance,
                        toleranceDefined,
                        tolerance,
                        startTime,
                        stopTimeDefined,
                        stopTime,
                    )
                }
            }
            check_type!(fmi3EnterInitializationMode, fmi3EnterInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { exit_initialization_mode::<M>(instance) }
            }
            check_type!(fmi3ExitInitializationMode, fmi3ExitInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const fmi3ValueReference,
                nKnowns: usize,
                seed: *const fmi3Float64,
                nSeed: usize,
                sensitivity: *mut fmi3Float64,
                nSensitivity: usize,
            ) -> fmi3Status {
                unsafe {
                    get_directional_derivative::<M>(instance, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity)
                }
            }
            check_type!(fmi3GetDirectionalDerivative, fmi3GetDirectionalDerivativeTYPE);

            // Capabilities this FMU does not declare: fmi3Error with the reason.
            $crate::__fmi3_unsupported! {
                fmi3GetNumberOfVariableDependencies fmi3GetNumberOfVariableDependenciesTYPE "providesPerElementDependencies is false" (_valueReference: fmi3ValueReference, _nDependencies: *mut usize);
                fmi3GetVariableDependencies fmi3GetVariableDependenciesTYPE "providesPerElementDependencies is false" (_dependent: fmi3ValueReference, _elementIndicesOfDependent: *mut usize, _independents: *mut fmi3ValueReference, _elementIndicesOfIndependents: *mut usize, _dependencyKinds: *mut fmi3DependencyKind, _nDependencies: usize);
                fmi3GetAdjointDerivative fmi3GetAdjointDerivativeTYPE "providesAdjointDerivatives is false" (_unknowns: *const fmi3ValueReference, _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize);
                fmi3GetIntervalDecimal fmi3GetIntervalDecimalTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier);
                fmi3GetIntervalFraction fmi3GetIntervalFractionTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier);
                fmi3GetShiftDecimal fmi3GetShiftDecimalTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *mut fmi3Float64);
                fmi3GetShiftFraction fmi3GetShiftFractionTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64);
                fmi3SetIntervalDecimal fmi3SetIntervalDecimalTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *const fmi3Float64);
                fmi3SetIntervalFraction fmi3SetIntervalFractionTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
                fmi3SetShiftDecimal fmi3SetShiftDecimalTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *const fmi3Float64);
                fmi3SetShiftFraction fmi3SetShiftFractionTYPE "there are no clocks" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64);
                fmi3GetOutputDerivatives fmi3GetOutputDerivativesTYPE "maxOutputDerivativeOrder is 0" (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _nValues: usize);
                fmi3ActivateModelPartition fmi3ActivateModelPartitionTYPE "Scheduled Execution is not provided" (_clockReference: fmi3ValueReference, _activationTime: fmi3Float64);
                fmi3EnterConfigurationMode fmi3EnterConfigurationModeTYPE "there are no structural parameters" ();
                fmi3ExitConfigurationMode fmi3ExitConfigurationModeTYPE "there are no structural parameters" ();
                fmi3EvaluateDiscreteStates fmi3EvaluateDiscreteStatesTYPE "hasEventMode is false" ();
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { enter_event_mode::<M>(instance) }
            }
            check_type!(fmi3EnterEventMode, fmi3EnterEventModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean,
                nextEventTime: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    update_discrete_states::<M>(
                        instance,
                        discreteStatesNeedUpdate,
                        terminateSimulation,
                        nominalsOfContinuousStatesChanged,
                        valuesOfContinuousStatesChanged,
                        nextEventTimeDefined,
                        nextEventTime,
                    )
                }
            }
            check_type!(fmi3UpdateDiscreteStates, fmi3UpdateDiscreteStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { enter_continuous_time_mode::<M>(instance) }
            }
            check_type!(fmi3EnterContinuousTimeMode, fmi3EnterContinuousTimeModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    completed_integrator_step::<M>(
                        instance,
                        noSetFMUStatePriorToCurrentPoint,
                        enterEventMode,
                        terminateSimulation,
                    )
                }
            }
            check_type!(fmi3CompletedIntegratorStep, fmi3CompletedIntegratorStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                unsafe { set_time::<M>(instance, time) }
            }
            check_type!(fmi3SetTime, fmi3SetTimeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *const fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                unsafe { set_continuous_states::<M>(instance, continuousStates, nContinuousStates) }
            }
            check_type!(fmi3SetContinuousStates, fmi3SetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                derivatives: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                unsafe {
                    get_me_array::<M>(instance, "fmi3GetContinuousStateDerivatives", derivatives, nContinuousStates, $crate::Instance::<M>::get_derivatives)
                }
            }
            check_type!(fmi3GetContinuousStateDerivatives, fmi3GetContinuousStateDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                eventIndicators: *mut fmi3Float64,
                nEventIndicators: usize,
            ) -> fmi3Status {
                unsafe {
                    get_me_array::<M>(instance, "fmi3GetEventIndicators", eventIndicators, nEventIndicators, $crate::Instance::<M>::get_event_indicators)
                }
            }
            check_type!(fmi3GetEventIndicators, fmi3GetEventIndicatorsTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                unsafe {
                    get_me_array::<M>(instance, "fmi3GetContinuousStates", continuousStates, nContinuousStates, $crate::Instance::<M>::get_continuous_states)
                }
            }
            check_type!(fmi3GetContinuousStates, fmi3GetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                nominals: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                unsafe {
                    get_me_array::<M>(instance, "fmi3GetNominalsOfContinuousStates", nominals, nContinuousStates, $crate::Instance::<M>::get_nominals)
                }
            }
            check_type!(fmi3GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                nEventIndicators: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    get_number::<M>(instance, "fmi3GetNumberOfEventIndicators", nEventIndicators, $crate::Instance::<M>::number_of_event_indicators)
                }
            }
            check_type!(fmi3GetNumberOfEventIndicators, fmi3GetNumberOfEventIndicatorsTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                nContinuousStates: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    get_number::<M>(instance, "fmi3GetNumberOfContinuousStates", nContinuousStates, $crate::Instance::<M>::number_of_continuous_states)
                }
            }
            check_type!(fmi3GetNumberOfContinuousStates, fmi3GetNumberOfContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { terminate::<M>(instance) }
            }
            check_type!(fmi3Terminate, fmi3TerminateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { reset::<M>(instance) }
            }
            check_type!(fmi3Reset, fmi3ResetTYPE);

            $crate::__fmi3_typed_accessors! {
                fmi3GetFloat64 get_float64 fmi3Float64 *mut fmi3GetFloat64TYPE;
                fmi3GetInt32 get_int32 fmi3Int32 *mut fmi3GetInt32TYPE;
                fmi3GetInt64 get_int64 fmi3Int64 *mut fmi3GetInt64TYPE;
                fmi3GetBoolean get_boolean fmi3Boolean *mut fmi3GetBooleanTYPE;
                fmi3GetString get_string fmi3String *mut fmi3GetStringTYPE;
                fmi3SetFloat64 set_float64 fmi3Float64 *const fmi3SetFloat64TYPE;
                fmi3SetInt32 set_int32 fmi3Int32 *const fmi3SetInt32TYPE;
                fmi3SetInt64 set_int64 fmi3Int64 *const fmi3SetInt64TYPE;
                fmi3SetBoolean set_boolean fmi3Boolean *const fmi3SetBooleanTYPE;
                fmi3SetString set_string fmi3String *const fmi3SetStringTYPE;
            }
            $crate::__fmi3_absent_types! {
                fmi3GetFloat32 fmi3Float32 *mut fmi3GetFloat32TYPE;
                fmi3GetInt8 fmi3Int8 *mut fmi3GetInt8TYPE;
                fmi3GetUInt8 fmi3UInt8 *mut fmi3GetUInt8TYPE;
                fmi3GetInt16 fmi3Int16 *mut fmi3GetInt16TYPE;
                fmi3GetUInt16 fmi3UInt16 *mut fmi3GetUInt16TYPE;
                fmi3GetUInt32 fmi3UInt32 *mut fmi3GetUInt32TYPE;
                fmi3GetUInt64 fmi3UInt64 *mut fmi3GetUInt64TYPE;
                fmi3SetFloat32 fmi3Float32 *const fmi3SetFloat32TYPE;
                fmi3SetInt8 fmi3Int8 *const fmi3SetInt8TYPE;
                fmi3SetUInt8 fmi3UInt8 *const fmi3SetUInt8TYPE;
                fmi3SetInt16 fmi3Int16 *const fmi3SetInt16TYPE;
                fmi3SetUInt16 fmi3UInt16 *const fmi3SetUInt16TYPE;
                fmi3SetUInt32 fmi3UInt32 *const fmi3SetUInt32TYPE;
                fmi3SetUInt64 fmi3UInt64 *const fmi3SetUInt64TYPE;
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                _valueSizes: *mut usize,
                _values: *mut fmi3Binary,
                _nValues: usize,
            ) -> fmi3Status {
                unsafe { no_such_type::<M>(instance, "fmi3GetBinary", valueReferences, nValueReferences) }
            }
            check_type!(fmi3GetBinary, fmi3GetBinaryTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                _valueSizes: *const usize,
                _values: *const fmi3Binary,
                _nValues: usize,
            ) -> fmi3Status {
                unsafe { no_such_type::<M>(instance, "fmi3SetBinary", valueReferences, nValueReferences) }
            }
            check_type!(fmi3SetBinary, fmi3SetBinaryTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { no_such_type::<M>(instance, "fmi3GetClock", valueReferences, nValueReferences) }
            }
            check_type!(fmi3GetClock, fmi3GetClockTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { no_such_type::<M>(instance, "fmi3SetClock", valueReferences, nValueReferences) }
            }
            check_type!(fmi3SetClock, fmi3SetClockTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { get_fmu_state::<M>(instance, FMUState) }
            }
            check_type!(fmi3GetFMUState, fmi3GetFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
                unsafe { set_fmu_state::<M>(instance, FMUState) }
            }
            check_type!(fmi3SetFMUState, fmi3SetFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { free_fmu_state::<M>(instance, FMUState) }
            }
            check_type!(fmi3FreeFMUState, fmi3FreeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { serialized_fmu_state_size::<M>(instance, FMUState, size) }
            }
            check_type!(fmi3SerializedFMUStateSize, fmi3SerializedFMUStateSizeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { serialize_fmu_state::<M>(instance, FMUState, serializedState, size) }
            }
            check_type!(fmi3SerializeFMUState, fmi3SerializeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serializedState: *const fmi3Byte,
                size: usize,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { deserialize_fmu_state::<M>(instance, serializedState, size, FMUState) }
            }
            check_type!(fmi3DeserializeFMUState, fmi3DeserializeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { enter_step_mode::<M>(instance) }
            }
            check_type!(fmi3EnterStepMode, fmi3EnterStepModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean,
                lastSuccessfulTime: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    do_step::<M>(
                        instance,
                        currentCommunicationPoint,
                        communicationStepSize,
                        noSetFMUStatePriorToCurrentPoint,
                        eventHandlingNeeded,
                        terminateSimulation,
                        earlyReturn,
                        lastSuccessfulTime,
                    )
                }
            }
            check_type!(fmi3DoStep, fmi3DoStepTYPE);

        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_typed_accessors {
    ($($fmi:ident $inner:ident $t:ident *$m:tt $ty:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *$m $t,
                nValues: usize,
            ) -> fmi3Status {
                unsafe { $inner::<M>(instance, valueReferences, nValueReferences, values, nValues) }
            }
            check_type!($fmi, $ty);
        )*
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_absent_types {
    ($($fmi:ident $t:ident *$m:tt $ty:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                _values: *$m $t,
                _nValues: usize,
            ) -> fmi3Status {
                unsafe { no_such_type::<M>(instance, stringify!($fmi), valueReferences, nValueReferences) }
            }
            check_type!($fmi, $ty);
        )*
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($($fmi:ident $ty:ident $reason:literal ($($arg:ident : $t:ty),*);)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $fmi(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
                unsafe { unsupported::<M>(instance, stringify!($fmi), $reason) }
            }
            check_type!($fmi, $ty);
        )*
    };
}
