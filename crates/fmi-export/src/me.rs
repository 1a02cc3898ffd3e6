//! What a model declares for Model Exchange (a leaf module): its continuous states, their
//! derivatives and its event indicators, each a variable of the model description with a value
//! reference in a range of its own, what an event update reports, and how the core reaches the
//! model's Model Exchange calls ([`MeCalls`]).
//!
//! A model description fixes the number of states and event indicators, so a model whose state
//! dimension depends on its parameters declares the dimension of its default parameters and
//! refuses, at ExitInitializationMode, parameters that change it (the core checks the count too).

use crate::{Model, ModelError, ModelExchangeModel};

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

/// What one state derivative or output may depend on (`ModelStructure` dependencies), in
/// every mode and for every value of the parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Dependencies {
    /// Indices of the continuous states, ascending.
    pub states: Vec<usize>,
    /// Value references of the inputs, ascending.
    pub inputs: Vec<u32>,
    /// The entries of `states` whose factor moves with the state (a nonlinear model:
    /// `dependenciesKind="dependent"`); the others are linear with a factor that changes only
    /// at events (`"discrete"`). Ascending.
    pub nonlinear_states: Vec<usize>,
    /// The entries of `inputs` likewise. Ascending.
    pub nonlinear_inputs: Vec<u32>,
}

impl Dependencies {
    /// `dependenciesKind` of state `j` (one of `states`).
    pub fn state_kind(&self, j: usize) -> &'static str {
        if self.nonlinear_states.binary_search(&j).is_ok() {
            "dependent"
        } else {
            "discrete"
        }
    }

    /// `dependenciesKind` of input `vr` (one of `inputs`).
    pub fn input_kind(&self, vr: u32) -> &'static str {
        if self.nonlinear_inputs.binary_search(&vr).is_ok() {
            "dependent"
        } else {
            "discrete"
        }
    }
}

/// The Model Exchange declaration of a model (built once by the FMU crate, see
/// [`ModelExchange::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelExchange {
    pub states: Vec<ContinuousState>,
    /// `der(<state name>)` of each state, made once so that a name can be lent for `'static`.
    derivative_names: Vec<String>,
    /// The description of each derivative, made from its state's.
    derivative_descriptions: Vec<String>,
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
    /// The declared sparsity of the state derivatives, one entry per state; `None`: each may
    /// depend on every known (the attribute is left out). Within a mode each dependency is
    /// linear with a factor that changes only at events (`dependenciesKind="discrete"`) but
    /// where [`Dependencies`] names it nonlinear (`"dependent"`).
    pub derivative_dependencies: Option<Vec<Dependencies>>,
    /// The states each listed output depends on under Model Exchange (where the states are
    /// knowns), by value reference; an output not listed may depend on every state.
    pub output_state_dependencies: Vec<(u32, Vec<usize>)>,
}

/// Which part of the Model Exchange declaration a value reference names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeVariable {
    State(usize),
    Derivative(usize),
    Indicator(usize),
}

impl ModelExchange {
    pub fn new(
        states: Vec<ContinuousState>,
        indicators: Vec<EventIndicator>,
        [state_vr, derivative_vr, indicator_vr]: [u32; 3],
        needs_completed_integrator_step: bool,
    ) -> Self {
        let derivative_names = states.iter().map(|s| format!("der({})", s.name)).collect();
        let derivative_descriptions = states
            .iter()
            .map(|s| format!("Time derivative of {}", s.name))
            .collect();
        ModelExchange {
            states,
            derivative_names,
            derivative_descriptions,
            indicators,
            state_vr,
            derivative_vr,
            indicator_vr,
            needs_completed_integrator_step,
            derivative_dependencies: None,
            output_state_dependencies: Vec::new(),
        }
    }

    /// The declaration with its sparsity (see the fields).
    pub fn with_dependencies(
        mut self,
        derivatives: Vec<Dependencies>,
        outputs: Vec<(u32, Vec<usize>)>,
    ) -> Self {
        self.derivative_dependencies = Some(derivatives);
        self.output_state_dependencies = outputs;
        self
    }

    /// The states output `vr` depends on, if declared.
    pub fn output_states(&self, vr: u32) -> Option<&[usize]> {
        self.output_state_dependencies
            .iter()
            .find(|(o, _)| *o == vr)
            .map(|(_, s)| s.as_slice())
    }

    /// `der(<state name>)` of each state, in the order of the states.
    pub fn derivative_names(&self) -> &[String] {
        &self.derivative_names
    }

    /// The description of each derivative, in the order of the states.
    pub fn derivative_descriptions(&self) -> &[String] {
        &self.derivative_descriptions
    }

    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    pub fn n_indicators(&self) -> usize {
        self.indicators.len()
    }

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

/// The Model Exchange calls of a model that implements [`ModelExchangeModel`], as the core
/// reaches them from any [`Model`] ([`Model::MODEL_EXCHANGE`]). Made only by [`MeCalls::of`]:
/// a model offers Model Exchange exactly when it implements the trait.
pub struct MeCalls<M> {
    declaration: fn() -> &'static ModelExchange,
    prepare: fn(&mut M) -> Result<(), ModelError>,
    n_states: fn(&M) -> usize,
    states: fn(&M, &mut [f64]),
    set_states: fn(&mut M, &[f64]) -> Result<(), ModelError>,
    derivatives: fn(&M, f64, &mut [f64]) -> Result<(), ModelError>,
    indicators: fn(&M, f64, &mut [f64]) -> Result<(), ModelError>,
    update: fn(&mut M, f64) -> Result<EventUpdate, ModelError>,
    completed_step: fn(&mut M, f64) -> Result<bool, ModelError>,
}

// Not derived: a derive would ask `M: Copy`, and the calls are plain function pointers.
impl<M> Clone for MeCalls<M> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<M> Copy for MeCalls<M> {}

impl<M: ModelExchangeModel> MeCalls<M> {
    /// The calls of `M`'s [`ModelExchangeModel`] implementation.
    pub const fn of() -> Self {
        MeCalls {
            declaration: M::declaration,
            prepare: M::prepare_model_exchange,
            n_states: M::n_continuous_states,
            states: M::continuous_states,
            set_states: M::set_continuous_states,
            derivatives: M::derivatives,
            indicators: M::event_indicators,
            update: M::update_discrete_states,
            completed_step: M::completed_integrator_step,
        }
    }
}

/// Each forwards to the [`ModelExchangeModel`] method of the same name.
impl<M> MeCalls<M> {
    pub fn declaration(&self) -> &'static ModelExchange {
        (self.declaration)()
    }
    pub fn prepare_model_exchange(&self, m: &mut M) -> Result<(), ModelError> {
        (self.prepare)(m)
    }
    pub fn n_continuous_states(&self, m: &M) -> usize {
        (self.n_states)(m)
    }
    pub fn continuous_states(&self, m: &M, x: &mut [f64]) {
        (self.states)(m, x)
    }
    pub fn set_continuous_states(&self, m: &mut M, x: &[f64]) -> Result<(), ModelError> {
        (self.set_states)(m, x)
    }
    pub fn derivatives(&self, m: &M, t: f64, dx: &mut [f64]) -> Result<(), ModelError> {
        (self.derivatives)(m, t, dx)
    }
    pub fn event_indicators(&self, m: &M, t: f64, z: &mut [f64]) -> Result<(), ModelError> {
        (self.indicators)(m, t, z)
    }
    pub fn update_discrete_states(&self, m: &mut M, t: f64) -> Result<EventUpdate, ModelError> {
        (self.update)(m, t)
    }
    pub fn completed_integrator_step(&self, m: &mut M, t: f64) -> Result<bool, ModelError> {
        (self.completed_step)(m, t)
    }
}

/// `M`'s Model Exchange declaration; `None` for a model that offers Co-Simulation only.
pub fn declaration_of<M: Model>() -> Option<&'static ModelExchange> {
    M::MODEL_EXCHANGE.map(|calls| calls.declaration())
}

/// The name of the state, derivative or indicator that `vr` names in `M`'s declaration.
pub fn name_of<M: Model>(vr: u32) -> Option<&'static str> {
    let me = declaration_of::<M>()?;
    Some(match me.lookup(vr)? {
        MeVariable::State(i) => me.states[i].name.as_str(),
        MeVariable::Derivative(i) => me.derivative_names()[i].as_str(),
        MeVariable::Indicator(j) => me.indicators[j].name.as_str(),
    })
}

/// Checks a model's Model Exchange declaration against its variable table: value references
/// apart from the table's and from time, names unique across both, units known, nominals
/// positive and finite, at least one state. `Ok` for a model without Model Exchange.
pub fn check_model_exchange<M: Model>() -> Result<(), String> {
    let Some(me) = declaration_of::<M>() else {
        return Ok(());
    };
    if me.n_states() == 0 {
        return Err("Model Exchange declares no continuous state".into());
    }
    // OMSimulator's FMI 3.0 components (b3cd4589 and its successors) take the `derivative`
    // attribute, a state's value reference, for a 1-based position in ModelVariables and write
    // there: a state value reference beyond the variable count corrupted its heap. States kept
    // below it are read as some variable's position, which that tool tolerates.
    let n_variables = 1 + M::variables().len() + 2 * me.n_states() + me.n_indicators();
    let last_state = me.state_vr as usize + me.n_states();
    if last_state > n_variables {
        return Err(format!(
            "state value references up to {} exceed the {n_variables} variables of the \
             description; start the states lower",
            last_state - 1
        ));
    }
    let ranges = me.ranges();
    for (i, &(a, b)) in ranges.iter().enumerate() {
        if (a..b).contains(&crate::variables::TIME_VR) {
            return Err("a Model Exchange range contains value reference 0 (time)".into());
        }
        for &(c, d) in &ranges[i + 1..] {
            if a < d && c < b {
                return Err(format!(
                    "value reference ranges [{a}, {b}) and [{c}, {d}) overlap"
                ));
            }
        }
        if let Some(v) = M::variables().iter().find(|v| a <= v.vr && v.vr < b) {
            return Err(format!(
                "{} (vr {}) lies in the Model Exchange range [{a}, {b})",
                v.name, v.vr
            ));
        }
    }
    let mut names: std::collections::HashSet<&str> =
        M::variables().iter().map(|v| v.name).collect();
    let me_names = me
        .states
        .iter()
        .map(|s| s.name.as_str())
        .chain(me.derivative_names().iter().map(String::as_str))
        .chain(me.indicators.iter().map(|z| z.name.as_str()));
    for name in me_names {
        if !names.insert(name) {
            return Err(format!("variable name {name:?} appears twice"));
        }
    }
    if let Some(deps) = &me.derivative_dependencies {
        if deps.len() != me.n_states() {
            return Err(format!(
                "{} derivative dependency lists for {} states",
                deps.len(),
                me.n_states()
            ));
        }
        for (i, d) in deps.iter().enumerate() {
            check_dependencies::<M>(&me.derivative_names()[i], d, me.n_states())?;
        }
    }
    for (vr, states) in &me.output_state_dependencies {
        let name = M::variables()
            .iter()
            .find(|v| v.vr == *vr && v.causality == crate::Causality::Output)
            .map(|v| v.name)
            .ok_or_else(|| format!("output dependencies of {vr}, which is no output"))?;
        let d = Dependencies {
            states: states.clone(),
            ..Dependencies::default()
        };
        check_dependencies::<M>(name, &d, me.n_states())?;
    }
    for s in &me.states {
        for u in [s.unit, s.derivative_unit].into_iter().flatten() {
            if crate::units::lookup(u).is_none() {
                return Err(format!("{}: unit {u:?} is not in the unit table", s.name));
            }
        }
        if !(s.nominal.is_finite() && s.nominal > 0.0) {
            return Err(format!(
                "{}: nominal {} must be positive and finite",
                s.name, s.nominal
            ));
        }
    }
    Ok(())
}

/// A dependency list names existing states and inputs, each once, ascending.
fn check_dependencies<M: Model>(
    name: &str,
    d: &Dependencies,
    n_states: usize,
) -> Result<(), String> {
    if !d.states.windows(2).all(|w| w[0] < w[1]) || d.states.iter().any(|&i| i >= n_states) {
        return Err(format!(
            "{name}: the state dependencies are not ascending state indices"
        ));
    }
    if !d.inputs.windows(2).all(|w| w[0] < w[1]) {
        return Err(format!("{name}: the input dependencies are not ascending"));
    }
    let ascending_within = |sub: &[usize], all: &[usize]| {
        sub.windows(2).all(|w| w[0] < w[1]) && sub.iter().all(|j| all.binary_search(j).is_ok())
    };
    let inputs: Vec<usize> = d.inputs.iter().map(|&v| v as usize).collect();
    let nonlinear_inputs: Vec<usize> = d.nonlinear_inputs.iter().map(|&v| v as usize).collect();
    if !ascending_within(&d.nonlinear_states, &d.states)
        || !ascending_within(&nonlinear_inputs, &inputs)
    {
        return Err(format!(
            "{name}: the nonlinear dependencies are not an ascending part of the dependencies"
        ));
    }
    for vr in &d.inputs {
        if !M::variables()
            .iter()
            .any(|v| v.vr == *vr && v.causality == crate::Causality::Input)
        {
            return Err(format!("{name}: dependency {vr} is not an input"));
        }
    }
    Ok(())
}
