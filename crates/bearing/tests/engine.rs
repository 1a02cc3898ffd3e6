//! Time-domain engine tests: analytic checks, invariants and robustness.
#![allow(clippy::needless_range_loop)]
use aab_bearing::frf::{frf, frf_lumped};
use aab_bearing::model::{AxisModel, Regime};
use aab_bearing::*;
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn pulse_run(
    p: &BearingParams,
    inp: BearingInput,
    steps_on: usize,
    steps: usize,
    h: f64,
) -> (ActiveAuxiliaryBearing, Vec<BearingOutput>) {
    let mut b = ActiveAuxiliaryBearing::new(p).unwrap();
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        let i = if k < steps_on {
            inp
        } else {
            BearingInput::default()
        };
        b.step(&i, h).unwrap();
        out.push(b.output());
    }
    (b, out)
}

/// Every damping term and the line's viscous friction off: the model is then conservative.
fn remove_damping(p: &mut BearingParams) {
    p.seal.damping = 0.0;
    p.isolator.damping = 0.0;
    p.piezo.damping = 0.0;
    p.fluid.viscosity = 0.0;
}

fn bearing_pulse(f: f64) -> BearingInput {
    BearingInput {
        contact_force: [f, 0.0],
        actuator_disturbance: [0.0; 4],
    }
}

#[test]
fn rest_is_equilibrium() {
    let (_, out) = pulse_run(
        &BearingParams::default(),
        BearingInput::default(),
        0,
        1000,
        1e-6,
    );
    let o = out.last().unwrap();
    assert_eq!(o.displacement, [0.0, 0.0]);
    assert_eq!(o.voltage, [500.0; 4]);
}

#[test]
fn serialize_round_trip_and_clone_are_bit_identical() {
    let mut p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    p.piezo.hysteresis = true;
    let mut a = ActiveAuxiliaryBearing::new(&p).unwrap();
    let inp = BearingInput {
        contact_force: [3e3, -2e3],
        actuator_disturbance: [1e3, 0.0, 0.0, -5e2],
    };
    for _ in 0..300 {
        a.step(&inp, 1e-6).unwrap();
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let mut b: ActiveAuxiliaryBearing = postcard::from_bytes(&bytes).unwrap();
    let mut c = a.clone();
    for k in 0..500 {
        let h = if k % 2 == 0 { 1e-6 } else { 2.5e-5 };
        a.step(&inp, h).unwrap();
        b.step(&inp, h).unwrap();
        c.step(&inp, h).unwrap();
        assert_eq!(a.output(), b.output());
        assert_eq!(a.output(), c.output());
    }
    assert_eq!(a.axis_state(0).unwrap(), b.axis_state(0).unwrap());
    assert_eq!(a.axis_state(1).unwrap(), c.axis_state(1).unwrap());
}

#[test]
fn energy_conserved_without_damping() {
    let mut p = BearingParams::default();
    remove_damping(&mut p);
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    for _ in 0..10 {
        b.step(&bearing_pulse(1e4), 1e-6).unwrap();
    }
    let e0 = b.energy();
    let mut worst: f64 = 0.0;
    let steps = 100_000;
    for _ in 0..steps {
        b.step(&BearingInput::default(), 1e-6).unwrap();
        worst = worst.max((b.energy() / e0 - 1.0).abs());
    }
    println!("energy drift over {steps} steps of 1 µs: max |E/E0 - 1| = {worst:.3e}");
    // Each exact-exponential step is orthogonal in the energy norm up to round-off
    // (~n·eps ≈ 1e-14); a random walk over 1e5 steps stays well below 1e-9.
    assert!(worst < 1e-9, "{worst}");
    assert!(b.regimes()[0] == Regime::default());
}

#[test]
fn opposing_actuators_are_mirror_symmetric() {
    let p = BearingParams::default();
    let l = BearingInput {
        contact_force: [0.0; 2],
        actuator_disturbance: [1e4, 0.0, 0.0, 0.0],
    };
    let r = BearingInput {
        contact_force: [0.0; 2],
        actuator_disturbance: [0.0, 1e4, 0.0, 0.0],
    };
    let (_, a) = pulse_run(&p, l, 10, 3000, 1e-6);
    let (_, b) = pulse_run(&p, r, 10, 3000, 1e-6);
    let scale = a.iter().fold(0.0f64, |m, o| m.max(o.displacement[0].abs()));
    for (x, y) in a.iter().zip(&b) {
        // Same equations in a permuted order: round-off only (1e-9 of the peak).
        assert!((x.displacement[0] + y.displacement[0]).abs() < 1e-9 * scale);
        assert!((x.actuator_displacement[0] - y.actuator_displacement[1]).abs() < 1e-9 * scale);
        assert!((x.actuator_displacement[1] - y.actuator_displacement[0]).abs() < 1e-9 * scale);
    }
}

#[test]
fn axes_are_independent() {
    let p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    let only_x = BearingInput {
        contact_force: [5e3, 0.0],
        actuator_disturbance: [1e3, 0.0, 0.0, 0.0],
    };
    let both = BearingInput {
        contact_force: [5e3, -7e3],
        actuator_disturbance: [1e3, 0.0, 2e3, 0.0],
    };
    let (_, a) = pulse_run(&p, only_x, 20, 2000, 1e-6);
    let (_, b) = pulse_run(&p, both, 20, 2000, 1e-6);
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.displacement[1], 0.0);
        assert_eq!(x.displacement[0], y.displacement[0]);
        assert_eq!(x.actuator_displacement[0], y.actuator_displacement[0]);
    }
}

#[test]
fn linear_below_saturation_and_lift_off() {
    let p = BearingParams::default();
    let (_, a) = pulse_run(&p, bearing_pulse(2e3), 10, 2000, 1e-6);
    let (_, b) = pulse_run(&p, bearing_pulse(4e3), 10, 2000, 1e-6);
    let scale = a.iter().fold(0.0f64, |m, o| m.max(o.displacement[0].abs()));
    for (x, y) in a.iter().zip(&b) {
        // Linear map: doubling is exact up to round-off.
        assert!((2.0 * x.displacement[0] - y.displacement[0]).abs() < 1e-10 * scale);
    }
}

/// Static compliance from the stiffness network: per side the line is a spring
/// k_h = A_b²/(C + A_a²/k_a) (fluid compliance C in series with the stack), in parallel with the
/// seal and in series with the contact; the bearing adds two lateral isolators.
#[test]
fn static_compliance_matches_network() {
    let p = BearingParams::default();
    let m = AxisModel::new(&p);
    let c = m.line.total_compliance();
    let (aa, ab) = (m.line.area_a, m.line.area_b);
    let kh = ab * ab / (c + aa * aa / p.piezo.stiffness);
    let ks = p.seal.stiffness + kh;
    let kc = p.plug.contact_stiffness;
    let side = ks * kc / (ks + kc);
    let k = 2.0 * side + 2.0 * p.isolator.stiffness;
    let f = 100.0;
    let (_, out) = pulse_run(&p, bearing_pulse(f), 500, 500, 1e-3);
    let x = out.last().unwrap().displacement[0];
    println!(
        "static: x = {x:e} m, network F/k = {:e} m, k = {k:e} N/m",
        f / k
    );
    // Slowest mode decays as exp(-ζω t) with ζω ≈ 370 1/s: after 0.5 s the transient is
    // e^-185; the remaining error is round-off (1e-9 relative is generous).
    assert!((x * k / f - 1.0).abs() < 1e-9);
}

/// Frequency responses of the lumped ladder converge to the exact distributed line
/// (second order in the segment length).
/// A singular solve is an error, not a zero response (which would read as infinite stability
/// margins): at ω = 0 the uncontrolled axis' integrator state z = ∫x_b has a zero column in
/// sI − A.
#[test]
fn a_singular_frequency_response_is_an_error() {
    let p = BearingParams {
        control_on: false,
        ..BearingParams::default()
    };
    let m = AxisModel::new(&p);
    let e = frf_lumped(&m, 0.0).unwrap_err();
    assert!(e.to_string().contains("singular"), "{e}");
    assert!(frf_lumped(&m, 1.0).is_ok());
}

#[test]
fn lumped_converges_to_exact() {
    let p = BearingParams::default();
    for f in [300.0, 800.0, 1500.0] {
        let w = 2.0 * PI * f;
        let ex = frf(&p, w, None).unwrap();
        let mut errs = Vec::new();
        for seg in [2u32, 4, 8, 16, 32] {
            let mut q = p.clone();
            q.line.segments = seg;
            let lu = frf_lumped(&AxisModel::new(&q), w).unwrap();
            let e = (0..3)
                .map(|i| (lu[i][0] - ex[i][0]).norm() / ex[i][0].norm())
                .fold(0.0, f64::max);
            errs.push(e);
        }
        println!("f = {f} Hz: relative FRF error for 2..32 segments {errs:?}");
        for k in 1..errs.len() {
            assert!(errs[k] < errs[k - 1], "not converging at {f} Hz: {errs:?}");
        }
        // 32 segments: Δx ≈ 11 mm, (kΔx)²/24 ≈ 1e-4 at 1.5 kHz, amplified near the
        // resonances by the peak sharpness; 1 % bounds it at all three frequencies.
        assert!(errs[4] < 1e-2, "{errs:?}");
    }
}

/// Exact ZOH: with inputs held constant, results at common times do not depend on h
/// (1 µs, 10 µs, 1 ms) beyond round-off.
#[test]
fn step_size_independent_with_held_input() {
    let p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    let inp = BearingInput {
        contact_force: [1e3, 0.0],
        actuator_disturbance: [0.0, 5e2, 0.0, 0.0],
    };
    let mut res = Vec::new();
    for (h, n) in [(1e-6, 3000), (1e-5, 300), (1e-3, 3)] {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        for _ in 0..n {
            b.step(&inp, h).unwrap();
        }
        res.push(b.output());
    }
    for r in &res[1..] {
        for k in 0..2 {
            // Up to 3000 matrix products: round-off growth ~1e-12 relative; 1e-8 is generous.
            assert!(
                (r.displacement[k] - res[0].displacement[k]).abs()
                    <= 1e-8 * res[0].displacement[0].abs()
            );
        }
        assert!(
            (r.actuator_displacement[1] - res[0].actuator_displacement[1]).abs()
                <= 1e-8 * res[0].actuator_displacement[1].abs()
        );
    }
}

#[test]
fn non_finite_input_is_rejected_and_state_kept() {
    let mut b = ActiveAuxiliaryBearing::new(&BearingParams::default()).unwrap();
    b.step(&bearing_pulse(1e3), 1e-6).unwrap();
    let before = b.output();
    let bad = BearingInput {
        contact_force: [f64::NAN, 0.0],
        actuator_disturbance: [0.0; 4],
    };
    assert!(matches!(
        b.step(&bad, 1e-6),
        Err(BearingError::NonFinite { .. })
    ));
    let bad = BearingInput {
        contact_force: [0.0, 0.0],
        actuator_disturbance: [0.0, f64::INFINITY, 0.0, 0.0],
    };
    assert!(matches!(
        b.step(&bad, 1e-6),
        Err(BearingError::NonFinite { .. })
    ));
    assert!(b.step(&BearingInput::default(), f64::NAN).is_err());
    assert!(b.step(&BearingInput::default(), 0.0).is_err());
    assert!(b.step(&BearingInput::default(), -1e-6).is_err());
    // Finite but absurd: overflows to inf -> NonFinite, state unchanged, no panic.
    let huge = BearingInput {
        contact_force: [1e308, -1e308],
        actuator_disturbance: [1e308; 4],
    };
    let r = b.step(&huge, 1e-3);
    assert!(r.is_err() || b.output().displacement[0].is_finite());
    if r.is_err() {
        assert_eq!(b.output(), before);
    }
    let mut p = BearingParams::default();
    p.fluid.density = f64::NAN;
    assert!(ActiveAuxiliaryBearing::new(&p).is_err());
}

/// Lift-off: with a small preload the 10 kN pulse separates a plug; the event is located
/// by bisection, contact forces stay ≥ 0, and the result is nearly independent of h.
#[test]
fn lift_off_events() {
    let mut p = BearingParams::default();
    p.seal.preload = 200.0;
    // At 200 N preload (1.3 MPa) the pulse also takes the lines to the vapour pressure; the
    // cavity model is a first-order splitting per substep, tested on its own below. This test
    // is about the event location of lift-off.
    p.line.cavitation = false;
    let run = |h: f64| {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let mut lifted = false;
        let n = (2e-3 / h).round() as usize;
        let on = (10e-6 / h).round() as usize;
        let mut xs = Vec::new();
        for k in 0..n {
            let i = if k < on {
                bearing_pulse(1e4)
            } else {
                BearingInput::default()
            };
            b.step(&i, h).unwrap();
            lifted |= b.regimes()[0].lift_r || b.regimes()[0].lift_l;
            assert!(b.plug_contact_forces().iter().all(|&c| c >= 0.0));
            xs.push(b.output().displacement[0]);
        }
        (lifted, xs)
    };
    let (l1, a) = run(1e-6);
    let (l2, b) = run(1e-5);
    assert!(l1 && l2, "no lift-off with 200 N preload");
    let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst: f64 = 0.0;
    for k in 0..b.len() {
        worst = worst.max((b[k] - a[10 * k + 9]).abs());
    }
    println!(
        "lift-off: max |x(h=10µs) - x(h=1µs)| / peak = {:.2e}",
        worst / scale
    );
    // Events are located to h_sub/256 (≤ 20 ns); their timing error times the velocity jump
    // accumulates over a few contact cycles: 1e-3 of the peak bounds it.
    assert!(worst < 1e-3 * scale);
}

#[test]
fn saturation_and_anti_windup() {
    let mut p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    p.pid.kp = 1e9;
    p.pid.ki = 1e12;
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    let u_max = 0.5 * p.piezo.transform_ratio * p.piezo.max_voltage;
    let mut saturated = false;
    for k in 0..4000 {
        let i = if k < 2000 {
            bearing_pulse(3e3)
        } else {
            BearingInput::default()
        };
        b.step(&i, 1e-6).unwrap();
        let o = b.output();
        saturated |= b.regimes()[0].sat != 0;
        for v in o.voltage {
            assert!((0.0..=p.piezo.max_voltage).contains(&v));
        }
        assert!(o.control_force[0].abs() <= u_max * (1.0 + 1e-12));
        assert!((o.voltage[0] + o.voltage[1] - p.piezo.max_voltage).abs() < 1e-9);
    }
    assert!(saturated);
}

/// Mass-spring frequencies: with a vanishingly short, wide line the fluid is a massless spring
/// k_h and the axis is a 5-DOF chain; its eigenfrequencies must match the state-space model.
#[test]
fn mass_spring_frequencies() {
    let mut p = BearingParams::default();
    for pipe in [&mut p.line.internal, &mut p.line.external] {
        pipe.length = 1e-4;
        pipe.inner_diameter = 14e-3;
        pipe.outer_diameter = 20e-3;
    }
    p.line.actuator_chamber.length = 1e-4;
    p.line.bearing_chamber.length = 1e-4;
    p.line.segments = 1;
    for d in [
        &mut p.seal.damping,
        &mut p.isolator.damping,
        &mut p.piezo.damping,
    ] {
        *d = 0.0;
    }
    p.fluid.viscosity = 0.0;
    let m = AxisModel::new(&p);
    let kh = m.line.area_b.powi(2) / m.line.total_compliance();
    let (ka, ks, kc, ki) = (
        p.piezo.stiffness,
        p.seal.stiffness,
        p.plug.contact_stiffness,
        p.isolator.stiffness,
    );
    // DOFs x_aL, x_pL, x_b, x_pR, x_aR (x_pR, x_aR positive towards the bearing = −x).
    let mass = [
        p.piezo.mass,
        p.plug.mass,
        p.bearing.mass,
        p.plug.mass,
        p.piezo.mass,
    ];
    let mut k = DMatrix::<f64>::zeros(5, 5);
    for (a, pl, sg) in [(0usize, 1usize, 1.0f64), (4, 3, -1.0)] {
        k[(a, a)] += ka + kh;
        k[(a, pl)] -= kh;
        k[(pl, a)] -= kh;
        k[(pl, pl)] += kh + ks + kc;
        k[(pl, 2)] -= sg * kc;
        k[(2, pl)] -= sg * kc;
        k[(2, 2)] += kc;
    }
    k[(2, 2)] += 2.0 * ki;
    let kn = DMatrix::from_fn(5, 5, |i, j| k[(i, j)] / (mass[i] * mass[j]).sqrt());
    let mut wref: Vec<f64> = kn
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .map(|l| l.sqrt())
        .collect();
    wref.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let (a, _) = m.continuous(Regime::default());
    let mut w: Vec<f64> = a
        .complex_eigenvalues()
        .iter()
        .filter(|e| e.im > 1.0)
        .map(|e| e.im)
        .collect();
    w.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!("reference {wref:?}\nmodel {:?}", &w[..5]);
    for i in 0..5 {
        // Residual fluid mass ρ l A ≈ 1e-5 kg vs the 25 g plug: relative shift ≤ 3e-4.
        assert!(
            (w[i] / wref[i] - 1.0).abs() < 1e-3,
            "{i}: {} vs {}",
            w[i],
            wref[i]
        );
    }
}

#[test]
fn step_cost() {
    let p = BearingParams::default();
    for h in [1e-6, 1e-5] {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        b.step(&bearing_pulse(1.0), h).unwrap();
        let n = 20_000;
        let t = std::time::Instant::now();
        for _ in 0..n {
            b.step(&bearing_pulse(1.0), h).unwrap();
        }
        let us = t.elapsed().as_secs_f64() / n as f64 * 1e6;
        println!(
            "step cost at h = {h:e} s: {us:.2} µs ({} states per axis)",
            b.model().layout.n
        );
        // Generous bound so a loaded shared machine does not fail it; the measured cost is
        // reported in docs/physics.md.
        assert!(us < 200.0);
    }
}

/// A one-off step (an adaptive master's) is covered by H_SUB_MAX substeps and ladder pieces
/// H_SUB_MAX/2^k instead of new matrix exponentials; it must agree with the step's own exact
/// discretisation (what a fresh engine uses on its first step).
#[test]
fn one_off_step_by_ladder_pieces_matches_its_own_discretisation() {
    let p = BearingParams::default();
    let input = BearingInput {
        contact_force: [300.0, -800.0],
        ..Default::default()
    };
    let mut worst: f64 = 0.0;
    for h in [3.7e-6, 1.3e-5, 7.77e-7] {
        let mut a = ActiveAuxiliaryBearing::new(&p).unwrap();
        for _ in 0..20 {
            a.step(&input, 1e-6).unwrap();
        }
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        for axis in 0..2 {
            b.set_axis_state_physical(axis, &a.axis_state_physical(axis).unwrap())
                .unwrap();
        }
        assert_eq!(a.regimes(), b.regimes());
        a.step(&input, h).unwrap(); // one-off: ladder pieces
        b.step(&input, h).unwrap(); // first step: its own Φ(h)
        for axis in 0..2 {
            let (xa, xb) = (a.axis_state(axis).unwrap(), b.axis_state(axis).unwrap());
            let scale = xb.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let err = xa
                .iter()
                .zip(xb)
                .fold(0.0f64, |m, (u, v)| m.max((u - v).abs()));
            worst = worst.max(err / scale);
        }
    }
    println!("ladder pieces vs own discretisation: max relative difference {worst:.2e}");
    // Each piece is exact to the matrix exponential's round-off (~1e-13 after scaling and
    // squaring); ~15 pieces add that up, and the uncovered rest (< 5 µs/2^30 ≈ 5 fs) is a
    // relative 5 fs × (fastest rate ≈ 1e5/s) ≈ 5e-10: 1e-9 bounds both.
    assert!(worst < 1e-9, "{worst:e}");
}

/// Column separation (DVCM): a stack pulled out of its line with 20 kN holds the nodes at the
/// vapour pressure and opens cavities, which collapse again when the pull ends; a load that
/// never reaches the vapour pressure runs bit-identical with and without the model.
#[test]
fn cavities_open_at_vapour_pressure_and_collapse_after_the_pull() {
    let run = |cavitation: bool, pull: f64| {
        let mut p = BearingParams::default();
        p.line.cavitation = cavitation;
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let p0 = b.model().static_pressure();
        let (mut min_p, mut max_v, mut states) = (f64::INFINITY, 0.0f64, Vec::new());
        for k in 0..8000 {
            let input = BearingInput {
                actuator_disturbance: [if k < 2000 { pull } else { 0.0 }, 0.0, 0.0, 0.0],
                ..Default::default()
            };
            b.step(&input, 1e-6).unwrap();
            min_p = min_p.min(b.min_abs_pressure());
            max_v = max_v.max(b.cavity_volume());
            states.push(b.axis_state(0).unwrap().to_vec());
        }
        (min_p / p0, max_v, b.cavity_volume(), states)
    };
    let (min_on, vmax_on, v_end, _) = run(true, -2.0e4);
    let (min_off, _, _, _) = run(false, -2.0e4);
    println!("20 kN pull: min p/p0 {min_on:.3e} with cavities (max {vmax_on:.3e} m³, {v_end:.1e} m³ at 8 ms), {min_off:.3} without");
    // Held at 0 Pa to the round-off of p0 + deviation (p0 = 32 MPa, 1e-9 relative).
    assert!(min_on.abs() < 1e-9, "{min_on:e}");
    assert!(
        min_off < -0.05,
        "the linear model must go below zero: {min_off}"
    );
    // A cavity of at least a cubic millimetre opened, and it closed once the pull ended
    // (6 ms of ringing at ζ ≈ 0.1 recompress the line).
    assert!(vmax_on > 1e-9, "{vmax_on:e}");
    assert_eq!(v_end, 0.0, "the cavity did not collapse");
    // 2 kN never reaches the vapour pressure: the model must not touch the run.
    let (min_small, vmax_small, _, s_on) = run(true, -2.0e3);
    let (_, _, _, s_off) = run(false, -2.0e3);
    assert!(min_small > 0.5 && vmax_small == 0.0);
    assert_eq!(s_on, s_off);
}

/// The cavity model is applied after every substep (first-order splitting): with lift-off and
/// cavitation together (200 N preload, the 10 kN pulse) the bearing displacement converges as
/// the communication step, hence the substep, shrinks.
#[test]
fn cavitation_with_lift_off_converges_with_the_step() {
    let mut p = BearingParams::default();
    p.seal.preload = 200.0;
    let run = |h: f64| {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let n = (2e-3 / h).round() as usize;
        let on = (10e-6 / h).round() as usize;
        let per = (1e-6 / h).round() as usize;
        let (mut xs, mut vmax) = (Vec::new(), 0.0f64);
        for k in 0..n {
            let i = if k < on {
                bearing_pulse(1e4)
            } else {
                BearingInput::default()
            };
            b.step(&i, h).unwrap();
            vmax = vmax.max(b.cavity_volume());
            if (k + 1) % per == 0 {
                xs.push(b.output().displacement[0]);
            }
        }
        (xs, vmax)
    };
    let (x1, v1) = run(1e-6);
    let (x2, _) = run(5e-7);
    let (x4, _) = run(2.5e-7);
    assert!(v1 > 0.0, "no cavity with 200 N preload");
    let scale = x4.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (u, v)| m.max((u - v).abs()))
            / scale
    };
    let (e1, e2) = (diff(&x1, &x4), diff(&x2, &x4));
    println!("cavitation + lift-off: error vs h = 0.25 µs: {e1:.2e} at 1 µs, {e2:.2e} at 0.5 µs");
    // First order: halving the step about halves the error (ratio 1.5–4 allows for the event
    // timing); and 1 µs is within 5 % of the peak.
    assert!(e1 < 0.05, "{e1}");
    assert!(e1 / e2 > 1.5, "{e1} {e2}");
}

/// A master's `t_next - t` at t ≈ 0.5 s is off 10 µs by up to ~1e-11 relative (the round-off
/// of t). Counted exactly, such steps would take a third substep or 30 femtosecond ladder
/// pieces, building 31 extra matrix exponentials and running 10× slower (`scripts/bench.sh`
/// shows it); counted with `aab_stepping::COUNT_TOL` they take the nominal step's substeps: no
/// extra discretisations, and the same response.
#[test]
fn a_masters_round_off_in_the_step_builds_no_extra_discretisations() {
    let p = BearingParams::default();
    let inp = BearingInput {
        contact_force: [300.0, -100.0],
        ..Default::default()
    };
    let h = 1e-5;
    let t0 = 0.5;
    let mut exact = ActiveAuxiliaryBearing::new(&p).unwrap();
    let mut jittered = ActiveAuxiliaryBearing::new(&p).unwrap();
    let (mut off, mut worst) = (0usize, 0.0f64);
    let mut drift = 0.0;
    for k in 0..2000 {
        let hk = (t0 + (k + 1) as f64 * h) - (t0 + k as f64 * h);
        off += usize::from(hk != h);
        worst = worst.max((hk / h - 1.0).abs());
        drift += hk - h;
        exact.step(&inp, h).unwrap();
        jittered.step(&inp, hk).unwrap();
    }
    println!(
        "{off} of 2000 steps off 10 µs, by up to {worst:.2e} relative; net time shift {drift:.2e} s; \
         discretisations built: {} exact, {} jittered",
        exact.discretisations_built(),
        jittered.discretisations_built()
    );
    assert!(
        off > 1000 && worst > 1e-12,
        "the test must exercise the round-off"
    );
    assert_eq!(
        jittered.discretisations_built(),
        exact.discretisations_built()
    );
    let (a, b) = (exact.output(), jittered.output());
    for i in 0..2 {
        // The jittered run drops only the round-off durations (|net shift| ≤ 2000 ulp(0.5 s)
        // ≈ 2e-13 s in a 20 ms run), so its response agrees to well within 1e-9 relative.
        let d = (a.displacement[i] - b.displacement[i]).abs();
        assert!(
            d <= 1e-9 * a.displacement[i].abs(),
            "axis {i}: {:e} vs {:e}",
            a.displacement[i],
            b.displacement[i]
        );
    }
}

/// Linear plant (no lift-off: a preload no load here overcomes; linear fluid): the static
/// stiffness k of the network, and a push that would move the bearing 2 s_h without a stop.
fn linear_plant_with_static_stiffness() -> (BearingParams, f64) {
    let mut p = BearingParams::default();
    p.seal.preload = 1.0e5;
    p.line.cavitation = false;
    let m = AxisModel::new(&p);
    let c = m.line.total_compliance();
    let (aa, ab) = (m.line.area_a, m.line.area_b);
    let kh = ab * ab / (c + aa * aa / p.piezo.stiffness);
    let ks = p.seal.stiffness + kh;
    let kc = p.plug.contact_stiffness;
    let k = 2.0 * ks * kc / (ks + kc) + 2.0 * p.isolator.stiffness;
    (p, k)
}

/// The housing end stop holds a static push beyond the travel where the network alone would
/// not: x = (F + k_h s_h) / (k + k_h) for both signs, against F / k = 2 s_h without it.
#[test]
fn end_stop_holds_a_static_push_beyond_the_travel() {
    let (p, k) = linear_plant_with_static_stiffness();
    let (sh, kh) = (p.end_stop.travel, p.end_stop.stiffness);
    let f = 2.0 * sh * k;
    for sign in [1.0, -1.0] {
        let (b, out) = pulse_run(&p, bearing_pulse(sign * f), 2000, 2000, 1e-3);
        let x = out.last().unwrap().displacement[0];
        let expected = sign * (f + kh * sh) / (k + kh);
        println!(
            "push {:.0} N: x = {x:e} m, stop network {expected:e} m, without the stop {:e} m",
            sign * f,
            sign * f / k
        );
        assert_eq!(b.regimes()[0].stop, sign as i8);
        // Pinned on the stop, the slowest mode decays at ≈ 22 1/s (1.5e-5 left after
        // 0.5 s); after 2 s the transient is ≈ e^-44, and what is left is round-off.
        assert!((x / expected - 1.0).abs() < 1e-9, "{x:e} vs {expected:e}");
        let mut free = p.clone();
        free.end_stop.stiffness = 0.0;
        let (_, out) = pulse_run(&free, bearing_pulse(sign * f), 500, 500, 1e-3);
        let x_free = out.last().unwrap().displacement[0];
        assert!((x_free / (sign * f / k) - 1.0).abs() < 1e-9, "{x_free:e}");
    }
}

/// Without damping, energy (including the stop's strain) is conserved through
/// an impact on the housing; the only loss is the event location: a switch found up to
/// τ = H_SUB_MAX / 2^EVENT_LEVELS late costs at most ½ k_h (v τ)² per crossing.
#[test]
fn end_stop_impacts_conserve_energy_without_damping() {
    let (mut p, _) = linear_plant_with_static_stiffness();
    remove_damping(&mut p);
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    // 30 kN for 20 µs: ≈ 2.6 m/s, an amplitude of ≈ 280 µm against the 200 µm stop.
    for _ in 0..20 {
        b.step(&bearing_pulse(3e4), 1e-6).unwrap();
    }
    let e0 = b.energy();
    let (mut crossings, mut vmax, mut worst) = (0u32, 0.0f64, 0.0f64);
    let mut prev = b.regimes()[0].stop;
    for _ in 0..20_000 {
        b.step(&BearingInput::default(), 1e-6).unwrap();
        let stop = b.regimes()[0].stop;
        crossings += u32::from(stop != prev);
        prev = stop;
        vmax = vmax.max(b.output().velocity[0].abs());
        worst = worst.max((b.energy() - e0).abs());
    }
    let tau = aab_bearing::engine::H_SUB_MAX / (1u64 << aab_bearing::engine::EVENT_LEVELS) as f64;
    let bound = f64::from(crossings) * 0.5 * p.end_stop.stiffness * (vmax * tau).powi(2);
    println!(
        "{crossings} stop crossings, v_max {vmax:.3} m/s: max |E − E0| = {worst:.3e} J of \
         {e0:.3e} J, event bound {bound:.3e} J"
    );
    assert!(crossings >= 2, "the bearing must hit the stop and leave it");
    assert!(worst <= bound + 1e-9 * e0, "{worst:e} > {bound:e}");
}
