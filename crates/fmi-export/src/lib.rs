//! A generic FMI 3.0 Co-Simulation export layer.
//!
//! An FMU crate declares its variable table ([`Variable`]) and its model ([`Model`]) and calls
//! [`export_fmu!`]; this crate supplies everything else: the C ABI of `fmi3Functions.h`
//! ([`ffi`], the only place with `unsafe`), the state machine and argument checks
//! ([`Instance`], a safe Rust API that tests can drive directly), FMU-state snapshots and their
//! versioned serialisation ([`snapshot`]), and the generated `modelDescription.xml` and
//! documentation ([`xml`], [`package`]).

pub mod ffi;
pub mod instance;
pub mod package;
pub mod snapshot;
pub mod units;
pub mod variables;
pub mod xml;

pub use instance::{Instance, LogCategory, LogSink, Mode, StepResult};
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
}

/// The instantiation token: a hash of everything an importer relies on in the variable table
/// (names, value references, types, causalities), so that a stale `modelDescription.xml` is
/// refused at instantiation.
pub fn instantiation_token<M: Model>() -> String {
    // FNV-1a, 64 bit, twice with different offsets: stable across platforms and Rust versions.
    fn fnv(seed: u64, bytes: &[u8], mut h: u64) -> u64 {
        h ^= seed;
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        h
    }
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
    let a = fnv(0, text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv(
        0x9e37_79b9_7f4a_7c15,
        text.as_bytes(),
        0x8422_2325_cbf2_9ce4,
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
