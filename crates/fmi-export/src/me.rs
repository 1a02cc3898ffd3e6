//! What a model declares for Model Exchange (a leaf module): its continuous states, their
//! derivatives and its event indicators, each a variable of the model description with a value
//! reference in a range of its own, and what an event update reports.
//!
//! A model description fixes the number of states and event indicators, so a model whose state
//! dimension depends on its parameters declares the dimension of its default parameters and
//! refuses, at ExitInitializationMode, parameters that change it (the core checks the count too).

/// One continuous state x_i, in the order of the state vector.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousState {
    /// Variable name of the state (the derivative is named `der(<name>)`).
    pub name: String,
    pub description: String,
    /// Unit of the state; must be known to [`crate::units`].
    pub unit: Option<&'static str>,
    /// Unit of its time derivative; must be known to [`crate::units`].
    pub derivative_unit: Option<&'static str>,
    /// Typical magnitude (`nominal`): error control of a solver divides by it, so a state in
    /// micrometres next to one in megapascals is weighted alike.
    pub nominal: f64,
}

/// One event indicator z_j: a mode of the model changes where z_j changes sign.
#[derive(Clone, Debug, PartialEq)]
pub struct EventIndicator {
    pub name: String,
    pub description: String,
}

/// The Model Exchange declaration of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelExchange {
    pub states: Vec<ContinuousState>,
    pub indicators: Vec<EventIndicator>,
    /// Value reference of state 0; state i has `state_vr + i`.
    pub state_vr: u32,
    /// Value reference of the derivative of state 0; that of state i is `derivative_vr + i`.
    pub derivative_vr: u32,
    /// Value reference of event indicator 0; indicator j has `indicator_vr + j`.
    pub indicator_vr: u32,
    /// Whether the model must hear of every completed integrator step
    /// (`needsCompletedIntegratorStep`).
    pub needs_completed_integrator_step: bool,
}

/// Which part of the Model Exchange declaration a value reference names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeVariable {
    State(usize),
    Derivative(usize),
    Indicator(usize),
}

impl ModelExchange {
    /// The state, derivative or indicator that `vr` names, if any.
    pub fn lookup(&self, vr: u32) -> Option<MeVariable> {
        let within =
            |base: u32, n: usize| vr.checked_sub(base).map(|i| i as usize).filter(|&i| i < n);
        let n = self.states.len();
        if let Some(i) = within(self.state_vr, n) {
            Some(MeVariable::State(i))
        } else if let Some(i) = within(self.derivative_vr, n) {
            Some(MeVariable::Derivative(i))
        } else {
            within(self.indicator_vr, self.indicators.len()).map(MeVariable::Indicator)
        }
    }

    /// The value reference ranges `[first, end)` of states, derivatives and indicators.
    pub fn ranges(&self) -> [(u32, u32); 3] {
        let n = self.states.len() as u32;
        [
            (self.state_vr, self.state_vr + n),
            (self.derivative_vr, self.derivative_vr + n),
            (
                self.indicator_vr,
                self.indicator_vr + self.indicators.len() as u32,
            ),
        ]
    }
}

/// What the model reports from an event update (`fmi3UpdateDiscreteStates`,
/// `fmi2NewDiscreteStates`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// Another update is needed at this instant (a mode change that moved another indicator
    /// across zero).
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    /// The update changed the continuous states (a reinitialisation): the importer reads them
    /// again.
    pub values_of_continuous_states_changed: bool,
    /// The next time event, if one is scheduled.
    pub next_event_time: Option<f64>,
}
