//! Every finite h > 0 is a communication step (FMI 3.0 `fmi3DoStep`): the steps importers send
//! besides their regular grid — OMSimulator's float remainder of 5.2e-18 s at the end of a
//! run, 1e-18 s, 1e-12 s, and 10 s at once — advance the rotor as the model says.

use aab_rotor::{RotorAmb, RotorError, RotorInput, RotorOutput, RotorParams};

/// A rotor falling after the AMB failure at 1 ms, `n` steps of 10 µs into the run; returns
/// it with the master's time.
fn falling(n: usize) -> (RotorAmb, f64) {
    let p = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let mut t = 0.0;
    for _ in 0..n {
        r.step(&RotorInput::default(), t, 1e-5).unwrap();
        t += 1e-5;
    }
    (r, t)
}

/// One step of `h` from the master's time `t` moves the auxiliary-bearing nodes by
/// Δd = v dt + O(dt² a), dt the representable (t + h) − t that the master's clock moves by,
/// a ≤ 1e4 m/s² (the impact deceleration). The outputs are sums over the modal coordinates,
/// each rounding at ε of the displacement: 1e-13 |d| bounds their round-off. Returns how many
/// of the 4 components moved by more than 10× that bound (an advanced state, not a held one).
fn step_follows_the_velocity(r: &mut RotorAmb, t: f64, h: f64) -> usize {
    let before: RotorOutput = r.output();
    r.step(&RotorInput::default(), t, h).unwrap();
    assert_eq!(r.time(), t + h, "the rotor's clock is the master's");
    let dt = (t + h) - t;
    let after = r.output();
    let mut resolved = 0;
    for b in 0..2 {
        for j in 0..2 {
            let d0 = before.rotor_displacement[b][j];
            let v0 = before.rotor_velocity[b][j];
            let moved = after.rotor_displacement[b][j] - d0;
            let expected = v0 * dt;
            let tol = 1e-13 * d0.abs() + 1e4 * dt * dt;
            assert!(
                (moved - expected).abs() <= tol,
                "h = {h:e}, bearing {b}, axis {j}: moved {moved:e}, expected {expected:e} (tol {tol:e})"
            );
            resolved += usize::from(expected.abs() > 10.0 * tol);
        }
    }
    println!("h = {h:e} at t = {t}: dt = {dt:e}, {resolved} of 4 components resolved");
    resolved
}

#[test]
fn a_step_of_1e_18_s_at_the_start_advances_the_clock_and_the_state() {
    let (mut r, t) = falling(0);
    // Motion of 1e-18 s (≤ 1e-21 m) is below a double's resolution of a displacement: the
    // check is that nothing jumps.
    step_follows_the_velocity(&mut r, t, 1e-18);
    // And the next regular step runs as without it.
    r.step(&RotorInput::default(), t + 1e-18, 1e-5).unwrap();
}

#[test]
fn a_step_of_1e_12_s_advances_the_state_by_its_velocity() {
    let (mut r, t) = falling(300);
    assert!(step_follows_the_velocity(&mut r, t, 1e-12) > 0);
}

/// OMSimulator's last step of a run on a 10 µs grid: the float remainder 5.2e-18 s; at
/// t ≈ 3 ms it is 3 ulps of the clock, advanced over exactly those.
#[test]
fn the_float_remainder_at_the_end_of_a_grid_is_a_step() {
    let (mut r, t) = falling(300);
    step_follows_the_velocity(&mut r, t, 5.2e-18);
}

/// 10 s in one step of a levitated rotor against the same 10 s in 1000 steps of 10 ms: the
/// long step is cut into chunks of 1 s, each covered by base substeps of solver.maxStep
/// (1e-4 s here, to keep the test short), so both runs take the same 10⁵ substeps. Only the
/// substep boundaries are computed from a different origin (chunk vs step start): each is off
/// by at most ulp(10 s) = 1.8e-15 s, not accumulating, which shifts the unbalance force's
/// phase by ≤ Ω · 1.8e-15 s ≈ 1e-12 rad (Ω = 500 rad/s). Bound: 1e-12 of the largest state
/// (the forced orbit); events (none here) and the bearing (at rest) add nothing. Quiet
/// substeps off: they cover both runs in other pieces (tests/quiet_substeps.rs).
#[test]
fn a_step_of_10_s_equals_the_same_interval_in_ordinary_steps() {
    let p = RotorParams {
        solver_max_step: 1e-4,
        ..Default::default()
    };
    let u = RotorInput::default();
    let mut one = RotorAmb::new(&p).unwrap();
    let mut many = RotorAmb::new(&p).unwrap();
    one.set_quiet_steps(false);
    many.set_quiet_steps(false);
    one.step(&u, 0.0, 10.0).unwrap();
    for i in 0..1000 {
        many.step(&u, i as f64 * 0.01, 0.01).unwrap();
    }
    let (a, b) = (one.linear_state(), many.linear_state());
    let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    println!(
        "10 s at once vs 1000 × 10 ms: {:.2e} of the largest state",
        worst / scale
    );
    assert!(worst <= 1e-12 * scale, "{worst:e} of {scale:e}");
    assert_eq!(one.time(), 10.0);
    // The unbalance orbit is running: not a rest state.
    assert!(one.output().rotor_velocity[0][0] != 0.0);
}

/// Alternating tiny (1e-18 and 5.2e-18 s) and regular (10 µs) steps through the drop and the
/// first impacts, against the regular steps alone. The tiny steps add T ≤ 1200 × 5.2e-18 s of
/// time, advanced exactly; a tiny step in contact re-solves the contact force (Newton to
/// 1e-9 of the force), which perturbs the following impact by at most that relative amount.
/// Bounds: 1e-6 relative on the velocity, 1e-12 m on the position (1e-9 of the 0.5 mm
/// excursion, plus the motion over T). The tiny steps are not taken for the master's typical
/// step: the ladders are the regular run's.
#[test]
fn alternating_tiny_and_regular_steps_match_regular_stepping() {
    let p = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let u = RotorInput::default();
    let mut ordinary = RotorAmb::new(&p).unwrap();
    let mut mixed = RotorAmb::new(&p).unwrap();
    let (mut t, mut tm) = (0.0, 0.0);
    let tiny = [1e-18, 5.2e-18];
    let mut contact = false;
    for k in 0..1200 {
        ordinary.step(&u, t, 1e-5).unwrap();
        t += 1e-5;
        mixed.step(&u, tm, 1e-5).unwrap();
        tm += 1e-5;
        mixed.step(&u, tm, tiny[k % 2]).unwrap();
        tm += tiny[k % 2];
        contact |= ordinary.output().normal_force.iter().any(|&f| f > 0.0);
    }
    assert!(contact, "the run must reach the auxiliary bearing");
    let (a, b) = (ordinary.output(), mixed.output());
    let dv = (a.rotor_velocity[0][1] - b.rotor_velocity[0][1]).abs() / a.rotor_velocity[0][1].abs();
    let dx = (a.rotor_displacement[0][1] - b.rotor_displacement[0][1]).abs();
    println!(
        "tiny/regular vs regular: velocity {dv:.2e} (relative), position {dx:.2e} m; {:?} vs {:?}",
        mixed.stats(),
        ordinary.stats()
    );
    assert!(dv < 1e-6 && dx < 1e-12, "{dv} {dx}");
    assert_eq!(mixed.stats().ladders_built, ordinary.stats().ladders_built);
}

#[test]
fn only_non_positive_and_non_finite_steps_are_refused() {
    let (mut r, t) = falling(10);
    let before = r.output();
    for h in [0.0, -1e-5, -0.0] {
        assert!(
            matches!(
                r.step(&RotorInput::default(), t, h),
                Err(RotorError::InvalidStep { .. })
            ),
            "h = {h}"
        );
    }
    for h in [f64::NAN, f64::INFINITY] {
        assert!(r.step(&RotorInput::default(), t, h).is_err());
    }
    assert_eq!(r.output(), before);
    for h in [5e-324, 1e-300, 1e-200] {
        r.step(&RotorInput::default(), t, h).unwrap();
    }
}
