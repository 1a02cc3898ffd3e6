//! Rotor / auxiliary-bearing contact, eq. (2)-(4), with regularised Coulomb friction.
//!
//! Normal compliance (eq. (3)), a line (cylinder-in-bore) Hertz contact:
//! `δ = 2(1-ν²)/(π E L) · (2/3 + ln(16 R r / l²)) · f`, with the contact width of eq. (4),
//! `l = 2.15 √(f · 2 R r / (E L c))`. The paper prints `R_i R_i` in eq. (4); with `R r / c` the
//! bracket is the effective radius of a cylinder (radius R) inside a bore (radius r = R + c),
//! `R r/(r - R)`, which is the standard Hertz line-contact width, so `R_i r_i` is used.
//! Substituting (4) in (3): `16 R r / l² = B / f` with `B = 8 E L c / 2.15²`, so
//! `δ(f) = A f (2/3 + ln(B/f))`, `A = 2(1-ν²)/(π E L)`. δ(f) is increasing for `f < B e^{-1/3}`;
//! above the transition force `f_t = B e^{-2}` (≈ 2.5e5 N for the defaults, 25 times the
//! bearing's 10 kN rating) it is continued linearly with the slope at `f_t` so that the law
//! stays monotone for any penetration. f(δ) is found by a bracketed Newton iteration.

/// Hertz line-contact law of eq. (3)-(4) in the form `δ(f) = A f (2/3 + ln(B/f))`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Hertz {
    /// A = 2(1-ν²)/(π E L) [m/N].
    pub a: f64,
    /// B = 8 E L c / 2.15² [N].
    pub b: f64,
    /// Transition force f_t = B e^{-2} [N].
    pub ft: f64,
    /// δ(f_t) [m].
    pub dt: f64,
    /// dδ/df at f_t = 5A/3 [m/N].
    pub ct: f64,
}

impl Hertz {
    /// From Young's modulus `e` [Pa], Poisson's ratio `nu`, axial length `l` [m] and clearance `c` [m].
    pub fn new(e: f64, nu: f64, l: f64, c: f64) -> Hertz {
        let a = 2.0 * (1.0 - nu * nu) / (core::f64::consts::PI * e * l);
        let b = 8.0 * e * l * c / (2.15 * 2.15);
        let ft = b * (-2.0f64).exp();
        let dt = a * ft * (2.0 / 3.0 + 2.0);
        Hertz {
            a,
            b,
            ft,
            dt,
            ct: a * 5.0 / 3.0,
        }
    }

    /// Contact width l of eq. (4) [m] for a normal force f [N] (`R r` in the bracket).
    pub fn width(e: f64, l: f64, c: f64, big_r: f64, small_r: f64, f: f64) -> f64 {
        2.15 * (f.max(0.0) * 2.0 * big_r * small_r / (e * l * c)).sqrt()
    }

    /// Penetration δ(f) [m] of eq. (3) for a normal force f ≥ 0 [N].
    pub fn penetration(&self, f: f64) -> f64 {
        if f <= 0.0 {
            0.0
        } else if f <= self.ft {
            self.a * f * (2.0 / 3.0 + (self.b / f).ln())
        } else {
            self.dt + self.ct * (f - self.ft)
        }
    }

    /// dδ/df [m/N] at f > 0.
    pub fn compliance(&self, f: f64) -> f64 {
        if f <= self.ft {
            self.a * ((self.b / f.max(1e-300)).ln() - 1.0 / 3.0)
        } else {
            self.ct
        }
    }

    /// Normal force f(δ) [N] and its derivative df/dδ [N/m] for a penetration δ [m]
    /// (zero for δ ≤ 0, eq. (2)).
    pub fn force(&self, delta: f64) -> (f64, f64) {
        if delta <= 0.0 || !delta.is_finite() {
            return (0.0, 0.0);
        }
        if delta >= self.dt {
            return (self.ft + (delta - self.dt) / self.ct, 1.0 / self.ct);
        }
        // Newton on u = ln f for g(u) = ln δ(e^u) - ln δ = u + ln A + ln(2/3 + ln B - u) - ln δ.
        // g is increasing (g' = 1 - 1/X ∈ [5/8, 1) with X = 2/3 + ln(B/f) ≥ 8/3 below f_t) and
        // concave, so Newton converges monotonically after at most one overshoot to the left;
        // a few iterations give full precision from the start f = δ / (11 A).
        let lnb = self.b.ln();
        let target = delta.ln() - self.a.ln();
        let umax = self.ft.ln();
        let mut u = (delta / (11.0 * self.a)).ln().min(umax);
        for _ in 0..50 {
            let x = 2.0 / 3.0 + lnb - u;
            let g = u + x.ln() - target;
            let du = g / (1.0 - 1.0 / x);
            u = (u - du).min(umax);
            if du.abs() <= 1e-15 * u.abs().max(1.0) {
                break;
            }
        }
        let f = u.exp();
        (f, 1.0 / self.compliance(f))
    }

    /// Elastic energy stored at penetration δ [J]: ∫ f dδ = A f² (1/12 + ½ ln(B/f)) below the
    /// transition force (closed form of eq. (3)), continued quadratically above it.
    pub fn energy(&self, delta: f64) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        let u = |f: f64| self.a * f * f * (1.0 / 12.0 + 0.5 * (self.b / f).ln());
        if delta <= self.dt {
            let (f, _) = self.force(delta);
            if f <= 0.0 {
                0.0
            } else {
                u(f)
            }
        } else {
            let x = delta - self.dt;
            u(self.ft) + self.ft * x + 0.5 * x * x / self.ct
        }
    }
}

/// Force on the rotor at one auxiliary bearing, with Jacobians, for the implicit solve.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactEval {
    /// Force on the rotor [N], [x, y].
    pub force: [f64; 2],
    /// ∂force/∂d (d = rotor − bearing displacement) [N/m], row-major.
    pub dfd: [[f64; 2]; 2],
    /// ∂force/∂v (v = rotor − bearing velocity) [N s/m].
    pub dfv: [[f64; 2]; 2],
    /// Normal force magnitude f_n [N].
    pub normal: f64,
    /// Penetration δ = |d| − c [m] (negative: free gap).
    pub delta: f64,
    /// Friction force along the tangent t = ẑ × n (signed, on the rotor) [N].
    pub tangential: f64,
    /// Drag torque on the rotor spin about +z [N m].
    pub torque: f64,
    /// Relative sliding velocity of the rotor surface over the bearing along t [m/s].
    pub slip: f64,
    /// ∂force/∂Ω (through the sliding velocity v_t = v·t + Ω R) [N s].
    pub dfo: [f64; 2],
    /// ∂f_n/∂d [N/m] and ∂f_n/∂v [N s/m] of the normal force magnitude.
    pub dnd: [f64; 2],
    /// See `dnd`.
    pub dnv: [f64; 2],
    /// ∂(friction force along t)/∂d [N/m], ∂/∂v [N s/m], ∂/∂Ω [N s]; the drag torque is R
    /// times the friction force, its derivatives too.
    pub dtd: [f64; 2],
    /// See `dtd`.
    pub dtv: [f64; 2],
    /// See `dtd`.
    pub dto: f64,
}

/// Contact law at one bearing.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactLaw {
    /// Normal law.
    pub hertz: Hertz,
    /// Radial clearance c [m].
    pub clearance: f64,
    /// Collar radius R [m].
    pub radius: f64,
    /// Friction coefficient μ.
    pub mu: f64,
    /// Regularisation velocity v_ε [m/s].
    pub v_eps: f64,
    /// Hunt-Crossley damping factor χ [s/m]: f_n = f(δ) (1 + χ δ̇), clamped at zero.
    pub damping: f64,
}

impl ContactLaw {
    /// Force on the rotor for relative displacement `d` and velocity `v` (rotor minus bearing)
    /// and spin speed `omega` (eq. (2): zero while |d| < c).
    ///
    /// Normal direction n = d/|d| (bearing centre to rotor centre), tangent t = ẑ × n. The rotor
    /// surface point touching the bearing moves relative to it at `v_t = v·t + Ω R` (the bearing
    /// race is taken as not rotating). Friction on the rotor is `-μ f_n s(v_t) t` with the
    /// regularised sign `s(v) = v/√(v² + v_ε²)`; its moment about the axis is `R·(-μ f_n s)`.
    pub fn eval(&self, d: [f64; 2], v: [f64; 2], omega: f64) -> ContactEval {
        let r = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let delta = r - self.clearance;
        let mut out = ContactEval {
            delta,
            ..Default::default()
        };
        if delta <= 0.0 || r <= 0.0 {
            return out;
        }
        let (fe, dfe) = self.hertz.force(delta);
        if fe <= 0.0 {
            return out;
        }
        let n = [d[0] / r, d[1] / r];
        let t = [-n[1], n[0]];
        // P = I - n nᵀ, ∂n/∂d = P/r, ∂t/∂d = J P / r with J = [[0,-1],[1,0]].
        let p = [
            [1.0 - n[0] * n[0], -n[0] * n[1]],
            [-n[0] * n[1], 1.0 - n[1] * n[1]],
        ];
        let jp = [[-p[1][0], -p[1][1]], [p[0][0], p[0][1]]];
        // Hunt-Crossley: f_n = f_e(δ) (1 + χ δ̇), δ̇ = n·v; gradients g_d = ∂f_n/∂d, g_v = ∂f_n/∂v.
        let ddot = n[0] * v[0] + n[1] * v[1];
        let hc = 1.0 + self.damping * ddot;
        if hc <= 0.0 {
            return out;
        }
        let fnn = fe * hc;
        let vp = [
            (v[0] * p[0][0] + v[1] * p[1][0]) / r,
            (v[0] * p[0][1] + v[1] * p[1][1]) / r,
        ];
        let gd = [
            dfe * hc * n[0] + fe * self.damping * vp[0],
            dfe * hc * n[1] + fe * self.damping * vp[1],
        ];
        let gv = [fe * self.damping * n[0], fe * self.damping * n[1]];
        let vt = v[0] * t[0] + v[1] * t[1] + omega * self.radius;
        let den = (vt * vt + self.v_eps * self.v_eps).sqrt();
        let s = vt / den;
        let ds = self.v_eps * self.v_eps / (den * den * den);
        // ∂v_t/∂d = vᵀ J P / r
        let dvt_dd = [
            (v[0] * jp[0][0] + v[1] * jp[1][0]) / r,
            (v[0] * jp[0][1] + v[1] * jp[1][1]) / r,
        ];
        let mu = self.mu;
        for i in 0..2 {
            out.force[i] = -fnn * n[i] - mu * fnn * s * t[i];
            for j in 0..2 {
                let normal = -n[i] * gd[j] - fnn * p[i][j] / r;
                let fric =
                    -mu * (t[i] * (s * gd[j] + fnn * ds * dvt_dd[j]) + fnn * s * jp[i][j] / r);
                out.dfd[i][j] = normal + fric;
                out.dfv[i][j] = -n[i] * gv[j] - mu * t[i] * (s * gv[j] + fnn * ds * t[j]);
            }
        }
        // ∂v_t/∂Ω = R: the friction force −μ f_n s(v_t) along t moves with Ω through s alone.
        let dso = ds * self.radius;
        for i in 0..2 {
            out.dfo[i] = -mu * fnn * dso * t[i];
            out.dtd[i] = -mu * (s * gd[i] + fnn * ds * dvt_dd[i]);
            out.dtv[i] = -mu * (s * gv[i] + fnn * ds * t[i]);
        }
        out.dnd = gd;
        out.dnv = gv;
        out.dto = -mu * fnn * dso;
        out.normal = fnn;
        out.tangential = -mu * fnn * s;
        out.torque = self.radius * out.tangential;
        out.slip = vt;
        out
    }
}
