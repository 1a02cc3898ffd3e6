//! Every finite h > 0 is a communication step (FMI 3.0 `fmi3DoStep`): the steps importers send
//! besides their regular grid — OMSimulator's float remainder of 5.2e-18 s at the end of a
//! run, 1e-18 s, 1e-12 s, and 10 s at once — advance the state as the model says.
#![allow(clippy::needless_range_loop)]
use aab_bearing::*;

fn input(f: f64) -> BearingInput {
    BearingInput {
        contact_force: [f, -0.4 * f],
        actuator_disturbance: [0.0, 50.0, 0.0, 0.0],
    }
}

/// A bearing in motion: 400 steps of 10 µs under a held push (the PID acting).
fn moving() -> ActiveAuxiliaryBearing {
    let p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    for _ in 0..400 {
        b.step(&input(800.0), 1e-5).unwrap();
    }
    b
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// One step of `h` moves each axis' scaled state ξ by the Taylor series of the exact update,
/// Δξ = h ξ̇ + h²/2 A ξ̇ + R, with ξ̇ = A ξ + B u in the current mode.
/// The remainder is |R| ≤ Σ_{k≥3} (h‖A‖)^(k−1)/k! · h|ξ̇| ≤ (h‖A‖)² h|ξ̇|∞ for h‖A‖ ≤ 1. The
/// update ξ_i ← Σ_j Φ_ij ξ_j + Σ_j Γ_ij u_j adds n + 4 ≤ 64 terms, each rounding at most
/// ε (|ξ_i| + h Σ_j |A_ij ξ_j| + h Σ_j |B_ij u_j|) for Φ ≈ I, Γ ≈ h B; 64 ε times that bounds
/// the round-off of component i. Returns how many components moved by more than 10× their
/// bound, i.e. where an advanced state is told from a held one.
fn step_follows_the_derivative(b: &mut ActiveAuxiliaryBearing, u: &BearingInput, h: f64) -> usize {
    let x0 = [
        b.axis_state(0).unwrap().to_vec(),
        b.axis_state(1).unwrap().to_vec(),
    ];
    let modes = b.regimes();
    b.step(u, h).unwrap();
    assert_eq!(
        b.regimes(),
        modes,
        "no mode switch inside a step this short"
    );
    let mut resolved = 0;
    for axis in 0..2 {
        let (a, bm) = b.model().continuous(modes[axis]);
        let n = x0[axis].len();
        let uv = [
            u.contact_force[axis],
            u.actuator_disturbance[2 * axis],
            u.actuator_disturbance[2 * axis + 1],
            1.0,
        ];
        let x = &x0[axis];
        let xd: Vec<f64> = (0..n)
            .map(|i| {
                (0..n).map(|j| a[(i, j)] * x[j]).sum::<f64>()
                    + (0..4).map(|j| bm[(i, j)] * uv[j]).sum::<f64>()
            })
            .collect();
        let axd: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| a[(i, j)] * xd[j]).sum::<f64>())
            .collect();
        let norm_a = (0..n)
            .map(|i| (0..n).map(|j| a[(i, j)].abs()).sum::<f64>())
            .fold(0.0, f64::max);
        assert!(h * norm_a <= 1.0);
        let rate = inf_norm(&xd);
        let series = (h * norm_a).powi(2) * h * rate;
        let x1 = b.axis_state(axis).unwrap();
        let mut worst: f64 = 0.0;
        for i in 0..n {
            let mag = x[i].abs()
                + h * (0..n).map(|j| (a[(i, j)] * x[j]).abs()).sum::<f64>()
                + h * (0..4).map(|j| (bm[(i, j)] * uv[j]).abs()).sum::<f64>();
            let roundoff = 64.0 * f64::EPSILON * mag;
            let tol = series + roundoff;
            let expected = h * xd[i] + 0.5 * h * h * axd[i];
            let err = (x1[i] - x[i] - expected).abs();
            worst = worst.max(err / tol);
            assert!(
                err <= tol,
                "h = {h:e}, axis {axis}, state {i}: Δξ = {:e}, expected {expected:e} (tol {tol:e})",
                x1[i] - x[i]
            );
            resolved += usize::from(expected.abs() > 10.0 * tol);
        }
        println!(
            "h = {h:e}, axis {axis}: h|ξ̇|∞ = {:.2e}, worst error / tolerance {worst:.2e}",
            h * rate
        );
    }
    println!("h = {h:e}: {resolved} components resolved");
    resolved
}

#[test]
fn a_step_of_1e_18_s_advances_the_state_by_its_derivative() {
    let mut b = moving();
    // Motion of 1e-18 s is resolved in a double only where a component is small against its
    // own rate (velocities, flows); at least one such component must show it.
    assert!(step_follows_the_derivative(&mut b, &input(800.0), 1e-18) > 0);
}

#[test]
fn a_step_of_1e_12_s_advances_the_state_by_its_derivative() {
    let mut b = moving();
    assert!(step_follows_the_derivative(&mut b, &input(800.0), 1e-12) > 0);
}

/// OMSimulator's last step of a 0.01 s run on a 10 µs grid: the float remainder 5.2e-18 s of
/// its time grid, after 1000 regular steps.
#[test]
fn the_float_remainder_at_the_end_of_a_grid_is_a_step() {
    let mut b = moving();
    for _ in 0..600 {
        b.step(&input(800.0), 1e-5).unwrap();
    }
    assert!(step_follows_the_derivative(&mut b, &input(800.0), 5.2e-18) > 0);
}

/// 10 s in one step against the same 10 s in 1000 steps of 10 ms with the same held input:
/// both cover it on the 5 µs grid where a mode could change and in long exact substeps where
/// none can (`aab_bearing::quiet`), in different pieces, so they agree to the round-off of
/// the pieces: each is exact to ~cond(V) ε (cond(V) ≤ 1e3 here, `tests/modal.rs`) of the
/// state, and the 10 ms run takes at most 2·10⁶ of them, which a stable system does not
/// accumulate beyond ~1e-9 of the state's size.
#[test]
fn a_step_of_10_s_equals_the_same_interval_in_ordinary_steps() {
    let mut one = moving();
    let mut many = one.clone();
    let u = input(-300.0);
    one.step(&u, 10.0).unwrap();
    for _ in 0..1000 {
        many.step(&u, 0.01).unwrap();
    }
    for axis in 0..2 {
        let (a, b) = (
            one.axis_state(axis).unwrap(),
            many.axis_state(axis).unwrap(),
        );
        let scale = inf_norm(a).max(inf_norm(b));
        let d = a
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        assert!(d <= 1e-9 * scale, "axis {axis}: {d:e} of {scale:e}");
    }
    // The step prediction depends on the steps taken (it is for the last step when that
    // repeated the one before: none after one step, 10 ms after a thousand); the rest of
    // the outputs is the state's.
    let motion = |o: BearingOutput| BearingOutput {
        step_prediction_horizon: 0.0,
        predicted_displacement: [0.0; 2],
        predicted_velocity: [0.0; 2],
        step_compliance: [0.0; 2],
        step_velocity_compliance: [0.0; 2],
        ..o
    };
    let (mo, mm) = (motion(one.output()), motion(many.output()));
    let close = |a: &[f64], b: &[f64]| {
        let scale = inf_norm(a).max(inf_norm(b)).max(f64::MIN_POSITIVE);
        a.iter().zip(b).all(|(p, q)| (p - q).abs() <= 1e-9 * scale)
    };
    assert!(close(&mo.displacement, &mm.displacement), "{mo:?} {mm:?}");
    // The velocity (at rest, itself of the state's round-off) is a state component, compared
    // above at the state's scale.
    assert!(close(&mo.actuator_displacement, &mm.actuator_displacement));
    assert!(close(&mo.voltage, &mm.voltage));
    assert!(close(&mo.control_force, &mm.control_force));
    assert_eq!(one.output().step_prediction_horizon, 0.0);
    assert_eq!(many.output().step_prediction_horizon, 0.01);
    // Settled under the held push: not a trivially equal rest state.
    assert!(one.output().displacement[0] != moving().output().displacement[0]);
}

/// Alternating tiny (1e-18 and 5.2e-18 s) and regular steps (10 µs, then a fixed-step
/// master's 1 µs, which gets discretisations of its own) against the regular steps alone,
/// through lift-off and re-contact. The tiny steps add at most T = 6000 × 5.2e-18 s of time and
/// are advanced exactly, so the runs differ by the motion over T, ≤ T · max|v|, plus the
/// round-off of 6000 extra updates, ≤ 6000 · 64 ε of the excursion (bound of
/// `step_follows_the_derivative`, propagated by a stable system). The tiny steps are not taken
/// for the master's typical step, so the regular steps keep their path and their matrices.
#[test]
fn alternating_tiny_and_regular_steps_match_regular_stepping() {
    let mut p = BearingParams::default();
    // A low preload lets a 10 kN pulse lift the plugs off (as in the lift-off event test).
    p.seal.preload = 200.0;
    let mut ordinary = ActiveAuxiliaryBearing::new(&p).unwrap();
    let mut mixed = ActiveAuxiliaryBearing::new(&p).unwrap();
    let tiny = [1e-18, 5.2e-18];
    let (mut lifted, mut vmax) = (false, 0.0f64);
    for k in 0..6000 {
        let h = if k < 3000 { 1e-5 } else { 1e-6 };
        let u = input(if (500..505).contains(&k) { 1e4 } else { 30.0 });
        ordinary.step(&u, h).unwrap();
        mixed.step(&u, h).unwrap();
        mixed.step(&u, tiny[k % 2]).unwrap();
        lifted |= ordinary.regimes().iter().any(|m| m.lift_l || m.lift_r);
        let o = ordinary.output();
        vmax = o.velocity.iter().fold(vmax, |m, v| m.max(v.abs()));
    }
    assert!(lifted, "the run must pass through lift-off");
    let (a, b) = (ordinary.output(), mixed.output());
    let scale = a
        .displacement
        .iter()
        .chain(&a.actuator_displacement)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst: f64 = 0.0;
    for (x, y) in a
        .displacement
        .iter()
        .chain(&a.actuator_displacement)
        .zip(b.displacement.iter().chain(&b.actuator_displacement))
    {
        worst = worst.max((x - y).abs());
    }
    let tol = 6000.0 * 5.2e-18 * vmax + 6000.0 * 64.0 * f64::EPSILON * scale;
    println!(
        "worst difference {worst:.2e} m of {scale:.2e} m (tolerance {tol:.2e}); \
         discretisations {} ordinary, {} mixed",
        ordinary.discretisations_built(),
        mixed.discretisations_built()
    );
    assert!(worst <= tol, "{worst:e} vs {tol:e}");
    // The regular steps' matrices survive the tiny steps' own in the cache.
    assert!(mixed.discretisations_built() > ordinary.discretisations_built());
}

#[test]
fn only_non_positive_and_non_finite_steps_are_refused() {
    let mut b = moving();
    let before = b.output();
    for h in [0.0, -1e-5, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(b.step(&input(1.0), h).is_err(), "h = {h}");
    }
    assert_eq!(b.output(), before);
    for h in [f64::MIN_POSITIVE, 5e-324, 1e-300] {
        b.step(&input(1.0), h).unwrap();
    }
}
