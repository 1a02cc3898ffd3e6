//! The numbers the paper reports, computed from our model (docs/physics.md, table).

use aab_bearing::engine::{ActiveAuxiliaryBearing, BearingInput};
use aab_bearing::frf::frf;
use aab_bearing::line::{line_chain_exact, peaks_hz, reynolds, sections};
use aab_bearing::BearingError;
use aab_bearing::BearingParams;
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

/// Default impulse: a 10 kN rectangular pulse lasting 10 µs (the paper gives the force only;
/// its specification says contact impacts last "in the order of micro seconds").
pub const PULSE_FORCE: f64 = 10.0e3;
/// Default pulse duration τ [s].
pub const PULSE_DURATION: f64 = 10.0e-6;

/// Where the impulse is applied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImpulseAt {
    /// On the bearing along +x (paper Fig. 6).
    Bearing,
    /// On stack xNeg, into its line (paper Fig. 7, Fig. 8).
    Piezo,
}

/// Time histories of the x axis.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// Time [s].
    pub t: Vec<f64>,
    /// Stack xNeg ("left") displacement [m].
    pub xl: Vec<f64>,
    /// Bearing displacement [m].
    pub xb: Vec<f64>,
    /// Stack xPos ("right") displacement [m].
    pub xr: Vec<f64>,
    /// Control signal u_c [N].
    pub uc: Vec<f64>,
    /// Smallest plug contact force seen [N].
    pub min_contact: f64,
    /// Smallest absolute line pressure seen [Pa].
    pub min_pressure: f64,
}

impl Trace {
    /// Largest value of a series.
    pub fn max(v: &[f64]) -> f64 {
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
    }
    /// Smallest value of a series.
    pub fn min(v: &[f64]) -> f64 {
        v.iter().cloned().fold(f64::INFINITY, f64::min)
    }
    /// Largest magnitude of a series.
    pub fn max_abs(v: &[f64]) -> f64 {
        v.iter().fold(0.0, |m, x| m.max(x.abs()))
    }
}

/// Simulate a rectangular pulse of `force` lasting `tau` at `at`, stepping with `h` up to
/// `t_end`; records every `record_every` steps.
pub fn impulse(
    p: &BearingParams,
    at: ImpulseAt,
    force: f64,
    tau: f64,
    h: f64,
    t_end: f64,
    record_every: usize,
) -> Result<Trace, BearingError> {
    let mut b = ActiveAuxiliaryBearing::new(p)?;
    let mut tr = Trace {
        min_contact: f64::INFINITY,
        min_pressure: f64::INFINITY,
        ..Default::default()
    };
    let steps = (t_end / h).round() as usize;
    let push = |tr: &mut Trace, b: &ActiveAuxiliaryBearing, t: f64| {
        let o = b.output();
        tr.t.push(t);
        tr.xl.push(o.actuator_displacement[0]);
        tr.xb.push(o.displacement[0]);
        tr.xr.push(o.actuator_displacement[1]);
        tr.uc.push(o.control_force[0]);
    };
    push(&mut tr, &b, 0.0);
    for k in 0..steps {
        let t0 = k as f64 * h;
        // Exact pulse on the step grid when tau is a multiple of h; otherwise the step that
        // straddles the pulse end carries the pulse's average over it (same impulse).
        let on = ((tau - t0) / h).clamp(0.0, 1.0);
        let mut inp = BearingInput::default();
        match at {
            ImpulseAt::Bearing => inp.contact_force[0] = force * on,
            ImpulseAt::Piezo => inp.actuator_disturbance[0] = force * on,
        }
        b.step(&inp, h)?;
        let c = b.plug_contact_forces();
        let nmin = b
            .model()
            .contact_forces(b.axis_state(0)?)
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        tr.min_contact = tr.min_contact.min(nmin).min(c[0].min(c[1]));
        tr.min_pressure = tr.min_pressure.min(b.min_abs_pressure());
        if (k + 1) % record_every.max(1) == 0 {
            push(&mut tr, &b, (k + 1) as f64 * h);
        }
    }
    Ok(tr)
}

/// Paper reading of its Reynolds number: Re = ρ v L / µ with v = 0.016 m/s and L the total
/// line length (0.433 m) gives 1986.
pub fn reynolds_paper_reading(p: &BearingParams) -> f64 {
    let l: f64 = sections(p).iter().map(|s| s.length).sum();
    reynolds(p.fluid.density, 0.016, l, p.fluid.viscosity)
}

/// Physical flow check at amplitude `x` [m] and frequency `f` [Hz] at the bearing piston:
/// returns (piston velocity amplitude, pipe velocity, Re in the 3 mm pipe, Womersley number,
/// Stokes-layer Reynolds number Re_δ = U δ/ν_k with δ = sqrt(2 ν_k/ω)).
pub fn reynolds_physical(p: &BearingParams, x: f64, f: f64) -> (f64, f64, f64, f64, f64) {
    let secs = sections(p);
    let w = 2.0 * PI * f;
    let v_piston = w * x;
    let pipe = &secs[1];
    let v_pipe = v_piston * secs[3].area() / pipe.area();
    let re = reynolds(p.fluid.density, v_pipe, pipe.diameter, p.fluid.viscosity);
    let nu_k = p.fluid.viscosity / p.fluid.density;
    let wom = 0.5 * pipe.diameter * (w / nu_k).sqrt();
    let delta = (2.0 * nu_k / w).sqrt();
    let re_delta = v_pipe * delta / nu_k;
    (v_piston, v_pipe, re, wom, re_delta)
}

/// Natural frequencies [Hz] of the chained line below `f_max`: peaks of |P2/P1| with the
/// bearing end blocked (eq. (11) chained, eq. (12) with Q2 = 0).
pub fn line_frequencies_chained(p: &BearingParams, f_max: f64) -> Vec<f64> {
    peaks_hz(10.0, f_max, 6000, |f| {
        line_chain_exact(p, C64::new(0.0, 2.0 * PI * f))
            .pressure_ratio(None)
            .norm()
    })
}

/// The reading that reproduces the paper's 5926/17709 rad/s: the product of the four
/// sections' blocked-end transfers 1/cosh(Γl) (no loading between sections); its poles are
/// the quarter-wave modes of each section. Returns peak frequencies [Hz] below `f_max`.
pub fn line_frequencies_product(p: &BearingParams, f_max: f64) -> Vec<f64> {
    peaks_hz(10.0, f_max, 6000, |f| {
        let s = C64::new(0.0, 2.0 * PI * f);
        sections(p)
            .iter()
            .map(|sec| sec.chain_exact(s).pressure_ratio(None))
            .fold(C64::new(1.0, 0.0), |a, b| a * b)
            .norm()
    })
}

/// The same product reading with each section's transfer from the truncated series, eq. (14)
/// with `n_terms` = N: what the paper's Fig. 3(b) plots. Peak frequencies [Hz] below `f_max`.
pub fn line_frequencies_product_series(p: &BearingParams, f_max: f64, n_terms: usize) -> Vec<f64> {
    peaks_hz(10.0, f_max, 6000, |f| {
        let s = C64::new(0.0, 2.0 * PI * f);
        sections(p)
            .iter()
            .map(|sec| sec.chain_series(s, n_terms).pressure_ratio(None))
            .fold(C64::new(1.0, 0.0), |a, b| a * b)
            .norm()
    })
}

/// Peaks [rad/s] of |X_b/(T V_l)| of the exact system (eq. 15) below `w_max`.
pub fn system_frequencies(p: &BearingParams, w_max: f64) -> Result<Vec<f64>, BearingError> {
    let mut q = p.clone();
    q.control_on = false;
    // The peak search takes a plain magnitude; the first failure is kept and returned.
    let failure = std::cell::RefCell::new(None);
    let peaks = peaks_hz(10.0, w_max / (2.0 * PI), 6000, |f| {
        match frf(&q, 2.0 * PI * f, None) {
            Ok(h) => h[1][0].norm(),
            Err(e) => {
                failure.borrow_mut().get_or_insert(e);
                f64::NAN
            }
        }
    });
    match failure.into_inner() {
        Some(e) => Err(e),
        None => Ok(peaks.into_iter().map(|f| 2.0 * PI * f).collect()),
    }
}

/// Flatness of |X_b/(T V_l)| up to `f` [Hz]: (max over (0, f] / DC value, value at f / DC).
pub fn flatness(p: &BearingParams, f: f64) -> Result<(f64, f64), BearingError> {
    let mut q = p.clone();
    q.control_on = false;
    let dc = frf(&q, 2.0 * PI * 0.1, None)?[1][0].norm();
    let mut mx: f64 = 0.0;
    for i in 1..=2000 {
        let fi = f * i as f64 / 2000.0;
        mx = mx.max(frf(&q, 2.0 * PI * fi, None)?[1][0].norm());
    }
    Ok((mx / dc, frf(&q, 2.0 * PI * f, None)?[1][0].norm() / dc))
}

/// Static gain from u_c to x_b [m/N] (both stacks, eq. (19)) and the PID's static loop gain
/// g_p · that, plus the derivative path's loop gain near the first system mode.
pub fn loop_gains(p: &BearingParams) -> Result<(f64, f64, f64), BearingError> {
    let mut q = p.clone();
    q.control_on = false;
    let h = frf(&q, 2.0 * PI * 0.1, None)?;
    // u_c on stack L (+) and stack R (−)
    let g = (h[1][0] - h[1][2]).norm();
    let w1 = system_frequencies(p, 2.0e4)?
        .first()
        .cloned()
        .unwrap_or(1.0e3);
    let s = C64::new(0.0, w1);
    let hw = frf(&q, w1, None)?;
    let gw = (hw[1][0] - hw[1][2]).norm();
    let wc = p.pid.cutoff;
    let d = (s * (p.pid.kd * wc) / (s + wc)).norm();
    Ok((g, p.pid.kp * g, d * gw))
}

/// Bisection for the pulse duration that makes the bearing peak equal `target` [m]
/// (an inference about the paper's unstated pulse, not a tuning of the model).
pub fn pulse_for_peak(p: &BearingParams, target: f64) -> Result<f64, BearingError> {
    let peak = |tau: f64| -> Result<f64, BearingError> {
        let tr = impulse(p, ImpulseAt::Bearing, PULSE_FORCE, tau, 1e-6, tau + 3e-3, 1)?;
        Ok(Trace::max(&tr.xb))
    };
    let (mut lo, mut hi) = (1e-6f64, 2e-4f64);
    for _ in 0..20 {
        let mid = (lo * hi).sqrt();
        if peak(mid)? < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((lo * hi).sqrt())
}
