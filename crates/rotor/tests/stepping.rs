//! Integrator tests: convergence over communication steps 1 µs .. 1 ms, contact-onset location,
#![allow(clippy::needless_range_loop)]
//! misuse (non-finite input, bad steps, bad parameters), base-motion shock.

use aab_rotor::{RotorAmb, RotorError, RotorInput, RotorOutput, RotorParams, PARAMETERS};

fn run(p: &RotorParams, h: f64, t_end: f64) -> (RotorOutput, f64) {
    let mut r = RotorAmb::new(p).unwrap();
    let inp = RotorInput::default();
    let n = (t_end / h).round() as usize;
    let mut peak: f64 = 0.0;
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
        let o = r.output();
        peak = peak.max(o.peak_normal_force[0]).max(o.peak_normal_force[1]);
    }
    (r.output(), peak)
}

/// A rotor drop (AMBs fail at 1 ms, first impact at ≈ 11 ms, rebound by 12 ms) gives the same
/// rebound for every communication step from 1 µs to 1 ms, and converges with the contact
/// substep towards a fine reference.
#[test]
fn drop_converges_for_all_communication_steps() {
    let base = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let t_end = 0.012;
    let reference = RotorParams {
        solver_contact_step: 0.0625e-6,
        solver_max_step: 2e-6,
        ..base.clone()
    };
    let (oref, pref) = run(&reference, 2e-6, t_end);
    let vref = oref.rotor_velocity[0][1];
    println!("reference: rebound velocity {vref:.6e} m/s, peak normal force {pref:.3} N");
    assert!(vref > 0.02, "the rotor must be rebounding at 12 ms");
    assert!(pref > 1000.0, "a 0.5 mm drop hits with > 1 kN");
    // Steps that divide t_end exactly, including ones that are no multiple of the 10 µs base substep.
    for h in [1e-6, 3e-6, 10e-6, 30e-6, 100e-6, 1e-3] {
        let (o, peak) = run(&base, h, t_end);
        let ev = (o.rotor_velocity[0][1] - vref).abs() / vref;
        let ex = (o.rotor_displacement[0][1] - oref.rotor_displacement[0][1]).abs();
        let ep = (peak - pref).abs() / pref;
        println!("h = {h:e}: rebound velocity error {ev:.2e}, position error {ex:.2e} m, peak force error {ep:.2e}");
        // Measured errors are ≤ 3e-4 (second order in the 1 µs contact substep, see
        // docs/rotor.md); the bounds leave a factor of > 3.
        assert!(ev < 1e-3, "h = {h}: velocity error {ev}");
        // Position error: a few 1e-9 m against a 5e-4 m excursion.
        assert!(ex < 1e-8, "h = {h}: position error {ex}");
        assert!(ep < 1e-3, "h = {h}: peak force error {ep}");
    }
    // Second-order convergence in the contact substep: halving it cuts the error by > 3.
    let e = |cs: f64| {
        let p = RotorParams {
            solver_contact_step: cs,
            ..base.clone()
        };
        let (o, _) = run(&p, 10e-6, t_end);
        (o.rotor_velocity[0][1] - vref).abs()
    };
    let (e4, e2) = (e(4e-6), e(2e-6));
    println!("contact substep 4 µs: {e4:.3e} m/s, 2 µs: {e2:.3e} m/s");
    assert!(e4 > 3.0 * e2, "not second order: {e4} vs {e2}");
}

/// Without contact the linear part is exact, so the result does not depend on how the time is
/// cut into communication steps (only round-off).
#[test]
fn levitated_step_independent() {
    let p = RotorParams::default();
    let (a, _) = run(&p, 10e-6, 0.01);
    let (b, _) = run(&p, 1e-3, 0.01);
    let (c, _) = run(&p, 1e-6, 0.01);
    for (x, y) in [(a, b), (a, c)] {
        for k in 0..2 {
            for j in 0..2 {
                // Unbalance response ≈ 1 µm; the first-order hold of the rotating unbalance force
                // (Ω dt = 5e-3 at 10 µs) and the round-off of 10⁴ products with Φ leave a
                // measured 4e-11 m (4e-5 relative); bound 1e-10 m.
                let d = (x.rotor_displacement[k][j] - y.rotor_displacement[k][j]).abs();
                println!("difference {d:.3e} m");
                assert!(d < 1e-10, "{d}");
            }
        }
        assert_eq!(x.normal_force, [0.0, 0.0]);
    }
}

/// Contact onset is located inside a step: with a 1 ms step the first contact force appears in
/// the step that contains the impact, and its peak matches the 10 µs run.
#[test]
fn contact_onset_located_inside_step() {
    let p = RotorParams {
        amb_failure_time: 0.0,
        speed: 0.0,
        unbalance: 0.0,
        ..Default::default()
    };
    let inp = RotorInput::default();
    let first_contact = |h: f64| -> (f64, f64) {
        let mut r = RotorAmb::new(&p).unwrap();
        for i in 0..(0.05 / h) as usize {
            r.step(&inp, i as f64 * h, h).unwrap();
            let o = r.output();
            if o.peak_normal_force[0] > 0.0 {
                return ((i + 1) as f64 * h, o.peak_normal_force[0]);
            }
        }
        (f64::NAN, 0.0)
    };
    let (t1, p1) = first_contact(1e-6);
    let (t2, _) = first_contact(1e-3);
    println!("first contact by t = {t1} s (h = 1 µs) and in the step ending {t2} s (h = 1 ms), peak {p1} N");
    // Free fall over the 0.5 mm clearance (plus the levitated sag): ≈ 10 ms.
    assert!(t1 > 0.009 && t1 < 0.0105, "{t1}");
    assert!(
        t2 >= t1 && t2 - 1e-3 < t1,
        "onset must fall inside the 1 ms step: {t2} vs {t1}"
    );
}

/// Misuse: non-finite inputs and times, bad steps and parameters give errors, never panics,
/// and a failed step leaves the state untouched.
#[test]
fn misuse_is_rejected() {
    let p = RotorParams::default();
    let mut r = RotorAmb::new(&p).unwrap();
    let good = RotorInput::default();
    r.step(&good, 0.0, 1e-5).unwrap();
    let before = r.output();
    let mut bad = good;
    bad.aux[1].velocity[0] = f64::NAN;
    assert_eq!(
        r.step(&bad, 1e-5, 1e-5),
        Err(RotorError::NonFinite { what: "input" })
    );
    bad = good;
    bad.aux[0].displacement[1] = f64::INFINITY;
    assert!(r.step(&bad, 1e-5, 1e-5).is_err());
    assert_eq!(
        r.step(&good, f64::NAN, 1e-5),
        Err(RotorError::NonFinite { what: "t" })
    );
    assert!(r.step(&good, 1e-5, f64::NAN).is_err());
    assert!(matches!(
        r.step(&good, 1e-5, 0.0),
        Err(RotorError::InvalidStep { .. })
    ));
    assert!(matches!(
        r.step(&good, 1e-5, -1e-5),
        Err(RotorError::InvalidStep { .. })
    ));
    assert_eq!(r.output(), before);
    // A huge bearing displacement is finite input: the rotor is violently pushed. Either the
    // step succeeds with finite outputs or it fails and leaves the state as it was.
    bad = good;
    bad.aux[0].displacement = [3e-3, -2e-3];
    let before = r.output();
    match r.step(&bad, 1e-5, 1e-5) {
        Ok(()) => {
            let o = r.output();
            assert!(o.contact_force[0].iter().all(|f| f.is_finite()), "{o:?}");
            assert!(
                o.peak_normal_force[0] > 0.0,
                "a 3 mm push must reach contact: {o:?}"
            );
        }
        Err(_) => assert_eq!(r.output(), before),
    }
    // Every parameter out of bounds or non-finite is rejected by name.
    for spec in PARAMETERS {
        for v in [
            f64::NAN,
            spec.min - 1.0 - spec.min.abs(),
            spec.max + 1.0 + spec.max.abs(),
        ] {
            let mut q = RotorParams::default();
            q.set(spec.name, v).unwrap();
            match q.validate() {
                Err(RotorError::InvalidParameter { name, .. }) => assert_eq!(name, spec.name),
                other => panic!("{} = {v}: {other:?}", spec.name),
            }
            assert!(RotorAmb::new(&q).is_err());
        }
        let q = RotorParams::default();
        assert_eq!(q.get(spec.name), Some(spec.default), "{}", spec.name);
    }
    assert!(RotorParams::default().set("nope", 1.0).is_err());
    // Auxiliary clearance must be below the AMB clearance.
    let q = RotorParams {
        amb_clearance: 0.45e-3,
        clearance: 0.5e-3,
        ..Default::default()
    };
    assert!(q.validate().is_err());
}

/// A base-motion shock of 20 g along -y lifts the rotor (housing frame: inertial load m a along
/// +y): with the AMBs acting they hold most of it and the rotor just reaches the top of the
/// bearings; with the AMBs off it is thrown against the top with forces of the order m·19 g.
#[test]
fn shock_throws_rotor_into_contact() {
    for failed in [false, true] {
        let p = RotorParams {
            shock_acceleration: 20.0 * aab_rotor::G0,
            shock_start: 1e-3,
            shock_duration: 20e-3,
            amb_failure_time: if failed { 0.0 } else { 1e9 },
            ..Default::default()
        };
        let mut r = RotorAmb::new(&p).unwrap();
        let inp = RotorInput::default();
        let h = 10e-6;
        let mut peak = [0.0f64; 2];
        let mut ymax = f64::MIN;
        for i in 0..2500 {
            r.step(&inp, i as f64 * h, h).unwrap();
            let o = r.output();
            for b in 0..2 {
                peak[b] = peak[b].max(o.peak_normal_force[b]);
                if o.normal_force[b] > 0.0 && (110..2100).contains(&i) {
                    // During the shock: contact on the upper side of the bearing.
                    assert!(o.rotor_displacement[b][1] > 0.0);
                    assert!(o.contact_force[b][1] > 0.0, "rotor pushes the bearing up");
                }
            }
            ymax = ymax.max(o.rotor_displacement[0][1]);
        }
        let w = r.model().mass * 19.0 * aab_rotor::G0;
        println!("AMB failed {failed}: peak normal forces {peak:?} N, net load {w:.0} N, max y {ymax:e} m");
        assert!(ymax > p.clearance);
        assert!(peak[0] > 0.0 && peak[1] > 0.0);
        if failed {
            // Impact after a 1 mm flight under 19 g: far above the quasi-static m·19g/2.
            assert!(peak[0] > 0.5 * w && peak[1] > 0.5 * w);
        }
    }
}

/// An adaptive master's one-off step sizes (landing on output points, halving) are covered
/// without building a ladder per size: full base substeps, dyadic pieces and a series micro step.
/// The result matches a fixed-step run, in and out of contact.
#[test]
fn irregular_steps_match_fixed_steps() {
    let p = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let inp = RotorInput::default();
    let t_end = 0.012;
    let mut fixed = RotorAmb::new(&p).unwrap();
    for i in 0..1200 {
        fixed.step(&inp, i as f64 * 1e-5, 1e-5).unwrap();
    }
    let mut irr = RotorAmb::new(&p).unwrap();
    let mut t = 0.0;
    let mut k = 0u64;
    while t < t_end - 1e-15 {
        // Pseudo-random steps between 0.7 µs and 170 µs, never repeating twice in a row.
        k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (k >> 11) as f64 / (1u64 << 53) as f64;
        let h = (0.7e-6 * (170.0f64 / 0.7).powf(u)).min(t_end - t);
        irr.step(&inp, t, h).unwrap();
        t += h;
    }
    let (a, b) = (fixed.output(), irr.output());
    let dv = (a.rotor_velocity[0][1] - b.rotor_velocity[0][1]).abs() / a.rotor_velocity[0][1].abs();
    let dx = (a.rotor_displacement[0][1] - b.rotor_displacement[0][1]).abs();
    println!(
        "irregular vs fixed: rebound velocity {dv:.2e} (relative), position {dx:.2e} m; {:?}",
        irr.stats()
    );
    // Same accuracy class as the fixed-step convergence test (measured 4e-5 and 6e-9 m, i.e.
    // 1e-5 of the 0.5 mm excursion); bounds 1e-3 and 3e-8 m.
    assert!(dv < 1e-3 && dx < 3e-8, "{dv} {dx}");
    // Only the base ladders (AMBs on and off) were built: no ladder per step size.
    assert!(irr.stats().ladders_built <= 2, "{:?}", irr.stats());
}

/// Friction drag slows the spin exactly as the reported drag torques say:
/// Ω(t) − Ω(0) = Σ ∫ τ dt / J_p (trapezoidal over the outputs, 10 µs steps).
#[test]
fn friction_torque_decelerates_spin() {
    let p = RotorParams {
        amb_failure_time: 0.0,
        unbalance: 0.0,
        friction: 0.3,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let h = 1e-6; // one substep per step, so the output torques are the substep torques
    let jp = r.model().polar_inertia;
    let mut impulse = 0.0;
    let mut tau_prev = 0.0;
    for i in 0..40_000 {
        r.step(&inp, i as f64 * h, h).unwrap();
        let o = r.output();
        let tau = o.drag_torque[0] + o.drag_torque[1];
        impulse += 0.5 * (tau + tau_prev) * h;
        tau_prev = tau;
    }
    let dom = r.output().spin_speed - p.speed;
    println!(
        "spin change {dom:.6} rad/s, torque impulse / J_p {:.6} rad/s",
        impulse / jp
    );
    assert!(dom < -0.1, "friction must slow the spin: {dom}");
    // Same trapezoidal rule as the engine, except in the few steps where a contact onset is
    // refined into sub-µs pieces whose torques the outputs do not show: measured 2e-5 relative.
    assert!((dom - impulse / jp).abs() < 1e-4 * dom.abs());
}

/// The initial state is on the steady unbalance orbit: no start-up transient.
#[test]
fn unbalance_orbit_is_steady_from_the_start() {
    let p = RotorParams::default();
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let h = 10e-6;
    let mut amp = [0.0f64; 2];
    for i in 0..20_000 {
        r.step(&inp, i as f64 * h, h).unwrap();
        let x = r.output().midspan_displacement[0];
        let w = if i < 2000 {
            0
        } else if i >= 18_000 {
            1
        } else {
            continue;
        };
        amp[w] = amp[w].max(x.abs());
    }
    println!(
        "mid-span orbit amplitude: first 20 ms {:.6e} m, last 20 ms {:.6e} m",
        amp[0], amp[1]
    );
    assert!(amp[0] > 1e-7);
    // A start-up transient of the heavily damped rigid modes would show up as a difference of
    // order 1; the FOH of the unbalance force leaves ~1e-6.
    assert!((amp[0] - amp[1]).abs() < 1e-3 * amp[1]);
}

/// AMB forces respect the 2.6 kN capacity along each 45° control axis (plus the
/// negative-stiffness force, which is not limited) during a 20 g shock on a failed-free rotor.
#[test]
fn amb_force_saturates_at_capacity() {
    let p = RotorParams {
        shock_acceleration: -20.0 * aab_rotor::G0,
        shock_start: 0.0,
        shock_duration: 0.05,
        amb_force_capacity: 500.0,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let mut hit = false;
    for i in 0..3000 {
        r.step(&inp, i as f64 * 10e-6, 10e-6).unwrap();
        let o = r.output();
        for b in 0..2 {
            let x = o.amb_displacement[b];
            let f = [
                o.amb_force[b][0] - p.amb_negative_stiffness * x[0],
                o.amb_force[b][1] - p.amb_negative_stiffness * x[1],
            ];
            let (a1, a2) = (s * (f[0] + f[1]), s * (-f[0] + f[1]));
            assert!(a1.abs() <= 500.0 * (1.0 + 1e-12) && a2.abs() <= 500.0 * (1.0 + 1e-12));
            if a1.abs() > 499.9 || a2.abs() > 499.9 {
                hit = true;
            }
        }
    }
    // 20 g on 6.5 kg is 1.3 kN, more than the 2 × √2 × 500 N the AMBs can give vertically.
    assert!(hit, "the AMBs should have saturated");
    assert!(
        r.output().normal_force.iter().any(|&f| f > 0.0),
        "rotor pushed into the bearings"
    );
}

/// Random parameters within their bounds, random bearing motion and random steps (1 µs..1 ms):
/// the engine never panics, and a step only fails on an unstable closed loop at `new` (refused)
/// — the contact solve always converges (retrying on shorter substeps if needed).
#[test]
fn random_parameters_and_inputs_are_robust() {
    let mut k: u64 = 12345;
    let mut rnd = || {
        k = k
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (k >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut steps = 0;
    let mut built = 0;
    for _ in 0..120 {
        let mut p = RotorParams::default();
        for spec in PARAMETERS {
            if rnd() < 0.3 {
                let (lo, hi) = (spec.min, spec.max);
                let v = if lo > 0.0 && hi / lo > 100.0 {
                    (lo.ln() + rnd() * (hi.ln() - lo.ln())).exp()
                } else {
                    lo + rnd() * (hi - lo)
                };
                p.set(spec.name, v).unwrap();
            }
        }
        if p.validate().is_err() {
            continue;
        }
        let mut r = match RotorAmb::new(&p) {
            Ok(r) => r,
            Err(RotorError::Model { .. }) => continue,
            Err(e) => panic!("unexpected error {e:?} for {p:?}"),
        };
        built += 1;
        let mut t = 0.0;
        let mut inp = RotorInput::default();
        for _ in 0..100 {
            let h = (1e-6f64.ln() + rnd() * (1e-3f64.ln() - 1e-6f64.ln())).exp();
            if rnd() < 0.2 {
                for b in 0..2 {
                    for j in 0..2 {
                        inp.aux[b].displacement[j] = (rnd() - 0.5) * 2e-4;
                        inp.aux[b].velocity[j] = (rnd() - 0.5) * 0.2;
                    }
                }
            }
            r.step(&inp, t, h)
                .unwrap_or_else(|e| panic!("{e:?} at t = {t}, h = {h}, {p:?}"));
            t += h;
            steps += 1;
        }
    }
    println!("{built} models built, {steps} steps");
    assert!(built >= 20 && steps >= 2000);
}

/// Contact is relative to the bearing inputs: bearing A moving towards +x at 50 mm/s (its
/// displacement and velocity inputs consistent) reaches the levitated rotor after the 0.5 mm
/// clearance, pushes it towards +x, and the rotor pushes back on the bearing towards -x.
#[test]
fn bearing_displacement_input_drives_contact() {
    let p = RotorParams {
        unbalance: 0.0,
        speed: 0.0,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let mut inp = RotorInput::default();
    let (h, v) = (10e-6, 0.05);
    let mut first = None;
    for i in 0..1500 {
        let t = i as f64 * h;
        inp.aux[0].displacement = [v * t, 0.0];
        inp.aux[0].velocity = [v, 0.0];
        r.step(&inp, t, h).unwrap();
        let o = r.output();
        if o.normal_force[0] > 0.0 {
            first.get_or_insert(t + h);
            assert!(
                o.contact_force[0][0] < 0.0,
                "rotor pushes bearing A towards -x"
            );
        }
        assert_eq!(o.normal_force[1], 0.0);
    }
    let t1 = first.expect("contact at A");
    println!(
        "first contact at {t1} s; rotor at A: {:?}",
        r.output().rotor_displacement[0]
    );
    // The gap closes at 50 mm/s: 0.5 mm (plus the tiny levitated offset) takes 10 ms.
    assert!((t1 - 0.01).abs() < 2e-4, "{t1}");
    assert!(
        r.output().rotor_displacement[0][0] > 1e-5,
        "the rotor is pushed towards +x"
    );
}

/// Restoring an FMU state (`clone_from` of a state saved before a step) keeps the
/// discretisation ladders built since: an adaptive master that rejects and retries steps
/// would otherwise rebuild a ladder (~1 ms) at every step.
#[test]
fn restoring_a_state_keeps_the_ladders_built_since() {
    let p = RotorParams::default();
    let mut r = RotorAmb::new(&p).unwrap();
    let input = RotorInput::default();
    let mut t = 0.0;
    for _ in 0..3 {
        r.step(&input, t, 1e-6).unwrap();
        t += 1e-6;
    }
    let saved = r.clone();
    let t_saved = t;
    for _ in 0..3 {
        r.step(&input, t, 2e-6).unwrap();
        t += 2e-6;
    }
    let built = r.stats().ladders_built;
    r.clone_from(&saved);
    t = t_saved;
    for _ in 0..3 {
        r.step(&input, t, 2e-6).unwrap();
        t += 2e-6;
    }
    // The counter is part of the restored copy; one more ladder would show as built + 1.
    assert!(
        r.stats().ladders_built < built,
        "the 2 µs ladder was rebuilt after the restore ({} vs {built})",
        r.stats().ladders_built
    );
}

/// A master's `t_next - t` at t ≈ 0.5 s is off the 10 µs base substep by up to ~1e-11
/// relative (the round-off of t). Counted exactly, two such steps in a row would take two
/// 5 µs substeps each and build a second ladder (~1 ms); counted with
/// `aab_stepping::COUNT_TOL` they take the nominal step's one base substep, with the same
/// response. The offset is the
/// positive one of the 0.5 s grid, 1e-5 (1 + 6.55e-12), in every step.
#[test]
fn a_masters_round_off_in_the_step_takes_the_regular_substeps() {
    let p = RotorParams::default();
    let inp = RotorInput::default();
    let h: f64 = 1e-5;
    let t0: f64 = 0.5;
    let grid: f64 = (t0 + 2.0 * h) - (t0 + h);
    let hk = h * (1.0 + 6.55e-12);
    assert!(
        grid > h && (grid / h - 1.0 - 6.55e-12).abs() < 1e-13,
        "{:e}",
        grid / h - 1.0
    );
    let mut exact = RotorAmb::new(&p).unwrap();
    let mut jittered = RotorAmb::new(&p).unwrap();
    for k in 0..2000 {
        exact.step(&inp, t0 + k as f64 * h, h).unwrap();
        jittered.step(&inp, t0 + k as f64 * hk, hk).unwrap();
    }
    let (se, sj) = (exact.stats(), jittered.stats());
    println!(
        "substeps {} exact, {} jittered; ladders {} / {}",
        se.substeps, sj.substeps, se.ladders_built, sj.ladders_built
    );
    assert_eq!(sj.substeps, se.substeps);
    assert_eq!(sj.ladders_built, se.ladders_built);
    let (a, b) = (exact.output(), jittered.output());
    // Only the round-off durations differ (2000 × 6.55e-17 s ≈ 1.3e-13 s in 20 ms).
    let d = (a.rotor_displacement[0][1] - b.rotor_displacement[0][1]).abs();
    assert!(
        d <= 1e-9 * a.rotor_displacement[0][1].abs().max(1e-9),
        "{d:e}"
    );
}

/// The in-step peak of the contact force: a 40 µs step covers the same four 10 µs base
/// substeps as four 10 µs steps (fixed bearings, inputs zero, so nothing else differs), so
/// through the landing its peak is exactly the largest of the four steps' peaks, and at least
/// the force's magnitude at the end of each of them: an impact shorter than the step is seen.
/// Quiet substeps off: before the failure they would cover the long step's four base
/// substeps in one, exact where the short steps interpolate the unbalance.
#[test]
fn a_long_steps_peak_is_the_largest_of_its_pieces() {
    let p = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let inp = RotorInput::default();
    let mut long = RotorAmb::new(&p).unwrap();
    let mut short = RotorAmb::new(&p).unwrap();
    long.set_quiet_steps(false);
    short.set_quiet_steps(false);
    let (hl, k) = (40e-6, 4);
    let hs = hl / k as f64;
    let mut hit = 0.0_f64;
    for i in 0..(0.013 / hl) as usize {
        let t = i as f64 * hl;
        long.step(&inp, t, hl).unwrap();
        let mut largest = [0.0_f64; 2];
        for j in 0..k {
            short.step(&inp, t + j as f64 * hs, hs).unwrap();
            let o = short.output();
            for b in 0..2 {
                let end = o.contact_force[b][0].hypot(o.contact_force[b][1]);
                assert!(o.peak_contact_force[b] >= end, "peak below the end value");
                largest[b] = largest[b].max(o.peak_contact_force[b]);
            }
        }
        let o = long.output();
        for b in 0..2 {
            assert_eq!(o.peak_contact_force[b], largest[b], "t = {t}, bearing {b}");
            hit = hit.max(largest[b]);
        }
    }
    // The 0.5 mm drop lands with more than 1 kN (drop_converges_for_all_communication_steps).
    assert!(hit > 1000.0, "no landing in the window: {hit} N");
}
