//! Quiet substeps (long exact substeps out of contact, `crates/rotor/src/quiet.rs`): the same
//! motion as today's short substeps, or the exact one those converge to, and no contact found
//! later than today.

use aab_rotor::{RotorAmb, RotorInput, RotorParams};

/// `steps` steps of `h` from the initial state, quiet substeps on or off, the inputs from
/// `input(t)`; with the index of the first step that saw a contact force.
fn run(
    p: &RotorParams,
    quiet: bool,
    steps: usize,
    h: f64,
    input: &dyn Fn(f64) -> RotorInput,
) -> (RotorAmb, Option<usize>) {
    let mut r = RotorAmb::new(p).unwrap();
    r.set_quiet_steps(quiet);
    let mut onset = None;
    let mut t = 0.0;
    for k in 0..steps {
        r.step(&input(t), t, h).unwrap();
        t += h;
        if onset.is_none() && r.output().peak_normal_force.iter().any(|f| *f > 0.0) {
            onset = Some(k);
        }
    }
    (r, onset)
}

/// Largest difference of the rotor displacement at the bearing nodes and the AMBs [m].
fn displacement_difference(a: &RotorAmb, b: &RotorAmb) -> f64 {
    let (oa, ob) = (a.output(), b.output());
    let mut d: f64 = 0.0;
    for k in 0..2 {
        for j in 0..2 {
            d = d.max((oa.rotor_displacement[k][j] - ob.rotor_displacement[k][j]).abs());
            d = d.max((oa.amb_displacement[k][j] - ob.amb_displacement[k][j]).abs());
        }
    }
    d
}

fn no_bearing_motion(_t: f64) -> RotorInput {
    RotorInput::default()
}

/// Without unbalance today's substep is exact too (constant loads), so after a shock that
/// sets the levitated rotor moving (1 g for 2 ms, gravity and AMB control acting) long quiet
/// substeps give today's motion, to the accuracy of the steady solution they start from: it
/// is solved from the closed loop, whose slowest pole (the integrators', ≈ 0.008 1/s) and
/// fastest (≈ 1e5 1/s) make its condition number ~1e8 even balanced, so ~1e-8 of the static
/// sag (≈ 2e-7 m) at most; today's own round-off over 20,000 substeps is far below.
#[test]
fn a_long_quiet_step_is_todays_short_steps_without_unbalance() {
    let p = RotorParams {
        unbalance: 0.0,
        shock_acceleration: aab_rotor::G0,
        shock_start: 0.001,
        shock_duration: 0.002,
        ..Default::default()
    };
    let (a, _) = run(&p, true, 20, 0.01, &no_bearing_motion);
    let (b, _) = run(&p, false, 20, 0.01, &no_bearing_motion);
    assert!(a.stats().quiet_substeps > 0 && a.stats().substeps < 1000);
    assert_eq!(b.stats().quiet_substeps, 0);
    let sag = b.output().rotor_displacement[0][1].abs();
    assert!(sag > 1e-7, "{sag:e} m");
    let d = displacement_difference(&a, &b);
    assert!(d <= 1e-8 * sag, "{d:e} m of {sag:e} m");
}

/// With the unbalance, today's substep interpolates the rotating force linearly (first-order
/// hold) over each substep, which passes its harmonic at sinc²(Ω dt/2) ≈ 1 - (Ω dt)²/12 of
/// its amplitude: second order in the substep. The quiet substep carries the unbalance as a
/// harmonic state (exact), so today's motion converges to it as dt²: the difference falls by
/// 4 per halving (to 1 %, the next term being (Ω dt)⁴ relative). Its size: the (Ω dt)²/12 of
/// the unbalance orbit (≤ 1e-6 m at the bearings and AMBs) in the steady state, plus the
/// transient the initial state (on the exact orbit, not today's) starts, at most as large.
#[test]
fn todays_short_steps_converge_to_the_quiet_step_with_unbalance() {
    let p0 = RotorParams::default();
    let (exact, _) = run(&p0, true, 2, 0.1, &no_bearing_motion);
    assert!(exact.stats().quiet_substeps > 0 && exact.stats().substeps < 100);
    let mut errs = vec![];
    for dt in [1e-5, 5e-6, 2.5e-6] {
        let p = RotorParams {
            solver_max_step: dt,
            ..Default::default()
        };
        let (short, _) = run(&p, false, 2, 0.1, &no_bearing_motion);
        let e = displacement_difference(&exact, &short);
        let bound = 2.0 * (p0.speed * dt).powi(2) / 12.0 * 1e-6;
        assert!(e <= bound, "dt {dt:e}: {e:e} m > {bound:e} m");
        errs.push(e);
    }
    for w in errs.windows(2) {
        let ratio = w[0] / w[1];
        assert!((ratio - 4.0).abs() <= 0.04, "ratio {ratio}");
    }
}

/// Bearing A moves towards the levitated rotor at 5 mm/s (its displacement extrapolated with
/// its velocity within a step): quiet substeps cover the approach, and the contact starts in
/// the same step, at the same substep (the same number of contact substeps and onset
/// refinements over the whole run), as today.
#[test]
fn a_slow_drift_into_contact_is_found_when_today_finds_it() {
    let drift = |t: f64| {
        let mut i = RotorInput::default();
        i.aux[0].displacement = [0.0, 5e-3 * t];
        i.aux[0].velocity = [0.0, 5e-3];
        i
    };
    let p = RotorParams::default();
    let (a, onset_a) = run(&p, true, 150, 1e-3, &drift);
    let (b, onset_b) = run(&p, false, 150, 1e-3, &drift);
    assert!(a.stats().quiet_substeps > 100);
    assert!(onset_b.is_some());
    assert_eq!(onset_a, onset_b);
    assert_eq!(a.stats().contact_substeps, b.stats().contact_substeps);
    assert_eq!(a.stats().rejected, b.stats().rejected);
    // The unbalance's interpolation error (1e-12 m) carried through 50 ms of contact.
    let d = displacement_difference(&a, &b);
    assert!(d <= 1e-8 * p.clearance, "{d:e} m");
}

/// A drop from the levitated centre: quiet substeps up to the AMB failure (never across it),
/// then today's path; the rotor meets the bearings at the same substep as today.
#[test]
fn a_drop_from_the_centre_is_found_when_today_finds_it() {
    let p = RotorParams {
        amb_failure_time: 0.0503,
        ..Default::default()
    };
    let (a, onset_a) = run(&p, true, 80, 1e-3, &no_bearing_motion);
    let (b, onset_b) = run(&p, false, 80, 1e-3, &no_bearing_motion);
    assert!(a.stats().quiet_substeps > 100);
    assert!(onset_b.is_some());
    assert_eq!(onset_a, onset_b);
    assert_eq!(a.stats().contact_substeps, b.stats().contact_substeps);
    assert_eq!(a.stats().rejected, b.stats().rejected);
    let d = displacement_difference(&a, &b);
    assert!(d <= 1e-6 * p.clearance, "{d:e} m");
}

/// An invariant: levitated at rest, the rotor stays on its steady unbalance orbit (the
/// initial state, solved separately), so 100 s in one step, bounded in work, end where a
/// chain of 0.37 s steps ends and at the orbit's radius about the static sag: the mid-span
/// displacement at 100 s and half a spin later are a diameter apart.
#[test]
fn one_hundred_seconds_at_rest_keep_the_steady_orbit() {
    let p = RotorParams::default();
    let input = RotorInput::default();
    let half = std::f64::consts::PI / p.speed;
    let diameter = |r: &mut RotorAmb, t: f64| {
        let a = r.output().midspan_displacement;
        r.step(&input, t, half).unwrap();
        let b = r.output().midspan_displacement;
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    let mut start = RotorAmb::new(&p).unwrap();
    let d0 = diameter(&mut start, 0.0);
    let mut one = RotorAmb::new(&p).unwrap();
    one.step(&input, 0.0, 100.0).unwrap();
    assert!(one.stats().substeps <= 100 * 20, "{:?}", one.stats());
    let mut chain = RotorAmb::new(&p).unwrap();
    let mut t = 0.0;
    while t < 100.0 - 1e-9 {
        let h = 0.37f64.min(100.0 - t);
        chain.step(&input, t, h).unwrap();
        t += h;
    }
    // Both on the orbit to its solve's accuracy (see above), the orbit ≈ 1e-6 m.
    let d = displacement_difference(&one, &chain);
    assert!(d <= 1e-14, "{d:e} m");
    let d1 = diameter(&mut one, 100.0);
    assert!((d1 - d0).abs() <= 1e-8 * d0, "{d1:e} against {d0:e}");
}
