//! Offline design of the bearing's controllers (`docs/control.md`): margins of a law's loop
//! on the exact plant, the ±30 % plant set, robust margins and the static stiffness. The laws
//! themselves are `aab_bearing::law`.

use crate::plants::plant_set;
use aab_bearing::frf::frf;
use aab_bearing::law::LinearLaw;
use aab_bearing::{BearingError, BearingParams};
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

/// The uncontrolled axis on a frequency grid: G = X_b/U_c and G_f = X_b/F_c (exact line).
/// The controller does not change them, so a design search evaluates many laws on one set.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantFrf {
    /// Frequencies [rad/s].
    pub grid: Vec<f64>,
    /// X_b/U_c (u_c with + on stack L, − on stack R, eq. 19).
    pub g: Vec<C64>,
    /// X_b/F_c.
    pub gf: Vec<C64>,
}

impl PlantFrf {
    /// Evaluate plant `p` on `grid`.
    pub fn new(p: &BearingParams, grid: &[f64]) -> Result<PlantFrf, BearingError> {
        let mut q = p.clone();
        q.control_on = false;
        let mut g = Vec::with_capacity(grid.len());
        let mut gf = Vec::with_capacity(grid.len());
        for &w in grid {
            let h = frf(&q, w, None)?;
            g.push(h[1][0] - h[1][2]);
            gf.push(h[1][1]);
        }
        Ok(PlantFrf {
            grid: grid.to_vec(),
            g,
            gf,
        })
    }
    /// Loop transfer L = −K_x G of `law` on the grid.
    pub fn loop_transfer(&self, law: &LinearLaw) -> Vec<C64> {
        self.grid
            .iter()
            .zip(&self.g)
            .map(|(&w, &g)| -law.k_x(C64::new(0.0, w)) * g)
            .collect()
    }
    /// Closed-loop compliance X_b/F_c = (G_f + G K_f)/(1 − G K_x) of `law` on the grid.
    pub fn compliance(&self, law: &LinearLaw) -> Vec<C64> {
        self.grid
            .iter()
            .zip(self.g.iter().zip(&self.gf))
            .map(|(&w, (&g, &gf))| {
                let s = C64::new(0.0, w);
                (gf + g * law.k_f(s)) / (C64::new(1.0, 0.0) - g * law.k_x(s))
            })
            .collect()
    }
    /// Margins of `law`.
    pub fn margins(&self, law: &LinearLaw) -> Margins {
        margins_of(&self.grid, &self.loop_transfer(law))
    }
}

/// Open-loop plant G(jω) = X_b/U_c of one uncontrolled axis (exact distributed line):
/// u_c acts with + on stack L and − on stack R, eq. (19).
pub fn plant(p: &BearingParams, omega: f64) -> Result<C64, BearingError> {
    let mut q = p.clone();
    q.control_on = false;
    let h = frf(&q, omega, None)?;
    Ok(h[1][0] - h[1][2])
}

/// Compliance X_b/F_c of the axis to the contact force, with the selected controller closing
/// the loop if `p.control_on` (exact line).
pub fn compliance(p: &BearingParams, omega: f64) -> Result<C64, BearingError> {
    Ok(frf(p, omega, None)?[1][1])
}

/// Loop transfer L(jω) = −K_x(jω) G(jω) of controller `law`.
pub fn loop_transfer(p: &BearingParams, law: &LinearLaw, omega: f64) -> Result<C64, BearingError> {
    let s = C64::new(0.0, omega);
    Ok(-law.k_x(s) * plant(p, omega)?)
}

/// Log-spaced frequency grid [rad/s] used by the margin analysis: 0.1 Hz to 50 kHz, 6000
/// points (about 860 per decade, so the 579 Hz mode with ζ ≈ 0.1 is resolved by ~100 points
/// across its half-power width).
pub fn analysis_grid() -> Vec<f64> {
    let n = 6000;
    let (lo, hi) = (2.0 * PI * 0.1, 2.0 * PI * 5.0e4);
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// Stability margins of a loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margins {
    /// Gain margin [1]: smallest 1/|L| at a crossing of the negative real axis (∞ if none).
    pub gain: f64,
    /// Frequency of that crossing [Hz] (0 for the DC limit of a positive-feedback law).
    pub gain_freq_hz: f64,
    /// Phase margin [deg]: smallest 180° − |∠L| at a crossing of |L| = 1 (∞ if none).
    pub phase_deg: f64,
    /// Frequency of that crossing [Hz].
    pub phase_freq_hz: f64,
    /// Modulus margin min |1 + L| [1] (distance of the Nyquist curve from −1).
    pub modulus: f64,
}

impl Margins {
    /// Gain margin in dB.
    pub fn gain_db(&self) -> f64 {
        20.0 * self.gain.log10()
    }
}

/// Margins of L sampled on `grid` ([`analysis_grid`]); crossings are located by linear
/// interpolation between grid points.
pub fn margins_of(grid: &[f64], l: &[C64]) -> Margins {
    let mut m = Margins {
        gain: f64::INFINITY,
        gain_freq_hz: f64::NAN,
        phase_deg: f64::INFINITY,
        phase_freq_hz: f64::NAN,
        modulus: f64::INFINITY,
    };
    // DC limit: a law with L(0) real negative (positive feedback, no integrator) meets the
    // negative real axis at ω → 0.
    if l[0].re < 0.0 && l[0].im.abs() < 1e-3 * l[0].re.abs() {
        m.gain = 1.0 / l[0].norm();
        m.gain_freq_hz = 0.0;
    }
    for i in 0..l.len() {
        m.modulus = m.modulus.min((l[i] + 1.0).norm());
        if i == 0 {
            continue;
        }
        let (a, b) = (l[i - 1], l[i]);
        // Negative real axis: Im changes sign while Re < 0.
        if a.im * b.im < 0.0 || (b.im == 0.0 && a.im != 0.0) {
            let t = a.im / (a.im - b.im);
            let re = a.re + t * (b.re - a.re);
            if re < 0.0 && 1.0 / -re < m.gain {
                m.gain = 1.0 / -re;
                m.gain_freq_hz = (grid[i - 1] + t * (grid[i] - grid[i - 1])) / (2.0 * PI);
            }
        }
        // Unit circle.
        let (na, nb) = (a.norm() - 1.0, b.norm() - 1.0);
        if na * nb < 0.0 {
            let t = na / (na - nb);
            let z = a + (b - a) * t;
            let pm = 180.0 - z.arg().abs().to_degrees();
            if pm < m.phase_deg {
                m.phase_deg = pm;
                m.phase_freq_hz = (grid[i - 1] + t * (grid[i] - grid[i - 1])) / (2.0 * PI);
            }
        }
    }
    m
}

/// Margins of `law` on plant `p` (exact line).
pub fn margins(p: &BearingParams, law: &LinearLaw) -> Result<Margins, BearingError> {
    Ok(PlantFrf::new(p, &analysis_grid())?.margins(law))
}

/// Worst margins of `c` over a plant set, with the name of the plant that attains each.
#[derive(Clone, Debug, PartialEq)]
pub struct RobustMargins {
    /// Margins at the nominal plant.
    pub nominal: Margins,
    /// Smallest gain margin and its plant.
    pub worst_gain: (f64, String),
    /// Smallest phase margin [deg] and its plant.
    pub worst_phase: (f64, String),
    /// Smallest modulus margin and its plant.
    pub worst_modulus: (f64, String),
}

/// Worst margins of `law` over the frequency responses `plants` (names alongside).
pub fn robust_margins(law: &LinearLaw, plants: &[(String, PlantFrf)]) -> RobustMargins {
    let nominal = plants[0].1.margins(law);
    let mut r = RobustMargins {
        nominal,
        worst_gain: (f64::INFINITY, String::new()),
        worst_phase: (f64::INFINITY, String::new()),
        worst_modulus: (f64::INFINITY, String::new()),
    };
    for (name, q) in plants {
        let m = q.margins(law);
        if m.gain < r.worst_gain.0 {
            r.worst_gain = (m.gain, name.clone());
        }
        if m.phase_deg < r.worst_phase.0 {
            r.worst_phase = (m.phase_deg, name.clone());
        }
        if m.modulus < r.worst_modulus.0 {
            r.worst_modulus = (m.modulus, name.clone());
        }
    }
    r
}

/// Frequency responses of [`plant_set`] on [`analysis_grid`] (the first is the nominal plant).
pub fn plant_frf_set(
    p: &BearingParams,
    corners: usize,
) -> Result<Vec<(String, PlantFrf)>, BearingError> {
    let grid = analysis_grid();
    plant_set(p, corners)
        .into_iter()
        .map(|(n, q)| Ok((n, PlantFrf::new(&q, &grid)?)))
        .collect()
}

/// Static stiffness of the bearing against the contact force [N/m] with the selected
/// controller acting (`p.control_on`), from the exact model at 0.01 Hz (an integrator makes
/// it grow without bound as ω → 0; the value then reports 0.01 Hz).
pub fn static_stiffness(p: &BearingParams) -> Result<f64, BearingError> {
    Ok(1.0 / compliance(p, 2.0 * PI * 0.01)?.norm())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plants::TABLE_PARAMETERS;

    #[test]
    fn table_parameters_exist() {
        let p = BearingParams::default();
        for n in TABLE_PARAMETERS {
            assert!(p.get(n).is_some(), "{n}");
        }
    }

    /// Margins of a known loop: L = k/(s+1)^3 has its phase crossover at ω = √3 with
    /// |L| = k/8, so GM = 8/k.
    #[test]
    fn margins_of_third_order_loop() {
        let grid: Vec<f64> = (0..20000)
            .map(|i| 1e-2 * 1e5f64.powf(i as f64 / 19999.0))
            .collect();
        let k = 4.0;
        let l: Vec<C64> = grid
            .iter()
            .map(|&w| {
                let s = C64::new(0.0, w);
                k / ((s + 1.0) * (s + 1.0) * (s + 1.0))
            })
            .collect();
        let m = margins_of(&grid, &l);
        // Linear interpolation between grid points 0.06 % apart: error ≪ 1e-4.
        assert!((m.gain - 2.0).abs() < 1e-4, "{}", m.gain);
        assert!((m.gain_freq_hz * 2.0 * PI - 3f64.sqrt()).abs() < 1e-3);
        // |L| = 1 at ω = sqrt(k^(2/3) − 1); PM = 180 − 3 atan(ω).
        let wc = (k.powf(2.0 / 3.0) - 1.0).sqrt();
        let pm = 180.0 - 3.0 * wc.atan().to_degrees();
        assert!((m.phase_deg - pm).abs() < 1e-2, "{} vs {pm}", m.phase_deg);
    }
}
