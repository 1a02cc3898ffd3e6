//! The Model Exchange operations of the core (FMI 3.0 §3, FMI 2.0.5 §3), for both versions:
//! Event Mode, Continuous-Time Mode, states, derivatives and event indicators. Every call checks
//! the interface, the state of the machine and the lengths and values of its arrays before the
//! model sees them.
//!
//! Where the standard allows a call in Initialization Mode (derivatives, event indicators,
//! states), the model is not built yet: the answer comes from a trial copy that leaves
//! initialization with the parameters set so far, the values the instance will start from.

use crate::instance::{FmiError, Instance};
use crate::logging::LogCategory;
use crate::me::{EventUpdate, MeCalls, MeVariable, ModelExchange};
use crate::mode::{Interface, Mode};
use crate::{Model, ModelError};
use std::borrow::Cow;

/// Where states, derivatives and event indicators can be read: from Initialization Mode on,
/// Failed included (a read changes nothing and helps diagnose).
const READ_MODES: [Mode; 5] = [
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::Terminated,
    Mode::Failed,
];

/// The values a Get of Model Exchange variables reads: states, derivatives, indicators.
pub(crate) type MeValues = (Vec<f64>, Vec<f64>, Vec<f64>);

impl<M: Model> Instance<M> {
    /// The model's Model Exchange calls, or a refusal naming `function` for a model without
    /// Model Exchange.
    fn offered(function: &'static str) -> Result<MeCalls<M>, FmiError> {
        M::MODEL_EXCHANGE.ok_or(FmiError::Unsupported {
            function,
            reason: "this FMU offers Co-Simulation only",
        })
    }

    /// The model's Model Exchange calls where this instance was made for Model Exchange.
    pub(crate) fn me_calls(&self) -> Option<MeCalls<M>> {
        M::MODEL_EXCHANGE.filter(|_| self.interface == Interface::ModelExchange)
    }

    /// A call that only a Model Exchange instance takes, in one of `allowed`: the model's calls
    /// and its declaration.
    fn require_me(
        &self,
        function: &'static str,
        allowed: &[Mode],
    ) -> Result<(MeCalls<M>, &'static ModelExchange), FmiError> {
        let calls = Self::offered(function)?;
        if self.interface != Interface::ModelExchange {
            return Err(FmiError::BadArgument(format!(
                "{function} is a Model Exchange function; this instance was made for Co-Simulation"
            )));
        }
        self.require(function, allowed)?;
        Ok((calls, calls.declaration()))
    }

    /// The state count of a model built for Model Exchange against the declaration.
    pub(crate) fn check_state_count(calls: MeCalls<M>, model: &M) -> Result<(), FmiError> {
        let me = calls.declaration();
        let n = calls.n_continuous_states(model);
        if n != me.n_states() {
            return Err(FmiError::ParametersRefused(format!(
                "these parameters give {n} continuous states; the model description declares {} \
                 (Model Exchange fixes the state dimension: keep the parameters that set it at \
                 their defaults)",
                me.n_states()
            )));
        }
        Ok(())
    }

    /// The model to evaluate: the instance's own once initialized, a trial copy in
    /// Initialization Mode (see the module documentation).
    pub(crate) fn evaluated_model(&self, function: &'static str) -> Result<Cow<'_, M>, FmiError> {
        if self.mode == Mode::InitializationMode {
            let mut trial = self.model.clone();
            let calls = self.me_calls();
            let exited = trial.exit_initialization().and_then(|()| match calls {
                Some(calls) => calls.prepare_model_exchange(&mut trial),
                None => Ok(()),
            });
            exited.map_err(|e| match e {
                ModelError::Fatal(m) => FmiError::ParametersRefused(m),
                e => e.into(),
            })?;
            if let Some(calls) = calls {
                Self::check_state_count(calls, &trial)?;
            }
            return Ok(Cow::Owned(trial));
        }
        if self.mode == Mode::Instantiated {
            return Err(FmiError::IllegalCall {
                function,
                mode: self.mode,
            });
        }
        Ok(Cow::Borrowed(&self.model))
    }

    /// States, derivatives and indicators for a Get of Model Exchange variables (any
    /// interface: a Co-Simulation importer may record the states too).
    pub(crate) fn me_values(&self, function: &'static str) -> Result<MeValues, FmiError> {
        let calls = Self::offered(function)?;
        let me = calls.declaration();
        let m = self.evaluated_model(function)?;
        let n = calls.n_continuous_states(&m);
        if n != me.n_states() {
            return Err(FmiError::BadArgument(format!(
                "the states of these parameters ({n}) are not the {} declared",
                me.n_states()
            )));
        }
        let mut x = vec![0.0; me.n_states()];
        let mut dx = vec![0.0; me.n_states()];
        let mut z = vec![0.0; me.n_indicators()];
        calls.continuous_states(&m, &mut x);
        calls.derivatives(&m, self.time, &mut dx)?;
        calls.event_indicators(&m, self.time, &mut z)?;
        Ok((x, dx, z))
    }

    /// SetFloat64 of a call that names Model Exchange states (Continuous-Time Mode only, where
    /// the standard lets an importer set states through their variables), all or nothing.
    pub(crate) fn set_float64_with_states(
        &mut self,
        calls: MeCalls<M>,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), FmiError> {
        let me = calls.declaration();
        if vrs.len() != values.len() {
            return Err(FmiError::ArrayLength {
                n_refs: vrs.len(),
                n_values: values.len(),
                expected: vrs.len(),
            });
        }
        let mut x = vec![0.0; me.n_states()];
        calls.continuous_states(&self.model, &mut x);
        let mut others = (Vec::new(), Vec::new());
        for (&vr, &v) in vrs.iter().zip(values) {
            match me.lookup(vr) {
                Some(MeVariable::State(i)) => {
                    if self.mode != Mode::ContinuousTimeMode
                        || self.interface != Interface::ModelExchange
                    {
                        return Err(FmiError::BadArgument(format!(
                            "the continuous state {} is set in Continuous-Time Mode of a Model \
                             Exchange instance only",
                            me.states[i].name
                        )));
                    }
                    if !v.is_finite() {
                        return Err(FmiError::BadArgument(format!(
                            "{} = {v} is not a finite number",
                            me.states[i].name
                        )));
                    }
                    x[i] = v;
                }
                Some(MeVariable::Derivative(i)) => {
                    return Err(FmiError::BadArgument(format!(
                        "{} is computed by the model and cannot be set",
                        me.derivative_names()[i]
                    )))
                }
                Some(MeVariable::Indicator(j)) => {
                    return Err(FmiError::BadArgument(format!(
                        "event indicator {} is computed by the model and cannot be set",
                        me.indicators[j].name
                    )))
                }
                None => {
                    others.0.push(vr);
                    others.1.push(v);
                }
            }
        }
        // Check the other variables without writing, then write both.
        let mut trial = self.model.clone();
        std::mem::swap(&mut trial, &mut self.model);
        let result = self.set_float64(&others.0, &others.1);
        std::mem::swap(&mut trial, &mut self.model);
        result?;
        calls.set_continuous_states(&mut trial, &x)?;
        self.model = trial;
        Ok(())
    }

    /// EnterEventMode: from Continuous-Time Mode; in Event Mode it asks for the state the
    /// instance has (answered OK and logged, as EnterStepMode in Step Mode).
    pub fn enter_event_mode(&mut self) -> Result<(), FmiError> {
        self.require_me(
            "EnterEventMode",
            &[Mode::ContinuousTimeMode, Mode::EventMode],
        )?;
        if self.mode == Mode::EventMode {
            self.log(LogCategory::Events, "already in Event Mode");
        } else {
            self.mode = Mode::EventMode;
            self.log(
                LogCategory::Events,
                &format!("entered Event Mode at t = {}", self.time),
            );
        }
        Ok(())
    }

    /// UpdateDiscreteStates / NewDiscreteStates: the model switches its modes to what the
    /// states call for at this instant.
    pub fn update_discrete_states(&mut self) -> Result<EventUpdate, FmiError> {
        let (calls, _) = self.require_me("UpdateDiscreteStates", &[Mode::EventMode])?;
        let mut trial = self.model.clone();
        let update = calls.update_discrete_states(&mut trial, self.time)?;
        if let Some(t) = update.next_event_time {
            if !t.is_finite() {
                return Err(FmiError::Model(ModelError::Fatal(format!(
                    "the model scheduled a time event at {t}"
                ))));
            }
        }
        self.model = trial;
        Ok(update)
    }

    /// EnterContinuousTimeMode: from Event Mode.
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), FmiError> {
        self.require_me("EnterContinuousTimeMode", &[Mode::EventMode])?;
        self.mode = Mode::ContinuousTimeMode;
        Ok(())
    }

    /// CompletedIntegratorStep: `true` asks the importer for Event Mode.
    pub fn completed_integrator_step(&mut self) -> Result<bool, FmiError> {
        let (calls, _) = self.require_me("CompletedIntegratorStep", &[Mode::ContinuousTimeMode])?;
        Ok(calls.completed_integrator_step(&mut self.model, self.time)?)
    }

    /// After an event update or a completed integrator step (the Model Exchange instants at
    /// which the importer has accepted the state, as a Co-Simulation step's end): a condition
    /// the model reports ([`Model::take_warning`]) is logged in `logStatusWarning` with the
    /// function and the time; `true` asks the caller to answer Warning.
    pub fn log_model_warning(&mut self, function: &str) -> bool {
        match self.model.take_warning() {
            Some(w) => {
                self.log(
                    LogCategory::Warning,
                    &format!("{function} at t = {}: {w}", self.time),
                );
                true
            }
            None => false,
        }
    }

    /// SetTime: in Event Mode and Continuous-Time Mode (FMI 2.0 allows both; FMI 3.0 sets the
    /// time in Continuous-Time Mode). The time is the importer's: finite, and not before the
    /// start.
    pub fn set_time(&mut self, t: f64) -> Result<(), FmiError> {
        self.require_me("SetTime", &[Mode::EventMode, Mode::ContinuousTimeMode])?;
        if !t.is_finite() {
            return Err(FmiError::BadArgument(format!("time {t} is not finite")));
        }
        if t < self.start_time {
            return Err(FmiError::BadArgument(format!(
                "time {t} is before the start time {}",
                self.start_time
            )));
        }
        self.time = t;
        Ok(())
    }

    fn check_length(me: &ModelExchange, what: &'static str, n: usize) -> Result<(), FmiError> {
        let expected = if what == "eventIndicators" {
            me.n_indicators()
        } else {
            me.n_states()
        };
        if n != expected {
            return Err(FmiError::BadArgument(format!(
                "{what} has {n} elements; this FMU has {expected}"
            )));
        }
        Ok(())
    }

    /// SetContinuousStates: Continuous-Time Mode, and Event Mode, where an importer re-sets
    /// the states after an event (OpenModelica's FMI 2.0 import does right after
    /// initialization; the next event update derives the modes from them); every value finite,
    /// all or nothing.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmiError> {
        let (calls, me) = self.require_me(
            "SetContinuousStates",
            &[Mode::ContinuousTimeMode, Mode::EventMode],
        )?;
        Self::check_length(me, "continuousStates", x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(FmiError::BadArgument(format!(
                "continuous state {i} ({}) = {} is not a finite number",
                me.states[i].name, x[i]
            )));
        }
        calls.set_continuous_states(&mut self.model, x)?;
        Ok(())
    }

    /// GetContinuousStates.
    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<(), FmiError> {
        let (calls, me) = self.require_me("GetContinuousStates", &READ_MODES)?;
        Self::check_length(me, "continuousStates", x.len())?;
        let m = self.evaluated_model("GetContinuousStates")?;
        calls.continuous_states(&m, x);
        Ok(())
    }

    /// GetContinuousStateDerivatives / GetDerivatives. A non-finite derivative (a state far
    /// outside the model's range) is refused, never handed to the solver.
    pub fn get_derivatives(&self, dx: &mut [f64]) -> Result<(), FmiError> {
        let (calls, me) = self.require_me("GetDerivatives", &READ_MODES)?;
        Self::check_length(me, "derivatives", dx.len())?;
        let m = self.evaluated_model("GetDerivatives")?;
        calls.derivatives(&m, self.time, dx)?;
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            return Err(FmiError::Model(ModelError::Discard(format!(
                "{} = {} at t = {}",
                me.derivative_names()[i],
                dx[i],
                self.time
            ))));
        }
        Ok(())
    }

    /// GetEventIndicators.
    pub fn get_event_indicators(&self, z: &mut [f64]) -> Result<(), FmiError> {
        let (calls, me) = self.require_me("GetEventIndicators", &READ_MODES)?;
        Self::check_length(me, "eventIndicators", z.len())?;
        let m = self.evaluated_model("GetEventIndicators")?;
        calls.event_indicators(&m, self.time, z)?;
        Ok(())
    }

    /// GetNominalsOfContinuousStates: the declared nominals (they never change).
    pub fn get_nominals(&self, out: &mut [f64]) -> Result<(), FmiError> {
        let (_, me) = self.require_me(
            "GetNominalsOfContinuousStates",
            &[
                Mode::Instantiated,
                Mode::InitializationMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Failed,
            ],
        )?;
        Self::check_length(me, "nominals", out.len())?;
        for (o, s) in out.iter_mut().zip(&me.states) {
            *o = s.nominal;
        }
        Ok(())
    }

    /// GetNumberOfContinuousStates (FMI 3.0).
    pub fn number_of_continuous_states(&self) -> Result<usize, FmiError> {
        Ok(self
            .require_me("GetNumberOfContinuousStates", &Mode::ALL)?
            .1
            .n_states())
    }

    /// GetNumberOfEventIndicators (FMI 3.0).
    pub fn number_of_event_indicators(&self) -> Result<usize, FmiError> {
        Ok(self
            .require_me("GetNumberOfEventIndicators", &Mode::ALL)?
            .1
            .n_indicators())
    }
}
