//! The line's modes above `line.mode_cutoff` at their static value (issue 25, route 2) against
//! the full lumped line: the kept subspace (invariant, shared by every regime), the frequency
//! response in the band, the response to a pulse, and the engine (Co-Simulation) and the ODE
//! (Model Exchange) running the same reduced dynamics.
#![allow(clippy::needless_range_loop)]
use aab_bearing::frf::{frf, frf_lumped};
use aab_bearing::model::{AxisModel, Regime};
use aab_bearing::ode::{Cavities, Play};
use aab_bearing::*;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// The defaults with the controller on and the line reduced at 5 kHz (the cavity model off,
/// which the reduction needs).
fn reduced(pid: bool) -> BearingParams {
    let mut p = full(pid);
    p.line.mode_cutoff = 5e3;
    p
}

/// The same with the full lumped line.
fn full(pid: bool) -> BearingParams {
    let mut p = BearingParams {
        control_on: pid,
        ..BearingParams::default()
    };
    p.line.cavitation = false;
    p
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// The line's physical (A_l, B_l) of the full model (its line L).
fn line_matrices(m: &AxisModel) -> (DMatrix<f64>, DMatrix<f64>) {
    let l = &m.layout;
    let nl = l.nn + l.nb;
    let (a, _) = m.continuous_lumped(Regime::default());
    let a_l = a.view((l.line_l, l.line_l), (nl, nl)).clone_owned();
    let b_l = DMatrix::from_fn(nl, 2, |i, c| a[(l.line_l + i, [1, l.xpl + 1][c])]);
    (a_l, b_l)
}

/// The default 4-segment line has its line-alone modes (pistons held) at 0 (its volume), 1.07,
/// 2.20, 3.36, 4.31, 4.86 kHz and 10.4, 17.3, 22.2, 47.3, 91.8 kHz; a 5 kHz cut-off drops the
/// last five. P is a projector that commutes with A_l (an invariant subspace: P A_l P = A_l P
/// = P A_l), and D lies in the dropped subspace (P D = 0), to round-off: entries relative to the
/// matrices' size in the energy scaling, ~cond(V) ε ≈ 1e-13. A cut-off above every mode is the
/// full line, exactly.
#[test]
fn the_kept_modes_span_an_invariant_subspace_of_the_line() {
    let m = AxisModel::new(&reduced(false));
    let r = m.reduction().unwrap().expect("modes above 5 kHz");
    assert_eq!(r.kept.len(), 6, "{:?}", r.kept);
    assert_eq!(r.dropped.len(), 5, "{:?}", r.dropped);
    assert!(r.kept.iter().all(|&f| f <= 5e3) && r.dropped.iter().all(|&f| f > 5e3));
    assert!((r.dropped[0] - 10.4e3).abs() < 0.1e3, "{:?}", r.dropped);
    let (a_l, _) = line_matrices(&m);
    let l = &m.layout;
    let s = &m.scale[l.line_l..l.line_l + l.nn + l.nb];
    let nl = s.len();
    // To the energy scaling, where A_l is nearly skew and P nearly orthogonal.
    let sc = |x: &DMatrix<f64>| {
        DMatrix::from_fn(nl, x.ncols(), |i, j| {
            x[(i, j)] * s[i] / if x.ncols() == nl { s[j] } else { 1.0 }
        })
    };
    let (p, a) = (sc(r.projector()), sc(&a_l));
    assert!(max_abs(&(&p * &p - &p)) < 1e-12, "P² ≠ P");
    let comm = &p * &a - &a * &p;
    assert!(
        max_abs(&comm) < 1e-12 * max_abs(&a),
        "P A ≠ A P: {}",
        max_abs(&comm)
    );
    let pd = &p * sc(r.static_part());
    assert!(max_abs(&pd) < 1e-12 * max_abs(&sc(r.static_part())));

    let mut q = reduced(false);
    q.line.mode_cutoff = 1e6;
    let above = AxisModel::new(&q);
    assert!(above.reduction().unwrap().is_none());
    for mode in Regime::all() {
        assert_eq!(
            above.continuous_physical(mode),
            above.continuous_lumped(mode)
        );
    }
}

/// The line and its coupling to the pistons are the same in every regime (lift-off,
/// saturation and the end stop change the mechanics only), so every regime's reduced A keeps
/// the dropped line directions to themselves: the rest of the axis never reads them, nothing
/// outside the line and nothing in the kept subspace drives them, and no input does. A state
/// in the kept subspace stays there through every switch, and a switch needs no projection.
/// Zero to round-off of A's entries in the energy scaling (1e-9 of its largest).
#[test]
fn every_regime_shares_the_kept_subspace() {
    for pid in [false, true] {
        let m = AxisModel::new(&reduced(pid));
        let r = m.reduction().unwrap().unwrap();
        let l = &m.layout;
        let (n, nl) = (l.n, l.nn + l.nb);
        for mode in Regime::all() {
            let (a, b) = m.continuous_physical(mode);
            let a_s = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * m.scale[i] / m.scale[j]);
            let tol = 1e-9 * max_abs(&a_s);
            for ls in [l.line_l, l.line_r] {
                let s = &m.scale[ls..ls + nl];
                let p = DMatrix::from_fn(nl, nl, |i, j| r.projector()[(i, j)] * s[i] / s[j]);
                let dropped = DMatrix::<f64>::identity(nl, nl) - &p;
                let outside = |i: usize| !(ls..ls + nl).contains(&i);
                let read = a_s.columns(ls, nl) * &dropped;
                let fed = &dropped * a_s.rows(ls, nl);
                for i in (0..n).filter(|&i| outside(i)) {
                    for j in 0..nl {
                        assert!(read[(i, j)].abs() < tol, "{mode:?}: row {i} reads {j}");
                        assert!(fed[(j, i)].abs() < tol, "{mode:?}: column {i} feeds {j}");
                    }
                }
                let from_kept = &dropped * a_s.view((ls, ls), (nl, nl)) * &p;
                assert!(
                    max_abs(&from_kept) < tol,
                    "{mode:?}: the kept modes feed the dropped"
                );
                assert!(
                    b.rows(ls, nl).iter().all(|&v| v == 0.0),
                    "an input drives the line"
                );
            }
        }
    }
}

/// In the band and beyond (10 Hz to 2 kHz, the specification's band is 1 kHz), controller off
/// and on, the reduction moves each entry of the lumped model's frequency response (stacks and
/// bearing, [`frf_lumped`]) by less than a quarter of the lumped line's own deviation from the
/// distributed line it discretises (eq. (15)-(17), [`frf`]), both relative to the exact
/// response: the reduction is finer than the resolution of the line it reduces. (Measured:
/// 0.11–0.19 of it below 300 Hz, 0.01–0.15 above.) The static part makes the error vanish
/// like f² towards 0 Hz (a plain truncation would keep the dropped modes' static share): 100
/// times larger at 100 Hz than at 10 Hz, to within 10 % (the next term, (f/f_1)² ≈ 3 % with
/// the first mode at f_1 = 584 Hz). Below 10 Hz the solves' round-off shows (cond(sI − A) ε:
/// 2e-9 and 6e-9 of the response at 1 Hz, with and without the dropped coordinates' rates).
#[test]
fn the_frequency_response_in_the_band_moves_by_less_than_the_lines_own_error() {
    for pid in [false, true] {
        let (pf, pr) = (full(pid), reduced(pid));
        let (mf, mr) = (AxisModel::new(&pf), AxisModel::new(&pr));
        let mut low = Vec::new();
        for f in [
            10.0, 30.0, 100.0, 300.0, 584.0, 1000.0, 1013.0, 1500.0, 2000.0,
        ] {
            let w = 2.0 * PI * f;
            let (hf, hr, ex) = (
                frf_lumped(&mf, w).unwrap(),
                frf_lumped(&mr, w).unwrap(),
                frf(&pf, w, None).unwrap(),
            );
            let (mut moved, mut own) = (0.0f64, 0.0f64);
            for o in 0..3 {
                for i in 0..3 {
                    moved = moved.max((hr[o][i] - hf[o][i]).norm() / ex[o][i].norm());
                    own = own.max((hf[o][i] - ex[o][i]).norm() / ex[o][i].norm());
                }
            }
            println!("pid {pid}, {f} Hz: moved {moved:.2e}, the lumped line's own error {own:.2e}");
            assert!(
                moved < 0.25 * own,
                "pid {pid}, {f} Hz: {moved:e} vs {own:e}"
            );
            low.push(moved);
        }
        let ratio = low[2] / low[0];
        assert!((ratio - 100.0).abs() < 10.0, "pid {pid}: not f²: {ratio}");
    }
}

/// A 1 ms raised-cosine force pulse on the bearing (peak 100 N; its spectrum lies below
/// 2 kHz, the side lobes 31 dB down), through the engine at 10 µs for 20 ms, controller on:
/// the bearing's and a stack's displacement with the reduced line follow the full one's to
/// 4e-3 of their peaks, the frequency response's largest move below 2 kHz in the test above
/// (measured: 7e-4 and 1e-3). A kick of 10 µs excites the dropped modes themselves and differs
/// by their ringing in the full model (4e-3 and 1e-2 of the peaks, docs/physics.md).
#[test]
fn a_pulse_in_the_band_has_the_same_response() {
    let (mut bf, mut br) = (
        ActiveAuxiliaryBearing::new(&full(true)).unwrap(),
        ActiveAuxiliaryBearing::new(&reduced(true)).unwrap(),
    );
    let (mut peak, mut diff) = ([0.0f64; 2], [0.0f64; 2]);
    for k in 0..2000 {
        let t = k as f64 * 1e-5;
        let f = if t < 1e-3 {
            50.0 * (1.0 - (2.0 * PI * t / 1e-3).cos())
        } else {
            0.0
        };
        let u = BearingInput {
            contact_force: [0.0, f],
            actuator_disturbance: [0.0; 4],
        };
        bf.step(&u, 1e-5).unwrap();
        br.step(&u, 1e-5).unwrap();
        let (of, or) = (bf.output(), br.output());
        for (j, (a, b)) in [
            (of.displacement[1], or.displacement[1]),
            (of.actuator_displacement[2], or.actuator_displacement[2]),
        ]
        .into_iter()
        .enumerate()
        {
            peak[j] = peak[j].max(a.abs());
            diff[j] = diff[j].max((a - b).abs());
        }
    }
    // The reduced regimes have an accepted modal basis (the dropped directions are an exact null
    // space), so the engine keeps its modal update.
    assert_eq!(br.modal_axes(), [true, true]);
    println!(
        "pulse: x_b {:.2e}, x_a {:.2e} of the peaks",
        diff[0] / peak[0],
        diff[1] / peak[1]
    );
    assert!(
        diff[0] < 4e-3 * peak[0] && diff[1] < 4e-3 * peak[1],
        "{diff:?} {peak:?}"
    );
}

/// The engine (Co-Simulation) and the ODE (Model Exchange) run the same reduced dynamics:
/// (x(h) − x)/h of the engine's exact step tends to the ODE's ẋ at first order (the error
/// halves with h, to within h ω_max ≈ 1e-3 with the 36 kHz plug mode left the fastest), and
/// the engine's line states stay in the kept subspace (the rest state is in it) through a
/// run that lifts a plug off and puts it back, to round-off (1e-12 of the axis's state in the
/// energy scaling, where the steps' round-off is cond(V) ε of it).
#[test]
fn engine_and_ode_run_the_same_reduced_dynamics() {
    let mut p = reduced(true);
    p.seal.preload = 200.0;
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    let m = AxisModel::new(&p);
    let r = m.reduction().unwrap().unwrap();
    let l = m.layout;
    let nl = l.nn + l.nb;
    let dropped = DMatrix::<f64>::identity(nl, nl) - r.projector();
    let load = BearingInput {
        contact_force: [1e3, -300.0],
        actuator_disturbance: [0.0; 4],
    };
    let mut lifted = false;
    for k in 0..600 {
        let u = if k < 300 {
            load
        } else {
            BearingInput::default()
        };
        b.step(&u, 1e-6).unwrap();
        lifted |= b.regimes()[0].lift_l;
        for axis in 0..2 {
            let x = b.axis_state_physical(axis).unwrap();
            let whole = (0..l.n)
                .map(|i| (x[i] * m.scale[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            for ls in [l.line_l, l.line_r] {
                let off = DMatrix::from_fn(nl, 1, |i, _| {
                    (0..nl).map(|k| dropped[(i, k)] * x[ls + k]).sum::<f64>() * m.scale[ls + i]
                });
                assert!(
                    off.norm() <= 1e-12 * whole,
                    "step {k}: {:e} of {whole:e}",
                    off.norm()
                );
            }
        }
    }
    assert!(lifted, "the load lifts plug L off");
    let input = load;
    let mut x0 = vec![0.0; b.ode_len()];
    b.ode_state(&mut x0);
    let mut dx = vec![0.0; b.ode_len()];
    b.ode_derivatives(
        &Cavities {
            open: [vec![false; 2 * l.nn], vec![false; 2 * l.nn]],
        },
        &Play::default(),
        &input,
        &mut dx,
    )
    .unwrap();
    let norm = |v: &[f64]| {
        v.iter()
            .enumerate()
            .map(|(i, x)| (m.scale[i % l.n] * x).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let err = |k: i32| {
        let h = 5e-6 / 2f64.powi(k);
        let mut c = b.clone();
        c.step(&input, h).unwrap();
        assert_eq!(c.regimes(), b.regimes());
        let mut x1 = vec![0.0; c.ode_len()];
        c.ode_state(&mut x1);
        let d: Vec<f64> = (0..x0.len()).map(|i| (x1[i] - x0[i]) / h - dx[i]).collect();
        norm(&d) / norm(&dx)
    };
    let (e1, e2, e3) = (err(10), err(11), err(12));
    println!("relative error {e1:.3e}, {e2:.3e}, {e3:.3e}");
    assert!(e3 < 1e-3, "{e3:e}");
    for ratio in [e1 / e2, e2 / e3] {
        assert!((ratio - 2.0).abs() < 0.1, "not first order: {ratio}");
    }
}

/// The reduction and the cavity model do not combine (a node held at the vapour pressure is
/// no combination of the kept modes), nor does a cut-off inside the specification's band:
/// both are refused with the parameter's name; 0 is the full line.
#[test]
fn a_cutoff_with_the_cavity_model_or_in_the_band_is_refused() {
    let mut p = BearingParams::default();
    p.line.mode_cutoff = 5e3;
    let e = ActiveAuxiliaryBearing::new(&p).unwrap_err().to_string();
    assert!(
        e.contains("line.modeCutoff") && e.contains("cavitation"),
        "{e}"
    );
    p.line.cavitation = false;
    p.line.mode_cutoff = 500.0;
    let e = ActiveAuxiliaryBearing::new(&p).unwrap_err().to_string();
    assert!(e.contains("line.modeCutoff") && e.contains("1000"), "{e}");
    p.line.mode_cutoff = 0.0;
    p.line.cavitation = true;
    assert!(ActiveAuxiliaryBearing::new(&p).is_ok());
}

/// With the line reduced, every regime, controller off and on, still has a modal form with a
/// well-conditioned basis, so the engine keeps its modal update: cond(V) below 1e3, as the
/// full line's. (With the dropped coordinates frozen, at eigenvalue 0, the regime with plug R
/// lifted and the PID on had none: cond(V) = 2.9e8, 0 shared with slow poles; each dropped
/// block relaxing at its own rate −|λ_b| keeps them apart.)
#[test]
fn every_reduced_regime_has_a_modal_form() {
    for pid in [false, true] {
        let m = AxisModel::new(&reduced(pid));
        for r in Regime::all() {
            let mm = aab_bearing::modal_axis::ModalMode::new(&m, r);
            let cond = mm.as_ref().map(|mm| mm.basis.cond());
            println!("pid {pid} {r:?}: cond(V) {cond:?}");
            assert!(cond.is_some_and(|c| c < 1e3), "pid {pid} {r:?}: {cond:?}");
        }
    }
}
