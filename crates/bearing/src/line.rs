//! Hydraulic transmission line, eq. (7)-(14), Table 1.
//!
//! Per section: area A, effective bulk modulus β_e (eq. 13 for pipes, β for the rigid
//! chambers), speed of sound c_0 = sqrt(β_e/ρ), series impedance per length
//! Z(s) = R' + s ρ/A (laminar resistance R' = 128 µ_f / (π d^4) and fluid inertance),
//! shunt admittance per length Y(s) = s A/β_e, propagation Γ = sqrt(Z Y) and characteristic
//! impedance Z_c = sqrt(Z/Y) (lossless: sqrt(β_e ρ)/A = sqrt(β_e ρ/(π² r⁴)) as in the paper).

use crate::params::{BearingParams, FluidParams};
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

/// One uniform section of the line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    /// Name for figures: "actuator chamber", "internal pipe", ...
    pub name: &'static str,
    /// Length l [m].
    pub length: f64,
    /// Flow diameter d [m].
    pub diameter: f64,
    /// Effective bulk modulus β_e [Pa], eq. (13).
    pub beta_e: f64,
    /// Fluid density ρ [kg/m^3].
    pub density: f64,
    /// Dynamic viscosity µ_f [Pa s].
    pub viscosity: f64,
}

/// Effective bulk modulus of fluid in an elastic pipe, eq. (13):
/// β_e = [1/β + (2/E)((d_i²+d_o²)/(d_o²−d_i²) + µ)]⁻¹.
pub fn effective_bulk_modulus(beta: f64, e: f64, mu: f64, d_i: f64, d_o: f64) -> f64 {
    let wall = (d_i * d_i + d_o * d_o) / (d_o * d_o - d_i * d_i) + mu;
    1.0 / (1.0 / beta + 2.0 / e * wall)
}

impl Section {
    /// Flow area A = π d²/4 [m²].
    pub fn area(&self) -> f64 {
        PI * self.diameter * self.diameter / 4.0
    }
    /// Speed of sound c_0 = sqrt(β_e/ρ) [m/s].
    pub fn c0(&self) -> f64 {
        (self.beta_e / self.density).sqrt()
    }
    /// Lossless characteristic impedance Z_c = sqrt(β_e ρ)/A [Pa s/m³].
    pub fn zc_lossless(&self) -> f64 {
        (self.beta_e * self.density).sqrt() / self.area()
    }
    /// Laminar (Hagen-Poiseuille) resistance per length R' = 128 µ_f/(π d⁴) [Pa s/m⁴].
    /// (The paper's "R_l = 128/(ν π r⁴)" has units 1/(Pa s m⁴); see docs/physics.md.)
    pub fn resistance_per_length(&self) -> f64 {
        128.0 * self.viscosity / (PI * self.diameter.powi(4))
    }
    /// Total laminar resistance R = R' l [Pa s/m³].
    pub fn resistance(&self) -> f64 {
        self.resistance_per_length() * self.length
    }
    /// Inertance per length ρ/A [kg/m⁵].
    pub fn inertance_per_length(&self) -> f64 {
        self.density / self.area()
    }
    /// Compliance per length A/β_e [m⁴/N].
    pub fn compliance_per_length(&self) -> f64 {
        self.area() / self.beta_e
    }
    /// Hydraulic compliance of the whole section V/β_e [m³/Pa].
    pub fn compliance(&self) -> f64 {
        self.compliance_per_length() * self.length
    }
    /// Series impedance per length Z(s) = R' + s ρ/A.
    pub fn z(&self, s: C64) -> C64 {
        s * self.inertance_per_length() + self.resistance_per_length()
    }
    /// Shunt admittance per length Y(s) = s A/β_e.
    pub fn y(&self, s: C64) -> C64 {
        s * self.compliance_per_length()
    }
    /// (Γ l)² = Z Y l².
    pub fn gamma_l_sq(&self, s: C64) -> C64 {
        self.z(s) * self.y(s) * self.length * self.length
    }

    /// Exact chain matrix of eq. (11): [P2, Q2]ᵀ = M [P1, Q1]ᵀ with
    /// M = [[cosh Γl, −Z_c sinh Γl], [−sinh Γl / Z_c, cosh Γl]].
    /// Written through entire functions of (Γl)² (Z_c sinh Γl = Z l · sinh(Γl)/(Γl)), so no
    /// branch of the square root is needed.
    pub fn chain_exact(&self, s: C64) -> Chain {
        let g2 = self.gamma_l_sq(s);
        let g = g2.sqrt();
        let ch = g.cosh();
        // sinh(g)/g, with its series near 0.
        let shc = if g.norm() < 1e-4 {
            C64::new(1.0, 0.0) + g2 / 6.0
        } else {
            g.sinh() / g
        };
        let zl = self.z(s) * self.length;
        let yl = self.y(s) * self.length;
        Chain([[ch, -zl * shc], [-yl * shc, ch]])
    }

    /// Chain matrix with cosh and sinh replaced by the N-term Taylor sums of eq. (14):
    /// cosh x ≈ Σ_{n=0}^{N} x^{2n}/(2n)!, sinh x / x ≈ Σ_{n=0}^{N} x^{2n}/(2n+1)!.
    pub fn chain_series(&self, s: C64, n_terms: usize) -> Chain {
        let g2 = self.gamma_l_sq(s);
        let (ch, shc) = series_cosh_sinhc(g2, n_terms);
        let zl = self.z(s) * self.length;
        let yl = self.y(s) * self.length;
        Chain([[ch, -zl * shc], [-yl * shc, ch]])
    }
}

/// Σ_{n=0}^{N} y^n/(2n)! and Σ_{n=0}^{N} y^n/(2n+1)! with y = x².
pub fn series_cosh_sinhc(y: C64, n_terms: usize) -> (C64, C64) {
    let mut ch = C64::new(0.0, 0.0);
    let mut shc = C64::new(0.0, 0.0);
    let mut term_c = C64::new(1.0, 0.0); // y^n/(2n)!
    for n in 0..=n_terms {
        ch += term_c;
        let term_s = term_c / (2.0 * n as f64 + 1.0); // y^n/(2n+1)!
        shc += term_s;
        term_c = term_c * y / ((2.0 * n as f64 + 1.0) * (2.0 * n as f64 + 2.0));
    }
    (ch, shc)
}

/// A 2x2 complex chain (transmission) matrix, eq. (11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chain(pub [[C64; 2]; 2]);

impl Chain {
    /// Identity.
    pub fn identity() -> Self {
        let o = C64::new(1.0, 0.0);
        let z = C64::new(0.0, 0.0);
        Chain([[o, z], [z, o]])
    }
    /// `next ∘ self`: the section `next` follows `self` (continuity of P and Q at the junction).
    pub fn then(&self, next: &Chain) -> Chain {
        let a = &next.0;
        let b = &self.0;
        let mut m = [[C64::new(0.0, 0.0); 2]; 2];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = a[i][0] * b[0][j] + a[i][1] * b[1][j];
            }
        }
        Chain(m)
    }
    /// P2/P1 with the far end terminated by a load impedance Z_L = P2/Q2 (eq. 12 generalised).
    /// `None` means a blocked (closed) end, Q2 = 0, giving P2/P1 = 1/M22 (det M = 1).
    pub fn pressure_ratio(&self, z_load: Option<C64>) -> C64 {
        let m = &self.0;
        match z_load {
            None => C64::new(1.0, 0.0) / m[1][1] * self.det(),
            Some(zl) => {
                // Q2 = P2/Z_L, Q1 = (Q2 - m21 P1)/m22, P2 = m11 P1 + m12 Q1.
                // P2 (1 - m12/(m22 Z_L)) = (m11 - m12 m21/m22) P1.
                let num = m[0][0] - m[0][1] * m[1][0] / m[1][1];
                let den = C64::new(1.0, 0.0) - m[0][1] / (m[1][1] * zl);
                num / den
            }
        }
    }
    /// Determinant (1 for a reciprocal section).
    pub fn det(&self) -> C64 {
        let m = &self.0;
        m[0][0] * m[1][1] - m[0][1] * m[1][0]
    }
    /// Impedance form: [P1, P2] = Zm [Q1, Q2] (Q1 into the line at end 1, Q2 out at end 2).
    pub fn impedance(&self) -> [[C64; 2]; 2] {
        let m = &self.0;
        // Q2 = m21 P1 + m22 Q1 -> P1 = (Q2 - m22 Q1)/m21 ; P2 = m11 P1 + m12 Q1.
        let z11 = -m[1][1] / m[1][0];
        let z12 = C64::new(1.0, 0.0) / m[1][0];
        let z21 = m[0][0] * z11 + m[0][1];
        let z22 = m[0][0] * z12;
        [[z11, z12], [z21, z22]]
    }
}

/// The four sections from the actuator to the bearing, in order.
pub fn sections(p: &BearingParams) -> [Section; 4] {
    let f: &FluidParams = &p.fluid;
    let chamber = |name, c: &crate::params::ChamberParams| Section {
        name,
        length: c.length,
        diameter: c.diameter,
        beta_e: f.bulk_modulus,
        density: f.density,
        viscosity: f.viscosity,
    };
    let pipe = |name, q: &crate::params::PipeParams| Section {
        name,
        length: q.length,
        diameter: q.inner_diameter,
        beta_e: effective_bulk_modulus(
            f.bulk_modulus,
            q.youngs_modulus,
            q.poisson_ratio,
            q.inner_diameter,
            q.outer_diameter,
        ),
        density: f.density,
        viscosity: f.viscosity,
    };
    [
        chamber("actuator chamber", &p.line.actuator_chamber),
        pipe("internal pipe", &p.line.internal),
        pipe("external pipe", &p.line.external),
        chamber("bearing chamber", &p.line.bearing_chamber),
    ]
}

/// Exact chain matrix of the whole line (sections chained through eq. (11)).
pub fn line_chain_exact(p: &BearingParams, s: C64) -> Chain {
    sections(p)
        .iter()
        .fold(Chain::identity(), |acc, sec| acc.then(&sec.chain_exact(s)))
}

/// Series (eq. 14, N terms) chain matrix of the whole line.
pub fn line_chain_series(p: &BearingParams, s: C64, n_terms: usize) -> Chain {
    sections(p).iter().fold(Chain::identity(), |acc, sec| {
        acc.then(&sec.chain_series(s, n_terms))
    })
}

/// Reynolds number Re = ρ v L / µ_f.
pub fn reynolds(density: f64, velocity: f64, length: f64, viscosity: f64) -> f64 {
    density * velocity * length / viscosity
}

/// Local maxima of |f(2π i f)| over [f_lo, f_hi] Hz (log grid of `n` points, refined by
/// golden-section search); returns the peak frequencies in Hz.
pub fn peaks_hz(f_lo: f64, f_hi: f64, n: usize, mag: impl Fn(f64) -> f64) -> Vec<f64> {
    let fs: Vec<f64> = (0..n)
        .map(|i| f_lo * (f_hi / f_lo).powf(i as f64 / (n - 1) as f64))
        .collect();
    let m: Vec<f64> = fs.iter().map(|&f| mag(f)).collect();
    let mut out = Vec::new();
    for i in 1..n - 1 {
        if m[i] > m[i - 1] && m[i] >= m[i + 1] {
            // golden section on [fs[i-1], fs[i+1]]
            let (mut a, mut b) = (fs[i - 1], fs[i + 1]);
            let g = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..60 {
                let c = b - g * (b - a);
                let d = a + g * (b - a);
                if mag(c) > mag(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            out.push(0.5 * (a + b));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn j(w: f64) -> C64 {
        C64::new(0.0, w)
    }

    #[test]
    fn effective_bulk_modulus_values() {
        // Hand evaluation of eq. (13) for the internal pipe: wall term 2/104e9*(34/16+0.34).
        let be = effective_bulk_modulus(1.6e9, 104e9, 0.34, 3e-3, 5e-3);
        let expected = 1.0 / (1.0 / 1.6e9 + 2.0 / 104e9 * (34.0 / 16.0 + 0.34));
        assert!((be / expected - 1.0).abs() < 1e-14);
        assert!(be < 1.6e9 && be > 1.4e9);
    }

    /// A single lossless section: blocked far end, pressure-driven near end -> resonances
    /// (poles of 1/cosh) at (2n-1) c0/(4l); both ends blocked (peaks of the input impedance
    /// with the far end closed... i.e. zeros of M21) at n c0/(2l).
    #[test]
    fn lossless_section_resonances() {
        let sec = Section {
            name: "t",
            length: 0.35,
            diameter: 3.36e-3,
            beta_e: 1.5e9,
            density: 860.0,
            viscosity: 0.0,
        };
        let c0 = sec.c0();
        // pressure ratio P2/P1 = 1/cosh(s l/c0); |.| peaks at quarter-wave frequencies.
        let pk = peaks_hz(100.0, 5000.0, 4000, |f| {
            sec.chain_exact(j(2.0 * PI * f)).pressure_ratio(None).norm()
        });
        assert!(pk.len() >= 2);
        for (n, f) in pk.iter().take(2).enumerate() {
            let fq = (2 * n + 1) as f64 * c0 / (4.0 * sec.length);
            // golden-section on a singular peak converges to ~1e-9 relative; 1e-6 is generous.
            assert!((f / fq - 1.0).abs() < 1e-6, "{f} vs {fq}");
        }
        // closed-closed: flow Q1 driven with Q2 = 0: P1/Q1 = -M22/M21 -> poles where
        // sinh(sl/c0) = 0: n c0/(2l).
        let pk2 = peaks_hz(100.0, 5000.0, 4000, |f| {
            let m = sec.chain_exact(j(2.0 * PI * f)).0;
            (m[1][1] / m[1][0]).norm() / sec.zc_lossless()
        });
        for (n, f) in pk2.iter().take(2).enumerate() {
            let fh = (n + 1) as f64 * c0 / (2.0 * sec.length);
            assert!((f / fh - 1.0).abs() < 1e-6, "{f} vs {fh}");
        }
    }

    /// Exact (11) and the N=10 series (14) agree below the first resonance: the Taylor
    /// remainder of cosh at x = Γl is ~x^22/22!, < 1e-12 for |x| < π/2 (quarter wave).
    #[test]
    fn series_matches_exact_below_first_resonance() {
        let p = BearingParams::default();
        for sec in sections(&p) {
            let f1 = sec.c0() / (4.0 * sec.length);
            for k in 1..=9 {
                let f = f1 * k as f64 / 10.0;
                let e = sec.chain_exact(j(2.0 * PI * f)).pressure_ratio(None);
                let s = sec.chain_series(j(2.0 * PI * f), 10).pressure_ratio(None);
                assert!((e - s).norm() / e.norm() < 1e-9, "{} at {f} Hz", sec.name);
            }
        }
    }

    #[test]
    fn chain_is_reciprocal() {
        let p = BearingParams::default();
        let m = line_chain_exact(&p, j(2.0 * PI * 777.0));
        // det = 1 for reciprocal sections; product keeps it. Round-off ~1e-12 with |cosh|~1e2.
        assert!((m.det() - C64::new(1.0, 0.0)).norm() < 1e-9);
    }
}
