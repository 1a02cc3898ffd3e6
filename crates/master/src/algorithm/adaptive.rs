//! The adaptive communication step: Gauss-Seidel steps whose length follows the change of
//! the coupled signals, rejected and retried from the saved state on an error or an event.

use indicatif::ProgressBar;

use super::fixed::run_fixed;
use super::{note_step, Options, Stats, DEFAULT_MIN_STEP_RATIO, PROGRESS_TICKS, TIME_RTOL};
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
                let name = coupler.sys.components[ci].name.clone();
                stats.notes.push(format!(
                    "{name} asked to terminate the simulation at t={time}"
                ));
                stats.terminated = Some(format!("{name} at t={time}"));
                stats.end_time = t;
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
        since_pb += 1;
        if since_pb >= PROGRESS_EVERY_ADAPTIVE {
            since_pb = 0;
            pb.set_position(((t - t0) / span * PROGRESS_TICKS as f64) as u64);
            pb.set_message(format!("{t:.6} h={hh:.2e}"));
        }
    }
    stats.end_time = t;
    Ok(())
}
