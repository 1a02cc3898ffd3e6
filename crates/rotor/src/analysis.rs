//! Linear analysis: natural frequencies of the rotor on its AMBs and the Campbell diagram.

use crate::fe::{FeOptions, PlaneModel};
use crate::model::{modal_basis, Model};
use crate::{RotorError, RotorParams};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// How the AMB enters the undamped natural-frequency calculation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AmbStiffness {
    /// Bearing stiffness k_p alone (what the paper's 1049/1252/2329/4599 rad/s imply).
    ProportionalOnly,
    /// Net stiffness k_p - k_s (physical: the bias flux's negative stiffness is always there).
    Net,
    /// No AMB at all (free-free rotor).
    None,
}

/// One whirl mode at a given speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WhirlMode {
    /// Natural (undamped) or damped circular frequency [rad/s].
    pub frequency: f64,
    /// Whirl direction: true = forward (with the spin), false = backward.
    pub forward: bool,
    /// Damping ratio (0 for the undamped analysis).
    pub damping_ratio: f64,
}

/// Modes per plane in the analysis model (truncation error on the first four flexible modes
/// below 1e-4, tested against the full FE basis).
pub const ANALYSIS_MODES: usize = 24;

/// Undamped eigen-analysis of eq. (1) with the AMB as a stiffness (sensor/actuator
/// non-collocation kept), at spin speed `speed`. Returns modes with positive frequency,
/// ascending. At zero speed each frequency appears twice (x and y).
pub fn undamped_modes(
    params: &RotorParams,
    speed: f64,
    amb: AmbStiffness,
) -> Result<Vec<WhirlMode>, RotorError> {
    undamped_modes_with(params, speed, amb, ANALYSIS_MODES)
}

/// [`undamped_modes`] with `modes` modes per plane in the reduction basis.
pub fn undamped_modes_with(
    params: &RotorParams,
    speed: f64,
    amb: AmbStiffness,
    modes: usize,
) -> Result<Vec<WhirlMode>, RotorError> {
    let plane = PlaneModel::new(params, FeOptions::FULL);
    let nm = modes.min(2 * plane.nodes());
    let (omega, psi) = modal_basis(&plane.m, &plane.k, nm)?;
    let row = |node: usize| -> DVector<f64> { psi.row(2 * node).transpose() };
    let (kp, ks) = match amb {
        AmbStiffness::ProportionalOnly => (params.amb_kp, 0.0),
        AmbStiffness::Net => (params.amb_kp, params.amb_negative_stiffness),
        AmbStiffness::None => (0.0, 0.0),
    };
    let mut kr = DMatrix::from_diagonal(&DVector::from_iterator(nm, omega.iter().map(|w| w * w)));
    for b in 0..2 {
        let ra = row(plane.amb_nodes[b]);
        let rs = row(plane.sensor_nodes[b]);
        kr += &ra * (rs.transpose() * kp - ra.transpose() * ks);
    }
    let rr = psi.transpose() * &plane.r * &psi;
    let nq = 2 * nm;
    let n = 2 * nq;
    let mut a = DMatrix::zeros(n, n);
    for i in 0..nq {
        a[(i, nq + i)] = 1.0;
    }
    for pl in 0..2 {
        for i in 0..nm {
            for j in 0..nm {
                a[(nq + pl * nm + i, pl * nm + j)] = -kr[(i, j)];
            }
        }
    }
    for i in 0..nm {
        for j in 0..nm {
            a[(nq + i, nq + nm + j)] = -speed * rr[(i, j)];
            a[(nq + nm + i, nq + j)] = speed * rr[(i, j)];
        }
    }
    let nodes: Vec<DVector<f64>> = (0..plane.nodes()).map(row).collect();
    classify(&a, nm, &nodes, 0)
}

/// Damped eigenvalues of the closed-loop linear model (PID, roll-off, negative stiffness,
/// shaft damping) at the nominal speed of `params`: the oscillatory ones (ω_d > 0), ascending.
pub fn closed_loop_modes(params: &RotorParams) -> Result<Vec<WhirlMode>, RotorError> {
    let model = Model::new(params)?;
    let nodes = vec![
        model.row_aux[0].clone(),
        model.row_amb[0].clone(),
        model.row_unb.clone(),
        model.row_amb[1].clone(),
        model.row_aux[1].clone(),
    ];
    classify(&model.a_on, model.nm, &nodes, 0)
}

/// Largest real part of the closed-loop eigenvalues [1/s] (negative: stable).
///
/// The rotor, the AMBs and their controllers are the same in x and y, and the gyroscopic
/// term turns x into y: in the state ordered as x-plane part x, y-plane part y, A is
/// `[[P, -Q], [Q, P]]`, similar to diag(P + iQ, P - iQ) (the complex coordinates x ± iy),
/// so its eigenvalues are those of P + iQ and their conjugates: the same real parts from a
/// matrix of half the order. Checked entry by entry; a matrix not of that form (none built
/// here) is solved whole.
pub fn closed_loop_abscissa(model: &Model) -> f64 {
    let a = &model.a_on;
    let (x, y) = plane_indices(model);
    let h = x.len();
    let mut pq = DMatrix::from_element(h, h, Complex64::new(0.0, 0.0));
    let mut split = true;
    'rows: for i in 0..h {
        for j in 0..h {
            let (p, q) = (a[(x[i], x[j])], a[(y[i], x[j])]);
            if a[(y[i], y[j])] != p || a[(x[i], y[j])] != -q {
                split = false;
                break 'rows;
            }
            pq[(i, j)] = Complex64::new(p, q);
        }
    }
    let abscissa = |re: &mut dyn Iterator<Item = f64>| re.fold(f64::NEG_INFINITY, f64::max);
    match pq.eigenvalues() {
        Some(l) if split => abscissa(&mut l.iter().map(|l| l.re)),
        _ => abscissa(&mut a.clone().complex_eigenvalues().iter().map(|l| l.re)),
    }
}

/// The states of the x plane and, in the same order, their y-plane counterparts: modal
/// displacements, modal velocities, integrators and filtered forces (A then B).
fn plane_indices(m: &Model) -> (Vec<usize>, Vec<usize>) {
    let (nm, nq, iz, iff) = (m.nm, m.nq(), m.iz(), m.iff());
    let x: Vec<usize> = (0..nm)
        .chain(nq..nq + nm)
        .chain([iz, iz + 2, iff, iff + 2])
        .collect();
    let y = x
        .iter()
        .map(|&i| if i < 2 * nq { i + nm } else { i + 1 })
        .collect();
    (x, y)
}

/// Eigenvalues of `a` with Im > 0, classified forward/backward from the eigenvector's orbit
/// at the given modal rows: forward if Σ Im(x̂ conj(ŷ)) > 0 (orbit x → y, the spin sense).
fn classify(
    a: &DMatrix<f64>,
    nm: usize,
    rows: &[DVector<f64>],
    q0: usize,
) -> Result<Vec<WhirlMode>, RotorError> {
    let n = a.nrows();
    let eig = a.clone().complex_eigenvalues();
    let ac = a.map(|v| Complex64::new(v, 0.0));
    let mut out = Vec::new();
    for lam in eig.iter() {
        if lam.im <= 1e-6 * lam.norm().max(1.0) {
            continue;
        }
        // Inverse iteration for the eigenvector (shift slightly off λ to keep it regular).
        let shift = *lam + Complex64::new(1e-9 * lam.norm(), 1e-9 * lam.norm());
        let mut m = ac.clone();
        for i in 0..n {
            m[(i, i)] -= shift;
        }
        let lu = m.lu();
        let mut v =
            nalgebra::DVector::from_fn(n, |i, _| Complex64::new(1.0 + 0.01 * i as f64, 0.3));
        for _ in 0..3 {
            if let Some(w) = lu.solve(&v) {
                let nrm = w.norm();
                if nrm > 0.0 && nrm.is_finite() {
                    v = w / Complex64::new(nrm, 0.0);
                }
            }
        }
        let mut dir = 0.0;
        for r in rows {
            let (mut x, mut y) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
            for i in 0..nm {
                x += v[q0 + i] * r[i];
                y += v[q0 + nm + i] * r[i];
            }
            dir += (x * y.conj()).im;
        }
        let wn = lam.norm();
        out.push(WhirlMode {
            frequency: lam.im,
            forward: dir > 0.0,
            damping_ratio: -lam.re / wn,
        });
    }
    out.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(out)
}

/// Distinct zero-speed natural frequencies [rad/s] (the x/y pairs merged), ascending.
pub fn zero_speed_frequencies(
    params: &RotorParams,
    amb: AmbStiffness,
) -> Result<Vec<f64>, RotorError> {
    let modes = undamped_modes(params, 0.0, amb)?;
    let mut f: Vec<f64> = Vec::new();
    for m in modes {
        if f.last()
            .is_none_or(|&l| (m.frequency - l).abs() > 1e-4 * l.max(1.0))
        {
            f.push(m.frequency);
        }
    }
    Ok(f)
}

/// One Campbell-diagram line: speed [rad/s] and the first `count` forward and backward
/// whirl frequencies [rad/s].
#[derive(Clone, Debug, PartialEq)]
pub struct CampbellPoint {
    /// Spin speed Ω [rad/s].
    pub speed: f64,
    /// Forward whirl frequencies, ascending.
    pub forward: Vec<f64>,
    /// Backward whirl frequencies, ascending.
    pub backward: Vec<f64>,
}

/// Campbell diagram over `speeds` (undamped, AMB stiffness as chosen).
pub fn campbell(
    params: &RotorParams,
    speeds: &[f64],
    amb: AmbStiffness,
    count: usize,
) -> Result<Vec<CampbellPoint>, RotorError> {
    speeds
        .iter()
        .map(|&s| {
            if s == 0.0 {
                // Degenerate x/y pairs: forward and backward coincide.
                let f: Vec<f64> = zero_speed_frequencies(params, amb)?
                    .into_iter()
                    .filter(|&w| w > 1.0)
                    .take(count)
                    .collect();
                return Ok(CampbellPoint {
                    speed: s,
                    forward: f.clone(),
                    backward: f,
                });
            }
            let modes = undamped_modes(params, s, amb)?;
            let forward: Vec<f64> = modes
                .iter()
                .filter(|m| m.forward)
                .map(|m| m.frequency)
                .take(count)
                .collect();
            let backward: Vec<f64> = modes
                .iter()
                .filter(|m| !m.forward)
                .map(|m| m.frequency)
                .take(count)
                .collect();
            Ok(CampbellPoint {
                speed: s,
                forward,
                backward,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The abscissa from the complex half-order matrix is the whole matrix's, for the default
    /// loop, at rest and at top speed, with no integrator, and for an unstable loop (k_p = 0).
    #[test]
    fn the_half_order_abscissa_is_the_whole_matrix_one() {
        let cases: [(&str, f64); 5] = [
            ("speed", 500.0),
            ("speed", 0.0),
            ("speed", 5000.0),
            ("amb.ki", 0.0),
            ("amb.kp", 0.0),
        ];
        for (name, v) in cases {
            let mut p = RotorParams::default();
            p.set(name, v).unwrap();
            let m = Model::new(&p).unwrap();
            let whole = m
                .a_on
                .clone()
                .complex_eigenvalues()
                .iter()
                .map(|l| l.re)
                .fold(f64::NEG_INFINITY, f64::max);
            let half = closed_loop_abscissa(&m);
            // Two QR iterations on matrices of norm ~1e10 (these units) find the slow pole
            // (-8.3e-3 1/s, the integrators') to ~1e-5 1/s (1.5e-5 apart at 5000 rad/s);
            // 1e-4 is a tenth of the 1e-3 1/s margin `RotorAmb::new` refuses beyond.
            let tol = 1e-4 + 1e-5 * whole.abs();
            assert!((half - whole).abs() <= tol, "{name} = {v}");
        }
    }
}
