//! Fixed communication steps, Jacobi or Gauss-Seidel, with a discarded step retried in
//! halves from the last saved state.

use indicatif::ProgressBar;

use super::{
    note_step, note_termination, steps_per_row, Options, Stats, PROGRESS_TICKS, TIME_RTOL,
};
use crate::error::{Error, Result};
use crate::exchange::{Coupler, SlotValues, Step};
use crate::sink::Sink;

/// Fixed steps: how often a discarded step is halved before the run gives up. 2^-20 of the
/// communication step (1e-6 s of a 1 s step) is far below any step an FMU that accepts small
/// steps at all would need; an FMU that still discards there will discard at any step.
const MAX_HALVINGS: u32 = 20;

/// The progress bar is updated every this many steps: drawing costs microseconds, a step of
/// the coupled drop about ten.
const PROGRESS_EVERY_FIXED: u64 = 256;

/// Step over [t, t + h]; on fmi3Discard roll back and cover it in halves (when possible).
fn fixed_interval(
    coupler: &mut Coupler<'_>,
    t: f64,
    h: f64,
    rollback: bool,
    depth: u32,
    stats: &mut Stats,
) -> Result<Option<(usize, f64)>> {
    let before = if rollback {
        coupler.save()?;
        Some(coupler.values.clone())
    } else {
        None
    };
    match coupler.step(t, h, !rollback)? {
        Step::Done => {
            note_step(stats, h);
            Ok(None)
        }
        Step::Terminate(ci, time) => Ok(Some((ci, time))),
        Step::Discard(ci) => {
            stats.discarded_steps += 1;
            let name = coupler.sys.components[ci].name.clone();
            let said = coupler.sys.components[ci]
                .instance
                .take_last_log()
                .map(|m| format!(" ({m})"))
                .unwrap_or_default();
            let Some(before) = before else {
                return Err(Error::system(format!(
                    "{name} discarded the step at t={t} (h={h}){said} and cannot be rolled back \
                     (canGetAndSetFMUState=false): try a smaller --step"
                )));
            };
            if depth >= MAX_HALVINGS {
                return Err(Error::system(format!(
                    "{name} keeps discarding the step at t={t} even at h={h}{said}"
                )));
            }
            coupler.restore(&before)?;
            let half = h / 2.0;
            if let Some(x) = fixed_interval(coupler, t, half, rollback, depth + 1, stats)? {
                return Ok(Some(x));
            }
            fixed_interval(coupler, t + half, h - half, rollback, depth + 1, stats)
        }
    }
}

pub(super) fn run_fixed(
    coupler: &mut Coupler<'_>,
    opts: &Options,
    rollback: bool,
    sink: &mut dyn Sink,
    pb: &ProgressBar,
    stats: &mut Stats,
) -> Result<()> {
    let (t0, t1, h) = (opts.start_time, opts.stop_time, opts.step);
    let span = t1 - t0;
    let n_float = span / h;
    let mut n_steps = n_float.round() as u64;
    if (n_float - n_float.round()).abs() > TIME_RTOL * n_float.max(1.0) {
        n_steps = n_float.ceil() as u64;
    }
    let every = steps_per_row(opts.output_interval, h)?;
    let grid = |n: u64| if n == n_steps { t1 } else { t0 + n as f64 * h };
    let k_cp = opts.checkpoint_interval.max(1);
    // Before the first discard the states are saved every k_cp steps (at step `cp`, with the
    // master's values then); from it on, at every step.
    let mut every_step = k_cp == 1;
    let mut cp: Option<(u64, SlotValues)> = None;
    let mut t = t0;
    for n in 1..=n_steps {
        let next = grid(n);
        let hh = next - t;
        let outcome = if rollback && !every_step {
            if (n - 1) % k_cp == 0 {
                coupler.save()?;
                cp = Some((n - 1, coupler.values.clone()));
            }
            match coupler.step(t, hh, false)? {
                Step::Done => {
                    note_step(stats, hh);
                    None
                }
                Step::Terminate(ci, time) => Some((ci, time)),
                Step::Discard(_) => {
                    // Back to the checkpoint, replay the steps since (deterministic: same
                    // states, same inputs), then retry this one with a save per step.
                    let (c, values) = cp.take().expect("a checkpoint precedes every step");
                    coupler.restore(&values)?;
                    for k in c + 1..n {
                        let (ta, tb) = (grid(k - 1), grid(k));
                        if !matches!(coupler.step(ta, tb - ta, false)?, Step::Done) {
                            return Err(Error::system(format!(
                                "replaying the step at t={ta} from the checkpoint at t={} did not \
                                 repeat its first result: an FMU is not deterministic under \
                                 fmi3SetFMUState; try --checkpoint-interval 1",
                                grid(c)
                            )));
                        }
                    }
                    every_step = true;
                    fixed_interval(coupler, t, hh, true, 0, stats)?
                }
            }
        } else {
            fixed_interval(coupler, t, hh, rollback, 0, stats)?
        };
        if let Some((ci, time)) = outcome {
            note_termination(stats, &coupler.sys.components[ci].name, time, t);
            return Ok(());
        }
        t = next;
        if n % every == 0 || n == n_steps {
            sink.row(t, coupler.recorded()?)?;
        }
        if n % PROGRESS_EVERY_FIXED == 0 {
            pb.set_position(((t - t0) / span * PROGRESS_TICKS as f64) as u64);
            pb.set_message(format!("{t:.6}"));
        }
    }
    stats.end_time = t;
    Ok(())
}
