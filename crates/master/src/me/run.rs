//! A run of a system with Model Exchange components: initialize, integrate the ME components
//! together between communication points, step the Co-Simulation components at each point,
//! record a row there.

use std::cell::RefCell;

use super::integrator::{integrate, PointEnd, Tolerances};
pub use super::integrator::{LinearAlgebra, SolverChoice};
use super::system::Plant;
use crate::algorithm::{check_span, steps_per_row, Stats};
use crate::error::{Error, Result};
use crate::sink::Sink;
use crate::system::{System, VarRef};

/// Default relative tolerance of the ME solver when neither `--tolerance` nor any ME FMU's
/// DefaultExperiment gives one: fmpy's default (`relative_tolerance` 1e-5 when the model
/// description has none), so that both integrate a model to the same accuracy by default.
pub(crate) const DEFAULT_ME_TOLERANCE: f64 = 1e-5;

/// How to run a system with Model Exchange components.
#[derive(Debug, Clone)]
pub struct MeOptions {
    pub start_time: f64,
    pub stop_time: f64,
    /// The communication step: Co-Simulation components step at it, rows are recorded at it.
    pub step: f64,
    /// Relative tolerance of the ME solver; `None`: the smallest DefaultExperiment tolerance
    /// of the ME FMUs, else [`DEFAULT_ME_TOLERANCE`].
    pub tolerance: Option<f64>,
    /// Record only every this many seconds (a whole multiple of the step).
    pub output_interval: Option<f64>,
    /// The Jacobian (assembled from the components' blocks, or differenced) and the LU.
    pub solver: SolverChoice,
}

/// The tolerance of a run: the option, else the smallest DefaultExperiment tolerance of the
/// ME components, else [`DEFAULT_ME_TOLERANCE`].
pub(crate) fn tolerance_of(sys: &System, given: Option<f64>) -> f64 {
    given.unwrap_or_else(|| {
        sys.components
            .iter()
            .filter(|c| c.instance.interface() == crate::fmu::Interface::ModelExchange)
            .filter_map(|c| c.md().default_experiment.as_ref()?.tolerance)
            .filter(|t| t.is_finite() && *t > 0.0)
            .fold(None, |m: Option<f64>, t| Some(m.map_or(t, |m| m.min(t))))
            .unwrap_or(DEFAULT_ME_TOLERANCE)
    })
}

/// Run `sys` (at least one ME component) from start to stop, recording `record` into `sink`.
pub fn run(
    sys: &mut System,
    record: &[VarRef],
    opts: &MeOptions,
    sink: &mut dyn Sink,
) -> Result<Stats> {
    let (t0, t1, h) = (opts.start_time, opts.stop_time, opts.step);
    check_span(t0, t1, h)?;
    let every = steps_per_row(opts.output_interval, h)?;
    let rtol = tolerance_of(sys, opts.tolerance);
    let mut plant = Plant::new(sys, record)?;
    sink.header(record)?;
    let (x0, nominals, first_event) = plant.initialize(t0, t1)?;
    sink.row(t0, &plant.recorded())?;
    let n_me = plant.n_me();
    let tol = Tolerances {
        rtol,
        atol: nominals.iter().map(|n| rtol * n).collect(),
    };
    let cell = RefCell::new(plant);
    let mut k: u64 = 0;
    let mut terminated: Option<String> = None;
    let mut sink_error: Option<Error> = None;
    let stop_at_points = cell.borrow().n_cs() > 0;
    let counts = integrate(
        &cell,
        t0,
        &x0,
        t1,
        h,
        &tol,
        opts.solver,
        first_event,
        stop_at_points,
        &mut |m, t, x| {
            let mut plant = m.borrow_mut();
            let (stop, changed) = plant.communication_point(t, x)?;
            k += 1;
            if k.is_multiple_of(every) || t >= t1 || stop.is_some() {
                if let Err(e) = sink.row(t, &plant.recorded()) {
                    sink_error = Some(e);
                    return Ok(PointEnd {
                        inputs_changed: false,
                        stop: true,
                    });
                }
            }
            let end = PointEnd {
                inputs_changed: changed,
                stop: stop.is_some(),
            };
            if stop.is_some() {
                terminated = stop;
            }
            Ok(end)
        },
    )?;
    if let Some(e) = sink_error {
        return Err(e);
    }
    sink.finish()?;
    let mut plant = cell.into_inner();
    for c in &mut plant.sys.components {
        c.instance.terminate()?;
    }
    let mut notes = std::mem::take(&mut plant.notes);
    let choice = counts.solver.unwrap_or_default();
    let lu = match choice.linear {
        LinearAlgebra::Dense => "dense",
        LinearAlgebra::Sparse => "sparse",
    };
    let jc = plant.jac.counts;
    let jacobian = if choice.assembled {
        format!(
            "{}; {} directional-derivative calls, {} single-component right-hand sides in its \
             differenced blocks",
            plant.jac.describe(),
            jc.directional_calls,
            jc.component_rhs
        )
    } else {
        "Jacobian by forward differences of the whole right-hand side".to_string()
    };
    notes.insert(0, format!(
        "Model Exchange: {n_me} component(s), {} states, BDF (diffsol, {lu} LU of faer) with rtol {rtol:e}: {} \
         steps, {} state, {} time and {} step events, {} right-hand-side evaluations, {} \
         Jacobians, {} factorisations, {} error-test failures; {jacobian}",
        x0.len(),
        counts.steps,
        counts.state_events,
        counts.time_events,
        counts.step_events,
        counts.rhs_calls,
        counts.jacobians,
        counts.factorisations,
        counts.error_test_failures,
    ));
    if let Some(t) = counts.terminated_at {
        terminated.get_or_insert_with(|| format!("a Model Exchange component at t={t}"));
    }
    if let Some(s) = &terminated {
        notes.push(format!("{s} asked to terminate the simulation"));
    }
    Ok(Stats {
        accepted_steps: counts.steps,
        rejected_steps: 0,
        discarded_steps: 0,
        events_located: counts.state_events + counts.time_events + counts.step_events,
        min_step_taken: counts.min_step,
        max_step_taken: counts.max_step,
        end_time: counts.end_time,
        rollback_available: false,
        terminated,
        notes,
    })
}
