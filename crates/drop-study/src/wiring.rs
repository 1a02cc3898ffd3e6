//! The wiring of a drop: the system of one case, per the contract's connections or the
//! interface-Jacobian coupling of docs/coupling.md (the bearings' step predictions into the
//! rotor's contact solve, the rotor's mean contact force into the bearings), and the signals
//! every case records.

use std::path::Path;

use aab_master::{SystemSpec, VarRef};

use crate::cases::{Case, Coupling, Settings};
use crate::metrics::{drop_signals, peak_signals, validity_signals, BEARINGS};

/// The step predictions a bearing offers (`stepPrediction.<name>.<axis>`).
pub const STEP_PREDICTIONS: [&str; 4] = [
    "displacement",
    "velocity",
    "compliance",
    "velocityCompliance",
];

/// A `NAME.VAR` literal of the wiring.
pub(crate) fn r(s: &str) -> VarRef {
    VarRef::parse(s).expect("a well-formed NAME.VAR literal")
}

/// The system of one case, per the contract's wiring or the interface-Jacobian coupling
/// (`settings.coupling`; the rigid case has no bearing to couple).
pub fn case_spec(
    case: Case,
    rotor_fmu: &Path,
    bearing_fmu: &Path,
    settings: &Settings,
) -> SystemSpec {
    let mut spec = SystemSpec::default();
    spec.components
        .push(("rotor".into(), rotor_fmu.to_path_buf()));
    spec.parameters.push((
        r("rotor.amb.failureTime"),
        format!("{:?}", settings.failure_time),
    ));
    if case == Case::Rigid {
        return spec;
    }
    let ij = settings.coupling == Coupling::InterfaceJacobian;
    for b in BEARINGS {
        spec.components.push((b.into(), bearing_fmu.to_path_buf()));
        spec.parameters.push((
            r(&format!("{b}.pid.enabled")),
            case.controller_on().to_string(),
        ));
        if let Some(c) = case.law() {
            spec.parameters
                .push((r(&format!("{b}.controller")), c.to_string()));
        }
        if ij {
            spec.connections.push((
                r(&format!("{b}.stepPrediction.horizon")),
                r(&format!("rotor.auxBearing{b}.stepPrediction.horizon")),
            ));
        }
        for ax in ["x", "y"] {
            let force = if ij {
                "meanContactForce"
            } else {
                "contactForce"
            };
            spec.connections.push((
                r(&format!("rotor.auxBearing{b}.{force}.{ax}")),
                r(&format!("{b}.contactForce.{ax}")),
            ));
            if ij {
                for q in STEP_PREDICTIONS {
                    spec.connections.push((
                        r(&format!("{b}.stepPrediction.{q}.{ax}")),
                        r(&format!("rotor.auxBearing{b}.stepPrediction.{q}.{ax}")),
                    ));
                }
            }
            spec.connections.push((
                r(&format!("{b}.displacement.{ax}")),
                r(&format!("rotor.auxBearing{b}.displacement.{ax}")),
            ));
            spec.connections.push((
                r(&format!("{b}.velocity.{ax}")),
                r(&format!("rotor.auxBearing{b}.velocity.{ax}")),
            ));
        }
    }
    spec
}

/// The signals recorded in every case: those of the drop metrics, and the bearings' control
/// forces where the bearings exist.
pub(crate) fn case_record(case: Case) -> Vec<VarRef> {
    let bearings: &[&str] = if case == Case::Rigid { &[] } else { &BEARINGS };
    let mut v = drop_signals(bearings);
    v.extend(peak_signals());
    v.extend(validity_signals());
    for b in bearings {
        for ax in ["x", "y"] {
            v.push(r(&format!("{b}.controlForce.{ax}")));
        }
    }
    v
}
