//! Physics tests of the rotor model against hand calculations and analytic solutions.
#![allow(clippy::needless_range_loop)]

use aab_rotor::analysis::{undamped_modes, zero_speed_frequencies, AmbStiffness};
use aab_rotor::contact::{ContactLaw, Hertz};
use aab_rotor::fe::{FeOptions, PlaneModel, SHAFT_DIAMETER, SHAFT_LENGTH};
use aab_rotor::model::{modal_basis, Model};
use aab_rotor::{RotorAmb, RotorInput, RotorParams};

fn section(p: &RotorParams) -> (f64, f64, f64, f64) {
    let r = 0.5 * SHAFT_DIAMETER;
    let a = std::f64::consts::PI * r * r;
    let i = std::f64::consts::PI * r.powi(4) / 4.0;
    let g = p.rotor_youngs_modulus / (2.0 * (1.0 + p.rotor_poisson_ratio));
    let kappa = 6.0 * (1.0 + p.rotor_poisson_ratio) / (7.0 + 6.0 * p.rotor_poisson_ratio);
    (a, i, g, kappa)
}

/// Static sag of the shaft with its collars and AMB cores, pinned at both ends, under gravity,
/// against the hand calculation (superposition of the uniform self-weight and the four point
/// loads, bending plus Timoshenko shear deflection).
#[test]
fn static_sag_matches_hand_calculation() {
    let p = RotorParams::default();
    let opts = FeOptions {
        shear: true,
        rotary_inertia: false,
        lumped: true,
    };
    let pl = PlaneModel::new(&p, opts);
    let nd = pl.m.nrows();
    let g = 9.81;
    let f = pl.body_load(-g);
    // Pin w at both ends.
    let keep: Vec<usize> = (0..nd).filter(|&i| i != 0 && i != nd - 2).collect();
    let k = pl.k.select_rows(&keep).select_columns(&keep);
    let fr = f.select_rows(&keep);
    let x = k.lu().solve(&fr).expect("pinned shaft is regular");
    let mid =
        pl.z.iter()
            .position(|&z| (z - 0.3).abs() < 1e-9)
            .expect("node at mid-span");
    let jm = keep.iter().position(|&i| i == 2 * mid).expect("mid w dof");
    let fe_sag = x[jm];

    let (a, i, gm, kappa) = section(&p);
    let e = p.rotor_youngs_modulus;
    let l = SHAFT_LENGTH;
    let w = p.rotor_density * a * g;
    let mut hand = 5.0 * w * l.powi(4) / (384.0 * e * i) + w * l * l / (8.0 * kappa * gm * a);
    for part in &pl.parts {
        let zp = pl.z[part.node];
        let ap = zp.min(l - zp);
        let pw = part.mass * g;
        hand += pw * ap * (3.0 * l * l - 4.0 * ap * ap) / (48.0 * e * i)
            + pw * ap / (2.0 * kappa * gm * a);
    }
    println!("mid-span sag: FE {:.6e} m, hand {:.6e} m", -fe_sag, hand);
    // Cubic Timoshenko elements with consistent loads are nodally exact for these load cases:
    // only round-off remains, so 1e-9 relative is a strict but safe bound.
    assert!(
        ((-fe_sag) - hand).abs() <= 1e-9 * hand,
        "FE {fe_sag} hand {hand}"
    );
}

/// Levitated equilibrium: the AMBs carry exactly the weight and the integrators centre the sensors.
#[test]
fn levitated_equilibrium_carries_the_weight() {
    let p = RotorParams {
        unbalance: 0.0,
        ..Default::default()
    };
    let r = RotorAmb::new(&p).unwrap();
    let o = r.output();
    let fy = o.amb_force[0][1] + o.amb_force[1][1];
    let fx = o.amb_force[0][0] + o.amb_force[1][0];
    let w = r.model().mass * p.gravity;
    println!(
        "AMB lift {fy} N, weight {w} N, sensors {:?}",
        o.sensor_displacement
    );
    // Linear solve of a 48-state system: round-off ~1e-12 relative.
    assert!((fy - w).abs() < 1e-9 * w);
    assert!(fx.abs() < 1e-9 * w);
    for s in o.sensor_displacement {
        assert!(
            s[0].abs() < 1e-12 && s[1].abs() < 1e-12,
            "sensor not centred: {s:?}"
        );
    }
    // Weight per AMB: symmetric rotor → half each.
    assert!((o.amb_force[0][1] - 0.5 * w).abs() < 1e-9 * w);
}

/// Free-free Euler-Bernoulli frequencies of the bare shaft: (β_n L)² √(EI / (ρ A L⁴)).
#[test]
fn free_free_beam_matches_euler_bernoulli() {
    let p = RotorParams::default();
    let pl = PlaneModel::new(&p, FeOptions::EULER_BERNOULLI);
    let (w, _) = modal_basis(&pl.m, &pl.k, 6).unwrap();
    let (a, i, _, _) = section(&p);
    let l = SHAFT_LENGTH;
    let c = (p.rotor_youngs_modulus * i / (p.rotor_density * a * l.powi(4))).sqrt();
    let beta_l = [4.730_040_745, 7.853_204_624, 10.995_607_838, 14.137_165_491];
    assert_eq!(w[0], 0.0);
    assert_eq!(w[1], 0.0);
    for (n, bl) in beta_l.iter().enumerate() {
        let exact = bl * bl * c;
        let fe = w[2 + n];
        let err = (fe - exact) / exact;
        println!(
            "mode {}: FE {fe:.3} rad/s, analytic {exact:.3} rad/s, error {err:.2e}",
            n + 1
        );
        // Hermite cubics converge as (β h)^4; with h ≤ 25 mm the 4th mode has β h ≈ 0.6, giving
        // an error of a few 1e-5 (always from above: Rayleigh-Ritz upper bound).
        assert!((-1e-10..2e-4).contains(&err), "mode {n}: {err}");
    }
    // Timoshenko (shear + rotary inertia) lies below Euler-Bernoulli; for L/d = 20 the first
    // mode drops by well under 2 %.
    let pt = PlaneModel::new(
        &p,
        FeOptions {
            shear: true,
            rotary_inertia: true,
            lumped: false,
        },
    );
    let (wt, _) = modal_basis(&pt.m, &pt.k, 3).unwrap();
    let d = (wt[2] - w[2]) / w[2];
    println!("Timoshenko first mode shift {d:.3e}");
    assert!(d < 0.0 && d > -0.02);
}

/// The 10-mode reduced model used for time stepping reproduces the 24-mode analysis model's
/// low frequencies.
#[test]
fn modal_truncation_is_accurate() {
    let p = RotorParams::default();
    let model = Model::new(&p).unwrap();
    let pl = PlaneModel::new(&p, FeOptions::FULL);
    let (wfull, _) = modal_basis(&pl.m, &pl.k, 2 * pl.nodes()).unwrap();
    for i in 0..6 {
        // Same eigenproblem, only truncated: identical up to round-off.
        assert!((model.omega[i] - wfull[i]).abs() <= 1e-9 * wfull[i].max(1.0));
    }
    // Undamped frequencies on the AMBs with the engine's 10 modes per plane vs the analysis
    // model's 24: the first six (2 rigid + 4 flexible per plane pair) agree to 1e-3 (the
    // truncated modes start at 5e4 rad/s, ten times the 4th flexible mode).
    for amb in [AmbStiffness::ProportionalOnly, AmbStiffness::Net] {
        let f24 = aab_rotor::analysis::undamped_modes_with(&p, 0.0, amb, 24).unwrap();
        let f10 = aab_rotor::analysis::undamped_modes_with(
            &p,
            0.0,
            amb,
            aab_rotor::model::MODES_PER_PLANE,
        )
        .unwrap();
        for i in 0..8 {
            let e = (f10[i].frequency - f24[i].frequency) / f24[i].frequency;
            println!(
                "{amb:?} mode {i}: 10 modes {:.2}, 24 modes {:.2} rad/s ({e:.1e})",
                f10[i].frequency, f24[i].frequency
            );
            assert!(e.abs() < 1e-3);
        }
    }
}

/// Gyroscopic splitting: forward whirl frequencies rise with speed, backward ones fall.
#[test]
fn gyroscopic_splitting() {
    let p = RotorParams::default();
    let f0 = zero_speed_frequencies(&p, AmbStiffness::ProportionalOnly).unwrap();
    let modes = undamped_modes(&p, 3000.0, AmbStiffness::ProportionalOnly).unwrap();
    let fw: Vec<f64> = modes
        .iter()
        .filter(|m| m.forward)
        .map(|m| m.frequency)
        .collect();
    let bw: Vec<f64> = modes
        .iter()
        .filter(|m| !m.forward)
        .map(|m| m.frequency)
        .collect();
    println!(
        "zero speed {:?}\nforward {:?}\nbackward {:?}",
        &f0[..4],
        &fw[..4],
        &bw[..4]
    );
    for i in 0..4 {
        assert!(
            fw[i] > f0[i] * (1.0 + 1e-4),
            "forward {i}: {} vs {}",
            fw[i],
            f0[i]
        );
        assert!(
            bw[i] < f0[i] * (1.0 - 1e-4),
            "backward {i}: {} vs {}",
            bw[i],
            f0[i]
        );
    }
    // Same number of forward and backward modes (each zero-speed pair splits in two).
    assert_eq!(fw.len(), bw.len());
}

fn law(p: &RotorParams) -> ContactLaw {
    Model::new(p).unwrap().law
}

/// Eq. (2): no force inside the clearance; eq. (3)-(4): the normal force beyond it.
#[test]
fn contact_force_matches_eq_3_4() {
    let p = RotorParams::default();
    let law = law(&p);
    // Inside the clearance, in every direction.
    for k in 0..16 {
        let a = k as f64 * 0.4;
        let r = p.clearance * (1.0 - 1e-9);
        let e = law.eval([r * a.cos(), r * a.sin()], [0.3, -0.2], 800.0);
        assert_eq!(e.force, [0.0, 0.0]);
        assert_eq!(e.normal, 0.0);
    }
    // Beyond: pick f, compute δ from eq. (3) with l from eq. (4) independently, and check that
    // the law returns f at that penetration.
    let e_mod = p.contact_youngs_modulus;
    let nu = p.contact_poisson_ratio;
    let len = p.contact_length;
    let c = p.clearance;
    let rr = p.contact_rotor_radius;
    let ri = rr + c;
    for &f in &[0.01, 1.0, 32.0, 500.0, 2.6e3, 1.0e4, 5.0e4] {
        let l = 2.15 * (f * 2.0 * rr * ri / (e_mod * len * c)).sqrt();
        let delta = 2.0 * (1.0 - nu * nu) / (std::f64::consts::PI * e_mod * len)
            * (2.0 / 3.0 + (16.0 * rr * ri / (l * l)).ln())
            * f;
        let ang: f64 = 1.1;
        let d = [(c + delta) * ang.cos(), (c + delta) * ang.sin()];
        let ev = law.eval(d, [0.0, 0.0], 0.0);
        println!(
            "f = {f} N: δ = {delta:.4e} m, law gives {:.9e} N",
            ev.normal
        );
        // Newton on a smooth monotone scalar function converges to round-off; 1e-9 leaves room
        // for the cancellation in c + δ - c.
        assert!(
            (ev.normal - f).abs() <= 1e-9 * f + 1e-12,
            "{} vs {f}",
            ev.normal
        );
        // Pure normal force with no friction (v = 0, Ω = 0): pushes the rotor back to the centre.
        let fr = ev.force;
        let radial = fr[0] * ang.cos() + fr[1] * ang.sin();
        assert!((radial + f).abs() <= 1e-9 * f + 1e-12);
    }
    let h = Hertz::new(e_mod, nu, len, c);
    assert!(
        (Hertz::width(e_mod, len, c, rr, ri, 100.0)
            - 2.15 * (100.0 * 2.0 * rr * ri / (e_mod * len * c)).sqrt())
        .abs()
            < 1e-15
    );
    // Energy is the integral of the force: check by quadrature (Simpson, 2000 intervals).
    let dmax = 2e-6;
    let nq = 2000;
    let hq = dmax / nq as f64;
    let mut integral = 0.0;
    for j in 0..=nq {
        let w = if j == 0 || j == nq {
            1.0
        } else if j % 2 == 1 {
            4.0
        } else {
            2.0
        };
        integral += w * h.force(j as f64 * hq).0;
    }
    integral *= hq / 3.0;
    let en = h.energy(dmax);
    println!("contact energy {en:.6e} J, quadrature {integral:.6e} J");
    // f(δ) has a logarithmic singularity in its slope at 0; Simpson is still accurate to ~1e-6.
    assert!((en - integral).abs() < 1e-5 * en);
}

/// Friction opposes the relative sliding velocity of the surfaces, and its drag torque
/// opposes the spin.
#[test]
fn friction_opposes_slip() {
    let p = RotorParams {
        contact_damping: 0.0,
        ..Default::default()
    };
    let law = law(&p);
    let c = p.clearance;
    let mut checked = 0;
    for k in 0..12 {
        let ang = -1.5 + 0.25 * k as f64;
        let d = [(c + 1e-6) * ang.cos(), (c + 1e-6) * ang.sin()];
        for &(v, om) in &[
            ([0.0, 0.0], 500.0),
            ([0.0, 0.0], -300.0),
            ([0.5, -0.2], 0.0),
            ([-2.0, 1.0], 40.0),
        ] {
            let e = law.eval(d, v, om);
            let n = [ang.cos(), ang.sin()];
            let t = [-n[1], n[0]];
            let vt = v[0] * t[0] + v[1] * t[1] + om * p.contact_rotor_radius;
            let ft = e.force[0] * t[0] + e.force[1] * t[1];
            assert!(e.normal > 0.0);
            assert!(ft * vt < 0.0, "friction {ft} must oppose slip {vt}");
            // Magnitude: μ f_n s(v_t), |s| ≤ 1.
            assert!(ft.abs() <= p.friction * e.normal * (1.0 + 1e-12));
            if vt.abs() > 100.0 * p.contact_friction_velocity {
                assert!((ft.abs() - p.friction * e.normal).abs() < 1e-3 * p.friction * e.normal);
            }
            assert!(e.torque * vt < 0.0);
            checked += 1;
        }
    }
    assert_eq!(checked, 48);
}

/// The analytic Jacobians of the contact law agree with central differences.
#[test]
fn contact_jacobian_matches_finite_differences() {
    let p = RotorParams::default();
    let law = law(&p);
    let c = p.clearance;
    let d = [(c + 3e-7) * 0.6, -(c + 3e-7) * 0.8];
    let v = [0.02, -0.013];
    let om = 2.0;
    let e = law.eval(d, v, om);
    for j in 0..2 {
        let hd = 1e-12;
        let mut dp = d;
        let mut dm = d;
        dp[j] += hd;
        dm[j] -= hd;
        let (fp, fm) = (law.eval(dp, v, om).force, law.eval(dm, v, om).force);
        let hv = 1e-6;
        let mut vp = v;
        let mut vm = v;
        vp[j] += hv;
        vm[j] -= hv;
        let (gp, gm) = (law.eval(d, vp, om).force, law.eval(d, vm, om).force);
        for i in 0..2 {
            let fd = (fp[i] - fm[i]) / (2.0 * hd);
            let fv = (gp[i] - gm[i]) / (2.0 * hv);
            // Central differences: truncation O(h²) plus round-off ~1e-16·f/h; 1e-4 relative
            // to the largest entry is safe.
            let sd = e.dfd.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
            let sv = e.dfv.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
            assert!(
                (fd - e.dfd[i][j]).abs() < 1e-4 * sd,
                "dfd[{i}][{j}] {fd} vs {}",
                e.dfd[i][j]
            );
            assert!(
                (fv - e.dfv[i][j]).abs() < 1e-4 * sv,
                "dfv[{i}][{j}] {fv} vs {}",
                e.dfv[i][j]
            );
        }
    }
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

/// Energy is conserved without damping and friction: a rotor drop with repeated elastic
/// impacts on both auxiliary bearings (gyroscopic coupling active at 500 rad/s).
#[test]
fn energy_is_conserved_without_dissipation() {
    let p = conservative();
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let e0 = r.mechanical_energy(&inp, 0.0);
    let scale = r.model().mass * p.gravity * p.clearance; // energy released by the drop
    let h = 10e-6;
    let mut maxdrift: f64 = 0.0;
    let mut impacts = 0;
    let mut was = false;
    let n = 10_000; // 0.1 s: several impacts
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
        let o = r.output();
        let now = o.normal_force[0] > 0.0 || o.normal_force[1] > 0.0;
        if now && !was {
            impacts += 1;
        }
        was = now;
        let e = r.mechanical_energy(&inp, (i + 1) as f64 * h);
        maxdrift = maxdrift.max((e - e0).abs() / scale);
    }
    println!("impacts {impacts}, max energy drift {maxdrift:.3e} of m g c = {scale:.3e} J");
    assert!(impacts >= 2, "expected repeated impacts, got {impacts}");
    // FOH-implicit contact integration with ≤ 1 µs substeps: energy error per impact of order
    // (ω_c Δt)² ≈ 1e-3 of the impact energy; over the run, well under 1 %.
    assert!(maxdrift < 1e-2, "energy drift {maxdrift}");
}

/// Rotor drop with a fixed auxiliary bearing (no spin): the rotor comes to rest on A and B
/// with the weight shared, and the rest penetration is eq. (3)-(4) for that load.
#[test]
fn rotor_drop_comes_to_rest_with_hertz_penetration() {
    // Shaft damping raised to ζ = 0.02 so that the lightly damped bending vibration excited by
    // the impacts (the contacts are near its nodes) dies out within the simulated second.
    let p = RotorParams {
        amb_failure_time: 0.0,
        speed: 0.0,
        unbalance: 0.0,
        rotor_damping_ratio: 0.02,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let h = 100e-6;
    let n = 10_000; // 1 s
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
        if i % 1000 == 999 {
            let o = r.output();
            println!(
                "t = {:.1} s: normal forces {:?} N",
                (i + 1) as f64 * h,
                o.normal_force
            );
        }
    }
    let o = r.output();
    let w = r.model().mass * p.gravity;
    let hertz = r.model().law.hertz;
    println!("at rest: {o:?}");
    let total = o.normal_force[0] + o.normal_force[1];
    // Residual vibration decays with a time constant of about 0.1 s (measured); after 1 s the
    // dynamic part of the contact forces is ~1e-4 of the weight, so 1e-3 is a safe bound.
    assert!(
        (total - w).abs() < 1e-3 * w,
        "normal forces {:?} vs weight {w}",
        o.normal_force
    );
    for b in 0..2 {
        assert!((o.normal_force[b] - 0.5 * w).abs() < 1e-3 * w);
        let expect = hertz.penetration(0.5 * w);
        // δ(f) is ~linear near 32 N, so a 1e-3 force tolerance gives ~1e-3 in δ.
        assert!(
            (o.penetration[b] - expect).abs() < 2e-3 * expect,
            "pen {} vs {expect}",
            o.penetration[b]
        );
        assert!(o.rotor_velocity[b][1].abs() < 1e-4);
        assert!(o.rotor_displacement[b][1] < -p.clearance);
        assert!(
            o.contact_force[b][1] < 0.0,
            "the rotor pushes the bearing down"
        );
    }
}

/// Clone and serde round trip continue bit-identically, mid-contact.
#[test]
fn clone_and_serde_are_bit_identical() {
    let p = RotorParams {
        amb_failure_time: 0.002,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let inp = RotorInput::default();
    let h = 10e-6;
    let mut i = 0;
    // Run into a contact.
    while r.output().normal_force == [0.0, 0.0] && i < 50_000 {
        r.step(&inp, i as f64 * h, h).unwrap();
        i += 1;
    }
    assert!(r.output().normal_force != [0.0, 0.0], "no contact reached");
    let mut c = r.clone();
    let bytes = postcard::to_allocvec(&r).unwrap();
    let mut d: RotorAmb = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(d.linear_state(), r.linear_state());
    for j in i..i + 2000 {
        let t = j as f64 * h;
        r.step(&inp, t, h).unwrap();
        c.step(&inp, t, h).unwrap();
        d.step(&inp, t, h).unwrap();
        assert_eq!(r.output(), c.output());
        assert_eq!(r.output(), d.output());
    }
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(r.linear_state()), bits(c.linear_state()));
    assert_eq!(bits(r.linear_state()), bits(d.linear_state()));
}

/// The chosen layout reproduces the paper's two rigid-body frequencies with k_p alone as the
/// bearing stiffness (the paper's convention), and the physical k_p − k_s model is far below.
#[test]
fn paper_rigid_body_frequencies_with_kp_alone() {
    let p = RotorParams::default();
    let kp = zero_speed_frequencies(&p, AmbStiffness::ProportionalOnly).unwrap();
    let net = zero_speed_frequencies(&p, AmbStiffness::Net).unwrap();
    println!("k_p alone: {:?}\nk_p - k_s: {:?}", &kp[..4], &net[..4]);
    // Paper: 1049 and 1252 rad/s; the layout was chosen to match them (0.5 % and 0.6 %).
    assert!((kp[0] - 1049.0).abs() < 0.01 * 1049.0);
    assert!((kp[1] - 1252.0).abs() < 0.01 * 1252.0);
    // Flexible modes: within the ±10 % that the unknown mass distribution allows.
    assert!((kp[2] - 2329.0).abs() < 0.1 * 2329.0);
    assert!((kp[3] - 4599.0).abs() < 0.1 * 4599.0);
    // Net stiffness 1.2 MN/m instead of 5.1 MN/m: rigid modes well below.
    assert!(net[0] < 0.3 * kp[0] && net[1] < 0.6 * kp[1]);
}
