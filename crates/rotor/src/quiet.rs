//! Long exact substeps out of contact (the quiet phases of issue 24): the rotor levitated in
//! its AMBs, away from both auxiliary bearings, is the linear system `ṡ = A s + B u` of
//! [`crate::model`] (eq. (1) with the AMBs' linear control, gyroscopics at the nominal spin,
//! which is constant without friction) under a constant body load (gravity) and the harmonic
//! unbalance `m e Ω² (cos φ, sin φ)`, `φ = φ0 + Ω τ`. Its solution over any length T is exact:
//!
//! `s(T) = s_p(φ0 + Ω T) + e^{AT} (s(0) - s_p(φ0))`,
//!
//! with `s_p(φ) = a_y s_g + m e Ω² Re(x e^{iφ})` the steady solution (`A s_g = -B L_body`,
//! `(iΩ - A) x = B L_unb`, the unbalance as a harmonic state rather than held or interpolated
//! over a substep). `e^{AT}` for `T = 2^j dt0` is the base rung's transition squared j times.
//!
//! Such a substep is taken only when a conservative bound proves that nothing can change the
//! model within it: no contact at either auxiliary bearing and no AMB saturation. The bound is
//! a Lyapunov function of the homogeneous part `s_h = s - s_p`: with `P` solving
//! `AᵀP + PA = -Q` (in states scaled by powers of two, `Q = I`; checked a posteriori,
//! `-(AᵀP + PA) ≥ Q/2` by a Cholesky factorisation), `V = s_hᵀ P s_h` never grows, so for every
//! row `c` and every τ ≥ 0, `|c s_h(τ)| ≤ √(c P⁻¹ cᵀ) √V(0)` (the largest of `c s_h` on the
//! ellipsoid `V ≤ V(0)`). The rotor's displacement at a bearing node then stays within
//! `|c s_g a_y| + (orbit radius) + √(c P⁻¹ cᵀ V(0))` of its static position for all time;
//! the bearing moves along a cubic (extrapolated with its velocity, or its prediction) whose
//! Bézier points bound it on the substep (convex hull). docs/rotor.md, "Quiet phases".

use crate::model::Model;
use nalgebra::{Cholesky, DMatrix, DVector};
use num_complex::Complex64;

/// Relative margin kept from the clearance and from the AMB force capacity: the short path
/// detects an onset with the cubic Hermite of the rotor's motion at mid-substep (its error at
/// a 10 µs substep is far below 1e-3 of the 0.5 mm clearance) and to round-off at the ends.
pub(crate) const MARGIN: f64 = 1e-3;
/// Longest quiet substep [s]: the chunk a step is covered in ([`crate::CHUNK_MAX`]).
const RUNG_MAX: f64 = crate::CHUNK_MAX;
/// Relative size of the last term of a series (and of the last doubling of the Lyapunov
/// integral) below which it is dropped: far below the unit round-off.
const SERIES_TOL: f64 = 1e-18;
/// Doublings of the Lyapunov integral at most: from h = 1/(4‖A‖) ≈ 1e-7 s, 2^100 h is
/// beyond any decay time a stable closed loop has; one that needs more is not quiet.
const MAX_DOUBLINGS: usize = 100;

/// How far a linear form of the state can get: `|form(s_p)| ≤ static·|a_y| + orbit·f_u`,
/// plus `gain · √V` for the homogeneous part.
#[derive(Clone, Debug)]
struct Envelope<const D: usize> {
    /// The form of the static solution per unit body acceleration [per m/s²].
    static_part: [f64; D],
    /// Radius of the form's harmonic orbit per unit unbalance force [per N].
    orbit: f64,
    /// √(Σ c P⁻¹ cᵀ) over the D rows (scaled states).
    gain: f64,
}

/// What the quiet substep needs of a model with the AMBs acting at the nominal spin Ω0.
#[derive(Clone, Debug)]
pub(crate) struct QuietModel {
    /// State scaling `s = D y` (powers of two, so exact).
    d: Vec<f64>,
    /// The Lyapunov matrix in the scaled states.
    p: DMatrix<f64>,
    /// Static solution per unit body acceleration along y.
    sg: Vec<f64>,
    /// Steady unbalance solution per unit force: `Re(x e^{iφ}) = xr cos φ - xi sin φ`.
    xr: Vec<f64>,
    xi: Vec<f64>,
    /// Rotor displacement at auxiliary bearing A, B.
    aux: [Envelope<2>; 2],
    /// AMB control axes (±45°) of A, B: r(f_x + f_y), r(-f_x + f_y).
    axes: [Envelope<1>; 4],
}

/// The transitions `e^{A 2^j dt0}`, j = 0 ..= J, in the scaled states (built once per base
/// substep; shared between clones).
#[derive(Clone, Debug)]
pub(crate) struct QuietRungs {
    /// Base substep [s] (canonical).
    pub(crate) dt0: f64,
    /// `phis[j]` over `2^j dt0`.
    phis: Vec<DMatrix<f64>>,
}

/// The loads of a quiet substep, constant over it: body acceleration [m/s²] and unbalance
/// force amplitude `m e Ω²` [N] at the spin angle φ0 [rad].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Loads {
    pub(crate) ay: f64,
    pub(crate) fu: f64,
    pub(crate) phi: f64,
}

impl QuietModel {
    /// Build for `model` with the AMBs acting; `None` if its closed loop has no Lyapunov
    /// function the check accepts (then no substep is quiet).
    pub(crate) fn new(model: &Model) -> Option<QuietModel> {
        let a = &model.a_on;
        let n = model.n;
        let (nm, nq) = (model.nm, model.nq());
        let d = balance(a);
        if d.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
            return None;
        }
        let a_s = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * d[j] / d[i]);
        let p = lyapunov(&a_s)?;
        let p = (&p + p.transpose()) * 0.5;
        let m = a_s.transpose() * &p + &p * &a_s;
        let check = (&m + m.transpose()) * -0.5 - DMatrix::identity(n, n) * 0.5;
        Cholesky::new(check)?;
        let pinv = Cholesky::new(p.clone())?.inverse();
        // Static and harmonic solutions, solved in the scaled states.
        let lu = a_s.clone().lu();
        let mut rhs = DVector::zeros(n);
        for i in 0..nm {
            rhs[nq + nm + i] = -model.body[i] / d[nq + nm + i];
        }
        let ys = lu.solve(&rhs)?;
        let mut mat = a_s.map(|x| Complex64::new(-x, 0.0));
        for i in 0..n {
            mat[(i, i)] += Complex64::new(0.0, model.omega0);
        }
        let mut b = DVector::from_element(n, Complex64::new(0.0, 0.0));
        for i in 0..nm {
            b[nq + i] = Complex64::new(model.row_unb[i] / d[nq + i], 0.0);
            b[nq + nm + i] = Complex64::new(0.0, -model.row_unb[i] / d[nq + nm + i]);
        }
        let yu = mat.lu().solve(&b)?;
        let sg: Vec<f64> = (0..n).map(|i| ys[i] * d[i]).collect();
        let xr: Vec<f64> = (0..n).map(|i| yu[i].re * d[i]).collect();
        let xi: Vec<f64> = (0..n).map(|i| yu[i].im * d[i]).collect();
        let envelope = |rows: &[Vec<f64>]| -> (Vec<f64>, f64, f64) {
            let mut stat = Vec::new();
            let (mut orbit2, mut gain2) = (0.0, 0.0);
            for c in rows {
                let dot = |x: &[f64]| c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>();
                stat.push(dot(&sg));
                orbit2 += dot(&xr).powi(2) + dot(&xi).powi(2);
                let cs = DVector::from_fn(n, |i, _| c[i] * d[i]);
                gain2 += cs.dot(&(&pinv * &cs));
            }
            (stat, orbit2.sqrt(), gain2.max(0.0).sqrt())
        };
        let node_rows = |row: &DVector<f64>| -> [Vec<f64>; 2] {
            let mut x = vec![0.0; n];
            let mut y = vec![0.0; n];
            for i in 0..nm {
                x[i] = row[i];
                y[nm + i] = row[i];
            }
            [x, y]
        };
        let aux = [0, 1].map(|b| {
            let (s, orbit, gain) = envelope(&node_rows(&model.row_aux[b]));
            Envelope {
                static_part: [s[0], s[1]],
                orbit,
                gain,
            }
        });
        let r = core::f64::consts::FRAC_1_SQRT_2;
        let iff = model.iff();
        let axes = [0, 1, 2, 3].map(|k| {
            let (b, second) = (k / 2, k % 2 == 1);
            let mut c = vec![0.0; n];
            c[iff + 2 * b] = if second { -r } else { r };
            c[iff + 2 * b + 1] = r;
            let (s, orbit, gain) = envelope(&[c]);
            Envelope {
                static_part: [s[0]],
                orbit,
                gain,
            }
        });
        let all = sg.iter().chain(&xr).chain(&xi).chain(p.iter());
        if !all.into_iter().all(|x| x.is_finite()) {
            return None;
        }
        Some(QuietModel {
            d,
            p,
            sg,
            xr,
            xi,
            aux,
            axes,
        })
    }

    /// The steady solution `s_p` at the loads into `out`.
    fn steady(&self, l: Loads, phi: f64, out: &mut [f64]) {
        let (c, s) = (phi.cos(), phi.sin());
        for (i, o) in out.iter_mut().enumerate() {
            *o = l.ay * self.sg[i] + l.fu * (self.xr[i] * c - self.xi[i] * s);
        }
    }

    /// Start of a quiet substep from state `s` at the loads `l`: the scaled homogeneous part
    /// into `y` and the radius `√V` of its Lyapunov ellipsoid; `None` if the AMBs may saturate
    /// (then no substep of any length is quiet).
    pub(crate) fn start(&self, s: &[f64], l: Loads, fmax: f64, y: &mut [f64]) -> Option<f64> {
        self.steady(l, l.phi, y);
        for i in 0..y.len() {
            y[i] = (s[i] - y[i]) / self.d[i];
        }
        let mut v = 0.0;
        for j in 0..y.len() {
            let col = self.p.column(j);
            let mut acc = 0.0;
            for i in 0..y.len() {
                acc += col[i] * y[i];
            }
            v += acc * y[j];
        }
        let root = v.max(0.0).sqrt();
        let ok = self.axes.iter().all(|e| {
            (e.static_part[0] * l.ay).abs() + e.orbit * l.fu.abs() + e.gain * root
                <= (1.0 - MARGIN) * fmax
        });
        (ok && root.is_finite()).then_some(root)
    }

    /// Whether the rotor stays clear of auxiliary bearing `b` (clearance `c` [m]) for all
    /// time, given the radius `root` from [`QuietModel::start`], while the bearing's position
    /// [x, y] lies in the convex hull of `points`.
    pub(crate) fn clear_of(
        &self,
        b: usize,
        l: Loads,
        root: f64,
        points: &[[f64; 2]],
        c: f64,
    ) -> bool {
        let e = &self.aux[b];
        let g = [e.static_part[0] * l.ay, e.static_part[1] * l.ay];
        let far = points
            .iter()
            .map(|p| (g[0] - p[0]).hypot(g[1] - p[1]))
            .fold(0.0, f64::max);
        far + e.orbit * l.fu.abs() + e.gain * root <= (1.0 - MARGIN) * c
    }

    /// The exact end of the substep over `rungs.phis[j]`: `s = s_p(φ1) + D Φ y` (`y` from
    /// [`QuietModel::start`], `end` the loads at the spin angle φ1 of the end; `work` of the
    /// state's length).
    pub(crate) fn advance(
        &self,
        rungs: &QuietRungs,
        j: usize,
        y: &[f64],
        end: Loads,
        s: &mut [f64],
        work: &mut [f64],
    ) {
        let phi = &rungs.phis[j];
        let n = y.len();
        work.fill(0.0);
        for k in 0..n {
            let yk = y[k];
            if yk != 0.0 {
                let col = phi.column(k);
                for i in 0..n {
                    work[i] += col[i] * yk;
                }
            }
        }
        self.steady(end, end.phi, s);
        for i in 0..n {
            s[i] += self.d[i] * work[i];
        }
    }

    /// The rungs over `2^j dt0` for j = 0 ..= J (2^J dt0 ≤ [`RUNG_MAX`]) from the exact
    /// transition over dt0, `phi0` (unscaled), by squaring.
    pub(crate) fn rungs(&self, dt0: f64, phi0: &DMatrix<f64>) -> QuietRungs {
        let n = self.d.len();
        let d = &self.d;
        let mut phis = vec![DMatrix::from_fn(n, n, |i, j| phi0[(i, j)] * d[j] / d[i])];
        let mut len = dt0;
        while 2.0 * len <= RUNG_MAX {
            let last = phis.last().expect("one rung at least");
            let next = last * last;
            phis.push(next);
            len *= 2.0;
        }
        QuietRungs { dt0, phis }
    }
}

impl QuietRungs {
    /// The longest rung index.
    pub(crate) fn top(&self) -> usize {
        self.phis.len() - 1
    }
}

/// `P = ∫₀^∞ e^{Aᵀt} e^{At} dt` (the solution of `AᵀP + PA = -I` for a stable A): over a
/// short h by its series `Σ h^{k+1}/(k+1)! L^k(I)`, `L(X) = AᵀX + XA`, then doubled,
/// `P(2T) = P(T) + e^{AᵀT} P(T) e^{AT}`, until the doubling adds nothing. `None` if it does
/// not settle (A not stable enough).
fn lyapunov(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let norm = a.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    // 2‖A‖h = 1/2: the terms of both series fall by at least 2(k + 1) each.
    let h = 0.25 / norm;
    let at = a.transpose();
    let mut lk = DMatrix::identity(n, n);
    let mut coef = h;
    let mut p = &lk * coef;
    for k in 1..60 {
        lk = &at * &lk + &lk * a;
        coef *= h / (k as f64 + 1.0);
        let term = &lk * coef;
        p += &term;
        if term.norm() <= SERIES_TOL * p.norm() {
            break;
        }
    }
    let mut t = DMatrix::identity(n, n);
    let mut phi = t.clone();
    for k in 1..60 {
        t = (a * &t) * (h / k as f64);
        phi += &t;
        if t.norm() <= SERIES_TOL * phi.norm() {
            break;
        }
    }
    for _ in 0..MAX_DOUBLINGS {
        let add = phi.transpose() * &p * &phi;
        let settled = add.norm() <= SERIES_TOL * p.norm();
        p += add;
        if settled {
            return Some(p);
        }
        phi = &phi * &phi;
        if !phi.iter().all(|x| x.is_finite()) {
            return None;
        }
    }
    None
}

/// Osborne's balancing (LAPACK's `gebal`, without permutations): the scaling d, powers of
/// two, for which each state's row and column of `D⁻¹ A D` (off the diagonal) have the same
/// 1-norm.
fn balance(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut d = vec![1.0f64; n];
    for _ in 0..100 {
        let mut changed = false;
        for i in 0..n {
            let (mut r, mut c) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    r += a[(i, j)].abs() * d[j] / d[i];
                    c += a[(j, i)].abs() * d[i] / d[j];
                }
            }
            if r == 0.0 || c == 0.0 {
                continue;
            }
            let f = 2f64.powi((0.5 * (r / c).log2()).round() as i32);
            if f != 1.0 {
                d[i] *= f;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    d
}
