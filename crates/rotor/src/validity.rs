//! Where the contact of eq. (2)-(4) leaves the range of its law: the validity flags of the
//! RotorAMB FMU (`docs/rotor.md`, section 3). Each is a function of the normal force alone,
//! since eq. (4) makes the contact width one; the FMU applies them to a step's peak force.

use crate::contact::Hertz;
use crate::RotorParams;

/// The peak Hertz pressure of a line contact at the onset of yield, over the yield strength:
/// (p_0)_Y = 1.79 σ_y by the von Mises criterion, in plane strain with ν = 0.3, where the
/// largest shear stress lies at 0.78 of the half-width below the surface (Johnson, Contact
/// Mechanics, 1985, §4.2 and §6.2; the Tresca criterion gives 1.67).
pub const YIELD_ONSET_PRESSURE_RATIO: f64 = 1.79;

/// The contact geometry and material of one auxiliary bearing, for the flags.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactValidity {
    /// Young's modulus E [Pa] of eq. (3)-(4).
    e: f64,
    /// Axial contact length L_i [m].
    length: f64,
    /// Radial clearance c_i [m].
    clearance: f64,
    /// Collar radius R_i [m].
    collar_radius: f64,
    /// Yield strength σ_y of the softer body [Pa].
    yield_strength: f64,
}

impl ContactValidity {
    /// From the model's parameters (the same at A and B).
    pub fn new(p: &RotorParams) -> ContactValidity {
        ContactValidity {
            e: p.contact_youngs_modulus,
            length: p.contact_length,
            clearance: p.clearance,
            collar_radius: p.contact_rotor_radius,
            yield_strength: p.contact_yield_strength,
        }
    }

    /// The contact width l of eq. (4) [m] at the normal force `f` [N] (bore radius
    /// r_i = R_i + c_i), an arc on the collar.
    pub fn width(&self, f: f64) -> f64 {
        let big_r = self.collar_radius;
        Hertz::width(
            self.e,
            self.length,
            self.clearance,
            big_r,
            big_r + self.clearance,
            f,
        )
    }

    /// The angle the contact arc of eq. (4) subtends at the collar's axis, l/R_i [rad]. Hertz's
    /// theory takes the contact as small against the radii: it replaces the collar's circle
    /// by a parabola and each body by a half-space, and takes the normal as one direction
    /// over the patch. At 1 rad (a sixth of the circumference) the normal turns by ±0.5 rad
    /// across the patch (the force along the mean normal is cos 0.5 = 0.88 of the local one
    /// at the edges) and the parabola misses the circle's gap there by (l/2R)²/4 = 6 %: the arc
    /// is comparable to the collar's circumference, past the theory. At the transition force
    /// f_t of eq. (3) the arc is 4√(R r)/(e R) ≈ 1.5 rad whatever E, L and c are.
    pub fn arc(&self, f: f64) -> f64 {
        self.width(f) / self.collar_radius
    }

    /// The peak pressure of the Hertz distribution over the contact width, p_0 = 4f/(π l L)
    /// [Pa] (elliptical across l: its mean f/(lL) times 4/π).
    pub fn peak_pressure(&self, f: f64) -> f64 {
        let l = self.width(f);
        if l > 0.0 {
            4.0 * f / (std::f64::consts::PI * l * self.length)
        } else {
            0.0
        }
    }

    /// The peak pressure over that of the onset of yield, p_0 / (1.79 σ_y): at 1 and beyond
    /// the contact has penetrated further than an elastic contact allows (steel yields under
    /// the surface; eq. (3), elastic, no longer holds). Monotone in the force, and the force
    /// in the penetration, so the flag is one on the penetration: δ ≥ δ(f_y), with f_y where
    /// the ratio is 1.
    pub fn elastic_limit(&self, f: f64) -> f64 {
        self.peak_pressure(f) / (YIELD_ONSET_PRESSURE_RATIO * self.yield_strength)
    }

    /// d(arc)/df [rad/N] at the normal force `f` (a directional derivative of
    /// `auxBearing*.contactArc`): the arc is l/R with l ∝ √f (eq. (4)), so its slope is
    /// arc/(2f) in contact; 0 at f ≤ 0, out of contact (the slope is infinite at the onset).
    pub fn arc_slope(&self, f: f64) -> f64 {
        if f > 0.0 {
            0.5 * self.arc(f) / f
        } else {
            0.0
        }
    }

    /// d(elastic limit)/df [1/N] at `f`: p_0 ∝ f/l ∝ √f, so limit/(2f) in contact, 0 out of
    /// it (as [`ContactValidity::arc_slope`]).
    pub fn elastic_limit_slope(&self, f: f64) -> f64 {
        if f > 0.0 {
            0.5 * self.elastic_limit(f) / f
        } else {
            0.0
        }
    }

    /// The normal force f_y [N] at the onset of yield: with l² = 16 R r f/B (eq. (4),
    /// B = 8 E L c/2.15²), p_0 = √(f B/(R r))/(π L), so f_y = (1.79 σ_y π L)² R r / B.
    pub fn yield_force(&self) -> f64 {
        let (big_r, l) = (self.collar_radius, self.length);
        let b = 8.0 * self.e * l * self.clearance / (2.15 * 2.15);
        let p = YIELD_ONSET_PRESSURE_RATIO * self.yield_strength * std::f64::consts::PI * l;
        p * p * big_r * (big_r + self.clearance) / b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn defaults() -> (ContactValidity, Hertz) {
        let p = RotorParams::default();
        let hertz = Hertz::new(
            p.contact_youngs_modulus,
            p.contact_poisson_ratio,
            p.contact_length,
            p.clearance,
        );
        (ContactValidity::new(&p), hertz)
    }

    /// At the transition force f_t = B e^{-2} of eq. (3) the log term ln(16 R r / l²) is 2, so
    /// l = 4√(R r)/e: the arc is 4√(r/R)/e rad, 1.49 rad for the defaults (R = 20 mm,
    /// c = 0.5 mm). Tolerance: the round-off of a square root and a few products.
    #[test]
    fn the_arc_at_the_transition_force_is_four_root_rr_over_e() {
        let (v, hertz) = defaults();
        let (big_r, r): (f64, f64) = (20e-3, 20.5e-3);
        let expected = 4.0 * (r / big_r).sqrt() / std::f64::consts::E;
        let arc = v.arc(hertz.ft);
        assert!(
            (arc - expected).abs() < 1e-12 * expected,
            "{arc} {expected}"
        );
        assert!((arc - 1.49).abs() < 0.01, "{arc}");
        // The arc goes as √f: a quarter of the force, half the arc.
        let quarter = v.arc(hertz.ft / 4.0);
        assert!(
            (quarter - expected / 2.0).abs() < 1e-12 * expected,
            "{quarter}"
        );
        // Within the bearing's 10 kN rating the arc is a small one (0.3 rad).
        assert!(v.arc(1e4) < 0.31, "{}", v.arc(1e4));
    }

    /// p_0 = 4f/(π l L) against the closed form √(f B/(R r))/(π L); the ratio is 1 exactly at
    /// the closed-form yield force, below 1 under it. For the defaults (σ_y = 1 GPa) the
    /// contact yields at about 7.1e5 N, 2.9 times f_t, and the 10 kN rating gives a peak
    /// pressure of about 0.21 GPa (0.12 of the onset). Tolerances: round-off.
    #[test]
    fn the_elastic_limit_is_one_at_the_yield_force() {
        let (v, hertz) = defaults();
        let fy = v.yield_force();
        assert!(
            (v.elastic_limit(fy) - 1.0).abs() < 1e-12,
            "{}",
            v.elastic_limit(fy)
        );
        assert!(v.elastic_limit(0.99 * fy) < 1.0);
        assert!(v.elastic_limit(1.01 * fy) > 1.0);
        assert!((fy / 7.13e5 - 1.0).abs() < 0.01, "{fy:e}");
        assert!((fy / hertz.ft - 2.9).abs() < 0.05, "{}", fy / hertz.ft);
        let f = 1e4;
        let closed = (f * hertz.b / (20e-3 * 20.5e-3)).sqrt() / (std::f64::consts::PI * 10e-3);
        assert!((v.peak_pressure(f) - closed).abs() < 1e-12 * closed);
        assert!((closed / 2.12e8 - 1.0).abs() < 0.01, "{closed:e}");
        assert_eq!(v.elastic_limit(0.0), 0.0);
    }

    /// The slopes are the central differences of the flags (√f: truncation (h/f)²/8 ~ 1e-9 at
    /// h = 1e-4 f, round-off 1e-16/1e-4), and 0 out of contact.
    #[test]
    fn the_slopes_are_those_of_the_flags() {
        let (v, hertz) = defaults();
        for f in [1.0, 1e3, 0.3 * hertz.ft] {
            let h = 1e-4 * f;
            let arc = (v.arc(f + h) - v.arc(f - h)) / (2.0 * h);
            let lim = (v.elastic_limit(f + h) - v.elastic_limit(f - h)) / (2.0 * h);
            assert!((v.arc_slope(f) - arc).abs() < 1e-8 * arc, "{f}");
            assert!((v.elastic_limit_slope(f) - lim).abs() < 1e-8 * lim, "{f}");
        }
        assert_eq!((v.arc_slope(0.0), v.elastic_limit_slope(0.0)), (0.0, 0.0));
    }
}
