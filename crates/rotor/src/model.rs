//! The linear part of the system in state-space form: modally reduced rotor of eq. (1) plus the
//! two AMBs (negative stiffness, PID, roll-off), and its exact discretisation.
//!
//! State `s = [ξ_x, ξ_y, ξ̇_x, ξ̇_y, z, f]` with `ξ` the mass-normalised modal coordinates of the
//! free-free, non-rotating rotor (first [`MODES_PER_PLANE`] modes of each plane, rigid modes
//! included), `z` the four PID integrator states (∫ sensor displacement: A x, A y, B x, B y) and
//! `f` the four low-pass filtered PID force commands. Inputs are generalised modal forces.
//!
//! Discretisation over a substep of length T with a first-order-hold (piecewise-linear) input
//! `u(τ) = u0 + (u1 - u0) τ/T` is exact: `s(T) = Φ s0 + Γ0 u0 + Γ1 (u1 - u0)` with
//! `Φ = e^{AT}`, `Γ0 = ∫ e^{A(T-τ)} B dτ`, `Γ1 = ∫ e^{A(T-τ)} B τ/T dτ`, all three summed
//! from one Taylor series of `e^{AT}` (`Model::discretise`). Halving ladders are built by exact
//! doubling.

use crate::contact::{ContactLaw, Hertz};
use crate::fe::{FeOptions, PlaneModel};
use crate::{RotorError, RotorParams};
use nalgebra::{DMatrix, DVector, Matrix4};

/// Modes kept per bending plane (2 rigid + 8 flexible). The highest kept mode is near
/// 1.7e5 rad/s, so everything up to the contact frequencies (≈ 3e4 rad/s) is resolved and the
/// first four flexible modes are within 0.1 % of the full FE model (tested).
pub const MODES_PER_PLANE: usize = 10;

/// Number of dyadic refinement levels below the base substep (onset located to dt0/2^K).
pub const LADDER_LEVELS: usize = 5;

/// The continuous-time linear model.
#[derive(Clone, Debug)]
pub struct Model {
    /// Modes per plane.
    pub nm: usize,
    /// State dimension 4 nm + 8.
    pub n: usize,
    /// Modal circular frequencies of the free-free rotor (one plane) [rad/s].
    pub omega: Vec<f64>,
    /// Modal displacement rows (length nm): aux A, aux B.
    pub row_aux: [DVector<f64>; 2],
    /// Rows at the AMBs.
    pub row_amb: [DVector<f64>; 2],
    /// Rows at the sensors.
    pub row_sensor: [DVector<f64>; 2],
    /// Row at the unbalance node.
    pub row_unb: DVector<f64>,
    /// Modal load of a unit body acceleration along one plane (Ψᵀ M r).
    pub body: DVector<f64>,
    /// Reduced gyroscopic matrix (2nm × 2nm), multiply by Ω.
    pub gyro: DMatrix<f64>,
    /// The non-zero blocks of `gyro` = [0 R; -R 0] by rows (2nm × nm, row-major): row i < nm
    /// is row i of R (it reads the y-plane velocities), row nm + i of -R (the x-plane ones).
    gyro_rows: Vec<f64>,
    /// Continuous system matrix with the AMBs acting, at the nominal speed.
    pub a_on: DMatrix<f64>,
    /// Continuous system matrix with the AMBs off (rotor drop).
    pub a_off: DMatrix<f64>,
    /// Nominal speed Ω0 built into `a_on`/`a_off` [rad/s].
    pub omega0: f64,
    /// Total polar inertia [kg m²].
    pub polar_inertia: f64,
    /// Total mass [kg].
    pub mass: f64,
    /// Contact law (identical at A and B).
    pub law: ContactLaw,
}

/// Index helpers into the state vector.
impl Model {
    /// Number of modal coordinates (both planes).
    pub fn nq(&self) -> usize {
        2 * self.nm
    }
    /// Index of the first integrator state.
    pub fn iz(&self) -> usize {
        4 * self.nm
    }
    /// Index of the first filtered-force state.
    pub fn iff(&self) -> usize {
        4 * self.nm + 4
    }

    /// The parameters (FMU names) that [`Model::new`] does not read: the loads (unbalance,
    /// gravity, shock), the failure time, the AMB limits (saturation, stator clearance) and
    /// the solver's substeps, and the yield strength of the contact's validity flag (no
    /// force). A test builds the model with each changed and finds it the same.
    pub const UNREAD: [&'static str; 11] = [
        "amb.failureTime",
        "shock.acceleration",
        "shock.start",
        "shock.duration",
        "unbalance",
        "amb.forceCapacity",
        "amb.clearance",
        "gravity",
        "solver.maxStep",
        "solver.contactStep",
        "contact.yieldStrength",
    ];

    /// Whether [`Model::new`] builds the same model from `a` and from `b`: every parameter it
    /// reads has the same bits in both.
    pub fn same_model(a: &RotorParams, b: &RotorParams) -> bool {
        crate::PARAMETERS.iter().all(|spec| {
            Self::UNREAD.contains(&spec.name)
                || a.get(spec.name).map(f64::to_bits) == b.get(spec.name).map(f64::to_bits)
        })
    }

    /// Build from parameters.
    pub fn new(p: &RotorParams) -> Result<Model, RotorError> {
        Self::with_layout(p, &crate::fe::LAYOUT)
    }

    /// Build with another axial layout (used by the layout study in the docs).
    pub fn with_layout(
        p: &RotorParams,
        layout: &crate::fe::AxialLayout,
    ) -> Result<Model, RotorError> {
        let plane = PlaneModel::with_layout(p, FeOptions::FULL, layout);
        let nm = MODES_PER_PLANE;
        let (omega, psi) = modal_basis(&plane.m, &plane.k, nm)?;
        let row = |node: usize| -> DVector<f64> { psi.row(2 * node).transpose() };
        let row_aux = [row(plane.aux_nodes[0]), row(plane.aux_nodes[1])];
        let row_amb = [row(plane.amb_nodes[0]), row(plane.amb_nodes[1])];
        let row_sensor = [row(plane.sensor_nodes[0]), row(plane.sensor_nodes[1])];
        let row_unb = row(plane.unbalance_node);
        let body = psi.transpose() * plane.body_load(1.0);
        let rr = psi.transpose() * &plane.r * &psi;
        let nq = 2 * nm;
        let mut gyro = DMatrix::zeros(nq, nq);
        gyro.view_mut((0, nm), (nm, nm)).copy_from(&rr);
        gyro.view_mut((nm, 0), (nm, nm)).copy_from(&(-&rr));
        let gyro_rows = (0..nq)
            .flat_map(|i| (0..nm).map(move |j| (i, j)))
            .map(|(i, j)| {
                if i < nm {
                    gyro[(i, nm + j)]
                } else {
                    gyro[(i, j)]
                }
            })
            .collect();
        let n = 4 * nm + 8;
        let omega0 = p.speed;
        // Rotor part shared by both matrices.
        let mut a_off = DMatrix::zeros(n, n);
        for i in 0..nq {
            a_off[(i, nq + i)] = 1.0;
        }
        for pl in 0..2 {
            for i in 0..nm {
                let w = omega[i];
                a_off[(nq + pl * nm + i, pl * nm + i)] = -w * w;
                a_off[(nq + pl * nm + i, nq + pl * nm + i)] = -2.0 * p.rotor_damping_ratio * w;
            }
        }
        for i in 0..nq {
            for j in 0..nq {
                a_off[(nq + i, nq + j)] -= omega0 * gyro[(i, j)];
            }
        }
        let mut a_on = a_off.clone();
        let iz = 4 * nm;
        let iff = iz + 4;
        let wr = p.amb_rolloff;
        for b in 0..2 {
            for pl in 0..2 {
                let ch = 2 * b + pl; // channel: A x, A y, B x, B y
                let (ra, rs) = (&row_amb[b], &row_sensor[b]);
                for i in 0..nm {
                    // AMB force f + k_s x_amb at the AMB node, in plane pl.
                    a_on[(nq + pl * nm + i, iff + ch)] += ra[i];
                    for j in 0..nm {
                        a_on[(nq + pl * nm + i, pl * nm + j)] +=
                            p.amb_negative_stiffness * ra[i] * ra[j];
                    }
                    // Integrator of the sensed displacement.
                    a_on[(iz + ch, pl * nm + i)] = rs[i];
                    // Roll-off filter of the PID command -(kp x + ki z + kd ẋ).
                    a_on[(iff + ch, pl * nm + i)] = -wr * p.amb_kp * rs[i];
                    a_on[(iff + ch, nq + pl * nm + i)] = -wr * p.amb_kd * rs[i];
                }
                a_on[(iff + ch, iz + ch)] = -wr * p.amb_ki;
                a_on[(iff + ch, iff + ch)] = -wr;
            }
        }
        let hertz = Hertz::new(
            p.contact_youngs_modulus,
            p.contact_poisson_ratio,
            p.contact_length,
            p.clearance,
        );
        let law = ContactLaw {
            hertz,
            clearance: p.clearance,
            radius: p.contact_rotor_radius,
            mu: p.friction,
            v_eps: p.contact_friction_velocity,
            damping: p.contact_damping,
        };
        Ok(Model {
            nm,
            n,
            omega,
            row_aux,
            row_amb,
            row_sensor,
            row_unb,
            body,
            gyro,
            gyro_rows,
            a_on,
            a_off,
            omega0,
            polar_inertia: plane.polar_inertia,
            mass: plane.mass,
            law,
        })
    }

    /// Input matrix B (n × nq): generalised modal forces act on the modal accelerations.
    pub fn b(&self) -> DMatrix<f64> {
        let nq = self.nq();
        let mut b = DMatrix::zeros(self.n, nq);
        for i in 0..nq {
            b[(nq + i, i)] = 1.0;
        }
        b
    }

    /// Exact FOH discretisation of `a` over `dt`: (Φ, Γ0, Γ1).
    ///
    /// With X = A h and `T_k = X^k / k!`, the three are the series `Φ = Σ T_k`,
    /// `Γ0 = h Σ T_k B / (k + 1)`, `Γ1 = h Σ T_k B / ((k + 1)(k + 2))` (B u puts the modal
    /// forces u on the modal accelerations, so `T_k B` is a block of columns of `T_k`), summed
    /// over a step h = dt / 2^s short enough that the series converges fast, then doubled s
    /// times exactly (`double`). The terms are bounded entry by entry in the norm scaled by
    /// a positive vector v with `|A| v ≤ ρ̄ v` (`abs_spectral_bound`): there
    /// `‖D⁻¹ |T_k| D‖ ≤ (ρ̄ h)^k / k!`, so the series is cut once that bound of the remainder is
    /// below `SERIES_TOL`, whatever the units of the states make the entries of A.
    pub fn discretise(
        &self,
        a: &DMatrix<f64>,
        dt: f64,
    ) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let n = self.n;
        let nq = self.nq();
        let (rho, _) = abs_spectral_bound(a);
        let mut halvings = 0;
        let mut h = dt;
        while rho * h > SERIES_THETA && halvings < MAX_HALVINGS {
            h *= 0.5;
            halvings += 1;
        }
        let theta = rho * h;
        let x = a * h;
        let mut t = DMatrix::identity(n, n);
        let mut phi = t.clone();
        let mut g0: DMatrix<f64> = t.columns(nq, nq).into_owned();
        let mut g1 = &g0 * 0.5;
        let mut work = DMatrix::zeros(n, n);
        // The remainder after term k is at most θ^(k+1)/(k+1)! · 1/(1 - θ/(k+2)).
        let mut term = 1.0;
        for k in 1..=MAX_TERMS {
            let kf = k as f64;
            work.gemm(1.0 / kf, &x, &t, 0.0);
            std::mem::swap(&mut t, &mut work);
            phi += &t;
            let tb = t.columns(nq, nq);
            g0 += tb / (kf + 1.0);
            g1 += tb / ((kf + 1.0) * (kf + 2.0));
            term *= theta / kf;
            let next = term * theta / (kf + 1.0);
            if next / (1.0 - theta / (kf + 2.0)) <= SERIES_TOL {
                break;
            }
        }
        g0 *= h;
        g1 *= h;
        for _ in 0..halvings {
            double(&mut phi, &mut g0, &mut g1);
        }
        (phi, g0, g1)
    }

    /// Modal force vector (length nq) of forces at aux A and B, `f = [A x, A y, B x, B y]`.
    pub fn aux_modal_force(&self, f: &[f64; 4], out: &mut DVector<f64>) {
        let nm = self.nm;
        for i in 0..nm {
            out[i] += self.row_aux[0][i] * f[0] + self.row_aux[1][i] * f[2];
            out[nm + i] += self.row_aux[0][i] * f[1] + self.row_aux[1][i] * f[3];
        }
    }

    /// Adds the modal loads of the unbalance `m e Ω²` (force `fu` [N] at spin angle `phi`
    /// [rad]) and of the body acceleration `ay` [m/s²] along y to `out` (length nq).
    pub fn add_unbalance_and_body(&self, fu: f64, phi: f64, ay: f64, out: &mut [f64]) {
        let nm = self.nm;
        for i in 0..nm {
            let r = self.row_unb[i];
            out[i] += r * fu * phi.cos();
            out[nm + i] += r * fu * phi.sin() + self.body[i] * ay;
        }
    }

    /// Adds what AMB saturation takes off the filtered force commands of state `s` (the
    /// system matrix applies them unsaturated): `sat(f) - f` at each AMB node, capacity `fmax`
    /// [N] per control axis.
    pub fn add_saturation_excess(&self, s: &[f64], fmax: f64, out: &mut [f64]) {
        self.add_amb_loads(&self.saturation_excess(s, fmax), out);
    }

    /// What AMB saturation takes off the filtered force commands of state `s`, `sat(f) - f`
    /// [N], per AMB axis [A x, A y, B x, B y] (capacity `fmax` [N] per control axis).
    pub fn saturation_excess(&self, s: &[f64], fmax: f64) -> [f64; 4] {
        let iff = self.iff();
        let mut e = [0.0; 4];
        for b in 0..2 {
            let f = [s[iff + 2 * b], s[iff + 2 * b + 1]];
            let fs = saturate(f, fmax);
            e[2 * b] = fs[0] - f[0];
            e[2 * b + 1] = fs[1] - f[1];
        }
        e
    }

    /// Adds the modal loads of forces `f` [N] at the AMB nodes [A x, A y, B x, B y] to `out`
    /// (length nq); an AMB with no force adds nothing.
    pub fn add_amb_loads(&self, f: &[f64; 4], out: &mut [f64]) {
        let nm = self.nm;
        for b in 0..2 {
            let (dx, dy) = (f[2 * b], f[2 * b + 1]);
            if dx != 0.0 || dy != 0.0 {
                for i in 0..nm {
                    out[i] += self.row_amb[b][i] * dx;
                    out[nm + i] += self.row_amb[b][i] * dy;
                }
            }
        }
    }

    /// Adds the change of the gyroscopic load at spin speed `omega` [rad/s] from the one at
    /// Ω0 built into the system matrices: `-(Ω - Ω0) G ξ̇`.
    pub fn add_gyroscopic_change(&self, omega: f64, s: &[f64], out: &mut [f64]) {
        let dom = omega - self.omega0;
        if dom == 0.0 {
            return;
        }
        let (nm, nq) = (self.nm, self.nq());
        let (vx, vy) = (&s[nq..nq + nm], &s[nq + nm..nq + 2 * nm]);
        // The sum over the zero block of a row of G leaves it at +0 (or, after the non-zero
        // block, unchanged), so each row's sum over its non-zero block, in the same order, is
        // the product with the whole row: `gyro_rows` holds those blocks.
        for (i, row) in self.gyro_rows.chunks_exact(nm).enumerate() {
            let v = if i < nm { vy } else { vx };
            let mut acc = 0.0;
            for (g, v) in row.iter().zip(v) {
                acc += g * v;
            }
            out[i] += -dom * acc;
        }
    }

    /// Physical displacement (x, y) at a node given its modal row, from state `s`.
    pub fn node_disp(&self, row: &DVector<f64>, s: &[f64]) -> [f64; 2] {
        let nm = self.nm;
        Self::row_xy(row, &s[..nm], &s[nm..2 * nm])
    }

    /// Physical velocity (x, y) at a node.
    pub fn node_vel(&self, row: &DVector<f64>, s: &[f64]) -> [f64; 2] {
        let nq = self.nq();
        Self::row_xy(row, &s[nq..nq + self.nm], &s[nq + self.nm..2 * nq])
    }

    /// `[row · x, row · y]`, each summed in index order.
    fn row_xy(row: &DVector<f64>, x: &[f64], y: &[f64]) -> [f64; 2] {
        let (mut px, mut py) = (0.0, 0.0);
        for ((r, x), y) in row.as_slice().iter().zip(x).zip(y) {
            px += r * x;
            py += r * y;
        }
        [px, py]
    }
}

/// First `nm` mass-normalised modes of `(K, M)` (ascending frequency): (ω [rad/s], Ψ).
pub fn modal_basis(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    nm: usize,
) -> Result<(Vec<f64>, DMatrix<f64>), RotorError> {
    let nd = m.nrows();
    let chol = m.clone().cholesky().ok_or_else(|| RotorError::Model {
        reason: "mass matrix not positive definite".into(),
    })?;
    let l = chol.l();
    let linv = l.clone().try_inverse().ok_or_else(|| RotorError::Model {
        reason: "singular mass factor".into(),
    })?;
    let mut s = &linv * k * linv.transpose();
    s = (&s + s.transpose()) * 0.5;
    let eig = s.symmetric_eigen();
    let mut idx: Vec<usize> = (0..nd).collect();
    idx.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let nm = nm.min(nd);
    let mut psi = DMatrix::zeros(nd, nm);
    let mut omega = Vec::with_capacity(nm);
    let lt_inv = linv.transpose();
    for (c, &i) in idx.iter().take(nm).enumerate() {
        let lam = eig.eigenvalues[i];
        let mut w = lam.max(0.0).sqrt();
        if w < 1.0 {
            w = 0.0; // rigid-body mode
        }
        omega.push(w);
        let mut v = &lt_inv * eig.eigenvectors.column(i);
        // Deterministic sign: largest-magnitude component positive.
        let imax = v.iamax();
        if v[imax] < 0.0 {
            v = -v;
        }
        psi.set_column(c, &v);
    }
    Ok((omega, psi))
}

/// The loads of the substep update by amplitude: the unbalance force along x (`m e Ω² cos φ`)
/// and y (`… sin φ`) at its node, the body acceleration along y, then the contact forces
/// `[A x, A y, B x, B y]` (the order of [`Level::g0f`]'s columns; the contact last, so that out
/// of contact the first three columns are the whole forcing).
pub const FORCING_CHANNELS: usize = 7;

impl Model {
    /// The modal loads (length nq) of unit forces at the AMB nodes [A x, A y, B x, B y], as
    /// columns.
    pub fn amb_loads(&self) -> DMatrix<f64> {
        let mut l = DMatrix::zeros(self.nq(), 4);
        for j in 0..4 {
            let mut f = [0.0; 4];
            f[j] = 1.0;
            let mut u = vec![0.0; self.nq()];
            self.add_amb_loads(&f, &mut u);
            l.set_column(j, &DVector::from_vec(u));
        }
        l
    }

    /// The modal load (length nq) of a unit amplitude of each forcing channel, as columns.
    pub fn forcing_loads(&self) -> DMatrix<f64> {
        let (nm, nq) = (self.nm, self.nq());
        let mut l = DMatrix::zeros(nq, FORCING_CHANNELS);
        for i in 0..nm {
            l[(i, 0)] = self.row_unb[i];
            l[(nm + i, 1)] = self.row_unb[i];
            l[(nm + i, 2)] = self.body[i];
        }
        for j in 0..4 {
            let mut f = [0.0; 4];
            f[j] = 1.0;
            let mut u = DVector::zeros(nq);
            self.aux_modal_force(&f, &mut u);
            l.set_column(3 + j, &u);
        }
        l
    }
}

/// One rung of the discretisation ladder.
#[derive(Clone, Debug)]
pub struct Level {
    /// Substep [s].
    pub dt: f64,
    /// e^{A dt}.
    pub phi: DMatrix<f64>,
    /// Γ1 Ψ_c: end-state response to contact forces at the end of the substep (n × 4).
    pub g1c: DMatrix<f64>,
    /// Γ0 times the load shapes of the [`FORCING_CHANNELS`] (n × 7): the response to the
    /// unbalance, body and contact forces through their amplitudes, not their 2nm modal loads.
    pub g0f: DMatrix<f64>,
    /// Γ1 times the same load shapes (n × 7).
    pub g1f: DMatrix<f64>,
    /// Γ0 times the load shapes of forces at the AMB nodes [A x, A y, B x, B y] (n × 4): the
    /// response to the saturation excess, held over the substep.
    pub g0s: DMatrix<f64>,
    /// Γ0 G (n × 2nm): the response to the gyroscopic change `-(Ω - Ω0) G ξ̇`, held over the
    /// substep, per unit of `-(Ω - Ω0) ξ̇`.
    pub g0g: DMatrix<f64>,
    /// Contact-node displacement sensitivity ∂d/∂F_c1 (4 × 4).
    pub sx: Matrix4<f64>,
    /// Contact-node velocity sensitivity ∂v/∂F_c1 (4 × 4).
    pub sv: Matrix4<f64>,
    /// States `0..active` are the ones the substep moves; the rest are held: their rows of Φ
    /// are unit rows and of Γ0, Γ1 zero, and no moving state reads them (Φ zero there), to
    /// the bit. With the AMBs off, the controller's integrators and filtered forces (no input,
    /// no dynamics in `a_off`); otherwise all n.
    pub active: usize,
}

/// Dyadic ladder: `levels[k].dt = dt0 / 2^k`.
#[derive(Clone, Debug)]
pub struct Ladder {
    /// Base substep [s].
    pub dt0: f64,
    /// AMBs acting?
    pub amb_on: bool,
    /// Rungs, coarse to fine.
    pub levels: Vec<Level>,
}

impl Ladder {
    /// Build for base substep `dt0`: one exponential at the finest rung, then exact doubling
    /// (`double`).
    pub fn new(model: &Model, dt0: f64, amb_on: bool) -> Ladder {
        let a = if amb_on { &model.a_on } else { &model.a_off };
        let kmax = LADDER_LEVELS;
        let dtf = dt0 / (1u64 << kmax) as f64;
        let (mut phi, mut g0, mut g1) = model.discretise(a, dtf);
        let mut fine_to_coarse = Vec::with_capacity(kmax + 1);
        let mut dt = dtf;
        for k in 0..=kmax {
            fine_to_coarse.push(make_level(model, dt, phi.clone(), g0.clone(), g1.clone()));
            if k < kmax {
                double(&mut phi, &mut g0, &mut g1);
                dt *= 2.0;
            }
        }
        fine_to_coarse.reverse();
        Ladder {
            dt0,
            amb_on,
            levels: fine_to_coarse,
        }
    }
}

/// The discretisation over 2T from the one over T (exact): `Φ' = Φ²`, `Γ0' = ΦΓ0 + Γ0`,
/// `Γ1' = ½(ΦΓ1 + Γ0 + Γ1)`.
fn double(phi: &mut DMatrix<f64>, g0: &mut DMatrix<f64>, g1: &mut DMatrix<f64>) {
    let g1n = (&*phi * &*g1 + &*g0 + &*g1) * 0.5;
    let g0n = &*phi * &*g0 + &*g0;
    *phi = &*phi * &*phi;
    *g0 = g0n;
    *g1 = g1n;
}

/// Largest θ = ρ̄ h the series of [`Model::discretise`] is summed at (≈ 16 terms there; a
/// halving costs a doubling, as much as two terms). For these matrices ρ̄ ≈ 3e5 1/s (the
/// Perron root of |A|, above the highest kept mode's 4.5e4 rad/s): the finest rung of a 10 µs
/// substep is at θ ≈ 0.09 (9 terms), of a 0.1 ms one after a halving.
const SERIES_THETA: f64 = 0.6;
/// Halvings at most (a dt of 1e12 s at ρ̄ = 1e9 1/s needs 70; more is no finite step).
const MAX_HALVINGS: usize = 200;
/// Terms at most: at θ ≤ [`SERIES_THETA`] the cut below comes after ~16.
const MAX_TERMS: usize = 40;
/// The series is cut where its remainder, in the scaled norm, is below this: a sixteenth of
/// the unit round-off, so the sum is the rounded one.
const SERIES_TOL: f64 = f64::EPSILON / 16.0;
/// Power iterations behind [`abs_spectral_bound`] (a bound at each; the least is kept).
const POWER_ITERATIONS: usize = 40;

/// An upper bound ρ̄ of the spectral radius of |A| (entrywise absolute values) and a vector
/// v > 0 with |A| v ≤ ρ̄ v (Collatz–Wielandt): `max_i (|A| v)_i / v_i` for the iterates v of
/// the power method, kept positive by a floor. Any v > 0 gives a valid bound; the iterations
/// only make it tight.
fn abs_spectral_bound(a: &DMatrix<f64>) -> (f64, DVector<f64>) {
    let n = a.nrows();
    let abs = a.abs();
    let mut v = DVector::from_element(n, 1.0);
    let mut w = DVector::zeros(n);
    let mut best = (f64::INFINITY, v.clone());
    for _ in 0..POWER_ITERATIONS {
        w.gemv(1.0, &abs, &v, 0.0);
        let bound = w
            .iter()
            .zip(v.iter())
            .map(|(w, v)| w / v)
            .fold(0.0, f64::max);
        if bound < best.0 {
            best = (bound, v.clone());
        }
        let top = w.max();
        if !(top > 0.0 && top.is_finite()) {
            break;
        }
        // The floor keeps every entry positive (a zero row of |A| would zero it).
        v.iter_mut()
            .zip(w.iter())
            .for_each(|(v, w)| *v = (w / top).max(1e-30));
    }
    best
}

fn make_level(
    model: &Model,
    dt: f64,
    phi: DMatrix<f64>,
    g0: DMatrix<f64>,
    g1: DMatrix<f64>,
) -> Level {
    let n = model.n;
    let nm = model.nm;
    let nq = 2 * nm;
    let mut g1c = DMatrix::zeros(n, 4);
    for j in 0..4 {
        let mut f = [0.0; 4];
        f[j] = 1.0;
        let mut u = DVector::zeros(nq);
        model.aux_modal_force(&f, &mut u);
        g1c.set_column(j, &(&g1 * u));
    }
    let mut sx = Matrix4::zeros();
    let mut sv = Matrix4::zeros();
    for j in 0..4 {
        let col: DVector<f64> = g1c.column(j).into_owned();
        for b in 0..2 {
            let d = model.node_disp(&model.row_aux[b], col.as_slice());
            let v = model.node_vel(&model.row_aux[b], col.as_slice());
            sx[(2 * b, j)] = d[0];
            sx[(2 * b + 1, j)] = d[1];
            sv[(2 * b, j)] = v[0];
            sv[(2 * b + 1, j)] = v[1];
        }
    }
    let active = held_from(model, &phi, &g0, &g1);
    let loads = model.forcing_loads();
    Level {
        dt,
        g0f: &g0 * &loads,
        g1f: &g1 * &loads,
        g0s: &g0 * &model.amb_loads(),
        g0g: &g0 * &model.gyro,
        phi,
        g1c,
        sx,
        sv,
        active,
    }
}

/// The first held state of a discretisation (see [`Level::active`]): the controller's first
/// state if every entry that makes it held is exactly 0 or 1 (so skipping them changes no bit
/// of a result but the sign of an exact zero), else n.
fn held_from(model: &Model, phi: &DMatrix<f64>, g0: &DMatrix<f64>, g1: &DMatrix<f64>) -> usize {
    let (n, k) = (model.n, model.iz());
    let held_rows = (k..n).all(|i| {
        (0..n).all(|j| phi[(i, j)] == if i == j { 1.0 } else { 0.0 })
            && g0.row(i).iter().all(|v| *v == 0.0)
            && g1.row(i).iter().all(|v| *v == 0.0)
    });
    let unread = (0..k).all(|i| (k..n).all(|j| phi[(i, j)] == 0.0));
    if held_rows && unread {
        k
    } else {
        n
    }
}

/// Rotate [x, y] into the AMB control axes at ±45° from the vertical, saturate each at ±fmax
/// and rotate back.
pub(crate) fn saturate(f: [f64; 2], fmax: f64) -> [f64; 2] {
    let r = core::f64::consts::FRAC_1_SQRT_2;
    let a1 = (r * (f[0] + f[1])).clamp(-fmax, fmax);
    let a2 = (r * (-f[0] + f[1])).clamp(-fmax, fmax);
    [r * (a1 - a2), r * (a1 + a2)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The augmented-matrix exponential (nalgebra's Padé with scaling and squaring) of the
    /// same FOH discretisation: an independent reference for [`Model::discretise`]. Padé is
    /// accurate relative to the norm of its argument, so the states are first scaled by powers
    /// of two (exact) that balance A: the entries of A mix units (a modal displacement drives
    /// the filtered force by ~1e9 N per unit), and unbalanced its norm would set the error of
    /// the small entries.
    fn discretise_by_exp(m: &Model, a: &DMatrix<f64>, dt: f64) -> [DMatrix<f64>; 3] {
        let (n, q) = (m.n, m.nq());
        let (_, v) = abs_spectral_bound(a);
        let d: Vec<f64> = v
            .iter()
            .map(|x| 2f64.powi(x.log2().round() as i32))
            .collect();
        let mut aug = DMatrix::zeros(n + 2 * q, n + 2 * q);
        let b = m.b();
        for i in 0..n {
            for j in 0..n {
                aug[(i, j)] = a[(i, j)] * dt * d[j] / d[i];
            }
            for j in 0..q {
                aug[(i, n + j)] = b[(i, j)] * dt / d[i];
            }
        }
        for i in 0..q {
            aug[(n + i, n + q + i)] = 1.0;
        }
        let e = aug.exp();
        let mut out = [
            e.view((0, 0), (n, n)).into_owned(),
            e.view((0, n), (n, q)).into_owned(),
            e.view((0, n + q), (n, q)).into_owned(),
        ];
        for i in 0..n {
            for j in 0..n {
                out[0][(i, j)] *= d[i] / d[j];
            }
            for j in 0..q {
                out[1][(i, j)] *= d[i];
                out[2][(i, j)] *= d[i];
            }
        }
        out
    }

    /// Each parameter that [`Model::same_model`] ignores leaves the model as it is (every
    /// field, to the bit, through its `Debug` form, which prints each f64 exactly), each
    /// other changes it.
    #[test]
    fn the_parameters_the_model_does_not_read_leave_it_unchanged() {
        let p0 = RotorParams::default();
        let m0 = format!("{:?}", Model::new(&p0).unwrap());
        for spec in crate::PARAMETERS {
            let mut p = p0.clone();
            // A valid value away from the default (the clearances stay apart).
            let v = if spec.name == "clearance" {
                0.6e-3
            } else if spec.name == "amb.clearance" {
                1e-3
            } else {
                spec.default + 0.25 * (spec.max - spec.default)
            };
            p.set(spec.name, v).unwrap();
            p.validate().unwrap();
            assert_ne!(v, spec.default, "{}", spec.name);
            let m = format!("{:?}", Model::new(&p).unwrap());
            let unread = Model::UNREAD.contains(&spec.name);
            assert_eq!(Model::same_model(&p0, &p), unread, "{}", spec.name);
            assert_eq!(m == m0, unread, "{} = {v}", spec.name);
        }
    }

    /// The series against the balanced Padé exponential, entry by entry in the norm scaled
    /// by the balancing vector (the units of the states): at the ladder's finest rungs
    /// (solver.maxStep 1e-7 .. 1e-4 over 32) and beyond, up to a 3 ms substep.
    #[test]
    fn the_series_discretisation_is_the_exponential() {
        let m = Model::new(&RotorParams::default()).unwrap();
        for (a, on) in [(&m.a_on, true), (&m.a_off, false)] {
            let (_, v) = abs_spectral_bound(a);
            for dt in [1e-7 / 32.0, 1e-5 / 32.0, 1e-4 / 32.0, 1e-5, 1e-4, 3e-3] {
                let (p, g0, g1) = m.discretise(a, dt);
                let r = discretise_by_exp(&m, a, dt);
                for (name, x, y, cols) in [
                    ("phi", &p, &r[0], Some(&v)),
                    ("g0", &g0, &r[1], None),
                    ("g1", &g1, &r[2], None),
                ] {
                    // ‖D⁻¹ (X - Y) E‖∞ / ‖D⁻¹ Y E‖∞, D = diag(v), E = D for Φ, else 1.
                    let scaled = |z: &DMatrix<f64>| -> f64 {
                        (0..z.nrows())
                            .map(|i| {
                                (0..z.ncols())
                                    .map(|j| z[(i, j)].abs() * cols.map_or(1.0, |c| c[j]) / v[i])
                                    .sum::<f64>()
                            })
                            .fold(0.0, f64::max)
                    };
                    let err = scaled(&(x - y)) / scaled(y);
                    // Each is a few round-offs from the exact map in this norm (1e-16 .. 1e-15
                    // up to 1e-4 s); over 3 ms both square ~10 times, each squaring doubling
                    // the relative error at least (1e-13 .. 1e-12).
                    let tol = if dt <= 1e-4 { 1e-14 } else { 1e-11 };
                    assert!(err <= tol, "AMBs on {on}, dt {dt:e}, {name}: {err:.2e}");
                }
            }
        }
    }

    /// At rest with the AMBs off each mode is a damped oscillator `ξ̈ + 2ζω ξ̇ + ω² ξ = u` of
    /// its own: Γ0 against its closed form `(1 - e^{-a}(cos b + a/b sin b))/ω²` (a = ζωh,
    /// b = ω_d h) at the ladder's finest rung. A Padé exponential of the unbalanced augmented
    /// matrix is off by 1.0e-10 there (mode 3, the second flexible one), its error relative
    /// to the norm the AMB gains' entries give the matrix.
    #[test]
    fn the_series_discretisation_of_a_mode_is_the_closed_form() {
        let p = RotorParams {
            speed: 0.0,
            ..Default::default()
        };
        let m = Model::new(&p).unwrap();
        let h = 1e-5 / 32.0;
        let (_, g0, _) = m.discretise(&m.a_off, h);
        for i in 2..m.nm {
            let (w, z) = (m.omega[i], p.rotor_damping_ratio);
            let wd = w * (1.0 - z * z).sqrt();
            let (a, b) = (z * w * h, wd * h);
            // 1 - e^{-a}(cos b + a/b sin b) without the cancellation of 1 - cos b:
            // e^{-a} = 1 + E, cos b = 1 - C. What still cancels are terms of order a, no
            // larger than the result (≈ b²/2), so a few round-offs remain; the series is as
            // close (6e-16 at most here).
            let (e, c) = ((-a).exp_m1(), 2.0 * (0.5 * b).sin().powi(2));
            let exact = (-e + c + e * c - (1.0 + e) * (a / b) * b.sin()) / (w * w);
            let tol = 16.0 * f64::EPSILON;
            let err = (g0[(i, i)] - exact).abs() / exact;
            assert!(
                err <= tol,
                "mode {i}, ω = {w:.4e} rad/s: {err:.2e} > {tol:.2e}"
            );
        }
    }

    /// With the AMBs off the controller's states are held (exactly, so the update skips them);
    /// with them on every state moves.
    #[test]
    fn the_controller_is_held_exactly_with_the_ambs_off() {
        let m = Model::new(&RotorParams::default()).unwrap();
        for (amb_on, active) in [(false, m.iz()), (true, m.n)] {
            let l = Ladder::new(&m, 1e-5, amb_on);
            for lv in &l.levels {
                assert_eq!(lv.active, active, "AMBs on: {amb_on}, dt {}", lv.dt);
            }
        }
    }
}
