//! The coupled rotor drop on the engines, in the master's Gauss-Seidel order with the
//! interface-Jacobian coupling (docs/coupling.md): RotorAMB and two ActiveAuxiliaryBearing with
//! the PID on, AMB failure at 10 ms, the rotor's contact substep as long as the 10 µs step
//! (`drop_args_pred` of `python/aab_bench/wiring.py` with `rotor.solver.contactStep=1e-5 --step 1e-5`).
//! Shared by the drop regression test and the per-step bench (`#[path]` include).

use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use aab_rotor::{RotorAmb, RotorInput, RotorOutput, RotorParams, StepPrediction};

/// Communication step [s].
pub const H: f64 = 1e-5;

/// Rotor parameters of the drop.
pub fn rotor_params() -> RotorParams {
    RotorParams {
        amb_failure_time: 0.01,
        solver_contact_step: H,
        ..RotorParams::default()
    }
}

/// The rotor's input for the next step from the bearings' outputs (the prediction connected).
fn rotor_input(bearings: &[ActiveAuxiliaryBearing; 2]) -> RotorInput {
    let mut input = RotorInput::default();
    for (a, b) in input.aux.iter_mut().zip(bearings) {
        let o = b.output();
        a.displacement = o.displacement;
        a.velocity = o.velocity;
        a.prediction = StepPrediction {
            horizon: o.step_prediction_horizon,
            displacement: o.predicted_displacement,
            velocity: o.predicted_velocity,
            compliance: o.step_compliance,
            velocity_compliance: o.step_velocity_compliance,
        };
    }
    input
}

/// What a run of the drop records.
pub struct Drop {
    /// The rotor's input at every step (step i starts at t = i H).
    pub inputs: Vec<RotorInput>,
    /// The rotor at the start of every step listed in `keep` (same order).
    pub rotors: Vec<RotorAmb>,
    /// The rotor's output after every step.
    pub outputs: Vec<RotorOutput>,
}

/// Run the coupled drop for `steps` steps of [`H`], keeping the rotor at the steps in `keep`.
pub fn run(steps: usize, keep: &[usize]) -> Drop {
    let mut rotor = RotorAmb::new(&rotor_params()).unwrap();
    let bp = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    let first = ActiveAuxiliaryBearing::new(&bp).unwrap();
    let mut bearings = [first.clone(), first];
    let mut d = Drop {
        inputs: Vec::with_capacity(steps),
        rotors: Vec::new(),
        outputs: Vec::with_capacity(steps),
    };
    for i in 0..steps {
        if keep.contains(&i) {
            d.rotors.push(rotor.clone());
        }
        let t = i as f64 * H;
        let input = rotor_input(&bearings);
        rotor.step(&input, t, H).unwrap();
        let ro = rotor.output();
        for (k, b) in bearings.iter_mut().enumerate() {
            b.step(
                &BearingInput {
                    contact_force: ro.mean_contact_force[k],
                    ..Default::default()
                },
                H,
            )
            .unwrap();
        }
        d.inputs.push(input);
        d.outputs.push(ro);
    }
    d
}
