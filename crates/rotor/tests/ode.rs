//! The rotor's ODE (Model Exchange) against the Co-Simulation engine and the invariants of the
//! physics: its derivative is the one the engine integrates, it conserves energy without
//! dissipation and dissipates with it, and its event indicators change sign where the engine
//! reports contact.
#![allow(clippy::needless_range_loop)]

use aab_rotor::ode::{next_time_event, Modes, N_INDICATORS};
use aab_rotor::{RotorAmb, RotorInput, RotorParams, G0};

/// Blocks of the ODE state `[ξ, ξ̇, z, f, Ω, φ]` (ranges into x), each with its own scale.
fn blocks(r: &RotorAmb) -> Vec<(&'static str, std::ops::Range<usize>)> {
    let m = r.model();
    let (nq, iz, iff, n) = (m.nq(), m.iz(), m.iff(), m.n);
    vec![
        ("modal coordinates", 0..nq),
        ("modal velocities", nq..iz),
        ("integrators", iz..iff),
        ("filtered forces", iff..n),
        ("spin speed", n..n + 1),
        ("spin angle", n + 1..n + 2),
    ]
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn state(r: &RotorAmb) -> Vec<f64> {
    let mut x = vec![0.0; r.ode_len()];
    r.ode_state(&mut x);
    x
}

fn derivatives(r: &RotorAmb, input: &RotorInput, modes: Modes) -> Vec<f64> {
    let mut dx = vec![0.0; r.ode_len()];
    r.ode_derivatives(input, modes, &mut dx);
    dx
}

/// The difference quotient (x(t + h) − x(t))/h of one engine step of length h.
fn quotient(r: &RotorAmb, input: &RotorInput, t: f64, h: f64) -> Vec<f64> {
    let x0 = state(r);
    let mut c = r.clone();
    c.step(input, t, h).unwrap();
    let x1 = state(&c);
    x0.iter().zip(&x1).map(|(a, b)| (b - a) / h).collect()
}

/// f(x0) against the engine's difference quotients D(h) over one step from x0, block by block.
/// The engine is consistent of first order (exact linear part, first-order-hold loads,
/// implicit contact, explicit saturation and gyroscopic change), so D(h) = f + a h + b h² and
/// the Richardson value R = 2 D(h/2) − D(h) = f − b h²/2. The remainder b h²/2 is ω h/4 of the
/// first-order difference |D(h) − D(h/2)| = |a| h/2 for the fastest rate ω acting on the block;
/// ω ≤ 1.7e5 rad/s (highest mode kept) and h = 1e-7 s make that 0.5 %, so 5 % of it bounds R −
/// f. A wrong f (by ε) would leave R − f = ε. Round-off of a quotient is a few ulp of the
/// block's x over h: 1e3 ε_mach |x| / h is allowed on top.
fn assert_derivative_is_the_engines(case: &str, r: &RotorAmb, input: &RotorInput, t: f64) {
    let modes = Modes::at(r.params(), t);
    let f = derivatives(r, input, modes);
    let x = state(r);
    let h = 1e-7;
    let d1 = quotient(r, input, t, h);
    let d2 = quotient(r, input, t, h / 2.0);
    for (name, rg) in blocks(r) {
        let fb = &f[rg.clone()];
        let rich: Vec<f64> = rg.clone().map(|i| 2.0 * d2[i] - d1[i]).collect();
        let first: Vec<f64> = rg.clone().map(|i| d1[i] - d2[i]).collect();
        let err: Vec<f64> = rich.iter().zip(fb).map(|(a, b)| a - b).collect();
        let roundoff = 1e3 * f64::EPSILON * norm(&x[rg.clone()]) / (h / 2.0);
        let tol = 0.05 * norm(&first) + roundoff;
        println!(
            "{case}: {name}: |f| {:.3e}, |D(h) - D(h/2)| {:.3e}, |R - f| {:.3e} (tol {tol:.3e})",
            norm(fb),
            norm(&first),
            norm(&err)
        );
        assert!(
            norm(&err) <= tol,
            "{case}: {name}: the engine integrates another derivative: |R - f| = {:.3e} > {tol:.3e}",
            norm(&err)
        );
    }
}

/// Levitated at the start: AMB loop, unbalance, gyroscopic term at the nominal speed.
#[test]
fn derivative_is_the_engines_levitated() {
    let p = RotorParams::default();
    let r = RotorAmb::new(&p).unwrap();
    assert_derivative_is_the_engines("levitated", &r, &RotorInput::default(), 0.0);
}

/// Off the equilibrium, saturated and slower than nominal: the saturation excess and the
/// gyroscopic change −(Ω − Ω0) G ξ̇ act, both explicit in the engine.
#[test]
fn derivative_is_the_engines_saturated_and_slowed() {
    let p = RotorParams {
        amb_force_capacity: 20.0,
        unbalance: 2e-4,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let m = r.model().clone();
    let mut x = state(&r);
    for i in 0..m.nq() {
        // Modal velocities of a few cm/s, off the orbit.
        x[m.nq() + i] += 0.02 * ((i as f64) * 0.7).sin();
    }
    for c in 0..4 {
        x[m.iff() + c] = [300.0, -250.0, 80.0, 400.0][c];
    }
    x[m.n] = 0.6 * p.speed;
    x[m.n + 1] = 1.3;
    let input = RotorInput::default();
    r.set_ode_state(&x, &input, Modes::at(&p, 0.0)).unwrap();
    assert_derivative_is_the_engines("saturated", &r, &input, 0.0);
}

/// AMBs failed, during a shock, in contact at both auxiliary bearings with friction and
/// Hunt-Crossley damping: the contact law, the drag torque on the spin, the body load.
#[test]
fn derivative_is_the_engines_in_contact_during_a_shock() {
    let p = RotorParams {
        amb_failure_time: 0.0,
        shock_acceleration: -5.0 * G0,
        shock_start: 1e-3,
        shock_duration: 1.0,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    // The bearings move: the inputs enter as relative displacement and velocity.
    let mut input = RotorInput::default();
    input.aux[0].velocity = [0.01, -0.02];
    let h = 1e-6;
    let mut t = 0.0;
    while !(r.output().normal_force[0] > 0.0 && r.output().normal_force[1] > 0.0) {
        input.aux[0].displacement[0] = input.aux[0].velocity[0] * t;
        input.aux[0].displacement[1] = input.aux[0].velocity[1] * t;
        r.step(&input, t, h).unwrap();
        t += h;
        assert!(t < 0.05, "no contact at both bearings");
    }
    for _ in 0..5 {
        r.step(&input, t, h).unwrap();
        t += h;
    }
    input.aux[0].displacement[0] = input.aux[0].velocity[0] * t;
    input.aux[0].displacement[1] = input.aux[0].velocity[1] * t;
    let modes = Modes::at(&p, t);
    assert!(!modes.amb_on && modes.shock_on);
    // The contact as the law gives it at this state (the engine's last one is from its solve).
    let x = state(&r);
    r.set_ode_state(&x, &input, modes).unwrap();
    let o = r.output();
    println!(
        "in contact: normal forces {:?} N at t = {t:.6} s",
        o.normal_force
    );
    assert!(o.normal_force.iter().all(|f| *f > 0.0));
    let f = derivatives(&r, &input, modes);
    assert!(
        f[r.model().n] < 0.0,
        "friction slows the spin: {}",
        f[r.model().n]
    );
    assert_derivative_is_the_engines("contact", &r, &input, t);
}

fn conservative() -> RotorParams {
    RotorParams {
        amb_failure_time: 0.0,
        rotor_damping_ratio: 0.0,
        contact_damping: 0.0,
        friction: 0.0,
        unbalance: 0.0,
        ..Default::default()
    }
}

/// dE/dt along f at the current state, by a central difference of the engine's mechanical
/// energy along x ± ε f; the scale Σ |ξ̇_i ξ̈_i| of the modal power terms that cancel; and the
/// round-off floor of the difference, 4 ulp of E over 2ε.
///
/// ε = 1e-8 s: E is quadratic but for the Hertz energy, so the difference is exact to
/// round-off there and errs by (ε v/δ)² of the contact power in contact (v ≈ 0.1 m/s the
/// impact velocity, δ ≥ 1e-6 m soon after onset): 1e-6. E carries the spin energy (≈ 430 J at
/// 500 rad/s), whose round-off over 2ε is the floor (≈ 1e-5 W).
fn power(r: &RotorAmb, input: &RotorInput, modes: Modes) -> (f64, f64, f64) {
    let x = state(r);
    let f = derivatives(r, input, modes);
    let eps = 1e-8;
    let energy = |sign: f64| {
        let mut c = r.clone();
        let y: Vec<f64> = x.iter().zip(&f).map(|(a, b)| a + sign * eps * b).collect();
        c.set_ode_state(&y, input, modes).unwrap();
        c.mechanical_energy(input, 0.0)
    };
    let (ep, em) = (energy(1.0), energy(-1.0));
    let de = (ep - em) / (2.0 * eps);
    let floor = 4.0 * f64::EPSILON * ep.abs().max(em.abs()) / (2.0 * eps);
    let nq = r.model().nq();
    let scale = (0..nq).map(|i| (x[nq + i] * f[nq + i]).abs()).sum::<f64>();
    (de, scale, floor)
}

/// Without damping, friction and AMBs the ODE conserves the engine's mechanical energy
/// (modal, gravity, Hertz contact, spin) at every state: dE/dt = ∇E · f = 0 in flight and in
/// contact, the gyroscopic term doing no work. Checked at the states of a drop with impacts,
/// to 1e-4 of the power scale (the difference's own error is 1e-6 of it, see [`power`]) plus
/// the round-off floor.
#[test]
fn energy_is_conserved_without_dissipation() {
    let p = conservative();
    let mut r = RotorAmb::new(&p).unwrap();
    let input = RotorInput::default();
    let modes = Modes::at(&p, 0.0);
    let (h, mut t) = (1e-6, 0.0);
    let (mut in_flight, mut in_contact) = (0, 0);
    let mut worst: f64 = 0.0;
    for k in 0..12_000 {
        r.step(&input, t, h).unwrap();
        t += h;
        let contact = r.output().normal_force.iter().any(|f| *f > 0.0);
        if k % if contact { 5 } else { 200 } != 0 {
            continue;
        }
        let (de, scale, floor) = power(&r, &input, modes);
        if contact {
            in_contact += 1;
        } else {
            in_flight += 1;
        }
        worst = worst.max(de.abs() / (scale + floor));
        assert!(
            de.abs() <= 1e-4 * scale + floor,
            "t = {t:.6}: dE/dt = {de:.3e} W against a power scale {scale:.3e} W (floor {floor:.1e})"
        );
    }
    println!(
        "power balance held at {in_flight} states in flight, {in_contact} in contact, \
         worst |dE/dt| {worst:.2e} of scale + floor"
    );
    assert!(in_flight > 5 && in_contact > 5);
}

/// With friction, contact damping and shaft damping every state dissipates: dE/dt ≤ 0
/// (friction −μ f_n s(v_t) v_t, Hunt-Crossley −f(δ) χ δ̇², modal damping −2ζω ξ̇²).
#[test]
fn energy_decreases_with_dissipation() {
    let p = RotorParams {
        amb_failure_time: 0.0,
        unbalance: 0.0,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let input = RotorInput::default();
    let modes = Modes::at(&p, 0.0);
    let (h, mut t) = (1e-6, 0.0);
    let mut dissipating = 0;
    for k in 0..12_000 {
        r.step(&input, t, h).unwrap();
        t += h;
        if k % 200 != 0 {
            continue;
        }
        let (de, scale, floor) = power(&r, &input, modes);
        // The bound of the conservative test: a conservative state may round to it.
        assert!(
            de <= 1e-4 * scale + floor,
            "t = {t:.6}: dE/dt = {de:.3e} W > 0"
        );
        if de < -1e-3 * scale - floor {
            dissipating += 1;
        }
    }
    assert!(dissipating > 0, "no state dissipated measurably");
}

/// The indicators are c − |x_r − x_b| exactly as the engine computes the penetration: along a
/// drop with bounces on moving bearings they are the negated penetration to the bit in
/// flight, to the round-off of the contact solve in contact, and positive exactly where the
/// engine reports no contact.
#[test]
fn indicators_change_sign_at_the_engines_contact_onset() {
    let p = RotorParams {
        amb_failure_time: 0.0,
        ..Default::default()
    };
    let c = p.clearance;
    let mut r = RotorAmb::new(&p).unwrap();
    let mut input = RotorInput::default();
    input.aux[1].displacement = [2e-5, -1e-5];
    let (h, mut t) = (2e-6, 0.0);
    let mut z = [0.0; N_INDICATORS];
    let mut onsets = 0;
    let mut was = [false; 2];
    for _ in 0..20_000 {
        r.step(&input, t, h).unwrap();
        t += h;
        r.ode_indicators(&input, &mut z);
        let o = r.output();
        for b in 0..2 {
            let contact = o.normal_force[b] > 0.0;
            if contact {
                // The engine's penetration is that of its contact solve, d_pred + S_x F, the
                // state that of Φ s + Γ1 Ψ F: equal to the round-off of 1e-3 m modal sums.
                assert!(
                    (z[b] + o.penetration[b]).abs() <= 1e-15,
                    "t = {t:.6}, bearing {b}: z {:.3e}, penetration {:.3e}",
                    z[b],
                    o.penetration[b]
                );
                assert!(z[b] < 1e-15, "in contact with z = {:.3e}", z[b]);
            } else {
                // Free: the same δ = |d| − c, rounded alike (eccentricity = δ + c adds one
                // rounding) before the first contact; after it, the engine solves every step
                // that starts in contact and reports δ of its solve (round-off as above).
                assert!(
                    z[b] >= 0.0,
                    "t = {t:.6}, bearing {b}: no contact, z = {:.3e}",
                    z[b]
                );
                let tol = if onsets == 0 {
                    2.0 * f64::EPSILON * c
                } else {
                    1e-15
                };
                assert!(
                    (z[b] - (c - o.eccentricity[b])).abs() <= tol,
                    "t = {t:.6}, bearing {b}: z {:e}, c - eccentricity {:e}",
                    z[b],
                    c - o.eccentricity[b]
                );
            }
            if contact && !was[b] {
                onsets += 1;
            }
            was[b] = contact;
        }
    }
    println!("{onsets} contact onsets");
    assert!(
        onsets >= 4,
        "expected bounces at both bearings, got {onsets} onsets"
    );
}

/// Time events: the AMB failure and the shock's start and end, each the right limit.
#[test]
fn modes_and_time_events() {
    let p = RotorParams {
        amb_failure_time: 2e-3,
        shock_acceleration: 10.0 * G0,
        shock_start: 1e-3,
        shock_duration: 3e-3,
        ..Default::default()
    };
    assert_eq!(next_time_event(&p, 0.0), Some(1e-3));
    assert_eq!(next_time_event(&p, 1e-3), Some(2e-3));
    assert_eq!(next_time_event(&p, 2e-3), Some(4e-3));
    assert_eq!(next_time_event(&p, 4e-3), None);
    let at = |t| Modes::at(&p, t);
    assert_eq!(
        at(0.0),
        Modes {
            amb_on: true,
            shock_on: false
        }
    );
    assert_eq!(
        at(1e-3),
        Modes {
            amb_on: true,
            shock_on: true
        }
    );
    assert_eq!(
        at(2e-3),
        Modes {
            amb_on: false,
            shock_on: true
        }
    );
    assert_eq!(
        at(4e-3),
        Modes {
            amb_on: false,
            shock_on: false
        }
    );
    // A shock of zero acceleration switches nothing.
    let q = RotorParams {
        shock_acceleration: 0.0,
        ..p.clone()
    };
    assert_eq!(next_time_event(&q, 0.0), Some(2e-3));
}

/// A wrongly sized or non-finite state is refused and leaves the rotor as it was.
#[test]
fn set_ode_state_refuses_bad_states() {
    let p = RotorParams::default();
    let mut r = RotorAmb::new(&p).unwrap();
    let before = state(&r);
    let input = RotorInput::default();
    let modes = Modes::at(&p, 0.0);
    assert!(r.set_ode_state(&before[1..], &input, modes).is_err());
    let mut bad = before.clone();
    bad[3] = f64::NAN;
    assert!(r.set_ode_state(&bad, &input, modes).is_err());
    assert_eq!(state(&r), before);
    // A valid one is taken, with the contact evaluated at it: the eccentricity is the
    // rotor's excursion at A (the levitated rotor sits near the centre).
    r.set_ode_state(&before, &input, modes).unwrap();
    assert_eq!(state(&r), before);
    let o = r.output();
    let d = o.rotor_displacement[0];
    // (δ + c, δ = |d| − c: two roundings of c's magnitude.)
    assert!(
        (o.eccentricity[0] - (d[0] * d[0] + d[1] * d[1]).sqrt()).abs()
            <= 2.0 * f64::EPSILON * p.clearance
    );
}
