//! Finite-element rotor of eq. (1): Timoshenko beam elements with lumped collars and AMB cores.
//!
//! Degrees of freedom per node and bending plane: the lateral displacement `w` and the slope
//! `w' = dw/dz`. Both planes (x-z and y-z) use the same element matrices; the gyroscopic matrix
//! couples them. Global ordering used by [`PlaneModel`] is plane-local: `[w_0, w'_0, w_1, w'_1, ...]`.
//! In the full two-plane system the x plane comes first, then the y plane.

use crate::RotorParams;
use nalgebra::DMatrix;

/// Shaft length [m] (paper: 0.6 m).
pub const SHAFT_LENGTH: f64 = 0.6;
/// Shaft diameter [m] (paper: 30 mm).
pub const SHAFT_DIAMETER: f64 = 0.030;
/// Axial length of each collar at A and B [m] (choice).
pub const COLLAR_LENGTH: f64 = 0.020;
/// Outer diameter of each laminated AMB rotor core [m] (choice).
pub const CORE_DIAMETER: f64 = 0.084;
/// Axial length of each AMB rotor core [m] (choice, sets the total mass to ≈ 6.5 kg).
pub const CORE_LENGTH: f64 = 0.040;
/// Largest element length of the mesh [m].
pub const MAX_ELEMENT_LENGTH: f64 = 0.025;

/// Axial positions [m], measured from the A end of the shaft (z = 0) to the B end (z = 0.6 m).
///
/// The paper gives no layout. Chosen: auxiliary bearings outboard near the shaft ends (they catch
/// the rotor where the rigid-body modes have their largest amplitude), AMBs inboard of them, the
/// eddy-current sensors adjacent to the AMBs on the inboard side (non-collocated by 45 mm, as in
/// most rigs), the unbalance at mid-span. Symmetric about mid-span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxialLayout {
    /// Auxiliary bearings (collars) A and B.
    pub aux: [f64; 2],
    /// AMB A and B (core centres).
    pub amb: [f64; 2],
    /// Position sensors of AMB A and B.
    pub sensor: [f64; 2],
    /// Unbalance plane.
    pub unbalance: f64,
}

/// The layout used by the model.
pub const LAYOUT: AxialLayout = AxialLayout {
    aux: [0.035, 0.565],
    amb: [0.130, 0.470],
    sensor: [0.165, 0.435],
    unbalance: 0.300,
};

/// Which terms the beam element includes (the full model uses all; tests switch them off to
/// compare with Euler-Bernoulli theory).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeOptions {
    /// Shear deformation (Timoshenko). Off: Euler-Bernoulli stiffness.
    pub shear: bool,
    /// Rotary inertia of the shaft cross-sections.
    pub rotary_inertia: bool,
    /// Collars and AMB cores as lumped masses/inertias.
    pub lumped: bool,
}

impl FeOptions {
    /// The model's choice: Timoshenko with rotary inertia and lumped parts.
    pub const FULL: FeOptions = FeOptions {
        shear: true,
        rotary_inertia: true,
        lumped: true,
    };
    /// Bare Euler-Bernoulli shaft.
    pub const EULER_BERNOULLI: FeOptions = FeOptions {
        shear: false,
        rotary_inertia: false,
        lumped: false,
    };
}

/// A rigid part mounted at a node: mass m, diametral inertia I_d, polar inertia I_p.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lumped {
    /// Node index.
    pub node: usize,
    /// Mass [kg].
    pub mass: f64,
    /// Diametral moment of inertia [kg m²].
    pub id: f64,
    /// Polar moment of inertia [kg m²].
    pub ip: f64,
}

/// Hollow cylinder (ring) of outer radius `ro`, inner `ri`, length `l`, density `rho`.
fn ring(rho: f64, ro: f64, ri: f64, l: f64) -> (f64, f64, f64) {
    let m = rho * core::f64::consts::PI * (ro * ro - ri * ri) * l;
    let ip = 0.5 * m * (ro * ro + ri * ri);
    let id = m * (3.0 * (ro * ro + ri * ri) + l * l) / 12.0;
    (m, id, ip)
}

/// One bending plane of the FE rotor: M, K and the gyroscopic pattern R (with the x-plane
/// equations getting `+Ω R ẏ` and the y-plane `-Ω R ẋ`; see [`PlaneModel::gyro_full`]).
#[derive(Clone, Debug)]
pub struct PlaneModel {
    /// Node positions [m].
    pub z: Vec<f64>,
    /// Mass matrix (2N × 2N).
    pub m: DMatrix<f64>,
    /// Stiffness matrix (2N × 2N).
    pub k: DMatrix<f64>,
    /// Polar-inertia pattern (2N × 2N): Σ elements 2·M_rot + Σ parts I_p on the slopes.
    pub r: DMatrix<f64>,
    /// Lumped parts.
    pub parts: Vec<Lumped>,
    /// Total polar moment of inertia about the spin axis [kg m²].
    pub polar_inertia: f64,
    /// Total mass [kg].
    pub mass: f64,
    /// Node of aux bearings A, B.
    pub aux_nodes: [usize; 2],
    /// Node of AMBs A, B.
    pub amb_nodes: [usize; 2],
    /// Node of sensors A, B.
    pub sensor_nodes: [usize; 2],
    /// Node of the unbalance.
    pub unbalance_node: usize,
}

/// Node positions: every feature of `layout` plus uniform subdivision so that no element is
/// longer than [`MAX_ELEMENT_LENGTH`].
pub fn mesh(layout: &AxialLayout) -> Vec<f64> {
    let mut pts = vec![0.0, SHAFT_LENGTH, layout.unbalance];
    pts.extend_from_slice(&layout.aux);
    pts.extend_from_slice(&layout.amb);
    pts.extend_from_slice(&layout.sensor);
    pts.sort_by(|a, b| a.total_cmp(b));
    pts.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut z = vec![pts[0]];
    for w in pts.windows(2) {
        let n = ((w[1] - w[0]) / MAX_ELEMENT_LENGTH).ceil().max(1.0) as usize;
        for j in 1..=n {
            z.push(w[0] + (w[1] - w[0]) * j as f64 / n as f64);
        }
    }
    z
}

fn node_at(z: &[f64], pos: f64) -> usize {
    z.iter()
        .enumerate()
        .min_by(|a, b| (a.1 - pos).abs().total_cmp(&(b.1 - pos).abs()))
        .map(|(i, _)| i)
        .unwrap_or(0)
}

/// A 4 × 4 element matrix.
pub type Mat4 = [[f64; 4]; 4];

/// Timoshenko element matrices (Friswell et al., Dynamics of Rotating Machines, §5.4) for
/// DOFs `[w1, w1', w2, w2']`: returns (stiffness, translational mass, rotary mass).
/// With `phi = 0` they reduce to the Euler-Bernoulli (Hermite cubic) element.
pub fn timoshenko_element(
    e: f64,
    i: f64,
    rho_a: f64,
    rho_i: f64,
    l: f64,
    phi: f64,
) -> (Mat4, Mat4, Mat4) {
    let c = e * i / ((1.0 + phi) * l * l * l);
    let k = [
        [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
        [
            6.0 * l * c,
            (4.0 + phi) * l * l * c,
            -6.0 * l * c,
            (2.0 - phi) * l * l * c,
        ],
        [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
        [
            6.0 * l * c,
            (2.0 - phi) * l * l * c,
            -6.0 * l * c,
            (4.0 + phi) * l * l * c,
        ],
    ];
    let p2 = phi * phi;
    let f = rho_a * l / ((1.0 + phi) * (1.0 + phi));
    let m1 = f * (13.0 / 35.0 + 7.0 / 10.0 * phi + p2 / 3.0);
    let m2 = f * l * (11.0 / 210.0 + 11.0 / 120.0 * phi + p2 / 24.0);
    let m3 = f * (9.0 / 70.0 + 3.0 / 10.0 * phi + p2 / 6.0);
    let m4 = -f * l * (13.0 / 420.0 + 3.0 / 40.0 * phi + p2 / 24.0);
    let m5 = f * l * l * (1.0 / 105.0 + phi / 60.0 + p2 / 120.0);
    let m6 = -f * l * l * (1.0 / 140.0 + phi / 60.0 + p2 / 120.0);
    let mt = [
        [m1, m2, m3, m4],
        [m2, m5, -m4, m6],
        [m3, -m4, m1, -m2],
        [m4, m6, -m2, m5],
    ];
    let g = rho_i / (l * (1.0 + phi) * (1.0 + phi));
    let m7 = g * 6.0 / 5.0;
    let m8 = g * l * (1.0 / 10.0 - phi / 2.0);
    let m9 = g * l * l * (2.0 / 15.0 + phi / 6.0 + p2 / 3.0);
    let m10 = g * l * l * (-1.0 / 30.0 - phi / 6.0 + p2 / 6.0);
    let mr = [
        [m7, m8, -m7, m8],
        [m8, m9, -m8, m10],
        [-m7, -m8, m7, -m8],
        [m8, m10, -m8, m9],
    ];
    (k, mt, mr)
}

impl PlaneModel {
    /// Assemble the rotor of `params` with the model's [`LAYOUT`].
    pub fn new(params: &RotorParams, opts: FeOptions) -> PlaneModel {
        Self::with_layout(params, opts, &LAYOUT)
    }

    /// Assemble with an arbitrary layout.
    pub fn with_layout(params: &RotorParams, opts: FeOptions, layout: &AxialLayout) -> PlaneModel {
        let z = mesh(layout);
        let n = z.len();
        let nd = 2 * n;
        let e = params.rotor_youngs_modulus;
        let nu = params.rotor_poisson_ratio;
        let rho = params.rotor_density;
        let gmod = e / (2.0 * (1.0 + nu));
        let rs = 0.5 * SHAFT_DIAMETER;
        let area = core::f64::consts::PI * rs * rs;
        let inertia = core::f64::consts::PI * rs.powi(4) / 4.0;
        // Shear coefficient of a solid circular section (Cowper 1966).
        let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
        let mut m = DMatrix::zeros(nd, nd);
        let mut k = DMatrix::zeros(nd, nd);
        let mut r = DMatrix::zeros(nd, nd);
        let mut mass = 0.0;
        let mut polar = 0.0;
        for el in 0..n - 1 {
            let l = z[el + 1] - z[el];
            let phi = if opts.shear {
                12.0 * e * inertia / (kappa * gmod * area * l * l)
            } else {
                0.0
            };
            let (ke, mte, mre) = timoshenko_element(e, inertia, rho * area, rho * inertia, l, phi);
            for a in 0..4 {
                for b in 0..4 {
                    let (ia, ib) = (2 * el + a, 2 * el + b);
                    k[(ia, ib)] += ke[a][b];
                    m[(ia, ib)] += mte[a][b];
                    if opts.rotary_inertia {
                        m[(ia, ib)] += mre[a][b];
                    }
                    // Polar inertia per length is 2ρI: the gyroscopic pattern is twice M_rot.
                    r[(ia, ib)] += 2.0 * mre[a][b];
                }
            }
            mass += rho * area * l;
            polar += rho * 2.0 * inertia * l;
        }
        let aux_nodes = [node_at(&z, layout.aux[0]), node_at(&z, layout.aux[1])];
        let amb_nodes = [node_at(&z, layout.amb[0]), node_at(&z, layout.amb[1])];
        let sensor_nodes = [node_at(&z, layout.sensor[0]), node_at(&z, layout.sensor[1])];
        let unbalance_node = node_at(&z, layout.unbalance);
        let mut parts = Vec::new();
        if opts.lumped {
            let (mc, idc, ipc) = ring(rho, params.contact_rotor_radius, rs, COLLAR_LENGTH);
            let (ma, ida, ipa) = ring(rho, 0.5 * CORE_DIAMETER, rs, CORE_LENGTH);
            for &node in &aux_nodes {
                parts.push(Lumped {
                    node,
                    mass: mc,
                    id: idc,
                    ip: ipc,
                });
            }
            for &node in &amb_nodes {
                parts.push(Lumped {
                    node,
                    mass: ma,
                    id: ida,
                    ip: ipa,
                });
            }
        }
        for p in &parts {
            m[(2 * p.node, 2 * p.node)] += p.mass;
            m[(2 * p.node + 1, 2 * p.node + 1)] += p.id;
            r[(2 * p.node + 1, 2 * p.node + 1)] += p.ip;
            mass += p.mass;
            polar += p.ip;
        }
        PlaneModel {
            z,
            m,
            k,
            r,
            parts,
            polar_inertia: polar,
            mass,
            aux_nodes,
            amb_nodes,
            sensor_nodes,
            unbalance_node,
        }
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.z.len()
    }

    /// Two-plane mass matrix (x plane then y plane).
    pub fn mass_full(&self) -> DMatrix<f64> {
        block_diag(&self.m)
    }

    /// Two-plane stiffness matrix.
    pub fn stiffness_full(&self) -> DMatrix<f64> {
        block_diag(&self.k)
    }

    /// Two-plane gyroscopic matrix G of eq. (1) (multiply by Ω): skew-symmetric,
    /// `G = [[0, R], [-R, 0]]` for the ordering (x plane, y plane) and slopes w' = dw/dz.
    pub fn gyro_full(&self) -> DMatrix<f64> {
        let nd = self.m.nrows();
        let mut g = DMatrix::zeros(2 * nd, 2 * nd);
        g.view_mut((0, nd), (nd, nd)).copy_from(&self.r);
        g.view_mut((nd, 0), (nd, nd)).copy_from(&(-&self.r));
        g
    }

    /// Consistent load vector (one plane) of a uniform body acceleration `a` along the plane's
    /// displacement: `M · r`, with `r` the rigid translation (1 on every `w`, 0 on slopes).
    pub fn body_load(&self, a: f64) -> nalgebra::DVector<f64> {
        let nd = self.m.nrows();
        let mut rv = nalgebra::DVector::zeros(nd);
        for i in 0..self.nodes() {
            rv[2 * i] = 1.0;
        }
        (&self.m * rv) * a
    }
}

fn block_diag(a: &DMatrix<f64>) -> DMatrix<f64> {
    let nd = a.nrows();
    let mut m = DMatrix::zeros(2 * nd, 2 * nd);
    m.view_mut((0, 0), (nd, nd)).copy_from(a);
    m.view_mut((nd, nd), (nd, nd)).copy_from(a);
    m
}
