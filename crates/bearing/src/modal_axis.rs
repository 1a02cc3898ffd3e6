//! One axis mode in modal coordinates: the basis of its continuous model ([`crate::modal`])
//! and the rows the engine's hot path reads from the modal coordinates z instead of the
//! physical state (each physical quantity cᵀx used there is one row (cᵀV) · z): the
//! switching functions of [`AxisModel::switching_functions`], the PID's u_lin, the outputs,
//! and a bound on the node pressures for the cavity check.
//!
//! With the default parameters every one of the 36 regimes has one, PID off and on
//! (`tests/modal.rs` checks it, cond(V) 27–638); a mode without one (a defective eigenvalue
//! that the decomposition does not resolve to round-off) keeps the dense update.

use crate::modal::{dot, ModalBasis};
use crate::model::{AxisModel, Regime};

/// The four sums Σ_k rows[k][j] z_k.
#[inline]
fn rows4(rows: &[[f64; 4]], z: &[f64]) -> [f64; 4] {
    let mut acc = [0.0; 4];
    for (r, &zk) in rows.iter().zip(z) {
        for j in 0..4 {
            acc[j] += r[j] * zk;
        }
    }
    acc
}

/// Σ_k w_k |a_k| in four independent partial sums, as the two pairs an SSE2 register holds,
/// so that it vectorises (a single running sum does not); the order differs from a sequential
/// sum's by round-off only.
fn weighted_abs_sum(w: &[f64], a: &[f64]) -> f64 {
    let m = w.len().min(a.len());
    let (w, a) = (w[..m].chunks_exact(4), a[..m].chunks_exact(4));
    let tail: f64 = (w.remainder().iter().zip(a.remainder()))
        .map(|(w, x)| w * x.abs())
        .sum();
    let (mut lo, mut hi) = ([0.0f64; 2], [0.0f64; 2]);
    for (w, x) in w.zip(a) {
        for j in 0..2 {
            lo[j] += w[j] * x[j].abs();
            hi[j] += w[2 + j] * x[2 + j].abs();
        }
    }
    ((lo[0] + lo[1]) + (hi[0] + hi[1])) + tail
}

/// A mode's modal basis and rows, see the module doc.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalMode {
    /// The basis of the mode's scaled (A, B).
    pub basis: ModalBasis,
    /// Per modal coordinate k, the rows of [k_c (x_pL − x_b) (the linear part of N_L) [N],
    /// k_c (x_pR + x_b) (of N_R) [N], u_lin [N] (zeros with the PID disabled, as
    /// [`AxisModel::u_lin`]), x_b [m]]: interleaved, so the four sums vectorise as one.
    switching: Vec<[f64; 4]>,
    /// u_lin [N].
    u_lin: Vec<f64>,
    /// Per switching row j, σ_j = max_k |R_jk| (in the row's unit), R the rows of `switching`.
    switch_scale: [f64; 4],
    /// Per modal coordinate k, ω_k = max_j |R_jk| / σ_j over the rows with σ_j > 0, so that
    /// |R_j · d| ≤ σ_j Σ_k ω_k |d_k| for every row and every d.
    switch_weight: Vec<f64>,
    /// Per modal coordinate, the rows of [x_b [m], v_b [m/s], x_aL [m], x_aR [m]].
    outputs: Vec<[f64; 4]>,
    /// The node states (scaled index) and their pressure per unit ξ, 1/s_i [Pa].
    nodes: Vec<(usize, f64)>,
    /// The node pressure deviations per unit z, column-major (nodes × n) [Pa]: p − p_0 of
    /// every node as one product whose inner loop runs over the nodes (vectorised).
    node_cols: Vec<f64>,
    /// Per modal coordinate k, max over the nodes of |V[i, k]| / s_i [Pa]:
    /// |p_i − p_0| = |Σ_k V[i, k] z_k| / s_i ≤ Σ_k (this) |z_k| (the triangle inequality).
    node_bound: Vec<f64>,
    /// Per modal coordinate k, [ω_k, node bound_k] side by side, the weights of
    /// [`ModalMode::changes`] (one load and one product of a pair per coordinate).
    change_weights: Vec<[f64; 2]>,
}

impl ModalMode {
    /// The modal form of `mode`, or None where its basis is not accepted (the dense update is
    /// used there).
    pub fn new(model: &AxisModel, mode: Regime) -> Option<Self> {
        let (a, b) = model.continuous(mode);
        let basis = ModalBasis::new(&a, &b)?;
        let l = &model.layout;
        let n = l.n;
        let s = &model.scale;
        let unit = |i: usize| -> Vec<f64> {
            let mut c = vec![0.0; n];
            c[i] = 1.0 / s[i];
            c
        };
        let kc = model.params.plug.contact_stiffness;
        let mut c_l = vec![0.0; n];
        c_l[l.xpl] = kc / s[l.xpl];
        c_l[l.xb] = -kc / s[l.xb];
        let mut c_r = vec![0.0; n];
        c_r[l.xpr] = kc / s[l.xpr];
        c_r[l.xb] = kc / s[l.xb];
        let mut c_u = vec![0.0; n];
        if model.params.control_on {
            let g = model.u_gains();
            for (idx, gain) in [(l.xb, g[0]), (l.z, g[1]), (l.w, g[2]), (l.xb + 1, g[3])] {
                c_u[idx] += gain / s[idx];
            }
        }
        let nodes: Vec<(usize, f64)> = [l.line_l, l.line_r]
            .into_iter()
            .flat_map(|ls| (ls..ls + l.nn).map(|i| (i, 1.0 / s[i])))
            .collect();
        let node_cols: Vec<f64> = (0..n)
            .flat_map(|k| nodes.iter().map(move |&(i, per)| (i, per, k)))
            .map(|(i, per, k)| basis.v_row(i)[k] * per)
            .collect();
        let node_bound: Vec<f64> = node_cols
            .chunks_exact(nodes.len())
            .map(|col| col.iter().fold(0.0f64, |m, c| m.max(c.abs())))
            .collect();
        let interleave = |rows: [Vec<f64>; 4]| -> Vec<[f64; 4]> {
            (0..n)
                .map(|k| [rows[0][k], rows[1][k], rows[2][k], rows[3][k]])
                .collect()
        };
        let u_lin = basis.row_of(&c_u);
        let switching = interleave([
            basis.row_of(&c_l),
            basis.row_of(&c_r),
            u_lin.clone(),
            basis.row_of(&unit(l.xb)),
        ]);
        let mut switch_scale = [0.0f64; 4];
        for r in &switching {
            for j in 0..4 {
                switch_scale[j] = switch_scale[j].max(r[j].abs());
            }
        }
        let switch_weight: Vec<f64> = switching
            .iter()
            .map(|r| {
                (0..4)
                    .filter(|&j| switch_scale[j] > 0.0)
                    .fold(0.0f64, |w, j| w.max(r[j].abs() / switch_scale[j]))
            })
            .collect();
        Some(ModalMode {
            switching,
            u_lin,
            switch_scale,
            change_weights: switch_weight
                .iter()
                .zip(&node_bound)
                .map(|(&w, &p)| [w, p])
                .collect(),
            switch_weight,
            outputs: interleave([
                basis.row_of(&unit(l.xb)),
                basis.row_of(&unit(l.xb + 1)),
                basis.row_of(&unit(0)),
                basis.row_of(&unit(l.xar)),
            ]),
            nodes,
            node_cols,
            node_bound,
            basis,
        })
    }

    /// The switching functions at z, in the order and with the constants of
    /// [`AxisModel::switching_functions`].
    pub fn switching(&self, model: &AxisModel, z: &[f64]) -> [f64; 6] {
        Self::thresholds(model, self.switching_sums(z))
    }

    /// The sums of the switching rows at z, [N_L − N₀, N_R − N₀, u_lin, x_b] ([N], [N], [N],
    /// [m]): what [`ModalMode::thresholds`] turns into the switching functions.
    pub fn switching_sums(&self, z: &[f64]) -> [f64; 4] {
        rows4(&self.switching, z)
    }

    /// The switching functions from the sums of their rows ([`ModalMode::switching_sums`]):
    /// each function is one sum plus a constant, so it is non-decreasing in that sum, also
    /// in floating point.
    pub fn thresholds(model: &AxisModel, [n_l, n_r, u, xb]: [f64; 4]) -> [f64; 6] {
        let p = &model.params;
        let n0 = p.seal.preload;
        let lim = model.u_limit();
        let sh = p.end_stop.travel;
        [n0 + n_l, n0 + n_r, u - lim, u + lim, xb - sh, xb + sh]
    }

    /// σ of the switching rows, see [`ModalMode::changes`].
    pub fn switch_scale(&self) -> [f64; 4] {
        self.switch_scale
    }

    /// Σ_k ω_k |a_k − b_k| (|R_j · (a − b)| ≤ σ_j times this, for each switching row j: n
    /// operations against the rows' 4 n) and Σ_k c_k |a_k − b_k| with c the node bound of
    /// [`ModalMode::pressure_deviation_bound`] (how far any node pressure moves from b to a,
    /// at most [Pa]), in one pass; summed in lanes, their round-off for the caller to allow
    /// for.
    pub fn changes(&self, a: &[f64], b: &[f64]) -> (f64, f64) {
        let cw = &self.change_weights;
        let m = cw.len().min(a.len()).min(b.len());
        // Two accumulator pairs (even and odd coordinates): independent sums, one vector each.
        let (cs, xs, ys) = (
            cw[..m].chunks_exact(2),
            a[..m].chunks_exact(2),
            b[..m].chunks_exact(2),
        );
        let mut acc = [[0.0f64; 2]; 2];
        if let (Some(c), Some(x), Some(y)) = (
            cs.remainder().first(),
            xs.remainder().first(),
            ys.remainder().first(),
        ) {
            let d = (x - y).abs();
            acc[0] = [c[0] * d, c[1] * d];
        }
        for ((c, x), y) in cs.zip(xs).zip(ys) {
            for h in 0..2 {
                let d = (x[h] - y[h]).abs();
                acc[h][0] += c[h][0] * d;
                acc[h][1] += c[h][1] * d;
            }
        }
        (acc[0][0] + acc[1][0], acc[0][1] + acc[1][1])
    }

    /// Σ_k ω_k |z_k|: |R_j| · |z| ≤ σ_j times this (the scale of the rows' round-off at z).
    pub fn switch_size(&self, z: &[f64]) -> f64 {
        self.switch_weight
            .iter()
            .zip(z)
            .map(|(w, zk)| w * zk.abs())
            .sum()
    }

    /// u_lin at z [N] (0 with the PID disabled).
    pub fn u_lin(&self, z: &[f64]) -> f64 {
        dot(&self.u_lin, z)
    }

    /// u_c at z in `mode` [N], as [`AxisModel::u_c`].
    pub fn u_c(&self, model: &AxisModel, z: &[f64], mode: Regime) -> f64 {
        Self::u_c_of(model, mode, || self.u_lin(z))
    }

    /// u_c in `mode` [N] with u_lin from `u_lin` (read only where the PID is not saturated).
    pub fn u_c_of(model: &AxisModel, mode: Regime, u_lin: impl FnOnce() -> f64) -> f64 {
        if mode.sat == 0 {
            u_lin()
        } else {
            mode.sat as f64 * model.u_limit()
        }
    }

    /// [x_b, v_b, x_aL, x_aR] at z (physical units).
    pub fn outputs(&self, z: &[f64]) -> [f64; 4] {
        rows4(&self.outputs, z)
    }

    /// The rows of [`ModalMode::outputs`], per modal coordinate.
    pub fn output_rows(&self) -> &[[f64; 4]] {
        &self.outputs
    }

    /// The row of [`ModalMode::u_lin`].
    pub fn u_lin_row(&self) -> &[f64] {
        &self.u_lin
    }

    /// A lower bound of every node pressure deviation p_i − p_0 at z [Pa], n operations
    /// against the exact rows' (nodes × n). The factor 1 + 1e-12 covers the round-off of the
    /// exact rows' sums (n ε ≈ 1e-14) and of the bound's own.
    pub fn pressure_deviation_bound(&self, z: &[f64]) -> f64 {
        // Summed in lanes (any order is within the factor's round-off).
        let sum = weighted_abs_sum(&self.node_bound, z);
        -sum * (1.0 + 1e-12)
    }

    /// The pressure deviation p_i − p_0 of every node at z [Pa], in the order of
    /// [`ModalMode::nodes`].
    pub fn node_pressures(&self, z: &[f64], out: &mut [f64]) {
        let m = self.nodes.len();
        let out = &mut out[..m];
        out.fill(0.0);
        for (col, &zk) in self.node_cols.chunks_exact(m).zip(z) {
            for (o, &c) in out.iter_mut().zip(col) {
                *o += c * zk;
            }
        }
    }

    /// The node states (scaled index) and pressure per unit ξ.
    pub fn nodes(&self) -> &[(usize, f64)] {
        &self.nodes
    }
}
