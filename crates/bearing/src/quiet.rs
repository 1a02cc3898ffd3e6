//! Long exact substeps where nothing can change a mode (issue 24, "quiet phases almost free").
//!
//! Within one mode an axis is linear, ż = Λ z + g in its modal coordinates (g = V⁻¹B u, the
//! held inputs' image), and the ZOH over any length is exact ([`crate::modal`]). The engine's
//! 5 µs substeps are only its event grid: they check the mode at their ends. A substep of
//! 2^k · 5 µs needs no grid if no switching function (contact of either plug, PID saturation,
//! end stop) and no node pressure (cavitation) can reach its threshold at any time within it.
//! This module bounds how far z can move from a centre ẑ over the whole interval, block by
//! block of Λ:
//!
//! * each block gets a quadratic (energy) norm ‖x‖_P = √(xᵀ P x) from the Lyapunov equation
//!   (Λ_b − α I)ᵀ P + P (Λ_b − α I) = −I, with α = 0 where that P is positive definite (the
//!   block is stable, however lightly damped) and a small α > 0 otherwise (the lines' volume
//!   invariants at λ ≈ 0 with the PID's integrator); the solved P is accepted only where
//!   both P and −((Λ_b − α I)ᵀ P + P (Λ_b − α I)) pass a Cholesky factorisation, so that
//!   ‖e^{Λ_b t} x‖_P ≤ e^{α t} ‖x‖_P holds for the P used. Each coordinate is bounded by the
//!   norm: |x_k| ≤ √((P⁻¹)_kk) ‖x‖_P (Cauchy–Schwarz in the P inner product);
//! * a stable, well-conditioned block is bounded about its equilibrium ẑ_b = −Λ_b⁻¹ g_b:
//!   ‖z_b(t) − ẑ_b‖_P ≤ ‖z_b(0) − ẑ_b‖_P for every t ≥ 0, whatever the substep's length;
//! * any other about its start, by its rate: z_b(t) − z_b(0) = ∫₀ᵗ e^{Λ_b s} ż_b(0) ds, so
//!   ‖z_b(t) − z_b(0)‖_P ≤ (e^{α t} − 1)/α · ‖ż_b(0)‖_P (t where α = 0).
//!
//! The radii r_b bound each coordinate's distance from ẑ; a switching row moves by at most
//! σ_j Σ_k ω_k r_{b(k)}, a node pressure by Σ_k c_k r_{b(k)} ([`ModalMode::changes`]). The mode
//! holds over the whole substep when that is below the sure margin of the mode at ẑ
//! ([`crate::switch_bound::sure_margin`]) and the lowest node pressure at ẑ less its move stays
//! above the vapour pressure.

use crate::modal_axis::ModalMode;
use nalgebra::DMatrix;

/// The shortest long substep is 2^QUIET_MIN_LEVEL substeps of the event grid (160 µs): a try
/// of the bound costs some ten grid substeps, so a shorter rung would not pay, and steps
/// shorter than it (a master's 10 µs or 100 µs) take the grid as before, bit for bit.
pub const QUIET_MIN_LEVEL: u32 = 5;
/// The longest: 2^40 · 5 µs ≈ 64 days.
pub const QUIET_MAX_LEVEL: u32 = 40;
/// Relative allowance for the round-off of the norms, of the centre and of the radii (a few
/// hundred ulps of each).
const SLACK: f64 = 1e-9;
/// A block's equilibrium is its centre only where cond(Λ_b) is below this (its error, cond ε,
/// is then far below any margin); else the block is bounded by its rate.
const COND_CENTRE: f64 = 1e8;
/// The shifts α tried, per unit ‖Λ_b‖_∞, after α = 0.
const SHIFTS: [f64; 4] = [1e-9, 1e-7, 1e-5, 1e-3];
/// And then absolute [1/s] (a block at λ = 0 exactly, ‖Λ_b‖ ≈ 0: P = I / 2α).
const ABS_SHIFTS: [f64; 4] = [1e-6, 1e-4, 1e-2, 1.0];

#[derive(Clone, Debug)]
struct Block {
    start: usize,
    dim: usize,
    /// Λ_b, row-major.
    lam: Vec<f64>,
    /// P, row-major.
    p: Vec<f64>,
    /// √((P⁻¹)_kk) per coordinate.
    reach: Vec<f64>,
    /// The shift α [1/s].
    alpha: f64,
    /// √(Σ_ij |P_ij|): ‖e‖_P ≤ this · max_i |e_i| (an error's norm).
    p_abs: f64,
    /// ‖Λ_b‖_∞ ‖Λ_b⁻¹‖_∞ where centred at the equilibrium.
    cond: f64,
    /// −Λ_b⁻¹ (row-major) where the block is centred at its equilibrium.
    neg_inv: Option<Vec<f64>>,
}

/// The per-block data of the bound of one mode (module doc), built once per mode.
#[derive(Clone, Debug)]
pub struct QuietMode {
    blocks: Vec<Block>,
}

/// ∞-norm (largest row sum) of a row-major d × d matrix.
fn norm_inf(m: &DMatrix<f64>) -> f64 {
    (0..m.nrows())
        .map(|i| m.row(i).iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|i| m.row(i).iter().copied().collect::<Vec<_>>())
        .collect()
}

/// P with (A − αI)ᵀ P + P (A − αI) = −I, where P and the left side's negative are both
/// positive definite to a Cholesky factorisation.
fn lyapunov(a: &DMatrix<f64>, alpha: f64) -> Option<DMatrix<f64>> {
    let d = a.nrows();
    let s = a - DMatrix::identity(d, d) * alpha;
    let st = s.transpose();
    let eye = DMatrix::<f64>::identity(d, d);
    let k = eye.kronecker(&st) + st.kronecker(&eye);
    let rhs = -DMatrix::<f64>::identity(d, d);
    let rhs = DMatrix::from_column_slice(d * d, 1, rhs.as_slice());
    let vp = k.lu().solve(&rhs)?;
    let p = DMatrix::from_column_slice(d, d, vp.as_slice());
    let p = (&p + p.transpose()) * 0.5;
    let m = -(&st * &p + &p * &s);
    let m = (&m + m.transpose()) * 0.5;
    (p.iter().all(|x| x.is_finite()) && p.clone().cholesky().is_some() && m.cholesky().is_some())
        .then_some(p)
}

/// √(xᵀ P x) of a row-major P.
fn p_norm(p: &[f64], x: &[f64]) -> f64 {
    let d = x.len();
    let mut q = 0.0;
    for i in 0..d {
        let row = &p[i * d..(i + 1) * d];
        q += x[i] * row.iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
    }
    q.max(0.0).sqrt()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

impl QuietMode {
    /// The blocks of `mm`'s basis, each with its norm (module doc); None where a block has
    /// none (no long substeps in this mode).
    pub fn new(mm: &ModalMode) -> Option<Self> {
        let blocks = mm
            .basis
            .blocks()
            .map(|(start, dim, lam)| {
                let l = DMatrix::from_row_slice(dim, dim, lam);
                let norm = norm_inf(&l);
                let (alpha, p) = std::iter::once(0.0)
                    .chain(SHIFTS.iter().map(|s| s * norm))
                    .chain(ABS_SHIFTS)
                    .find_map(|alpha| lyapunov(&l, alpha).map(|p| (alpha, p)))?;
                let pinv = p.clone().try_inverse()?;
                let reach = (0..dim).map(|k| pinv[(k, k)].max(0.0).sqrt()).collect();
                let (neg_inv, cond) = match (alpha, l.clone().try_inverse()) {
                    (a, Some(inv)) if a == 0.0 && norm * norm_inf(&inv) < COND_CENTRE => {
                        (Some(row_major(&-&inv)), norm * norm_inf(&inv))
                    }
                    _ => (None, 0.0),
                };
                let p_abs = p.iter().map(|x| x.abs()).sum::<f64>().sqrt();
                Some(Block {
                    start,
                    dim,
                    lam: lam.to_vec(),
                    p: row_major(&p),
                    reach,
                    alpha,
                    p_abs,
                    cond,
                    neg_inv,
                })
            })
            .collect::<Option<Vec<_>>>()?;
        Some(QuietMode { blocks })
    }

    /// The centre ẑ for the start `z` and the input image `g`: each equilibrium-centred
    /// block's equilibrium, the start elsewhere.
    pub fn centre(&self, z: &[f64], g: &[f64], out: &mut [f64]) {
        for b in &self.blocks {
            let span = b.start..b.start + b.dim;
            match &b.neg_inv {
                Some(ni) => {
                    let gb = &g[span.clone()];
                    for i in 0..b.dim {
                        let row = &ni[i * b.dim..(i + 1) * b.dim];
                        out[b.start + i] = row.iter().zip(gb).map(|(a, g)| a * g).sum::<f64>();
                    }
                }
                None => out[span.clone()].copy_from_slice(&z[span]),
            }
        }
    }

    /// Per coordinate, a bound of its distance from `centre` ([`QuietMode::centre`]) at every
    /// time within a substep of `h` from `z` with the input image `g` (module doc), into `r`;
    /// false where one is not finite.
    pub fn radii(&self, z: &[f64], centre: &[f64], g: &[f64], h: f64, r: &mut [f64]) -> bool {
        let mut d = [0.0f64; 16];
        for b in &self.blocks {
            let span = b.start..b.start + b.dim;
            let mut dv = vec![0.0; 0];
            let dx: &mut [f64] = if b.dim <= 16 {
                &mut d[..b.dim]
            } else {
                dv.resize(b.dim, 0.0);
                &mut dv
            };
            let size = match &b.neg_inv {
                Some(_) => {
                    let c = &centre[span.clone()];
                    for ((o, z), c) in dx.iter_mut().zip(&z[span.clone()]).zip(c) {
                        *o = z - c;
                    }
                    // The computed equilibrium is within d cond ε of the real one (×10).
                    let err = 1e-14 * b.dim as f64 * b.cond * (max_abs(c) + max_abs(dx));
                    p_norm(&b.p, dx) + err * b.p_abs
                }
                None => {
                    // ż_b(0) = Λ_b z_b(0) + g_b.
                    let zb = &z[span.clone()];
                    // Its round-off: d + 1 terms, each within ε of its size (×10).
                    let mut err = 0.0f64;
                    for (i, o) in dx.iter_mut().enumerate() {
                        let row = &b.lam[i * b.dim..(i + 1) * b.dim];
                        let gi = g[b.start + i];
                        *o = row.iter().zip(zb).map(|(a, z)| a * z).sum::<f64>() + gi;
                        let size = row.iter().zip(zb).map(|(a, z)| (a * z).abs()).sum::<f64>();
                        err = err.max(1e-15 * (b.dim + 1) as f64 * (size + gi.abs()));
                    }
                    let grow = if b.alpha > 0.0 {
                        (b.alpha * h).exp_m1() / b.alpha
                    } else {
                        h
                    };
                    grow * (p_norm(&b.p, dx) + err * b.p_abs)
                }
            };
            for (rk, reach) in r[span].iter_mut().zip(&b.reach) {
                *rk = reach * size * (1.0 + SLACK);
            }
            if !size.is_finite() {
                return false;
            }
        }
        true
    }
}
