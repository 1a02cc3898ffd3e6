//! One control axis as a linear, piecewise-affine state-space model (time domain), eq. (5)-(19);
//! its frequency response is [`crate::frf`].
//!
//! Layout (docs/physics.md, "Figure 2"): per axis, housing | piezo stack L (m_a, k_a, c_a) |
//! actuator piston | line L (4 sections) | plug L (m_p, seal k_s c_s to housing) | contact k_c
//! (compression only) | bearing m_b (plus lateral isolators 2 k_i, 2 c_i of the two
//! orthogonal lines) | contact | plug R | line R | piezo R | housing. L = the actuator on the
//! negative side of the axis (pushes +x), R = the positive side (pushes −x).
//!
//! State (deviations from the preloaded rest equilibrium):
//! `[x_aL, v_aL, p_L(0..nn), q_L(0..nb), x_pL, v_pL, x_b, v_b, x_pR, v_pR, p_R, q_R, x_aR, v_aR, z, w]`.
//! x_a is positive into its line, x_p positive out of its line (towards the bearing), x_b along
//! +axis, p node pressures (node 0 at the actuator piston), q branch flows towards the bearing,
//! z = ∫x_b dt, w the derivative-filter state. Inputs: `[f_c, d_L, d_R, 1]` (contact force on
//! the bearing along +axis, disturbance forces on the stacks positive into their lines, and the
//! constant 1 that carries the affine terms of lift-off and saturation).

use crate::law::LinearLaw;
use crate::line::{sections, Section};
use crate::line_reduction::LineReduction;
use crate::params::BearingParams;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Number of inputs of the axis model: `[f_c, d_L, d_R, 1]`.
pub const N_INPUTS: usize = 4;

/// The lumped ladder of one line: node compliances and branch inertances/resistances.
#[derive(Clone, Debug, PartialEq)]
pub struct LumpedLine {
    /// Node compliances C_k [m³/Pa] (half of each adjacent segment).
    pub node_c: Vec<f64>,
    /// Branch inertances I_j [kg/m⁴].
    pub br_i: Vec<f64>,
    /// Branch laminar resistances R_j [Pa s/m³].
    pub br_r: Vec<f64>,
    /// Actuator piston area A_a [m²].
    pub area_a: f64,
    /// Bearing piston area A_b [m²].
    pub area_b: f64,
}

/// Segments used for a section: pipes get `segments`, chambers ceil(segments·l/l_internal) ≥ 1.
pub fn segments_for(p: &BearingParams, sec: &Section, index: usize) -> usize {
    let n = p.line.segments.max(1) as usize;
    if index == 1 || index == 2 {
        n
    } else {
        ((n as f64 * sec.length / p.line.internal.length).ceil() as usize).clamp(1, n)
    }
}

impl LumpedLine {
    /// Build the ladder: each segment of length l_s contributes C = A l_s/β_e (half to each
    /// end node), I = ρ l_s/A and R = 128 µ_f l_s/(π d⁴) in its branch. Converges to the
    /// distributed line (eq. 7) with second-order error in the segment length.
    pub fn new(p: &BearingParams) -> Self {
        let secs = sections(p);
        let mut node_c = vec![0.0];
        let mut br_i = Vec::new();
        let mut br_r = Vec::new();
        for (k, sec) in secs.iter().enumerate() {
            let n = segments_for(p, sec, k);
            let ls = sec.length / n as f64;
            let c = sec.compliance_per_length() * ls;
            for _ in 0..n {
                *node_c.last_mut().unwrap_or(&mut 0.0) += 0.5 * c;
                node_c.push(0.5 * c);
                br_i.push(sec.inertance_per_length() * ls);
                br_r.push(sec.resistance_per_length() * ls);
            }
        }
        LumpedLine {
            node_c,
            br_i,
            br_r,
            area_a: secs[0].area(),
            area_b: secs[3].area(),
        }
    }
    /// Total compliance Σ C_k [m³/Pa].
    pub fn total_compliance(&self) -> f64 {
        self.node_c.iter().sum()
    }
}

/// Piecewise-linear regime of one axis: contact state of each plug, controller saturation and
/// the housing end stop (named apart from the export layer's FMI `Mode`, the state machine).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
pub struct Regime {
    /// Plug L separated from the bearing (lift-off).
    pub lift_l: bool,
    /// Plug R separated from the bearing (lift-off).
    pub lift_r: bool,
    /// PID saturation: 0 linear, +1 u_c clamped to +U, −1 clamped to −U (U = T v_max/2).
    pub sat: i8,
    /// Housing end stop: 0 free, +1 the bearing beyond +s_h, −1 beyond −s_h.
    pub stop: i8,
}

impl Regime {
    /// Number of regimes, the range of [`Regime::index`].
    pub const COUNT: usize = 36;

    /// Every regime, by [`Regime::index`].
    pub fn all() -> impl Iterator<Item = Regime> {
        (0..Self::COUNT).map(|i| Regime {
            lift_l: i % 2 == 1,
            lift_r: (i / 2) % 2 == 1,
            sat: ((i / 4) % 3) as i8 - 1,
            stop: (i / 12) as i8 - 1,
        })
    }

    /// Dense index 0..[`Regime::COUNT`].
    pub fn index(&self) -> usize {
        (self.lift_l as usize)
            + 2 * (self.lift_r as usize)
            + 4 * ((self.sat + 1) as usize)
            + 12 * ((self.stop + 1) as usize)
    }
}

/// Indices of the state vector of one axis (the rotor's `AxialLayout` is about positions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateLayout {
    /// Pressure nodes per line.
    pub nn: usize,
    /// Flow branches per line.
    pub nb: usize,
    /// State dimension.
    pub n: usize,
    /// Start of line L (nodes then branches).
    pub line_l: usize,
    /// Plug L displacement.
    pub xpl: usize,
    /// Bearing displacement.
    pub xb: usize,
    /// Plug R displacement.
    pub xpr: usize,
    /// Start of line R.
    pub line_r: usize,
    /// Piezo R displacement.
    pub xar: usize,
    /// PID integral state.
    pub z: usize,
    /// PID derivative-filter state.
    pub w: usize,
}

impl StateLayout {
    fn new(nn: usize, nb: usize) -> Self {
        let line_l = 2;
        let xpl = line_l + nn + nb;
        let xb = xpl + 2;
        let xpr = xb + 2;
        let line_r = xpr + 2;
        let xar = line_r + nn + nb;
        let z = xar + 2;
        let w = z + 1;
        StateLayout {
            nn,
            nb,
            n: w + 1,
            line_l,
            xpl,
            xb,
            xpr,
            line_r,
            xar,
            z,
            w,
        }
    }
    /// Piezo L displacement index (always 0).
    pub const XAL: usize = 0;
}

/// The assembled model of one axis.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisModel {
    /// Parameters it was built from.
    pub params: BearingParams,
    /// The lumped line (identical for both sides).
    pub line: LumpedLine,
    /// State indices.
    pub layout: StateLayout,
    /// Energy scaling ξ_i = s_i x_i of every state (sqrt of stiffness, mass, compliance or
    /// inertance), so the engine's matrices are well balanced (undamped part skew-symmetric).
    pub scale: Vec<f64>,
    /// The selected controller's linear law (used when `pid.enabled`), see [`crate::law`].
    pub law: LinearLaw,
    /// The line's modes above `line.mode_cutoff` replaced by their static contribution
    /// ([`crate::line_reduction`]): None with the full line (the cut-off 0, or no mode above
    /// it), or why the line has no modal basis to reduce in.
    reduction: Result<Option<LineReduction>, String>,
    /// [`AxisModel::continuous_physical`] of each regime, built on first use (the hybrid ODE,
    /// [`crate::ode`], evaluates it at every derivative).
    physical: PhysicalCache,
}

/// The physical (A, B) of each regime, by [`Regime::index`]. A cache of a function of the
/// model's parameters: two models are equal whatever their caches hold.
#[derive(Clone, Default)]
struct PhysicalCache(Vec<OnceLock<(DMatrix<f64>, DMatrix<f64>)>>);

impl PartialEq for PhysicalCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for PhysicalCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let built = self.0.iter().filter(|c| c.get().is_some()).count();
        write!(
            f,
            "PhysicalCache({built} of {} regimes built)",
            self.0.len()
        )
    }
}

impl AxisModel {
    /// Assemble from (validated) parameters.
    pub fn new(params: &BearingParams) -> Self {
        let line = LumpedLine::new(params);
        let layout = StateLayout::new(line.node_c.len(), line.br_i.len());
        let p = params;
        let l = &layout;
        let mut scale = vec![1.0; l.n];
        let kc = p.plug.contact_stiffness;
        let kb = 2.0 * p.isolator.stiffness + 2.0 * kc;
        for (xa, ls, xp) in [
            (StateLayout::XAL, l.line_l, l.xpl),
            (l.xar, l.line_r, l.xpr),
        ] {
            scale[xa] = p.piezo.stiffness.sqrt();
            scale[xa + 1] = p.piezo.mass.sqrt();
            for k in 0..l.nn {
                scale[ls + k] = line.node_c[k].sqrt();
            }
            for j in 0..l.nb {
                scale[ls + l.nn + j] = line.br_i[j].sqrt();
            }
            scale[xp] = (p.seal.stiffness + kc).sqrt();
            scale[xp + 1] = p.plug.mass.sqrt();
        }
        scale[l.xb] = kb.sqrt();
        scale[l.xb + 1] = p.bearing.mass.sqrt();
        let law = LinearLaw::of(params);
        // z is an integral of x_b (PID) or a low-passed x_b (contact-force laws).
        scale[l.z] = if law.z_rate == 0.0 {
            kb.sqrt() * law.w_rate
        } else {
            kb.sqrt()
        };
        // w is a displacement (PID derivative filter) or a force (contact-force filter).
        scale[l.w] = if law.w_is_force() {
            1.0 / kb.sqrt()
        } else {
            kb.sqrt()
        };
        let mut m = AxisModel {
            params: params.clone(),
            line,
            layout,
            scale,
            law,
            reduction: Ok(None),
            physical: PhysicalCache((0..Regime::COUNT).map(|_| OnceLock::new()).collect()),
        };
        if params.line.mode_cutoff > 0.0 {
            m.reduction = m.line_reduction(params.line.mode_cutoff);
        }
        m
    }

    /// The reduction of this model's line at `cutoff_hz` ([`crate::line_reduction`]), from
    /// the full lumped line of line L (line R is the same ladder, driven alike).
    pub fn line_reduction(&self, cutoff_hz: f64) -> Result<Option<LineReduction>, String> {
        let l = &self.layout;
        let (a, _) = self.continuous_lumped(Regime::default());
        let nl = l.nn + l.nb;
        let a_l = a.view((l.line_l, l.line_l), (nl, nl)).clone_owned();
        let b_l = DMatrix::from_fn(nl, 2, |i, c| {
            a[(l.line_l + i, [StateLayout::XAL + 1, l.xpl + 1][c])]
        });
        LineReduction::new(&a_l, &b_l, &self.scale[l.line_l..l.line_l + nl], cutoff_hz)
    }

    /// The line reduction in use (None: the full lumped line), or why `line.mode_cutoff`
    /// cannot be applied.
    pub fn reduction(&self) -> Result<Option<&LineReduction>, &str> {
        match &self.reduction {
            Ok(r) => Ok(r.as_ref()),
            Err(e) => Err(e),
        }
    }

    /// [`AxisModel::continuous_physical`] of `mode`, built once per model and regime.
    pub fn physical(&self, mode: Regime) -> &(DMatrix<f64>, DMatrix<f64>) {
        self.physical.0[mode.index()].get_or_init(|| self.continuous_physical(mode))
    }

    /// Physical value of state `i` from the scaled state ξ.
    #[inline]
    pub fn ph(&self, xi: &[f64], i: usize) -> f64 {
        xi[i] / self.scale[i]
    }

    /// Scaled matrices S A S⁻¹, S B used by the engine (state ξ = S x).
    pub fn continuous(&self, mode: Regime) -> (DMatrix<f64>, DMatrix<f64>) {
        let (mut a, mut b) = self.continuous_physical(mode);
        let n = self.layout.n;
        for i in 0..n {
            for j in 0..n {
                a[(i, j)] *= self.scale[i] / self.scale[j];
            }
            for j in 0..N_INPUTS {
                b[(i, j)] *= self.scale[i];
            }
        }
        (a, b)
    }

    /// Saturation limit U = T v_max / 2 of the control signal [N].
    pub fn u_limit(&self) -> f64 {
        0.5 * self.params.piezo.transform_ratio * self.params.piezo.max_voltage
    }

    /// Continuous-time matrices (A, B) of eq. (5)-(19) in `mode`, physical state: the lumped
    /// line's, with its modes above `line.mode_cutoff` at their static value where that is on
    /// ([`crate::line_reduction`]).
    pub fn continuous_physical(&self, mode: Regime) -> (DMatrix<f64>, DMatrix<f64>) {
        let (mut a, mut b) = self.continuous_lumped(mode);
        if let Ok(Some(r)) = &self.reduction {
            let l = &self.layout;
            r.apply(&mut a, &mut b, l.line_l, StateLayout::XAL + 1, l.xpl + 1);
            r.apply(&mut a, &mut b, l.line_r, l.xar + 1, l.xpr + 1);
        }
        (a, b)
    }

    /// (A, B) of eq. (5)-(19) in `mode` with the full lumped line, physical state.
    pub fn continuous_lumped(&self, mode: Regime) -> (DMatrix<f64>, DMatrix<f64>) {
        let p = &self.params;
        let l = &self.layout;
        let n = l.n;
        let mut a = DMatrix::<f64>::zeros(n, n);
        let mut b = DMatrix::<f64>::zeros(n, N_INPUTS);
        let (ma, ka, ca) = (p.piezo.mass, p.piezo.stiffness, p.piezo.damping);
        let (mp, ks, cs) = (p.plug.mass, p.seal.stiffness, p.seal.damping);
        let (mb, kc, n0) = (p.bearing.mass, p.plug.contact_stiffness, p.seal.preload);
        let (aa, ab) = (self.line.area_a, self.line.area_b);
        let one = N_INPUTS - 1;

        // Two sides: (piezo index, line start, plug index, disturbance input, sign of the
        // plug force on the bearing along +axis, lifted?).
        for (xa, ls, xp, din, sgn, lifted) in [
            (
                StateLayout::XAL,
                l.line_l,
                l.xpl,
                1usize,
                1.0f64,
                mode.lift_l,
            ),
            (l.xar, l.line_r, l.xpr, 2usize, -1.0f64, mode.lift_r),
        ] {
            let va = xa + 1;
            let vp = xp + 1;
            // Piezo stack, eq. (5): m_a ẍ_a = −k_a x_a − c_a ẋ_a + T Δv + f_e − A_a p_0.
            a[(xa, va)] = 1.0;
            a[(va, xa)] = -ka / ma;
            a[(va, va)] = -ca / ma;
            a[(va, ls)] = -aa / ma;
            b[(va, din)] = 1.0 / ma;
            // Line ladder, eq. (7) lumped.
            let nn = l.nn;
            let nb = l.nb;
            for k in 0..nn {
                let row = ls + k;
                let c = self.line.node_c[k];
                if k == 0 {
                    a[(row, va)] += aa / c;
                } else {
                    a[(row, ls + nn + k - 1)] += 1.0 / c;
                }
                if k == nn - 1 {
                    a[(row, vp)] -= ab / c;
                } else {
                    a[(row, ls + nn + k)] -= 1.0 / c;
                }
            }
            for j in 0..nb {
                let row = ls + nn + j;
                let i = self.line.br_i[j];
                a[(row, ls + j)] += 1.0 / i;
                a[(row, ls + j + 1)] -= 1.0 / i;
                a[(row, row)] -= self.line.br_r[j] / i;
            }
            // Plug: m_p ẍ_p = A_b p_last − k_s x_p − c_s ẋ_p − N.
            a[(xp, vp)] = 1.0;
            a[(vp, xp)] = -ks / mp;
            a[(vp, vp)] = -cs / mp;
            a[(vp, ls + nn - 1)] = ab / mp;
            // Contact N = N_0 + k_c (x_p + sgn·x_b·(−1))... compression grows with x_p and with
            // the bearing moving towards this plug: δ = x_p − sgn·x_b.
            let vb = l.xb + 1;
            if lifted {
                // N = 0: deviation −N_0 on the plug (−(−N_0)/m_p) and on the bearing.
                b[(vp, one)] += n0 / mp;
                b[(vb, one)] += sgn * (-n0) / mb;
            } else {
                a[(vp, xp)] -= kc / mp;
                a[(vp, l.xb)] += sgn * kc / mp;
                a[(vb, xp)] += sgn * kc / mb;
                a[(vb, l.xb)] -= kc / mb;
            }
        }
        // Bearing: m_b ẍ_b = f_c + N_L − N_R − 2k_i x_b − 2c_i ẋ_b − F_h.
        let vb = l.xb + 1;
        a[(l.xb, vb)] = 1.0;
        a[(vb, l.xb)] -= 2.0 * p.isolator.stiffness / mb;
        a[(vb, vb)] -= 2.0 * p.isolator.damping / mb;
        b[(vb, 0)] = 1.0 / mb;
        if mode.stop != 0 {
            // Housing end stop: F_h = k_h (x_b − stop·s_h) beyond the travel.
            let (kh, sh) = (p.end_stop.stiffness, p.end_stop.travel);
            a[(vb, l.xb)] -= kh / mb;
            b[(vb, one)] += mode.stop as f64 * kh * sh / mb;
        }

        // Controller (crate::law): u_lin = g_x x_b + g_v v_b + g_z z + g_w w,
        // ż = x_b (integrator) or r_z (x_b − z), ẇ = r_w (a_x x_b + a_v v_b + a_f f_c − w).
        // For the paper's PID this is eq. (18) with the sign of negative feedback:
        // u_c = −(g_p x_b + g_i z + g_d ω_c (x_b − w)), ż = x_b, ẇ = ω_c (x_b − w).
        // Eq. (19): T Δv_L = +u_c on stack L, T Δv_R = −u_c on stack R.
        if p.control_on {
            let law = &self.law;
            let wr = law.w_rate;
            a[(l.w, l.xb)] = wr * law.w_x;
            a[(l.w, vb)] = wr * law.w_v;
            b[(l.w, 0)] = wr * law.w_f;
            a[(l.w, l.w)] = -wr;
            let var = l.xar + 1;
            if law.z_rate != 0.0 {
                // A low-pass is no integrator: it runs on while u_c saturates.
                a[(l.z, l.xb)] = law.z_rate;
                a[(l.z, l.z)] = -law.z_rate;
            }
            if mode.sat == 0 {
                if law.z_rate == 0.0 {
                    a[(l.z, l.xb)] = 1.0;
                }
                let g = self.u_gains();
                for (idx, gain) in [(l.xb, g[0]), (l.z, g[1]), (l.w, g[2]), (vb, g[3])] {
                    a[(1, idx)] += gain / ma;
                    a[(var, idx)] -= gain / ma;
                }
            } else {
                // Saturated: u_c = ±U, integrator frozen (clamping anti-windup).
                let u = mode.sat as f64 * self.u_limit();
                b[(1, one)] += u / ma;
                b[(var, one)] -= u / ma;
            }
        }
        (a, b)
    }

    /// Coefficients of u_lin = g·[x_b, z, w, v_b].
    pub fn u_gains(&self) -> [f64; 4] {
        let g = &self.law;
        [g.gx, g.gz, g.gw, g.gv]
    }

    /// Unsaturated control signal u_lin from the state (0 if the PID is disabled).
    pub fn u_lin(&self, x: &[f64]) -> f64 {
        if !self.params.control_on {
            return 0.0;
        }
        let g = self.u_gains();
        let l = &self.layout;
        g[0] * self.ph(x, l.xb)
            + g[1] * self.ph(x, l.z)
            + g[2] * self.ph(x, l.w)
            + g[3] * self.ph(x, l.xb + 1)
    }

    /// Control signal u_c in `mode` [N].
    pub fn u_c(&self, x: &[f64], mode: Regime) -> f64 {
        if mode.sat == 0 {
            self.u_lin(x)
        } else {
            mode.sat as f64 * self.u_limit()
        }
    }

    /// Would-be total contact forces [N_L, N_R] = N_0 + k_c δ (negative = a gap).
    pub fn contact_forces(&self, x: &[f64]) -> [f64; 2] {
        let z = self.switching_functions(x);
        [z[0], z[1]]
    }

    /// The switching functions of the regimes at the scaled state ξ: [N_L, N_R, u_lin − U,
    /// u_lin + U, x_b − s_h, x_b + s_h]; [`AxisModel::regime_for`] switches where they change
    /// sign (those of a mode that cannot occur are computed all the same).
    pub fn switching_functions(&self, x: &[f64]) -> [f64; 6] {
        self.switching(x, 1.0)
    }

    /// Their time derivatives at the scaled state rate ξ̇ (they are affine in ξ).
    pub fn switching_rates(&self, dx: &[f64]) -> [f64; 6] {
        self.switching(dx, 0.0)
    }

    /// The switching functions with their constant terms times `affine` (1: the functions,
    /// 0: their linear part).
    fn switching(&self, x: &[f64], affine: f64) -> [f64; 6] {
        let l = &self.layout;
        let kc = self.params.plug.contact_stiffness;
        let n0 = self.params.seal.preload * affine;
        let u = self.u_lin(x);
        let lim = self.u_limit() * affine;
        let xb = self.ph(x, l.xb);
        let sh = self.params.end_stop.travel * affine;
        [
            n0 + kc * (self.ph(x, l.xpl) - xb),
            n0 + kc * (self.ph(x, l.xpr) + xb),
            u - lim,
            u + lim,
            xb - sh,
            xb + sh,
        ]
    }

    /// The mode consistent with the state, given the previous mode (hysteresis-free switching
    /// on the continuous functions N and u_lin).
    pub fn regime_for(&self, x: &[f64], prev: Regime) -> Regime {
        self.regime_of(&self.switching_functions(x), prev)
    }

    /// The mode of the switching-function values `z` ([`AxisModel::switching_functions`]),
    /// given the previous mode: lifted where N < 0, saturated beyond ±U (and back inside),
    /// on the end stop beyond ±s_h.
    pub fn regime_of(&self, z: &[f64; 6], prev: Regime) -> Regime {
        let (above, below) = (z[2] > 0.0, z[3] < 0.0);
        let sat = if !self.params.control_on {
            0
        } else {
            match prev.sat {
                0 if above => 1,
                0 if below => -1,
                1 if z[2] < 0.0 => {
                    if below {
                        -1
                    } else {
                        0
                    }
                }
                -1 if z[3] > 0.0 => {
                    if above {
                        1
                    } else {
                        0
                    }
                }
                s => s,
            }
        };
        let stop = if self.params.end_stop.stiffness == 0.0 {
            0
        } else if z[4] > 0.0 {
            1
        } else if z[5] < 0.0 {
            -1
        } else {
            0
        };
        Regime {
            lift_l: z[0] < 0.0,
            lift_r: z[1] < 0.0,
            sat,
            stop,
        }
    }

    /// Mechanical + hydraulic energy of the (scaled) deviation state in the all-contact mode
    /// [J] (kinetic, strain, fluid compression and fluid kinetic energy, and the end stop's
    /// strain beyond the travel); conserved without
    /// damping.
    pub fn energy(&self, xi: &[f64]) -> f64 {
        let x: Vec<f64> = (0..xi.len()).map(|i| self.ph(xi, i)).collect();
        let p = &self.params;
        let l = &self.layout;
        let mut e = 0.0;
        for (xa, ls, xp) in [
            (StateLayout::XAL, l.line_l, l.xpl),
            (l.xar, l.line_r, l.xpr),
        ] {
            e += 0.5 * p.piezo.mass * x[xa + 1].powi(2) + 0.5 * p.piezo.stiffness * x[xa].powi(2);
            e += 0.5 * p.plug.mass * x[xp + 1].powi(2) + 0.5 * p.seal.stiffness * x[xp].powi(2);
            for k in 0..l.nn {
                e += 0.5 * self.line.node_c[k] * x[ls + k].powi(2);
            }
            for j in 0..l.nb {
                e += 0.5 * self.line.br_i[j] * x[ls + l.nn + j].powi(2);
            }
        }
        let d = self.contact_forces(xi);
        let kc = p.plug.contact_stiffness;
        let n0 = p.seal.preload;
        for nf in d {
            e += 0.5 * (nf - n0).powi(2) / kc;
        }
        e += 0.5 * p.bearing.mass * x[l.xb + 1].powi(2) + p.isolator.stiffness * x[l.xb].powi(2);
        let beyond = (x[l.xb].abs() - p.end_stop.travel).max(0.0);
        e += 0.5 * p.end_stop.stiffness * beyond * beyond;
        e
    }

    /// Smallest absolute pressure over the nodes of both lines [Pa] (static p_0 = N_0/A_b plus
    /// the deviation). With `line.cavitation` the cavity model holds it at the vapour pressure
    /// (0 Pa); the linear fluid model alone lets it go below, outside its validity.
    pub fn min_abs_pressure(&self, x: &[f64]) -> f64 {
        let l = &self.layout;
        let p0 = self.static_pressure();
        let mut m = f64::INFINITY;
        for ls in [l.line_l, l.line_r] {
            for k in 0..l.nn {
                m = m.min(p0 + self.ph(x, ls + k));
            }
        }
        m
    }

    /// Static line pressure p_0 = N_0 / A_b [Pa] (the seals are unstrained at rest).
    pub fn static_pressure(&self) -> f64 {
        self.params.seal.preload / self.line.area_b
    }
}
