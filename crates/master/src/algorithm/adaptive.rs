//! The adaptive communication step: Gauss-Seidel steps whose length follows the change of
//! the coupled signals, rejected and retried from the saved state on an error or an event.

use indicatif::ProgressBar;

use super::fixed::run_fixed;
use super::{
    note_step, note_termination, Ladder, Options, Stats, DEFAULT_MIN_STEP_RATIO,
    LADDER_CLIMB_AFTER, PROGRESS_TICKS, TIME_RTOL,
};
use crate::error::{Error, Result};
use crate::exchange::{Coupler, Step};
use crate::sink::Sink;

/// Adaptive: time points closer than this share of the span are the same point (landing on
/// output points and on the stop time).
const SAME_TIME_RTOL: f64 = 1e-12;

/// Adaptive step control, first order: the next step is `h * SAFETY / err`, clamped to
/// [`SHRINK_MIN`, `GROW_MAX`] times `h`. 0.9 keeps the next error estimate below 1 when the
/// error grows with h; growing at most 2x and shrinking at most 5x per step keeps a single
/// outlier of the estimate from throwing the step far off.
const SAFETY: f64 = 0.9;
const SHRINK_MIN: f64 = 0.2;
const GROW_MAX: f64 = 2.0;

/// The progress bar is updated every this many accepted steps.
const PROGRESS_EVERY_ADAPTIVE: u32 = 64;

/// Counts an accepted step and redraws the bar every [`PROGRESS_EVERY_ADAPTIVE`] of them
/// (`done`: the share of the span covered).
fn show_progress(pb: &ProgressBar, since: &mut u32, done: f64, t: f64, h: f64) {
    *since += 1;
    if *since >= PROGRESS_EVERY_ADAPTIVE {
        *since = 0;
        pb.set_position((done * PROGRESS_TICKS as f64) as u64);
        pb.set_message(format!("{t:.6} h={h:.2e}"));
    }
}

pub(super) fn run_adaptive(
    coupler: &mut Coupler<'_>,
    opts: &Options,
    rollback: bool,
    variable_step: bool,
    sink: &mut dyn Sink,
    pb: &ProgressBar,
    stats: &mut Stats,
) -> Result<()> {
    if !variable_step {
        return run_fixed(coupler, opts, rollback, sink, pb, stats);
    }
    if let Some(ladder) = &opts.ladder {
        if rollback {
            return run_ladder(coupler, opts, ladder, sink, pb, stats);
        }
        stats.notes.push(
            "the ladder rejects the steps in which a contact begins, which needs every FMU's \
             state: running fixed steps of the base rung"
                .to_string(),
        );
        return run_fixed(coupler, opts, rollback, sink, pb, stats);
    }
    let (t0, t1, hmax) = (opts.start_time, opts.stop_time, opts.step);
    let hmin = opts
        .min_step
        .unwrap_or(hmax * DEFAULT_MIN_STEP_RATIO)
        .min(hmax);
    let span = t1 - t0;
    let eps = SAME_TIME_RTOL * span.max(t1.abs());
    let mut t = t0;
    let mut h = hmax;
    let mut next_out = opts.output_interval.map(|d| t0 + d);
    let mut out_count: u64 = 1;
    let mut since_pb = 0u32;
    // The values at the start of the step, for the error estimate and a rollback.
    let mut before = coupler.values.clone();
    while t < t1 - eps {
        // Land exactly on the stop time and on output points; a rest before the stop time
        // shorter than half the smallest step joins this step rather than becoming one.
        let mut target = t + h;
        if let Some(o) = next_out {
            if target > o - eps {
                target = o;
            }
        }
        if target > t1 - eps || t1 - target < hmin * 0.5 {
            target = t1;
        }
        let hh = target - t;
        before.copy_from(&coupler.values);
        if rollback {
            coupler.save()?;
        }
        let outcome = coupler.step(t, hh, !rollback)?;
        match outcome {
            Step::Terminate(ci, time) => {
                note_termination(stats, &coupler.sys.components[ci].name, time, t);
                return Ok(());
            }
            Step::Discard(ci) => {
                stats.discarded_steps += 1;
                let name = coupler.sys.components[ci].name.clone();
                if !rollback || hh <= hmin * (1.0 + TIME_RTOL) {
                    let said = coupler.sys.components[ci]
                        .instance
                        .take_last_log()
                        .map(|m| format!(" ({m})"))
                        .unwrap_or_default();
                    return Err(Error::system(format!(
                        "{name} discarded the step at t={t} (h={hh}){said}{}",
                        if rollback {
                            " at the smallest step"
                        } else {
                            " and cannot be rolled back"
                        }
                    )));
                }
                coupler.restore(&before)?;
                h = (hh / 2.0).max(hmin);
                continue;
            }
            Step::Done => {}
        }
        let (err, event) = coupler.assess(&before, opts.tolerance, opts.contact_events);
        let can_shrink = rollback && hh > hmin * (1.0 + TIME_RTOL);
        if can_shrink && (event || err > 1.0) {
            stats.rejected_steps += 1;
            coupler.restore(&before)?;
            h = if event {
                (hh / 2.0).max(hmin)
            } else {
                (hh * (SAFETY / err).max(SHRINK_MIN)).max(hmin)
            };
            continue;
        }
        if event {
            stats.events_located += 1;
        }
        coupler.accept();
        note_step(stats, hh);
        t = target;
        // Next step: grow gently after an event, otherwise follow the error (first order).
        let factor = if event {
            1.0
        } else if err > 0.0 {
            (SAFETY / err).clamp(SHRINK_MIN, GROW_MAX)
        } else {
            GROW_MAX
        };
        if target == t1 || Some(target) == next_out {
            // a step shortened to land on a point says nothing about the step size
            h = h.max(hh * factor).min(hmax).max(hmin);
        } else {
            h = (hh * factor).min(hmax).max(hmin);
        }
        match next_out {
            Some(o) if (t - o).abs() <= eps => {
                sink.row(t, coupler.recorded()?)?;
                out_count += 1;
                let d = opts.output_interval.unwrap_or(hmax);
                next_out = Some(t0 + out_count as f64 * d);
            }
            Some(_) => {
                if t >= t1 - eps {
                    sink.row(t, coupler.recorded()?)?;
                }
            }
            None => sink.row(t, coupler.recorded()?)?,
        }
        show_progress(pb, &mut since_pb, (t - t0) / span, t, hh);
    }
    stats.end_time = t;
    Ok(())
}

/// Ladder: in an active phase the step climbs a rung only after steps whose relative change
/// of the ladder signals stayed within this share of the tolerance, and falls a rung after a
/// step beyond the tolerance: a factor of 10 between the two keeps it from climbing into a
/// rung it leaves again a few steps later (each change costs the bearing's prediction for a
/// step, docs/coupling.md).
const LADDER_CLIMB_ERR: f64 = 0.1;

/// The rung of `h` on the ladder from `base`: the largest k with base × 2^k ≤ h (0 if h is
/// below the base).
fn rung_of(base: f64, h: f64) -> u32 {
    let mut k = 0;
    while k < 40 && base * (2u64 << k) as f64 <= h * (1.0 + TIME_RTOL) {
        k += 1;
    }
    k
}

/// The adaptive master on a dyadic ladder of steps ([`Ladder`]). The time is kept as a whole
/// number of base steps from the start (no sum of rounded steps), and a rung is only climbed
/// where the time is a whole number of the new rung's steps.
fn run_ladder(
    coupler: &mut Coupler<'_>,
    opts: &Options,
    ladder: &Ladder,
    sink: &mut dyn Sink,
    pb: &ProgressBar,
    stats: &mut Stats,
) -> Result<()> {
    let (t0, t1, base) = (opts.start_time, opts.stop_time, opts.step);
    let top = rung_of(base, ladder.max_step);
    let active_top = rung_of(base, ladder.active_max_step).min(top);
    let span = t1 - t0;
    let eps = SAME_TIME_RTOL * span.max(t1.abs());
    // base steps from t0 to t
    let mut n: u64 = 0;
    let mut t = t0;
    let mut k: u32 = 0;
    // calm steps (idle, or active within a tenth of the tolerance) on this rung in a row
    let mut calm_run = 0u32;
    // no climbing before this time: the end of a rejected step in which a contact began
    let mut hold_until = t0;
    let mut next_out = opts.output_interval.map(|d| t0 + d);
    let mut since_pb = 0u32;
    let mut before = coupler.values.clone();
    while t < t1 - eps {
        let units = 1u64 << k;
        let mut target = t0 + (n + units) as f64 * base;
        if target > t1 - eps || t1 - target < base * 0.5 {
            target = t1;
        }
        let hh = target - t;
        before.copy_from(&coupler.values);
        // Only a step above the base rung can be rejected (a save per step costs 15-20 % of
        // the drop, `CHECKPOINT_INTERVAL`).
        let can_reject = k > 0;
        if can_reject {
            coupler.save()?;
        }
        match coupler.step(t, hh, !can_reject)? {
            Step::Terminate(ci, time) => {
                note_termination(stats, &coupler.sys.components[ci].name, time, t);
                return Ok(());
            }
            Step::Discard(ci) => {
                stats.discarded_steps += 1;
                if k == 0 {
                    let name = coupler.sys.components[ci].name.clone();
                    let said = coupler.sys.components[ci]
                        .instance
                        .take_last_log()
                        .map(|m| format!(" ({m})"))
                        .unwrap_or_default();
                    return Err(Error::system(format!(
                        "{name} discarded the step at t={t} (h={hh}){said} on the ladder's \
                         base rung"
                    )));
                }
                coupler.restore(&before)?;
                k -= 1;
                calm_run = 0;
                continue;
            }
            Step::Done => {}
        }
        let (rose, active, err) = coupler.assess_peaks(&before, ladder.tolerance);
        // A contact began inside the step: retry on the base rung, which it then begins on
        // (and walks there on steps of one length, so that the bearing predicts for it).
        // A step too long for the active coupling's change: a rung lower.
        let reject = if rose && k > 0 {
            hold_until = hold_until.max(target);
            Some(0)
        } else if active && k > active_top {
            Some(active_top)
        } else if active && err > 1.0 && k > 0 {
            Some(k - 1)
        } else {
            None
        };
        if let Some(lower) = reject {
            stats.rejected_steps += 1;
            coupler.restore(&before)?;
            k = lower;
            calm_run = 0;
            continue;
        }
        if rose {
            stats.events_located += 1;
        }
        coupler.accept();
        note_step(stats, hh);
        t = target;
        n += units;
        // calm: idle, or active and changing within a tenth of the tolerance
        calm_run = if !active || err <= LADDER_CLIMB_ERR {
            calm_run + 1
        } else {
            0
        };
        let cap = if active { active_top } else { top };
        if k < cap
            && calm_run >= LADDER_CLIMB_AFTER
            && t >= hold_until - eps
            && n.is_multiple_of(2u64 << k)
        {
            k += 1;
            calm_run = 0;
        }
        match (next_out, opts.output_interval) {
            (Some(o), Some(d)) => {
                // a row at the first step end at or past each output point
                if t >= o - eps || t >= t1 - eps {
                    sink.row(t, coupler.recorded()?)?;
                    let past = ((t - t0) / d + TIME_RTOL).floor() as u64 + 1;
                    next_out = Some(t0 + past as f64 * d);
                }
            }
            _ => sink.row(t, coupler.recorded()?)?,
        }
        show_progress(pb, &mut since_pb, (t - t0) / span, t, hh);
    }
    stats.end_time = t;
    Ok(())
}
