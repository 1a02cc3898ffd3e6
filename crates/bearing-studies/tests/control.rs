//! Controller tests (docs/control.md): closed-loop stability of every controller on the
//! nominal and ±30 % plants (eigenvalues of the discretised closed loop), stated margins,
//! voltage limits, controller off = passive model exactly, bit reproducibility, and the
//! contact-force law's yield.
#![allow(clippy::needless_range_loop)]
use aab_bearing::engine::H_SUB_MAX;
use aab_bearing::model::{AxisModel, Regime};
use aab_bearing::zoh::Discrete;
use aab_bearing::*;
use aab_bearing_studies::control::*;
use aab_bearing_studies::plants::*;
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn with(c: Controller) -> BearingParams {
    let mut p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    p.controller = c;
    p
}

/// Orthonormal basis (scaled state ξ) of the subspace the axis never leaves: each line
/// conserves its fluid volume, ℓᵀx = Σ C_k p_k − A_a x_a + A_b x_p = 0 (continuity integrated;
/// the inputs act on velocities only, so ℓᵀB = 0). Each line contributes an exact zero
/// eigenvalue of A (a conserved quantity, not a mode); stability is a property of the rest.
fn invariant_basis(m: &AxisModel) -> DMatrix<f64> {
    let l = &m.layout;
    let n = l.n;
    let mut lv = DMatrix::<f64>::zeros(n, 2);
    for (col, (xa, ls, xp)) in [(0usize, l.line_l, l.xpl), (l.xar, l.line_r, l.xpr)]
        .into_iter()
        .enumerate()
    {
        // ℓ_ξ = S⁻¹ ℓ (ξ = S x).
        lv[(xa, col)] = -m.line.area_a / m.scale[xa];
        for k in 0..l.nn {
            lv[(ls + k, col)] = m.line.node_c[k] / m.scale[ls + k];
        }
        lv[(xp, col)] = m.line.area_b / m.scale[xp];
    }
    // Full QR of [ℓ_L ℓ_R | I]: the first two columns of Q span the ℓ's, the rest their
    // orthogonal complement.
    let mut aug = DMatrix::<f64>::identity(n, n);
    aug.column_mut(0).copy_from(&lv.column(0));
    aug.column_mut(1).copy_from(&lv.column(1));
    let q = aug.qr().q();
    q.columns(2, n - 2).into_owned()
}

/// Spectral radii of Φ = e^{A h} of the unsaturated, all-contact closed loop on the invariant
/// subspace, for the engine's substep h = 5 µs and for a long horizon T = 10 s. The first
/// shows that no mode grows over a step; the second resolves the slow integrator mode, whose
/// decay over 5 µs (the paper's PID: pole at −k_i G(0) = −7.5e-6 rad/s, ρ(5 µs) = 1 − 4e-11)
/// is below the eigenvalue solver's resolution of a 54-state nonnormal matrix.
fn discrete_spectral_radius(p: &BearingParams) -> (f64, f64) {
    discrete_spectral_radius_in_contact(p, 0.0, 10.0)
}

/// As [`discrete_spectral_radius`], with the loop closed through the contact: the rotor held
/// still and a linearised contact spring k_c between it and the bearing, f_c = −k_c x_b
/// (A′ = A − k_c B_f e_xbᵀ; in the scaled state ξ = S x the column x_b gains
/// −k_c B_f / s_xb). The spring acts on the bearing's velocity row and on the force filter
/// only, so ℓᵀB = 0 keeps the fluid-volume subspace invariant.
fn discrete_spectral_radius_in_contact(
    p: &BearingParams,
    k_contact: f64,
    horizon: f64,
) -> (f64, f64) {
    let m = AxisModel::new(p);
    let (mut a, b) = m.continuous(Regime::default());
    let xb = m.layout.xb;
    for i in 0..m.layout.n {
        a[(i, xb)] -= k_contact * b[(i, 0)] / m.scale[xb];
    }
    let q = invariant_basis(&m);
    let rho = |h: f64| {
        let d = Discrete::new(&a, &b, h);
        let n = d.n;
        if d.phi.iter().any(|v| !v.is_finite()) {
            // Overflow: the eigenvalue iteration would not converge on non-finite entries.
            return f64::INFINITY;
        }
        let phi = DMatrix::from_row_slice(n, n, &d.phi);
        (q.transpose() * phi * &q)
            .complex_eigenvalues()
            .iter()
            .map(|z| z.norm())
            .fold(0.0, f64::max)
    };
    let rho_h = rho(H_SUB_MAX);
    if rho_h > 1.0 + 1e-9 {
        // Growing over one substep: e^{A·10 s} would overflow.
        return (rho_h, f64::INFINITY);
    }
    (rho_h, rho(horizon))
}

/// The conserved volumes really are invariants: ℓᵀ A = 0 for both lines (so the reduction
/// above removes exactly the two zero eigenvalues and nothing else), for every controller.
#[test]
fn fluid_volume_is_conserved() {
    for c in Controller::ALL {
        let m = AxisModel::new(&with(c));
        let (a, b) = m.continuous(Regime::default());
        let q = invariant_basis(&m);
        let n = m.layout.n;
        // Projector onto the complement of the invariant subspace: I − Q Qᵀ.
        let pc = DMatrix::<f64>::identity(n, n) - &q * q.transpose();
        // A maps the subspace into itself, and B's columns lie in it. Round-off relative to
        // ‖A‖ (entries up to ~1e6 in the scaled state): 1e-9.
        let leak = (&pc * &a * &q).norm() / a.norm();
        let leak_b = (&pc * &b).norm() / b.norm();
        assert!(leak < 1e-9 && leak_b < 1e-9, "{c:?}: {leak} {leak_b}");
    }
}

/// Every controller, on the nominal plant, on each Table 1/2 parameter at ×0.7 and ×1.3 and
/// on 20 random corners of the ±30 % box: every eigenvalue of the discretised closed loop lies
/// inside the unit circle.
#[test]
fn closed_loop_stable_nominal_and_perturbed() {
    for c in Controller::ALL {
        let base = with(c);
        let mut worst = (0.0f64, String::new());
        for (name, q) in plant_set(&base, 20) {
            let (rho_h, rho_t) = discrete_spectral_radius(&q);
            if rho_t > worst.0 {
                worst = (rho_t, name.clone());
            }
            // Over one substep: no growth beyond round-off of Φ (entries O(1), 56 states:
            // a few 1e-14; 1e-12 is a safe bound that any real instability, |λ| ≥ 1 + 1e-9
            // for a growth rate of 2e-4 1/s, exceeds).
            assert!(rho_h < 1.0 + 1e-12, "{c:?} on {name}: ρ(5 µs) = {rho_h}");
            // Over 10 s every mode has decayed: the slowest, the paper PID's integrator at
            // 7.5e-6 rad/s, gives ρ = e^{−7.5e-5} = 1 − 7.5e-5; 1 − 1e-5 leaves margin for
            // the ±30 % plants and still fails for any mode slower than 1e-6 rad/s.
            assert!(rho_t < 1.0 - 1e-5, "{c:?} on {name}: ρ(10 s) = {rho_t}");
        }
        println!("{c:?}: worst ρ(10 s) {} on {}", worst.0, worst.1);
    }
}

/// Every controller with the loop closed through the contact (the rotor held, a contact
/// spring of 1e7 to 1e9 N/m, the range of the linearised Hertz stiffness over the contact
/// forces of the drop, docs/rotor.md), on the nominal plant and on the one-at-a-time ±30 %
/// set: every eigenvalue of the discretised closed loop inside the unit circle. This is the
/// loop in which a contact-force feed-forward y·f_c becomes a position feedback of gain
/// y·k_c (docs/control.md, section 4).
#[test]
fn closed_loop_stable_through_the_contact() {
    for c in Controller::ALL {
        let base = with(c);
        for (name, q) in plant_set(&base, 0) {
            for kc in [1.0e7, 1.0e8, 1.0e9] {
                let (rho_h, rho_t) = discrete_spectral_radius_in_contact(&q, kc, 1.0e5);
                // Over a substep as in closed_loop_stable_nominal_and_perturbed. The contact
                // spring stiffens the bearing, so an integrator acts ~10x slower in contact
                // (the paper PID's pole moves to ~1e-7 rad/s at 1e9 N/m): the horizon is 1e5 s,
                // over which that mode decays to e^{−0.01}; 1 − 1e-3 still fails for any mode
                // slower than 1e-8 rad/s.
                assert!(
                    rho_h < 1.0 + 1e-12,
                    "{c:?} on {name}, k_c {kc:e}: ρ(5 µs) = {rho_h}"
                );
                assert!(
                    rho_t < 1.0 - 1e-3,
                    "{c:?} on {name}, k_c {kc:e}: ρ(1e5 s) = {rho_t}"
                );
            }
        }
    }
}

/// The contact-loop check can fail: the contact-force feed-forward gain that the previous
/// admittance design used at a 2 kHz filter (yield 4) is unstable through a 1e9 N/m contact,
/// as the co-simulation showed (docs/control.md, section 4).
#[test]
fn contact_loop_check_detects_an_unstable_yield() {
    let mut p = with(Controller::Admittance);
    p.control.admittance.softening = 0.0;
    p.control.admittance.yield_gain = 4.0;
    p.control.admittance.cutoff = 2.0 * PI * 2000.0;
    let (rho_h, rho_t) = discrete_spectral_radius_in_contact(&p, 1.0e9, 1.0e5);
    assert!(
        rho_h > 1.0 + 1e-9 || rho_t > 1.0,
        "ρ(5 µs) {rho_h}, ρ(10 s) {rho_t}"
    );
}

/// The integrator alone would sit on the unit circle: the test above must be able to fail.
/// An absurd integral gain makes the closed loop unstable and the spectral radius exceed 1.
#[test]
fn stability_check_detects_an_unstable_loop() {
    let mut p = with(Controller::RetunedPid);
    p.control.retuned.kp = 2.0e8;
    let (rho_h, rho_t) = discrete_spectral_radius(&p);
    assert!(
        rho_h > 1.0 + 1e-9 && rho_t > 1.0,
        "ρ(5 µs) {rho_h}, ρ(10 s) {rho_t}"
    );
}

/// Margins stated in docs/control.md, on the nominal plant and the worst of the ±30 % set
/// (nominal, 50 one-at-a-time, 30 corners), exact distributed line.
#[test]
fn stated_margins() {
    let p = BearingParams::default();
    let set = plant_frf_set(&p, 30).unwrap();
    for c in Controller::ALL {
        let law = LinearLaw::for_controller(&p, c);
        let r = robust_margins(&law, &set);
        println!(
            "{c:?}: nominal GM {:.2} dB at {:.0} Hz, PM {:.1} deg at {:.1} Hz, MM {:.3}; \
             worst GM {:.2} dB ({}), PM {:.1} deg ({}), MM {:.3} ({})",
            r.nominal.gain_db(),
            r.nominal.gain_freq_hz,
            r.nominal.phase_deg,
            r.nominal.phase_freq_hz,
            r.nominal.modulus,
            20.0 * r.worst_gain.0.log10(),
            r.worst_gain.1,
            r.worst_phase.0,
            r.worst_phase.1,
            r.worst_modulus.0,
            r.worst_modulus.1
        );
        // The design requirement (docs/control.md): GM ≥ 6 dB and PM ≥ 45° on every plant.
        assert!(r.worst_gain.0 >= 2.0, "{c:?} worst GM {:?}", r.worst_gain);
        assert!(
            r.worst_phase.0 >= 45.0,
            "{c:?} worst PM {:?}",
            r.worst_phase
        );
    }
    // The paper's PID: documented nominal GM 16.1 dB at 3241 Hz, |L| < 1 everywhere (no
    // phase crossover). Crossing located by interpolation on an 860-per-decade grid: the
    // frequency is good to 0.1 %, the gain to 0.5 % (0.04 dB).
    let paper = margins(&p, &LinearLaw::of(&p)).unwrap();
    assert!((paper.gain_db() - 16.10).abs() < 0.05, "{paper:?}");
    assert!(
        (paper.gain_freq_hz / 3241.1 - 1.0).abs() < 1e-3,
        "{paper:?}"
    );
    assert!(paper.phase_deg.is_infinite());
}

/// The retuned PID's margins are a property of the gains: the margin test can fail
/// (tripling the derivative gain violates the 6 dB requirement on the nominal plant).
#[test]
fn margin_requirement_can_fail() {
    let p = BearingParams::default();
    let mut law_p = p.clone();
    law_p.control.retuned.kd *= 3.0;
    let m = margins(
        &p,
        &LinearLaw::for_controller(&law_p, Controller::RetunedPid),
    )
    .unwrap();
    assert!(m.gain < 2.0, "{m:?}");
}

/// Frequency-domain closed loop (exact line, controller inside `frf`) equals the loop formula
/// X_b/F_c = (G_f + G K_f)/(1 − G K_x) used by the design study, and the lumped model's
/// closed loop converges to it (4 segments: within 5 % at 300 Hz, where the lumped line is
/// within 1 % of the exact one, docs/physics.md; the remaining difference is the loop's
/// sensitivity near the 579 Hz mode).
#[test]
fn closed_loop_frequency_response_consistent() {
    let grid = [2.0 * PI * 50.0, 2.0 * PI * 300.0, 2.0 * PI * 800.0];
    for c in Controller::ALL {
        let p = with(c);
        let law = LinearLaw::of(&p);
        let pf = PlantFrf::new(&p, &grid).unwrap();
        let cl = pf.compliance(&law);
        for (k, &w) in grid.iter().enumerate() {
            let direct = compliance(&p, w).unwrap();
            // Two algebraically equal routes through the same 5x5 solve: round-off only.
            assert!(
                (direct - cl[k]).norm() < 1e-9 * direct.norm(),
                "{c:?} at {w}: {direct} vs {}",
                cl[k]
            );
        }
        let m = AxisModel::new(&p);
        let lumped = aab_bearing::frf::frf_lumped(&m, grid[1]).unwrap()[1][1];
        let exact = compliance(&p, grid[1]).unwrap();
        assert!(
            (lumped - exact).norm() < 0.05 * exact.norm(),
            "{c:?}: lumped {lumped} vs exact {exact}"
        );
    }
}

fn run(
    p: &BearingParams,
    inputs: &dyn Fn(usize) -> BearingInput,
    steps: usize,
    h: f64,
) -> Vec<BearingOutput> {
    let mut b = ActiveAuxiliaryBearing::new(p).unwrap();
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        b.step(&inputs(k), h).unwrap();
        out.push(b.output());
    }
    out
}

/// Large loads (10 kN contact pulses on both axes, a 10 kN stack impulse, then a sustained
/// 3 kN load for 60 ms that the integrating and yielding laws answer with saturated voltages): every
/// voltage stays within [0, v_max] and the limits are actually reached.
#[test]
fn voltages_within_limits() {
    let vmax = BearingParams::default().piezo.max_voltage;
    for c in Controller::ALL {
        let mut p = with(c);
        // Make the paper's PID reach its limits too (its gains never would).
        if c == Controller::PaperPid {
            p.pid.kp = 5.0e7;
        }
        // Nor would the contact-force laws' small default yields (0.1 of 3 kN is far below
        // U = T v_max / 2): the clamp is what is tested, so raise the yield to 4.
        if matches!(c, Controller::Admittance | Controller::WhirlBreaking) {
            p.control.admittance.yield_gain = 4.0;
            p.control.whirl.yield_gain = 4.0;
        }
        let inputs = |k: usize| {
            let t = k as f64 * 1e-5;
            let mut i = BearingInput::default();
            if t < 1e-4 {
                i.contact_force = [1.0e4, -1.0e4];
                i.actuator_disturbance = [1.0e4, 0.0, 0.0, 0.0];
            } else if t > 2e-3 {
                i.contact_force = [3.0e3, 3.0e3];
            }
            i
        };
        let out = run(&p, &inputs, 8000, 1e-5);
        let mut hit = false;
        for o in &out {
            for v in o.voltage {
                assert!((0.0..=vmax).contains(&v), "{c:?}: voltage {v}");
                hit |= v == 0.0 || v == vmax;
            }
        }
        assert!(hit, "{c:?}: the test load never saturated the voltages");
    }
}

/// With `pid.enabled = false` the bearing is the passive model exactly, whatever controller
/// is selected and whatever its gains: outputs are bit-identical to the passive defaults.
#[test]
fn controller_off_is_passive_exactly() {
    let passive = BearingParams::default();
    assert!(!passive.control_on);
    let inputs = |k: usize| BearingInput {
        contact_force: [if k < 20 { 8.0e3 } else { 300.0 }, -2.0e3],
        actuator_disturbance: [if k < 5 { 5.0e3 } else { 0.0 }, 0.0, 0.0, 1.0e3],
    };
    let reference = run(&passive, &inputs, 1500, 2e-6);
    for c in Controller::ALL {
        let mut p = BearingParams {
            controller: c,
            ..Default::default()
        };
        p.control.admittance.yield_gain = 7.0;
        p.control.whirl.damping = 5.0e4;
        p.control.retuned.ki = 3.0e10;
        let out = run(&p, &inputs, 1500, 2e-6);
        assert_eq!(out, reference, "{c:?}");
        for o in &out {
            assert_eq!(o.voltage, [500.0; 4]);
            assert_eq!(o.control_force, [0.0; 2]);
        }
    }
}

/// Clone and serialize/deserialize in the middle of a run continue bit-identically for every
/// controller (the controller choice and gains are part of the parameters).
#[test]
fn round_trip_bit_identical_every_controller() {
    for c in Controller::ALL {
        let p = with(c);
        let mut a = ActiveAuxiliaryBearing::new(&p).unwrap();
        let inp = BearingInput {
            contact_force: [2.0e3, -1.5e3],
            actuator_disturbance: [0.0; 4],
        };
        for _ in 0..200 {
            a.step(&inp, 3e-6).unwrap();
        }
        let bytes = postcard::to_allocvec(&a).unwrap();
        let mut b: ActiveAuxiliaryBearing = postcard::from_bytes(&bytes).unwrap();
        let mut cl = a.clone();
        assert_eq!(b.params().controller, c);
        for _ in 0..300 {
            a.step(&inp, 3e-6).unwrap();
            b.step(&inp, 3e-6).unwrap();
            cl.step(&inp, 3e-6).unwrap();
            assert_eq!(a.output(), b.output());
            assert_eq!(a.output(), cl.output());
        }
    }
}

/// The paper's PID selected through the enumeration is the paper's PID of docs/physics.md:
/// its loop law is eq. (18) with the pid.* gains.
#[test]
fn paper_pid_is_eq18() {
    let p = with(Controller::PaperPid);
    let law = LinearLaw::of(&p);
    let s = num_complex::Complex64::new(0.0, 2.0 * PI * 321.0);
    let wc = p.pid.cutoff;
    let c18 = p.pid.kp + p.pid.ki / s + s * p.pid.kd * wc / (s + wc);
    // Same expression rearranged: round-off only.
    assert!((law.k_x(s) + c18).norm() < 1e-12 * c18.norm());
}

/// The admittance law yields: under a quasi-static contact force the bearing travels further
/// than the passive one (by the factor documented in docs/control.md,
/// (1 + yield·G(0)/G_f(0))/(1 − softening·G(0)) at DC), the voltages follow the force, and when the force is removed the bearing
/// recentres (back within 0.1 µm of the centre 20 ms later).
#[test]
fn admittance_yields_and_recentres() {
    let f = 400.0;
    let inputs = |k: usize| BearingInput {
        contact_force: [if k < 2000 { f } else { 0.0 }, 0.0],
        actuator_disturbance: [0.0; 4],
    };
    let passive = run(&BearingParams::default(), &inputs, 4000, 1e-5);
    let adm = run(&with(Controller::Admittance), &inputs, 4000, 1e-5);
    let xp = passive[1999].displacement[0];
    let xa = adm[1999].displacement[0];
    let g0 = plant(&BearingParams::default(), 1e-3).unwrap().re;
    let gf0 = BearingParams::default();
    let gf0 = compliance(&gf0, 1e-3).unwrap().re;
    let law = BearingParams::default().control.admittance;
    // DC closed loop X_b/F_c = (G_f + y G)/(1 − s G) against the passive G_f.
    let expect = (1.0 + law.yield_gain * g0 / gf0) / (1.0 - law.softening * g0);
    println!("passive {xp:e} m, admittance {xa:e} m, ratio {}", xa / xp);
    // 20 ms after the load step the slowest mode (ms) has settled to < 1e-3 of the step.
    assert!(
        (xa / xp / expect - 1.0).abs() < 1e-3,
        "ratio {} vs {expect}",
        xa / xp
    );
    assert!(adm[1999].control_force[0] > 0.0);
    assert!(adm[3999].displacement[0].abs() < 1e-7);
}
