//! The interface-Jacobian coupling of the rotor drop (issue 15), on the engines directly in the
//! master's Gauss-Seidel order (rotor, then the bearings, each step): the rotor solves its
//! contact with each bearing's step prediction (`stepPrediction.*`), the bearings hold the rotor's
//! mean contact force over the step (`meanContactForce.*`). Against today's coupling (bearing
//! extrapolated with its velocity, end force held).

use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use aab_rotor::{RotorAmb, RotorInput, RotorParams, StepPrediction};

/// Largest |contact force| at A or B over the communication points of a drop from the AMB
/// failure at 10 ms to 20.5 ms (the first impact peaks at ≈ 20.13 ms) [N].
fn drop_peak(h: f64, predict: bool) -> f64 {
    let rp = RotorParams {
        amb_failure_time: 0.01,
        ..RotorParams::default()
    };
    let mut rotor = RotorAmb::new(&rp).unwrap();
    let bp = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    let first = ActiveAuxiliaryBearing::new(&bp).unwrap();
    let mut bearings = [first.clone(), first];
    let steps = (0.0205 / h).round() as usize;
    let mut peak: f64 = 0.0;
    for i in 0..steps {
        let t = i as f64 * h;
        let mut input = RotorInput::default();
        for (a, b) in input.aux.iter_mut().zip(&bearings) {
            let o = b.output();
            a.displacement = o.displacement;
            a.velocity = o.velocity;
            if predict {
                a.prediction = StepPrediction {
                    horizon: o.step_prediction_horizon,
                    displacement: o.predicted_displacement,
                    velocity: o.predicted_velocity,
                    compliance: o.step_compliance,
                    velocity_compliance: o.step_velocity_compliance,
                };
            }
        }
        rotor.step(&input, t, h).unwrap();
        let ro = rotor.output();
        for (k, b) in bearings.iter_mut().enumerate() {
            let f = if predict {
                ro.mean_contact_force[k]
            } else {
                ro.contact_force[k]
            };
            b.step(
                &BearingInput {
                    contact_force: f,
                    ..Default::default()
                },
                h,
            )
            .unwrap();
            peak = peak.max(ro.contact_force[k][0].hypot(ro.contact_force[k][1]));
        }
    }
    peak
}

/// At 5 µs the interface-Jacobian coupling keeps the peak within 1 % (the accuracy) of
/// its value at 0.5 µs, where today's coupling is more than 2 % off (docs/benchmarks.md: 3.1 %);
/// at 0.5 µs both agree within 0.5 % (today's converges at first order: 0.19 % from its 0.25 µs
/// value, the prediction's within 0.01 %), so the reference is the converged peak, not an
/// artefact of the new coupling.
#[test]
fn the_prediction_holds_one_percent_at_five_microseconds() {
    let reference = drop_peak(0.5e-6, true);
    let today_fine = drop_peak(0.5e-6, false);
    let coarse = drop_peak(5e-6, true);
    let today_coarse = drop_peak(5e-6, false);
    assert!(reference > 500.0, "no impact: peak {reference} N");
    let dev = |p: f64| (p - reference).abs() / reference;
    assert!(
        dev(today_fine) <= 0.005,
        "0.5 µs: {reference} N with the prediction, {today_fine} N without"
    );
    assert!(
        dev(coarse) <= 0.01,
        "5 µs: {coarse} N against {reference} N"
    );
    assert!(
        dev(today_coarse) > 0.02,
        "today's coupling at 5 µs: {today_coarse} N against {reference} N (the test would not tell them apart)"
    );
}
