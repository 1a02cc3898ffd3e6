//! A generic FMI export layer, Co-Simulation and Model Exchange, FMI 3.0 and FMI 2.0 from one
//! core.
//!
//! An FMU crate declares its variable table ([`Variable`]) and its model ([`Model`], and
//! [`ModelExchangeModel`] where it offers Model Exchange) and calls [`export_fmu!`]; this crate supplies everything else: one core with the state machine and
//! every argument check ([`Instance`], a safe Rust API that tests can drive directly), a thin C
//! ABI per FMI version over it ([`ffi::fmi3`], [`ffi::fmi2`]: the only place with `unsafe`),
//! FMU-state snapshots and their checksummed serialisation ([`snapshot`]), and the generated
//! `modelDescription.xml` of each version and the documentation ([`xml`], [`package`]).
//!
//! Modules, leaves first: [`mode`], [`logging`], [`me`], [`units`], [`hash`], [`variables`] →
//! [`snapshot`], [`xml`] → [`instance`] (Co-Simulation and the common calls),
//! [`model_exchange`] → [`ffi`], [`package`]; [`bounded`], what a model's bounded step shares.

pub mod bounded;
pub mod directional;
pub mod ffi;
mod get_plan;
pub mod hash;
pub mod instance;
pub mod logging;
pub mod me;
pub mod mode;
pub mod model_exchange;
pub mod package;
mod set_plan;
pub mod snapshot;
pub mod units;
pub mod variables;
pub mod xml;

pub use directional::{check_len, Seeds};
pub use instance::{Instance, StepResult};
pub use logging::{LogCategory, LogSink};
pub use me::{ContinuousState, Dependencies, EventIndicator, EventUpdate, MeCalls, ModelExchange};
pub use mode::{Interface, Mode};
pub use variables::{check_table, BaseType, Causality, Initial, Kind, Variability, Variable};

/// Static facts about a model, written to `modelDescription.xml`.
pub struct ModelInfo {
    /// `modelName`, also the `.fmu` file name.
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library is `binaries/<platform>/<modelIdentifier>.so`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub author: &'static str,
    /// `DefaultExperiment`: start, stop and step size [s].
    pub default_start: f64,
    pub default_stop: f64,
    pub default_step: f64,
    /// `DefaultExperiment` `tolerance`: the relative tolerance a solver integrating the model
    /// as Model Exchange should use (a Co-Simulation FMU steps with its own error control).
    pub default_tolerance: Option<f64>,
    /// `fixedInternalStepSize`, where the model steps internally on a fixed grid.
    pub fixed_internal_step_size: Option<f64>,
    /// HTML fragment describing the model, its sign conventions and the reference paper, for
    /// `documentation/index.html`; the variable table is appended to it.
    pub documentation_html: &'static str,
}

/// Errors a model reports to the export layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter (or combination) outside its physical range; refused, the instance goes on.
    #[error("invalid parameter {name} = {value}: {reason}")]
    InvalidParameter {
        name: String,
        value: String,
        reason: String,
    },
    /// The step could not be completed (e.g. the state would become non-finite); answered with
    /// `fmi3Discard` and the state before the step kept, so a master can retry.
    #[error("step discarded: {0}")]
    Discard(String),
    /// The model cannot go on; answered with `fmi3Error`.
    #[error("{0}")]
    Fatal(String),
}

/// Where a step that did not fail ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepEnd {
    /// At t + h.
    Complete,
    /// Short of t + h, at `time`, with the state there: the step needed more work than one
    /// call may take. `reason` names the bound and how to raise it.
    Early { time: f64, reason: String },
}

/// What an FMU crate implements: its state (the whole of it: parameters, inputs, engine) and
/// its variable table.
///
/// `Default` is the freshly instantiated model: start values in `modelDescription.xml` are read
/// from it. `Clone` serves `fmi3GetFMUState`, serde the serialised FMU state.
pub trait Model:
    Default + Clone + Send + serde::Serialize + serde::de::DeserializeOwned + 'static
{
    /// Whether a `do_step` that returns `Err` leaves the model as it was (everything that
    /// defines its future; caches may differ). If not, the export layer copies the model before
    /// every step to restore it on failure: for the FMUs here that copy cost more than the
    /// state update itself at 1 µs steps.
    const STEP_IS_ATOMIC: bool = false;
    fn info() -> &'static ModelInfo;
    /// The variable table, sorted by value reference.
    fn variables() -> &'static [Variable<Self>];
    /// `fmi3ExitInitializationMode`: check the parameters together and build the engine.
    fn exit_initialization(&mut self) -> Result<(), ModelError>;
    /// Advance by `h` from `t`, inputs as last set. Only called in Step Mode.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError>;
    /// Whether [`Model::do_step_bounded`] may end a step early (FMI 3.0's
    /// `mightReturnEarlyFromDoStep`).
    const MIGHT_RETURN_EARLY: bool = false;
    /// What the export layer calls for a step: [`Model::do_step`] within the model's bound on
    /// the work of one call, so that every call returns in bounded time. A step that needs
    /// more ends early at a time t < t_e < t + h with the state there when `may_stop_early`
    /// ([`StepEnd::Early`]); otherwise it is refused with `ModelError::Discard` and the state
    /// before the step. The default has no bound.
    fn do_step_bounded(
        &mut self,
        t: f64,
        h: f64,
        may_stop_early: bool,
    ) -> Result<StepEnd, ModelError> {
        let _ = may_stop_early;
        self.do_step(t, h).map(|()| StepEnd::Complete)
    }
    /// After a successful step: a condition the caller should know of but that does not stop
    /// the step (a model assumption left behind, say). Logged in `logStatusWarning` and
    /// answered with `fmi3Warning`.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
    /// A tunable parameter was set in Step Mode.
    fn tunable_changed(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    /// Parameters may have been set and outputs may be read next: called at
    /// EnterInitializationMode (Sets before it come in Instantiated, where no Get is allowed) and
    /// after every Set that writes a parameter in Initialization Mode. A model whose
    /// Initialization-Mode outputs follow its parameters brings them up to date here, once per
    /// batch of Sets rather than in every setter.
    fn parameters_changed(&mut self) {}
    /// Whether the outputs follow the inputs at the same instant. The FMUs here compute their
    /// outputs from the state at the communication point, so an input set now changes no output
    /// before the next step: `false` declares outputs without dependencies on inputs
    /// (`dependencies=""` in `ModelStructure`), which spares an importer a spurious algebraic
    /// loop when two FMUs feed each other (the rotor and its bearings).
    const DIRECT_FEEDTHROUGH: bool = true;
    /// With `DIRECT_FEEDTHROUGH = false`, the inputs that output `output_vr` nevertheless
    /// depends on at the same instant under Model Exchange, where an output is evaluated from
    /// the states and the inputs as set (the rotor's contact force from the bearing's
    /// displacement). The description has one `ModelStructure` for both interfaces, so these
    /// are declared for Co-Simulation too, where they over-state the dependency: harmless, a
    /// loop needs a dependency in both directions.
    fn output_dependencies(_output_vr: u32) -> &'static [u32] {
        &[]
    }
    /// `providesDirectionalDerivatives` (FMI 3.0) / `providesDirectionalDerivative` (FMI 2.0):
    /// the model answers [`Model::directional_derivatives`], exactly (not by differences, which
    /// an importer can do itself).
    const PROVIDES_DIRECTIONAL_DERIVATIVES: bool = false;
    /// The sensitivities along `seeds` at the model's state and inputs, its modes frozen: of
    /// every state derivative into `d_derivatives` (empty under Co-Simulation, where
    /// `seeds.states` is empty too) and of each output of `seeds.outputs` into `d_outputs`.
    /// The core has checked every reference (states, continuous inputs, outputs).
    fn directional_derivatives(
        &self,
        _t: f64,
        _seeds: &Seeds,
        _d_derivatives: &mut [f64],
        _d_outputs: &mut [f64],
    ) -> Result<(), ModelError> {
        Err(ModelError::Fatal(
            "directional derivatives are not provided".into(),
        ))
    }
    /// Checks a model decoded from a serialized FMU state: every field that a corrupted byte
    /// could make inconsistent (discrete modes, vector lengths against the parameters, finite
    /// values). Called before a deserialized state is accepted.
    fn validate_state(&self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Model Exchange, where the model offers it: `Some(MeCalls::of())` from a model that
    /// implements [`ModelExchangeModel`] (its one line for the core to reach it); `None`, the
    /// default: Co-Simulation only, and the core refuses every Model Exchange call.
    const MODEL_EXCHANGE: Option<MeCalls<Self>> = None;
}

/// What a model that offers Model Exchange implements besides [`Model`] (and names in
/// [`Model::MODEL_EXCHANGE`]). The core calls these only on an instance made by
/// InstantiateModelExchange (or, for reads, on one whose importer records the states), after
/// ExitInitializationMode, with slices of the declared lengths and finite values (it checks
/// both first).
pub trait ModelExchangeModel: Model {
    /// The continuous states and event indicators.
    fn declaration() -> &'static ModelExchange;
    /// Called after `exit_initialization` on a Model Exchange instance only (and on the trial
    /// copy that answers ME calls in Initialization Mode): refuse what Model Exchange cannot
    /// do with these parameters, switch to the ME representation. A refusal leaves the
    /// instance in Initialization Mode, as one of `exit_initialization` does.
    fn prepare_model_exchange(&mut self) -> Result<(), ModelError>;
    /// The state dimension these parameters give (checked against the declaration after
    /// `exit_initialization`).
    fn n_continuous_states(&self) -> usize;
    /// The continuous states x, in the declared order and units.
    fn continuous_states(&self, x: &mut [f64]);
    /// Sets x (`fmi3SetContinuousStates`); a refusal leaves the model as it was.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError>;
    /// ẋ = f(t, x, u, mode) at the model's states and inputs, its discrete modes frozen.
    fn derivatives(&self, t: f64, dx: &mut [f64]) -> Result<(), ModelError>;
    /// The event indicators z at the model's states and inputs.
    fn event_indicators(&self, t: f64, z: &mut [f64]) -> Result<(), ModelError>;
    /// Event Mode at time t: switch the discrete modes to those the states call for.
    fn update_discrete_states(&mut self, t: f64) -> Result<EventUpdate, ModelError>;
    /// An integrator step to t was accepted; `true` asks for Event Mode. The default asks for
    /// nothing (an importer may skip the call unless the declaration sets
    /// `needs_completed_integrator_step`).
    fn completed_integrator_step(&mut self, _t: f64) -> Result<bool, ModelError> {
        Ok(false)
    }
}

/// The instantiation token: a hash of everything an importer relies on in the variable table
/// (names, value references, types, causalities), so that a stale `modelDescription.xml` is
/// refused at instantiation.
pub fn instantiation_token<M: Model>() -> String {
    use hash::fnv1a;
    let info = M::info();
    let mut text = format!("{}|{}|", info.model_identifier, info.version);
    for v in M::variables() {
        text.push_str(&format!(
            "{}:{}:{}:{:?}:{:?};",
            v.vr,
            v.name,
            v.base_type(),
            v.causality,
            v.variability
        ));
    }
    // Two FNV-1a passes from different offsets: 128 bits for the UUID form.
    let a = fnv1a(0xcbf2_9ce4_8422_2325, text.as_bytes());
    let b = fnv1a(
        0x8422_2325_cbf2_9ce4 ^ 0x9e37_79b9_7f4a_7c15,
        text.as_bytes(),
    );
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}
