//! What a rotor drop did, measured once: the metrics of `aab demo`'s summary, of
//! `aab simulate --summary-json` and of the sweeps (`python/aab_sweep` reads them from the
//! summary file).
//!
//! The signals are those of the contract's wiring: the rotor component `rotor` (RotorAMB) with
//! its contact forces `rotor.auxBearing{A,B}.contactForce.{x,y}` and journal positions
//! `rotor.rotor{A,B}.{x,y}`, and, when present, the bearing components `A` and `B`
//! (ActiveAuxiliaryBearing) with `{A,B}.displacement.{x,y}`. A rigid case has no bearing
//! components: its bearing displacements are 0.

use serde::Serialize;

use aab_master::{Recording, VarRef};

/// The component name of the rotor in a drop.
pub(crate) const ROTOR: &str = "rotor";
/// The component names of the two auxiliary bearings, and the suffixes of the rotor's ports.
pub(crate) const BEARINGS: [&str; 2] = ["A", "B"];

/// Share of the time after the event (the AMB failure or a shock), at its end, over which a
/// rub and its whirl are judged.
/// The landing transient (the first bounces) is over a few milliseconds after the failure; the
/// last quarter of the demo's 90 ms after it starts 68 ms after, and spans several turns of a
/// whirl at the rates a rub reaches (hundreds of rad/s).
pub(crate) const TAIL_SHARE: f64 = 0.25;

/// A rub is sustained when one bearing is in contact during at least this share of the tail.
/// Bouncing drops stay well below it; a rub that loses contact briefly (a rebound off a
/// surface irregularity or a single bounce of the housing) stays above it.
pub(crate) const SUSTAINED_RUB_SHARE: f64 = 0.9;

/// A sustained rub is backward whirl when its orbit turns against the spin faster than this
/// [rad/s]. A rotor that rests or slides at the bottom of the clearance drifts at a few rad/s
/// either way; a backward whirl turns at a sizeable fraction of the spin (hundreds of rad/s at
/// the spins studied, 500–2000 rad/s).
pub(crate) const BACKWARD_WHIRL_RATE: f64 = -10.0;

/// The metrics of one drop.
///
/// The serialized names, with their units, are the columns of `summary.csv` and the metric
/// names of the sweeps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct DropMetrics {
    /// The largest |F| = hypot(Fx, Fy) of the contact force at either bearing [N]: within the
    /// steps, where the rotor reports its in-step peak ([`peak_signals`]), else at the
    /// recorded points.
    #[serde(rename = "peak_contact_force_N")]
    pub peak_contact_force: f64,
    /// Share of the samples at t >= the event time (the AMB failure, or an earlier shock) with
    /// a non-zero contact force at either bearing (0 when the event is after the run). The rotor's contact force is
    /// exactly 0 while the gap is open, so "non-zero" is "in contact".
    #[serde(rename = "contact_time_fraction")]
    pub contact_fraction: f64,
    /// The largest |x_b| of either bearing's displacement [m] (0 without bearing components).
    #[serde(rename = "peak_bearing_displacement_m")]
    pub peak_bearing_displacement: f64,
    /// One bearing in contact during at least [`SUSTAINED_RUB_SHARE`] of the samples of the
    /// last [`TAIL_SHARE`] of the time after the event (that bearing, the later one on a tie,
    /// is "the rubbing bearing").
    pub sustained_rub: bool,
    /// A sustained rub whose whirl rate is below [`BACKWARD_WHIRL_RATE`].
    pub backward_whirl: bool,
    /// Mean rate of the angle of the rotor about the rubbing bearing (`rotor.rotor{b}` minus
    /// `{b}.displacement`) over the tail [rad/s], positive with the spin.
    #[serde(rename = "whirl_rate_rad_s")]
    pub whirl_rate: f64,
}

/// The signals [`drop_metrics`] reads, for a drop with the bearing components `bearings`
/// (none in a rigid case).
pub(crate) fn drop_signals(bearings: &[&str]) -> Vec<VarRef> {
    let r = |c: &str, v: String| VarRef {
        component: c.to_string(),
        variable: v,
    };
    let mut v = Vec::new();
    for b in BEARINGS {
        for ax in ["x", "y"] {
            v.push(r(ROTOR, format!("rotor{b}.{ax}")));
        }
        for ax in ["x", "y"] {
            v.push(r(ROTOR, format!("auxBearing{b}.contactForce.{ax}")));
        }
    }
    for b in BEARINGS.iter().filter(|b| bearings.contains(b)) {
        for ax in ["x", "y"] {
            v.push(r(b, format!("displacement.{ax}")));
        }
    }
    v
}

/// The rotor's in-step peaks of the contact force (RotorAMB's
/// `auxBearing{A,B}.peakContactForce`: the largest over its internal substeps of the last
/// step), which [`drop_metrics`] reads where the rotor has them: an impact shorter than the
/// step or the output interval then still counts with its peak.
pub fn peak_signals() -> Vec<VarRef> {
    BEARINGS
        .iter()
        .map(|b| VarRef {
            component: ROTOR.to_string(),
            variable: format!("auxBearing{b}.peakContactForce"),
        })
        .collect()
}

/// The signals [`DropMetrics::peak_contact_force`] reads: each bearing's contact force and the
/// rotor's in-step peak of it ([`peak_signals`]). A run that wants only the peak (the step
/// check) records these alone, and the master gets nothing else from the FMUs at its steps.
pub(crate) fn peak_force_signals() -> Vec<VarRef> {
    let mut v: Vec<VarRef> = BEARINGS
        .iter()
        .flat_map(|b| {
            ["x", "y"].map(|ax| VarRef {
                component: ROTOR.to_string(),
                variable: format!("auxBearing{b}.contactForce.{ax}"),
            })
        })
        .collect();
    v.extend(peak_signals());
    v
}

/// The rotor's validity flags of its contact, per bearing, each the value of the largest
/// normal force of its last step: `contactLawRange` (over the transition force f_t of eq. (3),
/// above which the law is continued linearly beyond its range), `contactArc` (the angle of the
/// contact arc of eq. (4) at the collar's axis, rad: from 1 rad on comparable to the collar's
/// circumference) and `elasticLimit` (the Hertz peak pressure over the onset of yield).
pub(crate) const VALIDITY_FLAGS: [&str; 3] = ["contactLawRange", "contactArc", "elasticLimit"];

/// [`VALIDITY_FLAGS`] at both bearings (RotorAMB's `auxBearing{A,B}.<flag>`), read where the
/// rotor has them.
pub fn validity_signals() -> Vec<VarRef> {
    VALIDITY_FLAGS
        .iter()
        .flat_map(|f| {
            BEARINGS.iter().map(move |b| VarRef {
                component: ROTOR.to_string(),
                variable: format!("auxBearing{b}.{f}"),
            })
        })
        .collect()
}

/// The largest value of the rotor's validity flag `flag` (one of [`VALIDITY_FLAGS`]) at either
/// bearing in `rec`; `None` when the rotor does not report it.
pub(crate) fn validity_flag(rec: &Recording, flag: &str) -> Option<f64> {
    BEARINGS
        .iter()
        .filter_map(|b| rec.column(&format!("{ROTOR}.auxBearing{b}.{flag}")))
        .flat_map(|c| c.iter().copied())
        .reduce(f64::max)
}

/// The largest contact force of `rec` over the contact law's transition force f_t (from
/// [`validity_signals`]); `None` when the rotor does not report it. Above 1 the peak lies
/// beyond the range of eq. (3).
pub(crate) fn contact_law_range(rec: &Recording) -> Option<f64> {
    validity_flag(rec, "contactLawRange")
}

/// The time of the largest contact force of `rec` (as [`DropMetrics::peak_contact_force`]
/// finds it) [s]; 0 without contact.
pub(crate) fn peak_time(rec: &Recording) -> f64 {
    let col = |n: String| rec.column(&n).unwrap_or(&[]);
    let mut best = (0.0, 0.0);
    for b in BEARINGS {
        let f = magnitude(
            col(format!("{ROTOR}.auxBearing{b}.contactForce.x")),
            col(format!("{ROTOR}.auxBearing{b}.contactForce.y")),
        );
        let p = col(format!("{ROTOR}.auxBearing{b}.peakContactForce"));
        for (i, &t) in rec.time.iter().enumerate() {
            let fi = f
                .get(i)
                .copied()
                .unwrap_or(0.0)
                .max(p.get(i).copied().unwrap_or(0.0));
            if fi > best.0 {
                best = (fi, t);
            }
        }
    }
    best.1
}

/// |(x, y)| sample by sample.
pub(crate) fn magnitude(x: &[f64], y: &[f64]) -> Vec<f64> {
    x.iter().zip(y).map(|(a, b)| a.hypot(*b)).collect()
}

/// An angle step wrapped into [-π, π]: the samples are dense enough that the orbit turns by
/// less than half a turn between two of them.
fn wrapped(mut da: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    while da > PI {
        da -= TAU;
    }
    while da < -PI {
        da += TAU;
    }
    da
}

/// The metrics of a recorded drop whose event (the AMB failure, or a shock) starts at
/// `event_time` [s], spinning at `spin` [rad/s] (only its sign matters). Signals missing from
/// `rec` count as absent bearings.
pub(crate) fn drop_metrics(rec: &Recording, event_time: f64, spin: f64) -> DropMetrics {
    let t = &rec.time;
    let col = |n: String| rec.column(&n).unwrap_or(&[]);
    let after: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= event_time).collect();
    let tail_start = t
        .last()
        .map(|&te| te - TAIL_SHARE * (te - event_time))
        .unwrap_or(0.0);
    let tail: Vec<usize> = after
        .iter()
        .copied()
        .filter(|&i| t[i] >= tail_start)
        .collect();
    let mut m = DropMetrics::default();
    let mut in_contact = vec![false; t.len()];
    let mut rubbing = (0.0, None::<&str>);
    for b in BEARINGS {
        let f = magnitude(
            col(format!("{ROTOR}.auxBearing{b}.contactForce.x")),
            col(format!("{ROTOR}.auxBearing{b}.contactForce.y")),
        );
        for (i, &fi) in f.iter().enumerate() {
            m.peak_contact_force = m.peak_contact_force.max(fi);
            if fi > 0.0 {
                in_contact[i] = true;
            }
        }
        for &p in col(format!("{ROTOR}.auxBearing{b}.peakContactForce")) {
            m.peak_contact_force = m.peak_contact_force.max(p);
        }
        let tail_share = if tail.is_empty() || f.is_empty() {
            0.0
        } else {
            tail.iter().filter(|&&i| f[i] > 0.0).count() as f64 / tail.len() as f64
        };
        if tail_share >= rubbing.0 {
            rubbing = (tail_share, Some(b));
        }
        let d = magnitude(
            col(format!("{b}.displacement.x")),
            col(format!("{b}.displacement.y")),
        );
        for di in d {
            m.peak_bearing_displacement = m.peak_bearing_displacement.max(di);
        }
    }
    if !after.is_empty() {
        m.contact_fraction =
            after.iter().filter(|&&i| in_contact[i]).count() as f64 / after.len() as f64;
    }
    m.sustained_rub = rubbing.0 >= SUSTAINED_RUB_SHARE;
    if let Some(b) = rubbing.1 {
        m.whirl_rate = whirl_rate(rec, b, &tail, spin);
    }
    m.backward_whirl = m.sustained_rub && m.whirl_rate < BACKWARD_WHIRL_RATE;
    m
}

/// Mean rate of the rotor's angle about bearing `b` over the samples `tail`, signed with the
/// spin; 0 when there is too little to measure.
fn whirl_rate(rec: &Recording, b: &str, tail: &[usize], spin: f64) -> f64 {
    let col = |n: String| rec.column(&n).unwrap_or(&[]);
    let x = col(format!("{ROTOR}.rotor{b}.x"));
    let y = col(format!("{ROTOR}.rotor{b}.y"));
    let bx = col(format!("{b}.displacement.x"));
    let by = col(format!("{b}.displacement.y"));
    if tail.len() <= 2 || x.is_empty() {
        return 0.0;
    }
    let rel = |v: &[f64], w: &[f64], i: usize| v[i] - w.get(i).copied().unwrap_or(0.0);
    let angle = |i: usize| rel(y, by, i).atan2(rel(x, bx, i));
    let turned: f64 = tail
        .windows(2)
        .map(|w| wrapped(angle(w[1]) - angle(w[0])))
        .fold(0.0, |acc, da| acc + da);
    let t = &rec.time;
    let dt = t[tail[tail.len() - 1]] - t[tail[0]];
    if dt > 0.0 {
        let sign = if spin < 0.0 { -1.0 } else { 1.0 };
        turned / dt * sign
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A recording of the rotor at `b` orbiting the origin at `rate` [rad/s] on a circle of
    /// radius `r`, pressed with a force `f(t)`, sampled every `dt` from 0 to `end`.
    fn orbit(rate: f64, r: f64, f: impl Fn(f64) -> f64, dt: f64, end: f64) -> Recording {
        let n = (end / dt).round() as usize + 1;
        let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let names: Vec<String> = drop_signals(&[]).iter().map(ToString::to_string).collect();
        let columns = names
            .iter()
            .map(|name| {
                time.iter()
                    .map(|&t| match name.as_str() {
                        "rotor.rotorA.x" => r * (rate * t).cos(),
                        "rotor.rotorA.y" => r * (rate * t).sin(),
                        "rotor.auxBearingA.contactForce.x" => f(t),
                        _ => 0.0,
                    })
                    .collect()
            })
            .collect();
        Recording {
            names,
            time,
            columns,
        }
    }

    #[test]
    fn a_backward_whirl_is_measured_at_its_rate() {
        // -300 rad/s sampled every 10 µs turns 3 mrad per sample: no wrap ambiguity. The mean
        // of wrapped steps equals the rate up to round-off of the sum (1e-9 relative).
        let rec = orbit(-300.0, 1e-4, |_| 100.0, 1e-5, 0.1);
        let m = drop_metrics(&rec, 0.01, 500.0);
        assert!((m.whirl_rate + 300.0).abs() < 300.0 * 1e-9, "{m:?}");
        assert!(m.sustained_rub && m.backward_whirl);
        assert_eq!(m.contact_fraction, 1.0);
        assert_eq!(m.peak_contact_force, 100.0);
        // The same orbit spun the other way is a forward whirl.
        let m = drop_metrics(&rec, 0.01, -500.0);
        assert!(m.whirl_rate > 0.0 && !m.backward_whirl, "{m:?}");
    }

    /// An impact between two recorded points: the end values miss it, the rotor's in-step
    /// peak does not, and the larger of the two counts.
    #[test]
    fn the_peak_is_taken_inside_the_steps_where_the_rotor_reports_it() {
        let mut rec = orbit(0.0, 0.0, |t| if t > 0.05 { 100.0 } else { 0.0 }, 1e-5, 0.1);
        assert_eq!(drop_metrics(&rec, 0.01, 500.0).peak_contact_force, 100.0);
        let n = rec.time.len();
        let mut peak = vec![0.0; n];
        peak[n / 4] = 900.0;
        rec.names.push(peak_signals()[1].to_string());
        rec.columns.push(peak);
        assert_eq!(drop_metrics(&rec, 0.01, 500.0).peak_contact_force, 900.0);
    }

    #[test]
    fn a_bouncing_contact_is_no_sustained_rub() {
        // In contact during the first half of every millisecond: half the tail.
        let rec = orbit(
            -300.0,
            1e-4,
            |t| if (t * 1e3).fract() < 0.5 { 50.0 } else { 0.0 },
            1e-5,
            0.1,
        );
        let m = drop_metrics(&rec, 0.01, 500.0);
        assert!(!m.sustained_rub && !m.backward_whirl, "{m:?}");
        assert!((m.contact_fraction - 0.5).abs() < 0.01, "{m:?}");
    }

    #[test]
    fn nothing_recorded_is_all_zero() {
        let m = drop_metrics(&Recording::default(), 0.01, 500.0);
        assert_eq!(m, DropMetrics::default());
    }
}
