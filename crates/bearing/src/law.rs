//! The control laws of the active auxiliary bearing, as the time-domain model runs them and
//! as the frequency response sees them (`docs/control.md`).
//!
//! Every controller is a linear law of what one axis senses, clamped to the voltage limits:
//!
//! u_lin = g_x x_b + g_v v_b + g_z z + g_w w,   ż = x_b (frozen while saturated),
//! ẇ = ω_w (a_x x_b + a_f f_c − w),
//!
//! where x_b, v_b are the bearing's displacement and velocity (eddy-current sensors and their
//! derivative), f_c the contact force it feels, z the integral of x_b and w a first-order filter
//! of x_b (the PID's derivative filter) or of f_c (the contact-force laws). u_c = clamp(u_lin,
//! ±U) with U = T v_max / 2, so v_L = v_max/2 + u_c/T and v_R = v_max/2 − u_c/T stay in
//! [0, v_max] (eq. 19). Because the law is linear in the model's state, it is a part of the
//! piecewise-linear axis model and the engine's exact ZOH stepping holds for every controller.
//! The laws are identical on the x and y axes, so the axes stay independent.
//!
//! Frequency domain: u_c = K_x(s) X_b + K_f(s) F_c with
//! K_x = g_x + g_v s + g_z / s + g_w ω_w a_x / (s + ω_w) and K_f = g_w ω_w a_f / (s + ω_w).
//! The loop, broken at u_c, is L(s) = −K_x(s) G(s) with G = X_b / U_c of the uncontrolled
//! axis from the exact distributed-line model ([`crate::frf::frf`]).

use crate::params::{BearingParams, Controller, ForceLawParams};
use num_complex::Complex64 as C64;

/// The linear law of one axis (module documentation):
/// u_lin = g_x x_b + g_v v_b + g_z z + g_w w,
/// ż = x_b (integrator, r_z = 0) or ż = r_z (x_b − z) (low-pass),
/// ẇ = r_w (a_x x_b + a_v v_b + a_f f_c − w).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearLaw {
    /// Gain on x_b [N/m].
    pub gx: f64,
    /// Gain on v_b [N s/m].
    pub gv: f64,
    /// Gain on z [N/(m s) for the integrator, N/m for the low-pass].
    pub gz: f64,
    /// Gain on w [N/m when w is a displacement, 1 when it is a force].
    pub gw: f64,
    /// Rate of z [rad/s]; 0 makes z the integral of x_b (frozen while saturated).
    pub z_rate: f64,
    /// Rate r_w of the w filter [rad/s].
    pub w_rate: f64,
    /// Weight a_x of x_b in the w filter's input.
    pub w_x: f64,
    /// Weight a_v of v_b in the w filter's input [N s/m when w is a force].
    pub w_v: f64,
    /// Weight a_f of f_c in the w filter's input [1 when w is a force].
    pub w_f: f64,
}

impl LinearLaw {
    /// The law of the selected controller (`p.controller`), regardless of `pid.enabled`.
    pub fn of(p: &BearingParams) -> LinearLaw {
        Self::for_controller(p, p.controller)
    }

    /// The law of controller `c` with the gains in `p`.
    pub fn for_controller(p: &BearingParams, c: Controller) -> LinearLaw {
        match c {
            Controller::PaperPid => Self::pid(p.pid.kp, p.pid.ki, p.pid.kd, p.pid.cutoff),
            Controller::RetunedPid => {
                let r = &p.control.retuned;
                Self::pid(r.kp, r.ki, r.kd, r.cutoff)
            }
            Controller::Admittance => Self::force_law(&p.control.admittance),
            Controller::WhirlBreaking => Self::force_law(&p.control.whirl),
        }
    }

    /// Eq. (18) with the negative-feedback sign: u = −(k_p x + k_i z + k_d ω_c (x − w)),
    /// ż = x, ẇ = ω_c (x − w).
    pub fn pid(kp: f64, ki: f64, kd: f64, cutoff: f64) -> LinearLaw {
        LinearLaw {
            gx: -(kp + kd * cutoff),
            gv: 0.0,
            gz: -ki,
            gw: kd * cutoff,
            z_rate: 0.0,
            w_rate: cutoff,
            w_x: 1.0,
            w_v: 0.0,
            w_f: 0.0,
        }
    }

    /// u = softening · z + w, ż = r (x_b − z), ẇ = r (yield · f_c − damping · v_b − w).
    pub fn force_law(f: &ForceLawParams) -> LinearLaw {
        LinearLaw {
            gx: 0.0,
            gv: 0.0,
            gz: f.softening,
            gw: 1.0,
            z_rate: f.cutoff,
            w_rate: f.cutoff,
            w_x: 0.0,
            w_v: -f.damping,
            w_f: f.yield_gain,
        }
    }

    /// Feedback part K_x(s) = U_c/X_b.
    pub fn k_x(&self, s: C64) -> C64 {
        let z = if self.z_rate == 0.0 {
            C64::new(1.0, 0.0) / s
        } else {
            self.z_rate / (s + self.z_rate)
        };
        C64::new(self.gx, 0.0)
            + s * self.gv
            + z * self.gz
            + (s * self.w_v + self.w_x) * (self.gw * self.w_rate) / (s + self.w_rate)
    }

    /// Feed-forward part K_f(s) = U_c/F_c.
    pub fn k_f(&self, s: C64) -> C64 {
        C64::new(self.gw * self.w_rate * self.w_f, 0.0) / (s + self.w_rate)
    }

    /// Whether the filter state w is a force (scaled differently in the engine).
    pub fn w_is_force(&self) -> bool {
        self.w_f != 0.0 || self.w_v != 0.0
    }
}
