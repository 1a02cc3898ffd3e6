//! The coupling algorithms: fixed-step Jacobi and Gauss-Seidel, and an adaptive communication step
//! with rollback through FMU states.
//! The exchange of values they step is [`crate::exchange`]; the fixed-step loop is
//! [`fixed`], the adaptive one [`adaptive`].

mod adaptive;
mod fixed;

use adaptive::run_adaptive;
use fixed::run_fixed;

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use crate::error::{Error, Result};
use crate::exchange::{Coupler, Order};
use crate::sink::Sink;
use crate::system::{System, VarRef};

/// A coupling algorithm of the command line (`--algorithm`): a stepping [`Order`] with a
/// [`StepControl`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// Jacobi order, fixed step.
    Jacobi,
    /// Gauss-Seidel order, fixed step.
    GaussSeidel,
    /// Gauss-Seidel order, adaptive step.
    Adaptive,
}

/// How the communication step is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StepControl {
    /// The given step throughout (a discarded step retried at halves).
    Fixed,
    /// Adapted to the change of the coupled signals (`tolerance`), with steps rejected and
    /// retried where the FMUs can restore their state.
    Adaptive,
}

impl Algorithm {
    pub const ALL: [Algorithm; 3] = [
        Algorithm::Jacobi,
        Algorithm::GaussSeidel,
        Algorithm::Adaptive,
    ];
    pub(crate) fn order(self) -> Order {
        match self {
            Algorithm::Jacobi => Order::Jacobi,
            Algorithm::GaussSeidel | Algorithm::Adaptive => Order::GaussSeidel,
        }
    }
    pub(crate) fn step_control(self) -> StepControl {
        match self {
            Algorithm::Jacobi | Algorithm::GaussSeidel => StepControl::Fixed,
            Algorithm::Adaptive => StepControl::Adaptive,
        }
    }
    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Adaptive => "adaptive",
        }
    }
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
                format!("unknown algorithm `{s}` ({})", names.join(", "))
            })
    }
}

/// How to run a system.
#[derive(Debug, Clone)]
pub struct Options {
    pub algorithm: Algorithm,
    pub start_time: f64,
    pub stop_time: f64,
    /// Fixed algorithms: the communication step. Adaptive: the initial and largest step.
    pub step: f64,
    /// Adaptive: the smallest step (default step × [`DEFAULT_MIN_STEP_RATIO`]).
    pub min_step: Option<f64>,
    /// Adaptive: relative tolerance on the change of every coupled signal over one step.
    pub tolerance: f64,
    /// Record only every this many seconds (a multiple of the step for fixed algorithms).
    pub output_interval: Option<f64>,
    /// Extra signals whose sign change the adaptive master locates (`NAME.VAR`).
    pub event_signals: Vec<VarRef>,
    /// Recorded signals (Float) recorded as their largest value over the steps since the last
    /// recorded row instead of their value at it, read at every step: a signal that is itself
    /// the peak of an FMU's last step (RotorAMB's `peakContactForce`) keeps its peak whatever
    /// the output interval.
    pub peak_signals: Vec<VarRef>,
    /// Adaptive: locate changes between zero and non-zero of coupled signals (contact state),
    /// and the rise of a peak signal from zero (a contact inside one step).
    pub contact_events: bool,
    /// Fixed algorithms with FMUs that can save their state: save every FMU every this many
    /// steps, so that a discarded step can be retried in halves (restore, replay the steps
    /// since, halve). After the first discard the states are saved at every step.
    pub checkpoint_interval: u64,
    /// Adaptive: step on a dyadic ladder ([`Ladder`]) instead of the error-controlled step.
    pub ladder: Option<Ladder>,
    pub progress: bool,
}

/// The adaptive master's dyadic ladder of steps: rungs `step × 2^k` (`step`, the base rung, is
/// [`Options::step`], the step the coupling needs where it is active), up to `max_step`.
///
/// The step changes only between rungs, so a component that prepares for its last step
/// (the bearing's interface-Jacobian prediction, for a step that repeated the one before)
/// has it again one step after each change, and each rung's preparation is the same. While
/// every ladder signal is 0 (the coupling idle: no contact) the step climbs a rung after
/// [`LADDER_CLIMB_AFTER`] steps on a rung; a step in which one rises from 0 (or an event signal changes
/// sign) is rejected and retried a rung lower, down to the base rung, so a contact begins on
/// the base rung. While one is non-zero the step stays at most `active_max_step`, climbing a
/// rung after [`LADDER_CLIMB_AFTER`] steps whose relative change of the signals is within a
/// tenth of [`Ladder::tolerance`], and falling a rung after a step beyond it.
#[derive(Debug, Clone)]
pub struct Ladder {
    /// The top rung [s] (rounded down to `step × 2^k`).
    pub max_step: f64,
    /// The top rung while a ladder signal is non-zero [s] (rounded down likewise; the base
    /// rung if smaller).
    pub active_max_step: f64,
    /// Float outputs that are 0 while the coupling is idle (RotorAMB's in-step peaks of the
    /// contact force).
    pub signals: Vec<VarRef>,
    /// The largest relative change of a non-zero ladder signal over one step in an active
    /// phase (default [`DEFAULT_LADDER_TOLERANCE`]).
    pub tolerance: f64,
}

/// Default of [`Ladder::tolerance`]: a step changing the in-step contact peak by more than 10 %
/// is followed by one a rung lower, and the step climbs only after steps that change it by at
/// most 1 %. Measured on the drop's rolling contact (docs/benchmarks.md, "The adaptive master's
/// ladder"): with 20 µs allowed in contact, the late forces as close to the 5 µs run's as the
/// fixed 10 µs run's (rms 0.27 N against 0.59 N on ~36 N).
pub const DEFAULT_LADDER_TOLERANCE: f64 = 0.1;

/// Ladder: calm steps on a rung before the step climbs to the next ([`Ladder`]). Each change
/// of the step costs the components (the bearing rebuilds its prediction rows, and predicts
/// nothing for the step after the change): on the drop's bounces, whose flights last a few ms,
/// climbing after 4 steps cost 0.24 s of CPU to 0.2 s against 0.19 s at the fixed base step;
/// after 16, 0.21 s (one run each, docs/benchmarks.md); after 64, 0.20 s, but the levitated
/// phase then takes longer to reach the top rung.
pub const LADDER_CLIMB_AFTER: u32 = 16;

/// Adaptive: the default smallest step as a share of the largest ([`Options::min_step`]).
/// Four decades of step adaptation cover a contact event resolved to 1e-4 of the step.
pub(crate) const DEFAULT_MIN_STEP_RATIO: f64 = 1e-4;

/// Adaptive: default relative tolerance on the change of a coupled signal over one step
/// ([`Options::tolerance`]): 0.1 % of the signal's running scale.
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// Relative slack in comparisons of times and step counts: far above the round-off of sums of
/// steps (1e-16 per addition, over up to 1e7 steps) and far below any step ratio that matters.
pub(super) const TIME_RTOL: f64 = 1e-9;

/// Resolution of the progress bar (positions per run).
pub(super) const PROGRESS_TICKS: u64 = 1000;

/// Default of [`Options::checkpoint_interval`]: a state save per step cost 15–20 % of a coupled
/// run; one per 64 steps is noise, and a first discard replays at most 63 steps.
pub const CHECKPOINT_INTERVAL: u64 = 64;

impl Options {
    pub fn fixed(algorithm: Algorithm, start: f64, stop: f64, step: f64) -> Self {
        Options {
            algorithm,
            start_time: start,
            stop_time: stop,
            step,
            min_step: None,
            tolerance: DEFAULT_TOLERANCE,
            output_interval: None,
            event_signals: Vec::new(),
            peak_signals: Vec::new(),
            contact_events: true,
            checkpoint_interval: CHECKPOINT_INTERVAL,
            ladder: None,
            progress: true,
        }
    }
}

/// What a run did.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Stats {
    #[serde(rename = "steps")]
    pub accepted_steps: u64,
    #[serde(rename = "rejected_steps")]
    pub rejected_steps: u64,
    #[serde(rename = "discarded_steps")]
    pub discarded_steps: u64,
    pub events_located: u64,
    pub min_step_taken: f64,
    pub max_step_taken: f64,
    pub end_time: f64,
    pub(crate) rollback_available: bool,
    /// Set when an FMU asked to terminate before the stop time.
    pub terminated: Option<String>,
    /// What the user should know about how the run went (e.g. no rollback available);
    /// the caller decides where to show it.
    pub notes: Vec<String>,
}

fn progress_bar(opts: &Options) -> ProgressBar {
    if !opts.progress || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::with_draw_target(Some(PROGRESS_TICKS), ProgressDrawTarget::stderr());
    pb.set_style(
        ProgressStyle::with_template("{bar:40} {percent:>3}% t={msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    pb
}

/// Run the system from start to stop, recording `record` into `sink`.
pub fn run(
    sys: &mut System,
    record: &[VarRef],
    opts: &Options,
    sink: &mut dyn Sink,
) -> Result<Stats> {
    let (t0, t1) = (opts.start_time, opts.stop_time);
    check_span(t0, t1, opts.step)?;
    if let Some(d) = opts.output_interval {
        check_interval(d)?;
    }
    let rollback = sys
        .components
        .iter()
        .all(|c| c.instance.fmu().can_roll_back());
    let variable_step = sys.components.iter().all(|c| {
        c.md()
            .co_simulation
            .can_handle_variable_communication_step_size
    });
    let mut coupler = Coupler::new(
        sys,
        record,
        &opts.event_signals,
        &opts.peak_signals,
        opts.ladder.as_ref().map_or(&[][..], |l| &l.signals[..]),
        opts.algorithm.order(),
    )?;
    sink.header(record)?;
    coupler.initialize(t0, t1)?;
    sink.row(t0, coupler.recorded()?)?;
    let pb = progress_bar(opts);
    let mut stats = Stats {
        rollback_available: rollback,
        min_step_taken: f64::INFINITY,
        ..Default::default()
    };
    let result = match opts.algorithm.step_control() {
        StepControl::Fixed => run_fixed(&mut coupler, opts, rollback, sink, &pb, &mut stats),
        StepControl::Adaptive => {
            if !rollback {
                stats.notes.push(format!(
                    "not every FMU can save and restore its state; the adaptive master \
                     adapts the step but cannot reject a step{}",
                    if variable_step {
                        ""
                    } else {
                        ", and some FMU needs a fixed step: running fixed steps"
                    }
                ));
            }
            run_adaptive(
                &mut coupler,
                opts,
                rollback,
                variable_step,
                sink,
                &pb,
                &mut stats,
            )
        }
    };
    pb.finish_and_clear();
    result?;
    sink.finish()?;
    for c in &mut coupler.sys.components {
        c.instance.terminate()?;
    }
    if stats.min_step_taken == f64::INFINITY {
        stats.min_step_taken = 0.0;
    }
    Ok(stats)
}

/// Relative slack of "the output interval is a whole multiple of the step": intervals are
/// given in decimal (1e-5 over 1e-6 is 10.000000000000002 in binary).
const MULTIPLE_RTOL: f64 = 1e-6;

/// What every run (Co-Simulation or Model Exchange) asks of its span and step.
pub(crate) fn check_span(t0: f64, t1: f64, h: f64) -> Result<()> {
    if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
        return Err(Error::system(format!(
            "stop time {t1} must be finite and after start time {t0}"
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::system(format!("step {h} must be positive")));
    }
    Ok(())
}

fn check_interval(d: f64) -> Result<()> {
    if !(d.is_finite() && d > 0.0) {
        return Err(Error::system(format!(
            "output interval {d} must be positive"
        )));
    }
    Ok(())
}

/// Steps per recorded row of a run on a fixed grid of step `h`: the output interval (every
/// step if none) as a whole multiple of the step.
pub(crate) fn steps_per_row(output_interval: Option<f64>, h: f64) -> Result<u64> {
    let Some(d) = output_interval else {
        return Ok(1);
    };
    check_interval(d)?;
    let m = d / h;
    if (m - m.round()).abs() > MULTIPLE_RTOL * m.max(1.0) || m.round() < 1.0 {
        return Err(Error::system(format!(
            "output interval {d} is not a whole multiple of the step {h}"
        )));
    }
    Ok(m.round() as u64)
}

/// An FMU asked to end the run at its `time`; the run ends at the last communication point `t`.
fn note_termination(stats: &mut Stats, name: &str, time: f64, t: f64) {
    stats.notes.push(format!(
        "{name} asked to terminate the simulation at t={time}"
    ));
    stats.terminated = Some(format!("{name} at t={time}"));
    stats.end_time = t;
}

fn note_step(stats: &mut Stats, h: f64) {
    stats.accepted_steps += 1;
    stats.min_step_taken = stats.min_step_taken.min(h);
    stats.max_step_taken = stats.max_step_taken.max(h);
}
