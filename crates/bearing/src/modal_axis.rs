//! One axis mode in modal coordinates: the basis of its continuous model ([`crate::modal`])
//! and the rows the engine's hot path reads from the modal coordinates z instead of the
//! physical state (each physical quantity cᵀx used there is one row (cᵀV) · z): the
//! switching functions of [`AxisModel::switching_functions`], the PID's u_lin, the outputs,
//! and a bound on the node pressures for the cavity check.
//!
//! Which modes have one with the default parameters (`tests/modal.rs` checks it): all 36
//! without the PID; with the PID, all but the linear-controller modes with the end stop
//! engaged and plug R lifted (a defective eigenvalue 0 of the PID's integrator and the lines'
//! volume invariants that the decomposition does not resolve to round-off). Those keep the
//! dense update.

use crate::modal::{dot, ModalBasis};
use crate::model::{AxisModel, Regime};

/// A mode's modal basis and rows, see the module doc.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalMode {
    /// The basis of the mode's scaled (A, B).
    pub basis: ModalBasis,
    /// k_c (x_pL − x_b) [N]: the linear part of N_L.
    n_l: Vec<f64>,
    /// k_c (x_pR + x_b) [N]: the linear part of N_R.
    n_r: Vec<f64>,
    /// u_lin [N] (zeros with the PID disabled, as [`AxisModel::u_lin`]).
    u_lin: Vec<f64>,
    /// x_b [m].
    x_b: Vec<f64>,
    /// v_b [m/s].
    v_b: Vec<f64>,
    /// x_aL [m].
    x_al: Vec<f64>,
    /// x_aR [m].
    x_ar: Vec<f64>,
    /// The node states (scaled index) and their pressure per unit ξ, 1/s_i [Pa].
    nodes: Vec<(usize, f64)>,
    /// max over the nodes of ‖V[i, :]‖₂ / s_i [Pa]: |p_i − p_0| ≤ this × ‖z‖₂ (Cauchy-Schwarz).
    node_bound: f64,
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
        if model.params.pid.enabled {
            let g = model.u_gains();
            for (idx, gain) in [(l.xb, g[0]), (l.z, g[1]), (l.w, g[2]), (l.xb + 1, g[3])] {
                c_u[idx] += gain / s[idx];
            }
        }
        let nodes: Vec<(usize, f64)> = [l.line_l, l.line_r]
            .into_iter()
            .flat_map(|ls| (ls..ls + l.nn).map(|i| (i, 1.0 / s[i])))
            .collect();
        let node_bound = nodes
            .iter()
            .map(|&(i, per)| dot(basis.v_row(i), basis.v_row(i)).sqrt() * per)
            .fold(0.0, f64::max);
        Some(ModalMode {
            n_l: basis.row_of(&c_l),
            n_r: basis.row_of(&c_r),
            u_lin: basis.row_of(&c_u),
            x_b: basis.row_of(&unit(l.xb)),
            v_b: basis.row_of(&unit(l.xb + 1)),
            x_al: basis.row_of(&unit(0)),
            x_ar: basis.row_of(&unit(l.xar)),
            nodes,
            node_bound,
            basis,
        })
    }

    /// The switching functions at z, in the order and with the constants of
    /// [`AxisModel::switching_functions`].
    pub fn switching(&self, model: &AxisModel, z: &[f64]) -> [f64; 6] {
        let p = &model.params;
        let n0 = p.seal.preload;
        let u = self.u_lin(z);
        let lim = model.u_limit();
        let xb = dot(&self.x_b, z);
        let sh = p.end_stop.travel;
        [
            n0 + dot(&self.n_l, z),
            n0 + dot(&self.n_r, z),
            u - lim,
            u + lim,
            xb - sh,
            xb + sh,
        ]
    }

    /// u_lin at z [N] (0 with the PID disabled).
    pub fn u_lin(&self, z: &[f64]) -> f64 {
        dot(&self.u_lin, z)
    }

    /// u_c at z in `mode` [N], as [`AxisModel::u_c`].
    pub fn u_c(&self, model: &AxisModel, z: &[f64], mode: Regime) -> f64 {
        if mode.sat == 0 {
            self.u_lin(z)
        } else {
            mode.sat as f64 * model.u_limit()
        }
    }

    /// [x_b, v_b, x_aL, x_aR] at z (physical units).
    pub fn outputs(&self, z: &[f64]) -> [f64; 4] {
        [
            dot(&self.x_b, z),
            dot(&self.v_b, z),
            dot(&self.x_al, z),
            dot(&self.x_ar, z),
        ]
    }

    /// A lower bound of every node pressure deviation p_i − p_0 at z [Pa], from ‖z‖₂. The
    /// factor 1 + 1e-12 covers the round-off of the exact rows' dot products (n ε ≈ 1e-14).
    pub fn pressure_deviation_bound(&self, z: &[f64]) -> f64 {
        -self.node_bound * dot(z, z).sqrt() * (1.0 + 1e-12)
    }

    /// The node states (scaled index) and pressure per unit ξ.
    pub fn nodes(&self) -> &[(usize, f64)] {
        &self.nodes
    }
}
