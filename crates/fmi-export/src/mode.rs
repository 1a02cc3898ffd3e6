//! The states of the FMI state machine that the export layer implements, shared by the FMI 2.0
//! and FMI 3.0 ABIs (a leaf module: the core, snapshots and XML generation all name it).

/// The states this layer supports (no Configuration Mode, no Event Mode in Co-Simulation), plus
/// `Failed` after an error that may have left the model inconsistent.
///
/// | here | FMI 3.0 | FMI 2.0 |
/// | --- | --- | --- |
/// | `Instantiated` | Instantiated | instantiated |
/// | `InitializationMode` | Initialization Mode | initializationMode |
/// | `StepMode` | Step Mode (Co-Simulation) | stepComplete (and stepFailed after a discarded step: the step was rolled back) |
/// | `EventMode` | Event Mode (Model Exchange) | eventMode |
/// | `ContinuousTimeMode` | Continuous-Time Mode (Model Exchange) | continuousTimeMode |
/// | `Terminated` | Terminated | terminated |
/// | `Failed` | after `fmi3Error` from a call that may have corrupted the model | error |
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Failed,
    // Appended: a serialized state's mode tag keeps its number.
    EventMode,
    ContinuousTimeMode,
}

impl Mode {
    /// Every mode, for validating a decoded snapshot and for exhaustive tests.
    pub const ALL: [Mode; 7] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepMode,
        Mode::Terminated,
        Mode::Failed,
        Mode::EventMode,
        Mode::ContinuousTimeMode,
    ];

    /// The interface a mode belongs to, where only one has it.
    pub fn interface(self) -> Option<Interface> {
        match self {
            Mode::StepMode => Some(Interface::CoSimulation),
            Mode::EventMode | Mode::ContinuousTimeMode => Some(Interface::ModelExchange),
            _ => None,
        }
    }
}

/// The interface an instance was made for (`fmi3InstantiateCoSimulation` or
/// `fmi3InstantiateModelExchange`, `fmi2Instantiate`'s `fmuType`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}
