//! Each model step next to the bare arithmetic of its state update (the limit), native (no
//! FFI), and the cheaper forms of the same update:
//! - `bearing_step/{1us,10us,100us}`: `ActiveAuxiliaryBearing::step` (both axes, the modal
//!   update); `bearing_step_dense/*`: the same with `use_dense_update(true)` (the dense [Φ Γ]
//!   update); `bearing_step_output/*` and `bearing_step_output_dense/*`: a step and the
//!   outputs after it, what the FMU's `fmi3DoStep` does;
//!   `bearing_limit/dense/*`: the same number of dense n×n (+ n×m input) mat-vecs, two axes,
//!   nothing else; `bearing_limit/sparse_phi/*`: Φ(h) with the entries below 1e-12 of its
//!   largest dropped, in CSR (the "banded" form: a wave crosses only a few segments per
//!   substep); `bearing_limit/modal/*`: a block-diagonal (2×2) modal update plus the input
//!   and the 4 output rows the mode check needs.
//! - `rotor_step/{free,contact}`: `RotorAmb::step` at 1 µs (levitated; in contact after a
//!   drop, state cloned outside the timing); `rotor_limit/dense`: Φ s + Γ0 u0 + Γ1 u1 and the
//!   gyroscopic product, the mat-vecs of one out-of-contact substep; `rotor_limit/contact`: those
//!   plus the implicit contact solve's arithmetic (law, 4×4 Jacobian and inverse per Newton
//!   iteration, at the engine's measured iteration count) and the n×4 end correction.
//!
//! - `bearing_modal_basis/{pid_off,pid_on}`: the modal basis of the mode at rest, what a
//!   bearing instance computes on its first step.
//!
//! With `AAB_LIMITS_REPORT=FILE` it also writes the sizes and accuracy figures that
//! `docs/benchmarks.md` quotes (nonzeros, the truncation error of the sparse Φ, the error of a
//! trapezoidal banded step) as `key value` lines.

use aab_bearing::model::Regime;
use aab_bearing::zoh::Discrete;
use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use aab_rotor::{RotorAmb, RotorInput, RotorParams};
use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use nalgebra::DMatrix;
use std::fmt::Write as _;

/// Internal substeps of one communication step (the engine's H_SUB_MAX = 5 µs).
fn substeps(h: f64) -> usize {
    ((h / aab_bearing::engine::H_SUB_MAX) * (1.0 - 1e-12))
        .ceil()
        .max(1.0) as usize
}

/// Compressed sparse rows of the entries of `m` (row-major n×n) above `tol` times its largest.
struct Csr {
    ptr: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl Csr {
    fn from_dense(m: &[f64], n: usize, rel_tol: f64) -> Csr {
        let big = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let mut c = Csr {
            ptr: vec![0],
            col: Vec::new(),
            val: Vec::new(),
        };
        for i in 0..n {
            for j in 0..n {
                let v = m[i * n + j];
                if v.abs() > rel_tol * big {
                    c.col.push(j);
                    c.val.push(v);
                }
            }
            c.ptr.push(c.col.len());
        }
        c
    }
    fn nnz(&self) -> usize {
        self.val.len()
    }
    #[inline]
    fn apply(&self, x: &[f64], g: &[f64], m: usize, u: &[f64], out: &mut [f64]) {
        for i in 0..out.len() {
            let mut acc = 0.0;
            for k in self.ptr[i]..self.ptr[i + 1] {
                acc += self.val[k] * x[self.col[k]];
            }
            for k in 0..m {
                acc += g[i * m + k] * u[k];
            }
            out[i] = acc;
        }
    }
}

/// ∞-norm of a row-major n×n matrix.
fn norm_inf(m: &[f64], n: usize) -> f64 {
    (0..n)
        .map(|i| m[i * n..(i + 1) * n].iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn bearing(c: &mut Criterion) {
    let params = BearingParams::default();
    let engine = ActiveAuxiliaryBearing::new(&params).expect("default bearing");
    let model = engine.model();
    let n = model.layout.n;
    let m = aab_bearing::model::N_INPUTS;
    let (a, b) = model.continuous(Regime::default());
    let input = BearingInput {
        contact_force: [0.0, -100.0],
        ..Default::default()
    };
    let mut report = String::new();
    let _ = writeln!(report, "bearing.states_per_axis {n}");
    let nnz_a = a.iter().filter(|v| **v != 0.0).count();
    let _ = writeln!(report, "bearing.nnz_A {nnz_a}");

    {
        // How often the piecewise-linear mode changes under the bench input (each change is
        // located by bisection: extra mat-vecs).
        let mut e = engine.clone();
        let mut changes = 0;
        let mut last = e.regimes();
        for _ in 0..100_000 {
            e.step(&input, 1e-6).expect("step");
            if e.regimes() != last {
                changes += 1;
                last = e.regimes();
            }
        }
        let _ = writeln!(report, "bearing.mode_changes_per_1e5_steps {changes}");
        let _ = writeln!(report, "bearing.mode_after_0.1s {:?}", e.regimes());
    }
    for (group, dense, output) in [
        ("bearing_step", false, false),
        ("bearing_step_dense", true, false),
        ("bearing_step_output", false, true),
        ("bearing_step_output_dense", true, true),
    ] {
        let mut g = c.benchmark_group(group);
        for (label, h) in [("1us", 1e-6), ("10us", 1e-5), ("100us", 1e-4)] {
            let mut e = engine.clone();
            e.use_dense_update(dense);
            e.step(&input, h).expect("warm-up step");
            assert_eq!(e.modal_axes(), [!dense; 2], "{group}: the update measured");
            g.bench_function(label, |bch| {
                bch.iter(|| {
                    e.step(&input, h).expect("step");
                    if output {
                        black_box(e.output());
                    }
                })
            });
        }
        g.finish();
    }

    let mut g = c.benchmark_group("bearing_limit");
    for (label, h) in [("1us", 1e-6), ("10us", 1e-5), ("100us", 1e-4)] {
        let ns = substeps(h);
        let hs = h / ns as f64;
        let d = Discrete::new(&a, &b, hs);
        let x0: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() * 1e-6).collect();
        let u = [0.0, 0.0, 0.0, 1.0];
        let (mut xa, mut xb) = (x0.clone(), x0.clone());
        let (mut ya, mut yb) = (vec![0.0; n], vec![0.0; n]);
        g.bench_function(format!("dense/{label}"), |bch| {
            bch.iter(|| {
                for _ in 0..ns {
                    d.apply2(&xa, &u, &mut ya, &xb, &u, &mut yb);
                    std::mem::swap(&mut xa, &mut ya);
                    std::mem::swap(&mut xb, &mut yb);
                }
                black_box(&xa);
            })
        });
        // The same product by nalgebra's SIMD matrix product, both axes as one n×2 block:
        // what the dense form costs with the best kernel at hand.
        let phim = DMatrix::<f64>::from_row_slice(n, n, &d.phi);
        let gam = DMatrix::<f64>::from_row_slice(n, m, &d.gamma);
        let mut xs = DMatrix::<f64>::from_fn(n, 2, |i, _| x0[i]);
        let mut ys = DMatrix::<f64>::zeros(n, 2);
        let us = DMatrix::<f64>::from_fn(m, 2, |i, _| u[i]);
        g.bench_function(format!("dense_simd/{label}"), |bch| {
            bch.iter(|| {
                for _ in 0..ns {
                    ys.gemm(1.0, &phim, &xs, 0.0);
                    ys.gemm(1.0, &gam, &us, 1.0);
                    std::mem::swap(&mut xs, &mut ys);
                }
                black_box(&xs);
            })
        });
        // Sparse Φ: drop entries below 1e-12 of the largest; the error this makes per
        // substep is at most ||ΔΦ||∞ relative to ||x||∞.
        let csr = Csr::from_dense(&d.phi, n, 1e-12);
        let mut dphi = d.phi.clone();
        for i in 0..n {
            for k in csr.ptr[i]..csr.ptr[i + 1] {
                dphi[i * n + csr.col[k]] = 0.0;
            }
        }
        let _ = writeln!(
            report,
            "bearing.phi_{label}.substeps {ns}\nbearing.phi_{label}.nnz_1e-12 {}\nbearing.phi_{label}.dropped_norm {:.3e}",
            csr.nnz(),
            norm_inf(&dphi, n) / norm_inf(&d.phi, n).max(1e-300)
        );
        let (mut xa, mut xb) = (x0.clone(), x0.clone());
        g.bench_function(format!("sparse_phi/{label}"), |bch| {
            bch.iter(|| {
                for _ in 0..ns {
                    csr.apply(&xa, &d.gamma, m, &u, &mut ya);
                    csr.apply(&xb, &d.gamma, m, &u, &mut yb);
                    std::mem::swap(&mut xa, &mut ya);
                    std::mem::swap(&mut xb, &mut yb);
                }
                black_box(&xa);
            })
        });
        // Modal: n/2 rotations-with-decay, the n×m input, and 4 output rows for the mode
        // check, per axis (the arithmetic only; the basis change at a mode switch is n×n).
        let blocks: Vec<[f64; 4]> = (0..n / 2)
            .map(|j| {
                let (s, c) = (0.01 * j as f64).sin_cos();
                [c, -s, s, c]
            })
            .collect();
        let rows: Vec<f64> = (0..4 * n).map(|k| (k as f64).cos()).collect();
        let (mut xa, mut xb) = (x0.clone(), x0.clone());
        g.bench_function(format!("modal/{label}"), |bch| {
            bch.iter(|| {
                let mut chk = 0.0;
                for _ in 0..ns {
                    for x in [&mut xa, &mut xb] {
                        for (j, bl) in blocks.iter().enumerate() {
                            let (p, q) = (x[2 * j], x[2 * j + 1]);
                            let gi = &d.gamma[2 * j * m..2 * j * m + 2 * m];
                            let mut up = 0.0;
                            let mut uq = 0.0;
                            for k in 0..m {
                                up += gi[k] * u[k];
                                uq += gi[m + k] * u[k];
                            }
                            x[2 * j] = bl[0] * p + bl[1] * q + up;
                            x[2 * j + 1] = bl[2] * p + bl[3] * q + uq;
                        }
                        for r in 0..4 {
                            let row = &rows[r * n..(r + 1) * n];
                            chk += row.iter().zip(x.iter()).map(|(a, b)| a * b).sum::<f64>();
                        }
                    }
                }
                black_box(chk);
            })
        });
    }
    g.finish();

    // Accuracy of the banded alternative: a trapezoidal (Cayley) step, 2nd order, whose
    // matrices keep A's sparsity: error after 1 ms of a unit step of contact force.
    for (label, h) in [("1us", 1e-6f64), ("5us", 5e-6)] {
        let steps = (1e-3 / h).round() as usize;
        let exact = Discrete::new(&a, &b, h);
        let id = DMatrix::<f64>::identity(n, n);
        let lhs = (&id - &a * (0.5 * h)).lu();
        let rhs_m = &id + &a * (0.5 * h);
        let bu = &b * h;
        let u = nalgebra::DVector::from_column_slice(&[1.0, 0.0, 0.0, 0.0]);
        let mut xe = vec![0.0; n];
        let mut ye = vec![0.0; n];
        let mut xt = nalgebra::DVector::<f64>::zeros(n);
        for _ in 0..steps {
            exact.apply(&xe, u.as_slice(), &mut ye);
            std::mem::swap(&mut xe, &mut ye);
            let r = &rhs_m * &xt + &bu * &u;
            xt = lhs.solve(&r).expect("trapezoidal solve");
        }
        let err = xe
            .iter()
            .zip(xt.iter())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let scale = xe.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let _ = writeln!(
            report,
            "bearing.trapezoidal_{label}.rel_error_1ms {:.3e}",
            err / scale.max(1e-300)
        );
    }

    // Rotor: n = 48, nq = 20.
    let rp = RotorParams::default();
    let rotor = RotorAmb::new(&rp).expect("default rotor");
    let rm = rotor.model();
    let (rn, nq) = (rm.n, rm.nq());
    let _ = writeln!(report, "rotor.states {rn}\nrotor.modal_forces {nq}");
    let mut g = c.benchmark_group("rotor_step");
    let h = 1e-6;
    let free_in = RotorInput::default();
    {
        let mut r = rotor.clone();
        r.step(&free_in, 0.0, h).expect("warm-up");
        let mut t = h;
        g.bench_function("free", |bch| {
            bch.iter(|| {
                r.step(&free_in, t, h).expect("step");
                t += h;
            })
        });
    }
    let mut drop = rp.clone();
    drop.amb_failure_time = 0.0;
    let mut r = RotorAmb::new(&drop).expect("drop rotor");
    let mut t = 0.0;
    let mut contact_steps = 0u32;
    loop {
        r.step(&free_in, t, h).expect("step");
        t += h;
        if r.output().normal_force.iter().any(|f| *f != 0.0) {
            contact_steps += 1;
            if contact_steps >= 50 {
                break;
            }
        }
        assert!(t < 0.1, "the dropped rotor never touched");
    }
    g.bench_function("contact", |bch| {
        bch.iter_batched_ref(
            || r.clone(),
            |x| x.step(&free_in, t, h).expect("step"),
            BatchSize::SmallInput,
        )
    });
    g.finish();
    let mut g = c.benchmark_group("rotor_limit");
    let phi = DMatrix::<f64>::from_fn(rn, rn, |i, j| ((i * rn + j) as f64).sin());
    let g0 = DMatrix::<f64>::from_fn(rn, nq, |i, j| ((i + j) as f64).cos());
    let g1 = g0.clone();
    let gyro = DMatrix::<f64>::from_fn(nq, nq, |i, j| ((i * j) as f64).sin());
    let s = nalgebra::DVector::<f64>::from_fn(rn, |i, _| i as f64 * 1e-3);
    let u0 = nalgebra::DVector::<f64>::from_fn(nq, |i, _| i as f64);
    let mut pred = nalgebra::DVector::<f64>::zeros(rn);
    let mut tmp = nalgebra::DVector::<f64>::zeros(nq);
    g.bench_function("dense", |bch| {
        bch.iter(|| {
            tmp.gemv(1.0, &gyro, &s.rows(nq, nq), 0.0);
            pred.gemv(1.0, &phi, &s, 0.0);
            pred.gemv(1.0, &g0, &u0, 1.0);
            pred.gemv(1.0, &g1, &tmp, 1.0);
            black_box(&pred);
        })
    });
    // In contact a substep adds the implicit solve for the 4 contact forces: per Newton
    // iteration one evaluation of the law at both bearings, the 4×4 Jacobian (two 4×4
    // products) and its inverse; then the end-state correction Γ1c F (n×4). The iteration
    // count is the engine's own mean over 200 steps of the contact bench's state.
    let (iters, subs) = {
        let mut x = r.clone();
        let s0 = x.stats();
        let mut tt = t;
        for _ in 0..200 {
            x.step(&free_in, tt, h).expect("step");
            tt += h;
        }
        let s1 = x.stats();
        (
            (s1.newton_iterations - s0.newton_iterations) as f64,
            (s1.contact_substeps - s0.contact_substeps).max(1) as f64,
        )
    };
    let per_sub = iters / subs;
    let subs_per_step = subs / 200.0;
    let _ = writeln!(
        report,
        "rotor.contact.newton_per_substep {per_sub:.2}\nrotor.contact.substeps_per_step {subs_per_step:.2}"
    );
    let law = rm.law;
    let omega = rp.speed;
    let sx = nalgebra::Matrix4::<f64>::from_fn(|i, j| if i == j { -1e-9 } else { 1e-11 });
    let sv = sx * 1e3;
    let g1c = DMatrix::<f64>::from_fn(rn, 4, |i, j| ((i + 3 * j) as f64).sin());
    let n_iter = per_sub.round().max(1.0) as usize;
    let n_sub = subs_per_step.round().max(1.0) as usize;
    let c0 = law.clearance;
    g.bench_function("contact", |bch| {
        bch.iter(|| {
            for _ in 0..n_sub {
                tmp.gemv(1.0, &gyro, &s.rows(nq, nq), 0.0);
                pred.gemv(1.0, &phi, &s, 0.0);
                pred.gemv(1.0, &g0, &u0, 1.0);
                pred.gemv(1.0, &g1, &tmp, 1.0);
                let mut f = nalgebra::Vector4::<f64>::new(10.0, -300.0, 5.0, -200.0);
                for _ in 0..n_iter {
                    let d = sx * f;
                    let v = sv * f;
                    let mut res = f;
                    let mut ld = nalgebra::Matrix4::<f64>::zeros();
                    let mut lvv = nalgebra::Matrix4::<f64>::zeros();
                    for b in 0..2 {
                        let e = law.eval(
                            [d[2 * b], -c0 - 2e-6 + d[2 * b + 1]],
                            [v[2 * b] + 1e-3, v[2 * b + 1] - 1e-3],
                            omega,
                        );
                        for i in 0..2 {
                            res[2 * b + i] -= e.force[i];
                            for j in 0..2 {
                                ld[(2 * b + i, 2 * b + j)] = e.dfd[i][j];
                                lvv[(2 * b + i, 2 * b + j)] = e.dfv[i][j];
                            }
                        }
                    }
                    let jac = nalgebra::Matrix4::identity() - ld * sx - lvv * sv;
                    if let Some(ji) = jac.try_inverse() {
                        f -= ji * res * 1e-3;
                    }
                }
                pred.gemv(1.0, &g1c, &f, 1.0);
            }
            black_box(&pred);
        })
    });
    g.finish();

    if let Some(path) = std::env::var_os("AAB_LIMITS_REPORT") {
        std::fs::write(path, report).expect("write the limits report");
    }
}

/// `bearing_modal_basis/{pid_off,pid_on}`: `ModalBasis::new` of the default parameters' mode
/// at rest (the basis a bearing builds on its first step), once per iteration.
fn modal_basis(c: &mut Criterion) {
    let mut g = c.benchmark_group("bearing_modal_basis");
    for (label, pid) in [("pid_off", false), ("pid_on", true)] {
        let params = BearingParams {
            control_on: pid,
            ..BearingParams::default()
        };
        let engine = ActiveAuxiliaryBearing::new(&params).expect("default bearing");
        let (a, b) = engine.model().continuous(Regime::default());
        g.bench_function(label, |bch| {
            bch.iter(|| aab_bearing::modal::ModalBasis::new(black_box(&a), black_box(&b)))
        });
    }
    g.finish();
}

criterion_group!(benches, bearing, modal_basis);
criterion_main!(benches);
