//! The states of the FMI state machine that the export layer implements, shared by the FMI 2.0
//! and FMI 3.0 ABIs (a leaf module: the core, snapshots and XML generation all name it).

/// The Co-Simulation states this layer supports (no Event Mode, no Configuration Mode), plus
/// `Failed` after an error that may have left the model inconsistent.
///
/// | here | FMI 3.0 | FMI 2.0 |
/// | --- | --- | --- |
/// | `Instantiated` | Instantiated | instantiated |
/// | `InitializationMode` | Initialization Mode | initializationMode |
/// | `StepMode` | Step Mode | stepComplete (and stepFailed after a discarded step: the step was rolled back) |
/// | `Terminated` | Terminated | terminated |
/// | `Failed` | after `fmi3Error` from a call that may have corrupted the model | error |
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Failed,
}

impl Mode {
    /// Every mode, for validating a decoded snapshot and for exhaustive tests.
    pub const ALL: [Mode; 5] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepMode,
        Mode::Terminated,
        Mode::Failed,
    ];
}
