//! The safe core of the export layer: one FMU instance, its state machine, and every check on
//! the arguments of a call, for both FMI versions. The C ABIs ([`crate::ffi::fmi3`],
//! [`crate::ffi::fmi2`]) are thin `extern "C"` twins of these methods; operations are named here
//! without a version prefix (`DoStep`), and the ABI prefixes its own function name to each
//! message it logs.

use crate::get_plan::GetPlans;
use crate::logging::{LogCategory, LogSink};
use crate::me::{declaration_of, MeVariable};
use crate::mode::{Interface, Mode};
use crate::set_plan::SetPlan;
use crate::snapshot::Snapshot;
use crate::variables::{find, BaseType, Causality, Initial, Kind, Variability, Variable, TIME_VR};
use crate::{instantiation_token, Model, ModelError, StepEnd};

/// References a Set resolves on the stack; a larger Set takes one allocation.
const RESOLVED_ON_STACK: usize = 32;

/// Why a call was refused. Each message names what was wrong and, where it helps, what is
/// allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FmiError {
    #[error("{function} is not allowed in {mode:?}")]
    IllegalCall { function: &'static str, mode: Mode },
    #[error("instantiation token {got:?} does not match this FMU's {expected:?}")]
    TokenMismatch { expected: String, got: String },
    #[error("unknown value reference {0}")]
    UnknownValueReference(u32),
    #[error("value reference {vr} ({name}) is a {actual}, not a {requested}")]
    WrongType {
        vr: u32,
        name: &'static str,
        actual: BaseType,
        requested: BaseType,
    },
    #[error("nValues = {n_values} does not match the {expected} values of the {n_refs} value references (all variables are scalars)")]
    ArrayLength {
        n_refs: usize,
        n_values: usize,
        expected: usize,
    },
    #[error("argument {0} must not be NULL")]
    NullPointer(&'static str),
    #[error("{name} (vr {vr}, causality {causality:?}, variability {variability:?}) cannot be set in {mode:?}")]
    NotSettable {
        vr: u32,
        name: &'static str,
        causality: Causality,
        variability: Variability,
        mode: Mode,
    },
    /// `range` is ` (range [min, max])` for a bounded variable, empty otherwise.
    #[error("{name} = {value} is not a finite number{range}")]
    NonFinite {
        name: &'static str,
        value: f64,
        range: String,
    },
    #[error("{name} = {value} is outside its range [{min}, {max}]")]
    OutOfRange {
        name: &'static str,
        value: String,
        min: String,
        max: String,
    },
    #[error("{name}: {value} is not a valid item of the enumeration")]
    BadEnumerationItem { name: &'static str, value: i64 },
    #[error("currentCommunicationPoint {got} does not match the FMU's time {expected}")]
    TimeMismatch { expected: f64, got: f64 },
    #[error("value reference 0 is the independent variable time: {operation} cannot set it (it is read with GetFloat64/fmi2GetReal)")]
    IndependentVariable { operation: &'static str },
    #[error("communicationStepSize {0} must be positive and finite")]
    BadStepSize(f64),
    #[error("the step to {end} goes beyond the stop time {stop}")]
    BeyondStopTime { end: f64, stop: f64 },
    #[error("{0}")]
    BadArgument(String),
    #[error("the parameters, taken together, are refused: {0}")]
    ParametersRefused(String),
    #[error("FMU state: {0}")]
    BadState(String),
    #[error("{function} is not supported by this FMU ({reason})")]
    Unsupported {
        function: &'static str,
        reason: &'static str,
    },
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("internal error (panic caught): {0}")]
    Panic(String),
}

/// How the FFI layer answers an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorStatus {
    Discard,
    Error,
}

impl FmiError {
    pub fn status(&self) -> ErrorStatus {
        match self {
            FmiError::Model(ModelError::Discard(_)) => ErrorStatus::Discard,
            _ => ErrorStatus::Error,
        }
    }
}

/// Which variables a typed Get/Set reaches: FMI 3.0 has one function per base type, FMI 2.0's
/// `fmi2GetInteger`/`fmi2SetInteger` reach Int32 and Enumeration variables alike.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Access {
    Float64,
    Int32,
    Int64,
    Boolean,
    String,
    Integer,
}

impl Access {
    fn reaches(self, t: BaseType) -> bool {
        match self {
            Access::Float64 => t == BaseType::Float64,
            Access::Int32 => t == BaseType::Int32,
            Access::Int64 => t == BaseType::Int64,
            Access::Boolean => t == BaseType::Boolean,
            Access::String => t == BaseType::String,
            Access::Integer => matches!(t, BaseType::Int32 | BaseType::Int64),
        }
    }

    /// The type named in a refusal.
    fn base(self) -> BaseType {
        match self {
            Access::Float64 => BaseType::Float64,
            Access::Int32 | Access::Integer => BaseType::Int32,
            Access::Int64 => BaseType::Int64,
            Access::Boolean => BaseType::Boolean,
            Access::String => BaseType::String,
        }
    }
}

/// What a DoStep reports besides its status.
#[derive(Debug, Clone, PartialEq)]
pub struct StepResult {
    pub last_successful_time: f64,
    /// The model's warning, if it raised one: the ABI logs it under its own function name
    /// (`logStatusWarning`) and answers Warning.
    pub warning: Option<String>,
    /// The step ended early, at `last_successful_time`, for this reason (the model's bound on
    /// the work of one call): FMI 3.0 answers with `earlyReturn`, FMI 2.0 with `fmi2Discard`.
    pub early: Option<String>,
}

/// One instance of model `M`.
pub struct Instance<M: Model> {
    name: String,
    pub(crate) interface: Interface,
    pub(crate) mode: Mode,
    /// Current communication point (Co-Simulation) or the time set by the importer (Model
    /// Exchange) [s]; taken from the importer's own numbers so it never drifts from its time.
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    stop_time: Option<f64>,
    pub(crate) model: M,
    sink: Option<LogSink>,
    logging_on: bool,
    categories: [bool; 4],
    /// The importer's repeated Float64 Set of inputs, checked and written without lookups.
    set_plan: SetPlan<M>,
    /// The importer's repeated Float64 Gets of table variables, read without lookups.
    get_plans: GetPlans<M>,
}

impl<M: Model> Instance<M> {
    /// Co-Simulation instantiation: refuses a token that is not this table's.
    pub fn new(
        name: &str,
        token: &str,
        logging_on: bool,
        sink: Option<LogSink>,
    ) -> Result<Self, (FmiError, Option<LogSink>)> {
        Self::with_interface(Interface::CoSimulation, name, token, logging_on, sink)
    }

    /// Instantiation for `interface`; Model Exchange only where the model declares it.
    pub fn with_interface(
        interface: Interface,
        name: &str,
        token: &str,
        logging_on: bool,
        sink: Option<LogSink>,
    ) -> Result<Self, (FmiError, Option<LogSink>)> {
        if interface == Interface::ModelExchange && M::MODEL_EXCHANGE.is_none() {
            return Err((
                FmiError::Unsupported {
                    function: "InstantiateModelExchange",
                    reason: "this FMU offers Co-Simulation only",
                },
                sink,
            ));
        }
        let expected = instantiation_token::<M>();
        if token != expected {
            return Err((
                FmiError::TokenMismatch {
                    expected,
                    got: token.to_owned(),
                },
                sink,
            ));
        }
        let mut inst = Instance {
            name: name.to_owned(),
            interface,
            mode: Mode::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            model: M::default(),
            sink,
            logging_on,
            categories: [true; 4],
            set_plan: SetPlan::default(),
            get_plans: GetPlans::default(),
        };
        inst.log(LogCategory::Events, "instantiated");
        Ok(inst)
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn mode(&self) -> Mode {
        self.mode
    }
    pub fn interface(&self) -> Interface {
        self.interface
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn model(&self) -> &M {
        &self.model
    }

    /// Logs through the sink if logging is on and the category enabled. Errors are logged
    /// even with logging off unless `fmi3SetDebugLogging` disabled their category, as the
    /// Reference FMUs do: an importer that refuses debug output still learns why a call failed.
    pub fn log(&mut self, category: LogCategory, message: &str) {
        let enabled = self.categories[category.index()]
            && (self.logging_on || category == LogCategory::Error);
        if enabled {
            if let Some(sink) = self.sink.as_mut() {
                sink(category, message);
            }
        }
    }

    /// Logs a refused call and moves to `Failed` where the model may be inconsistent.
    pub fn report(&mut self, function: &str, err: &FmiError) {
        let category = match err.status() {
            ErrorStatus::Discard => LogCategory::Discard,
            ErrorStatus::Error => LogCategory::Error,
        };
        if matches!(
            err,
            FmiError::Panic(_) | FmiError::Model(ModelError::Fatal(_))
        ) {
            self.mode = Mode::Failed;
        }
        self.log(category, &format!("{function}: {err}"));
    }

    pub(crate) fn require(&self, function: &'static str, allowed: &[Mode]) -> Result<(), FmiError> {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            Err(FmiError::IllegalCall {
                function,
                mode: self.mode,
            })
        }
    }

    /// `fmi3SetDebugLogging`. An empty category list means all categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), FmiError> {
        let mut selected = [categories.is_empty(); 4];
        for c in categories {
            let cat = LogCategory::ALL
                .iter()
                .find(|k| k.name() == *c)
                .ok_or_else(|| {
                    FmiError::BadArgument(format!(
                        "unknown log category {c:?}; declared: {}",
                        LogCategory::ALL.map(|k| k.name()).join(", ")
                    ))
                })?;
            selected[cat.index()] = true;
        }
        self.logging_on = on;
        if on {
            self.categories = selected;
        } else if !categories.is_empty() {
            for (i, s) in selected.iter().enumerate() {
                if *s {
                    self.categories[i] = false;
                }
            }
        }
        Ok(())
    }

    /// EnterInitializationMode (FMI 2.0 passes what `fmi2SetupExperiment` stored).
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), FmiError> {
        self.require("EnterInitializationMode", &[Mode::Instantiated])?;
        Self::check_experiment(tolerance, start_time, stop_time)?;
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        self.mode = Mode::InitializationMode;
        self.model.parameters_changed();
        self.log(LogCategory::Events, "entered Initialization Mode");
        Ok(())
    }

    /// The experiment's numbers: finite start, positive finite tolerance, finite stop not
    /// before the start. FMI 2.0 checks them at `fmi2SetupExperiment`, FMI 3.0 at
    /// `fmi3EnterInitializationMode`.
    pub fn check_experiment(
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), FmiError> {
        if !start_time.is_finite() {
            return Err(FmiError::BadArgument(format!(
                "startTime {start_time} is not finite"
            )));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(FmiError::BadArgument(format!(
                    "tolerance {tol} must be positive and finite"
                )));
            }
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(FmiError::BadArgument(format!(
                    "stopTime {stop} must be finite and not before startTime {start_time}"
                )));
            }
        }
        Ok(())
    }

    /// ExitInitializationMode: the model checks its parameters together; a refusal
    /// leaves the instance in Initialization Mode so the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.require("ExitInitializationMode", &[Mode::InitializationMode])?;
        let mut trial = self.model.clone();
        let calls = self.me_calls();
        let exited = trial.exit_initialization().and_then(|()| match calls {
            Some(calls) => calls.prepare_model_exchange(&mut trial),
            None => Ok(()),
        });
        match exited {
            Ok(()) => {
                if let Some(calls) = calls {
                    Self::check_state_count(calls, &trial)?;
                }
                self.model = trial;
                self.mode = match self.interface {
                    Interface::CoSimulation => Mode::StepMode,
                    Interface::ModelExchange => Mode::EventMode,
                };
                self.log(LogCategory::Events, &format!("entered {:?}", self.mode));
                Ok(())
            }
            // The engine refused the parameters as a whole (say, an unstable closed loop):
            // not an internal failure, the instance stays in Initialization Mode.
            Err(ModelError::Fatal(m)) => Err(FmiError::ParametersRefused(m)),
            Err(e) => Err(e.into()),
        }
    }

    /// EnterStepMode (FMI 3.0): the transition from Event Mode, which an instance without Event
    /// Mode never is in. An importer that calls it in Step Mode asks for the state it already
    /// has: answered OK and logged, not refused (the call's postcondition holds).
    pub fn enter_step_mode(&mut self) -> Result<(), FmiError> {
        self.require("EnterStepMode", &[Mode::StepMode])?;
        self.log(
            LogCategory::Events,
            "already in Step Mode (no Event Mode: Step Mode follows initialization)",
        );
        Ok(())
    }

    /// Terminate.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.require(
            "Terminate",
            &[
                Mode::InitializationMode,
                Mode::StepMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
            ],
        )?;
        self.mode = Mode::Terminated;
        self.log(LogCategory::Events, "terminated");
        Ok(())
    }

    /// Reset: back to a freshly instantiated model, from any state.
    pub fn reset(&mut self) {
        self.model = M::default();
        self.mode = Mode::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.log(LogCategory::Events, "reset");
    }

    fn check_counts(n_refs: usize, n_values: usize) -> Result<(), FmiError> {
        if n_refs != n_values {
            return Err(FmiError::ArrayLength {
                n_refs,
                n_values,
                expected: n_refs,
            });
        }
        Ok(())
    }

    /// The variable `vr` if `access` reaches it. The independent variable (vr 0) and the Model
    /// Exchange states, derivatives and indicators are not in the table: they are answered by
    /// [`Self::get_float64`] and refused everywhere else with their names.
    fn variable(vr: u32, access: Access) -> Result<&'static Variable<M>, FmiError> {
        // The table first: time and the Model Exchange variables are apart from it
        // (`check_table`, `check_model_exchange`), and the table is what every step reads.
        let Some(v) = find(M::variables(), vr) else {
            let float_only = if vr == TIME_VR {
                Some("time")
            } else {
                crate::me::name_of::<M>(vr)
            };
            return Err(match float_only {
                Some(name) => FmiError::WrongType {
                    vr,
                    name,
                    actual: BaseType::Float64,
                    requested: access.base(),
                },
                None => FmiError::UnknownValueReference(vr),
            });
        };
        if !access.reaches(v.base_type()) {
            return Err(FmiError::WrongType {
                vr,
                name: v.name,
                actual: v.base_type(),
                requested: access.base(),
            });
        }
        Ok(v)
    }

    /// Get is allowed wherever the model holds values, `Failed` included: both standards let an
    /// importer read variables after an error to diagnose it (FMI 2.0 §4.2.4 "error" state), and
    /// a read changes nothing.
    fn check_get(&self, operation: &'static str) -> Result<(), FmiError> {
        self.require(
            operation,
            &[
                Mode::InitializationMode,
                Mode::StepMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Failed,
            ],
        )
    }

    fn check_settable(&self, v: &Variable<M>) -> Result<(), FmiError> {
        let ok = match self.mode {
            Mode::Instantiated | Mode::InitializationMode => {
                matches!(v.causality, Causality::Parameter | Causality::Input)
                    && v.variability != Variability::Constant
                    && v.effective_initial() != Some(Initial::Calculated)
            }
            Mode::StepMode | Mode::EventMode => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            // Relations are frozen between events: only continuous inputs may change.
            Mode::ContinuousTimeMode => {
                v.causality == Causality::Input && v.variability == Variability::Continuous
            }
            Mode::Terminated | Mode::Failed => false,
        };
        if ok {
            Ok(())
        } else {
            Err(FmiError::NotSettable {
                vr: v.vr,
                name: v.name,
                causality: v.causality,
                variability: v.variability,
                mode: self.mode,
            })
        }
    }

    /// Checks every value reference, mode and value first, then writes: a refused call
    /// changes nothing. Tunable parameters in Step Mode go through a trial copy so the model
    /// can refuse the new combination.
    fn set_all<T: Copy>(
        &mut self,
        operation: &'static str,
        vrs: &[u32],
        values: &[T],
        access: Access,
        check: impl Fn(&Variable<M>, T) -> Result<(), FmiError>,
        write: impl Fn(&Variable<M>, &mut M, T),
    ) -> Result<(), FmiError> {
        if matches!(self.mode, Mode::Terminated | Mode::Failed) {
            return Err(FmiError::IllegalCall {
                function: operation,
                mode: self.mode,
            });
        }
        Self::check_counts(vrs.len(), values.len())?;
        // Each reference is looked up once, for the checks and the writes: a Set of an
        // importer's usual size resolves on the stack.
        let mut on_stack = [None; RESOLVED_ON_STACK];
        let mut on_heap = Vec::new();
        let resolved: &mut [Option<&'static Variable<M>>] = if vrs.len() <= RESOLVED_ON_STACK {
            &mut on_stack[..vrs.len()]
        } else {
            on_heap.resize(vrs.len(), None);
            &mut on_heap
        };
        let mut tunable = false;
        for ((&vr, &x), slot) in vrs.iter().zip(values).zip(resolved.iter_mut()) {
            if vr == TIME_VR {
                return Err(FmiError::IndependentVariable { operation });
            }
            let v = Self::variable(vr, access)?;
            self.check_settable(v)?;
            check(v, x)?;
            tunable |= matches!(self.mode, Mode::StepMode | Mode::EventMode)
                && v.causality == Causality::Parameter;
            *slot = Some(v);
        }
        let resolved = resolved.iter().flatten().zip(values);
        if tunable {
            let mut trial = self.model.clone();
            for (v, &x) in resolved {
                write(v, &mut trial, x);
            }
            trial.tunable_changed()?;
            self.model = trial;
        } else {
            let mut parameter = false;
            for (v, &x) in resolved {
                parameter |= v.causality == Causality::Parameter;
                write(v, &mut self.model, x);
            }
            if parameter && self.mode == Mode::InitializationMode {
                self.model.parameters_changed();
            }
        }
        Ok(())
    }

    /// Reads Float64 variables; value reference 0 is the independent variable and answers the
    /// instance's current time.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        self.check_get("GetFloat64")?;
        Self::check_counts(vrs.len(), out.len())?;
        if self.get_plans.apply(vrs, &self.model, out) {
            return Ok(());
        }
        let table = M::variables();
        let mut me_values = None;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Some(Kind::Float64 { get, .. }) = find(table, vr).map(|v| &v.kind) {
                *o = get(&self.model);
            } else if vr == TIME_VR {
                *o = self.time;
            } else if let Some(which) = declaration_of::<M>().and_then(|d| d.lookup(vr)) {
                if me_values.is_none() {
                    me_values = Some(self.me_values("GetFloat64")?);
                }
                let (x, dx, z) = me_values.as_ref().expect("set above");
                *o = match which {
                    MeVariable::State(i) => x[i],
                    MeVariable::Derivative(i) => dx[i],
                    MeVariable::Indicator(j) => z[j],
                };
            } else {
                // Neither a Float64 of the table, nor time, nor a Model Exchange variable:
                // `variable` names the refusal (wrong type or unknown reference).
                Self::variable(vr, Access::Float64)?;
            }
        }
        self.get_plans.observe(vrs, table);
        Ok(())
    }

    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        if self.set_plan.apply(self.mode, vrs, values, &mut self.model) {
            return Ok(());
        }
        // The Model Exchange declaration is asked only for references outside the table: a
        // Co-Simulation importer never makes the model build it (RotorAMB's takes ~1 ms).
        if vrs.iter().any(|&vr| find(M::variables(), vr).is_none()) {
            if let Some(calls) = M::MODEL_EXCHANGE {
                if vrs
                    .iter()
                    .any(|&vr| calls.declaration().lookup(vr).is_some())
                {
                    return self.set_float64_with_states(calls, vrs, values);
                }
            }
        }
        self.set_all(
            "SetFloat64",
            vrs,
            values,
            Access::Float64,
            check_float,
            |v, m, x| {
                if let Kind::Float64 { set: Some(set), .. } = &v.kind {
                    set(m, x);
                }
            },
        )?;
        self.set_plan.observe(self.mode, vrs, M::variables());
        Ok(())
    }

    pub fn get_int32(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.check_get("GetInt32")?;
        Self::check_counts(vrs.len(), out.len())?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Kind::Int32 { get, .. } = &Self::variable(vr, Access::Int32)?.kind {
                *o = get(&self.model);
            }
        }
        Ok(())
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.set_all(
            "SetInt32",
            vrs,
            values,
            Access::Int32,
            check_int,
            |v, m, x| {
                if let Kind::Int32 { set: Some(set), .. } = &v.kind {
                    set(m, x);
                }
            },
        )
    }

    /// FMI 3.0 reads Enumeration variables as Int64.
    pub fn get_int64(&self, vrs: &[u32], out: &mut [i64]) -> Result<(), FmiError> {
        self.check_get("GetInt64")?;
        Self::check_counts(vrs.len(), out.len())?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Kind::Enumeration { get, .. } = &Self::variable(vr, Access::Int64)?.kind {
                *o = get(&self.model);
            }
        }
        Ok(())
    }

    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Result<(), FmiError> {
        self.set_all(
            "SetInt64",
            vrs,
            values,
            Access::Int64,
            check_enum,
            |v, m, x| {
                if let Kind::Enumeration { set: Some(set), .. } = &v.kind {
                    set(m, x);
                }
            },
        )
    }

    /// FMI 2.0's Integer access: Int32 and Enumeration variables alike (`fmi2GetInteger`).
    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        self.check_get("GetInteger")?;
        Self::check_counts(vrs.len(), out.len())?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = Self::variable(vr, Access::Integer)?;
            *o = match &v.kind {
                Kind::Int32 { get, .. } => get(&self.model),
                Kind::Enumeration { get, .. } => enum_as_i32(v, get(&self.model))?,
                _ => unreachable!("Access::Integer reaches Int32 and Enumeration only"),
            };
        }
        Ok(())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.set_all(
            "SetInteger",
            vrs,
            values,
            Access::Integer,
            |v, x| match &v.kind {
                Kind::Enumeration { .. } => check_enum(v, i64::from(x)),
                _ => check_int(v, x),
            },
            |v, m, x| match &v.kind {
                Kind::Int32 { set: Some(set), .. } => set(m, x),
                Kind::Enumeration { set: Some(set), .. } => set(m, i64::from(x)),
                _ => {}
            },
        )
    }

    pub fn get_boolean(&self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmiError> {
        self.check_get("GetBoolean")?;
        Self::check_counts(vrs.len(), out.len())?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Kind::Boolean { get, .. } = &Self::variable(vr, Access::Boolean)?.kind {
                *o = get(&self.model);
            }
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.set_all(
            "SetBoolean",
            vrs,
            values,
            Access::Boolean,
            |_, _| Ok(()),
            |v, m, x| {
                if let Kind::Boolean { set: Some(set), .. } = &v.kind {
                    set(m, x);
                }
            },
        )
    }

    pub fn get_string(&self, vrs: &[u32], n_values: usize) -> Result<Vec<String>, FmiError> {
        self.check_get("GetString")?;
        Self::check_counts(vrs.len(), n_values)?;
        vrs.iter()
            .map(|&vr| match &Self::variable(vr, Access::String)?.kind {
                Kind::String { get, .. } => Ok(get(&self.model)),
                _ => Err(FmiError::UnknownValueReference(vr)),
            })
            .collect()
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmiError> {
        self.set_all(
            "SetString",
            vrs,
            values,
            Access::String,
            |_, _| Ok(()),
            |v, m, x| {
                if let Kind::String { set: Some(set), .. } = &v.kind {
                    set(m, x);
                }
            },
        )
    }

    /// DoStep. A model failure that leaves the state consistent is a Discard with the
    /// state before the step kept, as is a step beyond the model's bound on the work of one
    /// call (the importer did not allow an early return).
    pub fn do_step(
        &mut self,
        current_communication_point: f64,
        step: f64,
    ) -> Result<StepResult, FmiError> {
        self.do_step_bounded(current_communication_point, step, false)
    }

    /// DoStep that may end early (`may_stop_early`: FMI 3.0 with `earlyReturnAllowed`, FMI
    /// 2.0 always, whose `fmi2Discard` reports the time reached): a step beyond the model's
    /// bound on the work of one call ends at the time in `last_successful_time`, the
    /// instance's time from then on, with `early` set.
    pub fn do_step_bounded(
        &mut self,
        current_communication_point: f64,
        step: f64,
        may_stop_early: bool,
    ) -> Result<StepResult, FmiError> {
        self.require("DoStep", &[Mode::StepMode])?;
        if !(step.is_finite() && step > 0.0) {
            return Err(FmiError::BadStepSize(step));
        }
        let t = current_communication_point;
        // Tools accumulate the time in their own arithmetic (0.0010000000000000009 for
        // 0.001); a millionth of the step plus a few ulps of t absorbs that and nothing more.
        let tol = 1e-6 * step + 16.0 * f64::EPSILON * self.time.abs().max(t.abs());
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(FmiError::TimeMismatch {
                expected: self.time,
                got: t,
            });
        }
        let end = t + step;
        if let Some(stop) = self.stop_time {
            if end > stop + tol {
                return Err(FmiError::BeyondStopTime { end, stop });
            }
        }
        let before = (!M::STEP_IS_ATOMIC).then(|| self.model.clone());
        match self.model.do_step_bounded(t, step, may_stop_early) {
            Ok(reached) => {
                let (time, early) = match reached {
                    StepEnd::Complete => (end, None),
                    // A model's early end lies inside the step; anything else is its bug, and
                    // the time is kept within the step whatever it says.
                    StepEnd::Early { time, reason } if may_stop_early => {
                        (time.clamp(t, end), Some(reason))
                    }
                    StepEnd::Early { .. } => {
                        return Err(FmiError::Panic(
                            "the model ended a step early without being allowed to".into(),
                        ))
                    }
                };
                self.time = time;
                let warning = self
                    .model
                    .take_warning()
                    .map(|w| format!("at t = {t}: {w}"));
                Ok(StepResult {
                    last_successful_time: time,
                    warning,
                    early,
                })
            }
            Err(e) => {
                if let Some(before) = before {
                    self.model = before;
                }
                Err(e.into())
            }
        }
    }

    /// The modes in which an FMU state may be taken (every one but `Failed`).
    const STATE_MODES: [Mode; 6] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepMode,
        Mode::EventMode,
        Mode::ContinuousTimeMode,
        Mode::Terminated,
    ];

    /// GetFMUState.
    pub fn get_state(&self) -> Result<Snapshot<M>, FmiError> {
        self.require("GetFMUState", &Self::STATE_MODES)?;
        Ok(Snapshot {
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        })
    }

    /// GetFMUState into a state taken before: `clone_from` lets the model reuse the
    /// snapshot's buffers, so a master that saves every step allocates nothing.
    pub fn get_state_into(&self, dst: &mut Snapshot<M>) -> Result<(), FmiError> {
        self.require("GetFMUState", &Self::STATE_MODES)?;
        dst.mode = self.mode;
        dst.time = self.time;
        dst.start_time = self.start_time;
        dst.stop_time = self.stop_time;
        dst.model.clone_from(&self.model);
        Ok(())
    }

    /// SetFMUState: also the way out of `Failed`. A state taken in a mode of the other
    /// interface (Step Mode for a Model Exchange instance, say) is refused: this instance's
    /// state machine has no such state.
    pub fn set_state(&mut self, s: &Snapshot<M>) -> Result<(), FmiError> {
        if let Some(other) = s.mode.interface().filter(|&i| i != self.interface) {
            return Err(FmiError::BadState(format!(
                "the state was taken in {:?} by a {other:?} instance; this is a {:?} instance",
                s.mode, self.interface
            )));
        }
        self.mode = s.mode;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.model.clone_from(&s.model);
        Ok(())
    }
}

pub(crate) fn check_float<M>(v: &Variable<M>, x: f64) -> Result<(), FmiError> {
    if !x.is_finite() {
        // A bounded parameter's refusal names its bounds too, as every other refusal does.
        let range = match &v.kind {
            Kind::Float64 { min, max, .. } if min.is_some() || max.is_some() => format!(
                " (range [{}, {}])",
                min.map_or("-inf".into(), |m| format!("{m:e}")),
                max.map_or("inf".into(), |m| format!("{m:e}"))
            ),
            _ => String::new(),
        };
        return Err(FmiError::NonFinite {
            name: v.name,
            value: x,
            range,
        });
    }
    if let Kind::Float64 { min, max, .. } = &v.kind {
        if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
            return Err(FmiError::OutOfRange {
                name: v.name,
                value: format!("{x:e}"),
                min: min.map_or("-inf".into(), |m| format!("{m:e}")),
                max: max.map_or("inf".into(), |m| format!("{m:e}")),
            });
        }
    }
    Ok(())
}

/// An Enumeration value through FMI 2.0's 32-bit Integer access; the tables' items are small,
/// so a value outside i32 can only come from a corrupted model and is reported, not wrapped.
fn enum_as_i32<M>(v: &Variable<M>, x: i64) -> Result<i32, FmiError> {
    i32::try_from(x).map_err(|_| FmiError::OutOfRange {
        name: v.name,
        value: x.to_string(),
        min: i32::MIN.to_string(),
        max: i32::MAX.to_string(),
    })
}

fn check_int<M>(v: &Variable<M>, x: i32) -> Result<(), FmiError> {
    if let Kind::Int32 { min, max, .. } = &v.kind {
        if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
            return Err(FmiError::OutOfRange {
                name: v.name,
                value: x.to_string(),
                min: min.map_or("-inf".into(), |m| m.to_string()),
                max: max.map_or("inf".into(), |m| m.to_string()),
            });
        }
    }
    Ok(())
}

fn check_enum<M>(v: &Variable<M>, x: i64) -> Result<(), FmiError> {
    if let Kind::Enumeration { items, .. } = &v.kind {
        if !items.iter().any(|(value, _, _)| *value == x) {
            return Err(FmiError::BadEnumerationItem {
                name: v.name,
                value: x,
            });
        }
    }
    Ok(())
}
