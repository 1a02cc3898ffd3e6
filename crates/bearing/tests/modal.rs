//! The modal update against the dense one (`use_dense_update`): the same physics to
//! round-off on the paper's load cases, and the modes that have a modal form.
use aab_bearing::modal_axis::ModalMode;
use aab_bearing::model::{AxisModel, Regime};
use aab_bearing::*;

/// Whether a run shows what its case is about, from its regimes and its outputs.
type Shows = fn(&[[Regime; 2]], &[Vec<f64>]) -> bool;

/// One load case: `load` held for the first `on` seconds, then nothing, until `stop`.
struct Case {
    name: &'static str,
    params: BearingParams,
    load: BearingInput,
    on: f64,
    stop: f64,
    /// What the case is about happens in the run (its regimes, its outputs).
    shows: Shows,
}

fn anything(_: &[[Regime; 2]], _: &[Vec<f64>]) -> bool {
    true
}

fn pulse(f: f64) -> BearingInput {
    BearingInput {
        contact_force: [f, 0.3 * f],
        actuator_disturbance: [0.0; 4],
    }
}

/// The load cases of `tests/fmu_bearing_me.rs` (the paper's Fig. 6 pulse, lift-off, a saturated
/// PID, the play operator, a cavitating pull) and an end-stop impact. The y axis takes 0.3 of
/// the x load, so the two axes run in different modes at times.
fn cases() -> Vec<Case> {
    let mut lift = BearingParams::default();
    lift.seal.preload = 200.0;
    lift.line.cavitation = false;
    let mut saturating = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    saturating.piezo.max_voltage = 2.0;
    saturating.piezo.hysteresis_width = 0.0;
    let mut play = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    play.piezo.hysteresis = true;
    play.piezo.hysteresis_width = 0.5;
    // A preload no load here overcomes, so the bearing reaches the housing.
    let mut stop = BearingParams::default();
    stop.seal.preload = 1.0e5;
    stop.line.cavitation = false;
    let pid = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    vec![
        Case {
            name: "Fig. 6 pulse",
            params: BearingParams::default(),
            load: pulse(1e4),
            on: 10e-6,
            stop: 3e-3,
            shows: anything,
        },
        Case {
            name: "Fig. 6 pulse, paper PID",
            params: pid,
            load: pulse(1e4),
            on: 10e-6,
            stop: 3e-3,
            shows: anything,
        },
        Case {
            name: "lift-off",
            params: lift,
            load: pulse(1e4),
            on: 10e-6,
            stop: 2e-3,
            shows: |r, _| r.iter().flatten().any(|m| m.lift_l || m.lift_r),
        },
        Case {
            name: "saturated PID",
            params: saturating,
            load: pulse(3e3),
            on: 300e-6,
            stop: 3e-3,
            shows: |r, _| r.iter().flatten().any(|m| m.sat != 0),
        },
        Case {
            name: "end stop",
            params: stop,
            load: pulse(6e4),
            on: 30e-6,
            stop: 2e-3,
            shows: |r, _| r.iter().flatten().any(|m| m.stop != 0),
        },
        Case {
            name: "play operator",
            params: play,
            load: pulse(3e3),
            on: 100e-6,
            stop: 2e-3,
            // The stacks' voltages differ from the play operator's output: its lag acts.
            shows: anything,
        },
        Case {
            name: "cavitating pull",
            params: BearingParams::default(),
            load: BearingInput {
                actuator_disturbance: [-2e4, 0.0, 0.0, -5e3],
                ..Default::default()
            },
            on: 2e-3,
            stop: 4e-3,
            shows: |_, o| o.iter().any(|o| o.last().is_some_and(|&v| v > 0.0)),
        },
    ]
}

/// Every output of a step, flattened.
fn outputs(b: &ActiveAuxiliaryBearing) -> Vec<f64> {
    let o = b.output();
    let mut v = Vec::new();
    v.extend(o.displacement);
    v.extend(o.velocity);
    v.extend(o.actuator_displacement);
    v.extend(o.voltage);
    v.extend(o.control_force);
    v.extend(o.predicted_displacement);
    v.extend(o.predicted_velocity);
    v.push(b.cavity_volume());
    v
}

/// The run of `case` at step `h`, modal or dense: the outputs of every step, the steps taken
/// with an axis in modal coordinates, and the regimes visited.
fn run(case: &Case, h: f64, dense: bool) -> (Vec<Vec<f64>>, usize, Vec<[Regime; 2]>) {
    let mut b = ActiveAuxiliaryBearing::new(&case.params).unwrap();
    b.use_dense_update(dense);
    let n = (case.stop / h).round() as usize;
    let on = (case.on / h).round() as usize;
    let (mut out, mut modal, mut regimes) = (Vec::with_capacity(n), 0, Vec::new());
    for k in 0..n {
        let input = if k < on {
            case.load
        } else {
            BearingInput::default()
        };
        b.step(&input, h).unwrap();
        modal += usize::from(b.modal_axes().iter().any(|&m| m));
        // The bound-first answer is the exact one (the FMU's cavitation warning asks it).
        let p0 = b.model().static_pressure();
        for p in [0.0, 0.5 * p0, 0.99 * p0] {
            assert_eq!(
                b.pressure_reaches(p),
                b.min_abs_pressure() <= p,
                "{} at {h:e}, step {k}, {p} Pa",
                case.name
            );
        }
        if regimes.last() != Some(&b.regimes()) {
            regimes.push(b.regimes());
        }
        out.push(outputs(&b));
    }
    (out, modal, regimes)
}

/// The step-independent response of the modal update is that of the dense one within 1e-9 of
/// each output's peak (issue 15), and both visit the same regimes in the same order.
///
/// Why 1e-9 holds: both are the exact ZOH of the same linear model to round-off. The modal
/// update's round-off per step is ≈ cond(V) n ε of the state (cond(V) ≤ 638 with these
/// parameters, n = 54: ≈ 5e-12), the dense one's ≈ n ε; the damped modes forget older errors
/// within a few of their time constants, so the difference stays near the per-step round-off
/// times the steps a mode remembers. A switch found at another bisection tick would cost far
/// more (a 20 ns timing error, ~1e-4 of the peak): that the worst case stays at round-off
/// shows no switching function came within round-off of zero at a check.
#[test]
fn modal_matches_dense_on_the_paper_cases() {
    for case in cases() {
        for h in [1e-6, 1e-5] {
            let (dense, modal_steps_dense, reg_dense) = run(&case, h, true);
            let (modal, modal_steps, reg_modal) = run(&case, h, false);
            assert_eq!(
                modal_steps_dense, 0,
                "{}: the dense run is dense",
                case.name
            );
            // The comparison is of two paths: most steps must have run in modal coordinates.
            assert!(
                modal_steps * 2 > modal.len(),
                "{} at {h:e}: only {modal_steps} of {} steps modal",
                case.name,
                modal.len()
            );
            assert_eq!(reg_modal, reg_dense, "{} at {h:e}: regimes", case.name);
            assert!((case.shows)(&reg_dense, &dense), "{}: not shown", case.name);
            let m = dense[0].len();
            let mut worst = 0.0f64;
            for j in 0..m {
                let peak = dense.iter().map(|o| o[j].abs()).fold(0.0, f64::max);
                if peak == 0.0 {
                    assert!(
                        modal.iter().all(|o| o[j] == 0.0),
                        "{}: output {j}",
                        case.name
                    );
                    continue;
                }
                let diff = dense
                    .iter()
                    .zip(&modal)
                    .map(|(d, o)| (d[j] - o[j]).abs())
                    .fold(0.0, f64::max);
                worst = worst.max(diff / peak);
            }
            println!(
                "{} at h = {h:e}: {modal_steps} of {} steps modal, {} regimes, worst |modal − dense| / peak {worst:.2e}",
                case.name,
                modal.len(),
                reg_modal.len()
            );
            assert!(worst <= 1e-9, "{} at {h:e}: {worst:e}", case.name);
        }
    }
}

/// FMU-state round trips stay bit-identical with modal coordinates as the running state: a
/// serialised and restored engine, and a clone, continue exactly as the original.
#[test]
fn a_restored_modal_state_continues_bit_identically() {
    for case in cases() {
        let mut b = ActiveAuxiliaryBearing::new(&case.params).unwrap();
        let h = 1e-5;
        for _ in 0..(case.on / h).round().max(1.0) as usize {
            b.step(&case.load, h).unwrap();
        }
        assert!(b.modal_axes().iter().any(|&m| m), "{}", case.name);
        let bytes = postcard::to_allocvec(&b).unwrap();
        let mut restored: ActiveAuxiliaryBearing = postcard::from_bytes(&bytes).unwrap();
        let mut cloned = b.clone();
        let mut into = ActiveAuxiliaryBearing::new(&case.params).unwrap();
        into.clone_from(&b);
        for _ in 0..100 {
            for e in [&mut b, &mut restored, &mut cloned, &mut into] {
                e.step(&BearingInput::default(), h).unwrap();
            }
            let o = b.output();
            assert_eq!(restored.output(), o, "{}: restored", case.name);
            assert_eq!(cloned.output(), o, "{}: cloned", case.name);
            assert_eq!(into.output(), o, "{}: clone_from", case.name);
        }
        assert_eq!(
            postcard::to_allocvec(&restored).unwrap(),
            postcard::to_allocvec(&b).unwrap()
        );
    }
}

/// Every regime of the default parameters, PID off and on, has a modal form (`modal_axis`
/// documents it), with a well-conditioned basis.
#[test]
fn the_default_parameters_modes_that_have_a_modal_form() {
    for pid in [false, true] {
        let p = BearingParams {
            control_on: pid,
            ..BearingParams::default()
        };
        let m = AxisModel::new(&p);
        let mut dense = Vec::new();
        for idx in 0..Regime::COUNT {
            let r = Regime {
                lift_l: idx & 1 != 0,
                lift_r: idx & 2 != 0,
                sat: ((idx / 4) % 3) as i8 - 1,
                stop: (idx / 12) as i8 - 1,
            };
            assert_eq!(r.index(), idx);
            match ModalMode::new(&m, r) {
                Some(mm) => assert!(mm.basis.cond() < 1e3, "{r:?}: {}", mm.basis.cond()),
                None => dense.push(r),
            }
        }
        assert_eq!(dense, Vec::<Regime>::new(), "PID {pid}");
    }
}
