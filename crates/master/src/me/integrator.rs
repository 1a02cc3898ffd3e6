//! The integration core of the Model Exchange path: a hybrid ODE (continuous states, event
//! indicators, time and step events) integrated with diffsol's BDF, with the event handling of
//! FMI 3.0 3.2.3 / FMI 2.0 3.2.3 around it.
//!
//! diffsol (variable-order, variable-step BDF with error control, CVODE-style root finding on
//! the dense output) does the stiff integration; this module decides where it stops: at a sign
//! change of an indicator (located by diffsol's root finder, the event taken at the upper end of
//! the bracket, where the indicator has changed sign), at the next time event, at a step the
//! model asks to end in an event (`CompletedIntegratorStep`), and at every communication point.
//! After each event the solver restarts from the states the event left (order one, a fresh
//! Jacobian), because the right-hand side is discontinuous there.
//!
//! The model is borrowed through a `RefCell`: diffsol's closures are `Fn`, and each call of one
//! borrows the model for the duration of that call only.

use std::cell::RefCell;

use diffsol::error::OdeSolverError;
use diffsol::{
    DiffsolError, FaerContext, FaerLU, FaerMat, FaerSparseLU, FaerSparseMat, FaerVec, LinearSolver,
    Matrix, OdeBuilder, OdeEquations, OdeSolverConfig, OdeSolverMethod, OdeSolverStopReason, Op,
    Vector,
};

use crate::error::{Error, Result};

/// What a step ended with, as the model reports it (`CompletedIntegratorStep`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct StepEnd {
    pub event: bool,
    pub terminate: bool,
}

/// What an event iteration ended with.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct EventEnd {
    pub terminate: bool,
    /// The next time event, if the model scheduled one.
    pub next_event_time: Option<f64>,
}

/// A hybrid ODE: the Model Exchange components together, or an analytic model in the tests.
pub(crate) trait Hybrid {
    fn n_states(&self) -> usize;
    fn n_indicators(&self) -> usize;
    /// dx/dt at (t, x).
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<()>;
    /// The event indicators at (t, x).
    fn indicators(&mut self, t: f64, x: &[f64], z: &mut [f64]) -> Result<()>;
    /// An accepted step ended at (t, x).
    fn completed_step(&mut self, t: f64, x: &[f64]) -> Result<StepEnd>;
    /// An event at (t, x): the event iteration; `x` holds the states it leaves.
    fn event(&mut self, t: f64, x: &mut [f64]) -> Result<EventEnd>;
    /// The pattern of the model's own Jacobian ∂ẋ/∂x (CSR: row pointers, columns), fixed for
    /// the run; `None`: the integrator differences the right-hand side.
    fn jacobian_pattern(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        None
    }
    /// Evaluate the model's Jacobian at (t, x) (with a pattern only).
    fn eval_jacobian(&mut self, _t: f64, _x: &[f64]) -> Result<()> {
        Ok(())
    }
    /// y = J v, J as last evaluated (with a pattern only).
    fn jacobian_times(&self, _v: &[f64], y: &mut [f64]) {
        y.fill(0.0);
    }
}

/// The linear algebra of the Newton iterations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinearAlgebra {
    /// faer's dense LU.
    Dense,
    /// faer's sparse LU on the Jacobian's pattern (needs the model's own Jacobian).
    Sparse,
}

/// Where the Jacobian comes from and how the Newton matrix is factorised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolverChoice {
    /// The model's own Jacobian where it has one (`Hybrid::jacobian_pattern`), else forward
    /// differences of the whole right-hand side.
    pub assembled: bool,
    pub linear: LinearAlgebra,
}

impl Default for SolverChoice {
    fn default() -> Self {
        SolverChoice {
            assembled: true,
            linear: LinearAlgebra::Sparse,
        }
    }
}

/// What the caller does at a communication point.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct PointEnd {
    /// Inputs from outside the hybrid ODE changed (Co-Simulation outputs held over the next
    /// interval): the right-hand side jumps, the solver restarts.
    pub(crate) inputs_changed: bool,
    /// Stop here.
    pub stop: bool,
}

/// What the caller does at each communication point (time, states there).
pub(crate) type AtPoint<'a, M> = dyn FnMut(&RefCell<M>, f64, &[f64]) -> Result<PointEnd> + 'a;

/// Tolerances of the integration.
#[derive(Debug, Clone)]
pub(crate) struct Tolerances {
    /// Relative tolerance of the local error control.
    pub rtol: f64,
    /// Absolute tolerance per state (rtol × the state's nominal, as fmpy and CVODE importers
    /// set it).
    pub atol: Vec<f64>,
}

/// What the integration did.
#[derive(Debug, Clone, Default)]
pub(crate) struct Counts {
    pub steps: u64,
    pub(crate) state_events: u64,
    pub(crate) time_events: u64,
    pub(crate) step_events: u64,
    pub(crate) rhs_calls: u64,
    /// Jacobian evaluations (the solver's), Newton matrix factorisations, error-test failures.
    pub(crate) jacobians: u64,
    pub(crate) factorisations: u64,
    pub(crate) error_test_failures: u64,
    /// Which Jacobian and linear algebra the run used.
    pub(crate) solver: Option<SolverChoice>,
    pub min_step: f64,
    pub max_step: f64,
    /// Set when the model asked to terminate: the time.
    pub(crate) terminated_at: Option<f64>,
    pub end_time: f64,
}

/// Relative step of the forward-difference Jacobian: the square root of the unit round-off
/// balances truncation (∝ δ) against cancellation (∝ ε/δ), the textbook optimum for one-sided
/// differences (Dennis & Schnabel, 5.4).
fn fd_step() -> f64 {
    f64::EPSILON.sqrt()
}

/// Two times within this share of the span are the same instant (landing on communication
/// points and time events with sums of steps).
const SAME_TIME_RTOL: f64 = 1e-12;

/// An event update that leaves the next time event at or before the current time has no way
/// forward; this many such updates in a row at one instant are refused as an event loop
/// (FMI 3.0 3.2.4 asks the importer to detect it).
const MAX_EVENTS_PER_INSTANT: u32 = 100;

struct Shared<'m, M> {
    model: &'m RefCell<M>,
    /// The first error of a callback: diffsol's closures cannot return one, so it is kept here,
    /// the callback answers NaN (which fails the step), and the integration reports it.
    error: RefCell<Option<Error>>,
    /// (t, x, f(t, x)) of the last base point of the Jacobian.
    base: RefCell<(f64, Vec<f64>, Vec<f64>)>,
    /// The model's own Jacobian is used (else differences).
    assembled: bool,
    nominal_scale: Vec<f64>,
    calls: std::cell::Cell<u64>,
    /// Number of states of the model; 0 integrates one dummy state with derivative 0 so that
    /// diffsol has a state vector at all.
    n: usize,
}

impl<M: Hybrid> Shared<'_, M> {
    fn fail(&self, e: Error) {
        let mut slot = self.error.borrow_mut();
        if slot.is_none() {
            *slot = Some(e);
        }
    }

    fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        if self.n == 0 {
            dx.fill(0.0);
            return;
        }
        if self.error.borrow().is_some() {
            dx.fill(f64::NAN);
            return;
        }
        self.calls.set(self.calls.get() + 1);
        if let Err(e) = self.model.borrow_mut().derivatives(t, x, dx) {
            self.fail(e);
            dx.fill(f64::NAN);
        }
    }

    /// J v: by the model's Jacobian at (t, x) (evaluated once per point), else by a forward
    /// difference.
    fn jac_mul(&self, t: f64, x: &[f64], v: &[f64], y: &mut [f64]) {
        if self.n == 0 {
            y.fill(0.0);
            return;
        }
        if !self.assembled {
            return self.fd_jac_mul(t, x, v, y);
        }
        if self.error.borrow().is_some() {
            y.fill(f64::NAN);
            return;
        }
        {
            let mut base = self.base.borrow_mut();
            if base.0 != t || base.1 != x {
                if let Err(e) = self.model.borrow_mut().eval_jacobian(t, x) {
                    self.fail(e);
                    y.fill(f64::NAN);
                    return;
                }
                *base = (t, x.to_vec(), Vec::new());
            }
        }
        self.model.borrow().jacobian_times(v, y);
        self.refuse_non_finite(t, v, y);
    }

    /// A finite v must give a finite J v: a NaN or infinite entry of the model's Jacobian (or
    /// of a difference quotient of a finite right-hand side) is the model's fault and would
    /// only be spread by the LU, then cut the step down to nothing. Refused at once, naming the
    /// row. (diffsol finds J's pattern by products with NaN in v, which are not checked.)
    fn refuse_non_finite(&self, t: f64, v: &[f64], y: &mut [f64]) {
        if !v.iter().all(|a| a.is_finite()) {
            return;
        }
        if let Some(i) = y.iter().position(|a| !a.is_finite()) {
            self.fail(Error::system(format!(
                "Model Exchange: the Jacobian of the right-hand side is not finite at t={t} \
                 (row {i} of J v is {}): the Newton matrix cannot be factorised",
                y[i]
            )));
            y.fill(f64::NAN);
        }
    }

    /// J v by a forward difference along v from a cached base point.
    fn fd_jac_mul(&self, t: f64, x: &[f64], v: &[f64], y: &mut [f64]) {
        let vmax = v.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
        if vmax == 0.0 || self.n == 0 {
            y.fill(0.0);
            return;
        }
        {
            let mut base = self.base.borrow_mut();
            if base.0 != t || base.1 != x {
                let mut f0 = vec![0.0; x.len()];
                self.rhs(t, x, &mut f0);
                *base = (t, x.to_vec(), f0);
            }
        }
        // The step along v: δ‖v‖∞ is sqrt(ε) times the larger of |x_i| and its nominal over
        // the states v moves, so that no component is perturbed below its own scale.
        let scale = x
            .iter()
            .zip(v)
            .zip(&self.nominal_scale)
            .filter(|((_, vi), _)| **vi != 0.0)
            .fold(0.0_f64, |m, ((xi, _), nom)| m.max(xi.abs().max(*nom)));
        let delta = fd_step() * scale.max(f64::MIN_POSITIVE) / vmax;
        let xp: Vec<f64> = x.iter().zip(v).map(|(xi, vi)| xi + delta * vi).collect();
        let mut f1 = vec![0.0; x.len()];
        self.rhs(t, &xp, &mut f1);
        {
            let base = self.base.borrow();
            for ((yi, a), b) in y.iter_mut().zip(&f1).zip(&base.2) {
                *yi = (a - b) / delta;
            }
        }
        if self.error.borrow().is_none() {
            self.refuse_non_finite(t, v, y);
        }
    }

    fn roots(&self, t: f64, x: &[f64], z: &mut [f64]) {
        if self.model.borrow().n_indicators() == 0 {
            // diffsol needs a root function of at least one component: a constant never
            // changes sign.
            z.fill(1.0);
            return;
        }
        if self.error.borrow().is_some() {
            z.fill(1.0);
            return;
        }
        let xs = if self.n == 0 { &[][..] } else { x };
        if let Err(e) = self.model.borrow_mut().indicators(t, xs, z) {
            self.fail(e);
            z.fill(1.0);
        }
    }

    fn take_error(&self) -> Option<Error> {
        self.error.borrow_mut().take()
    }
}

fn solver_error(t: f64, e: impl std::fmt::Display) -> Error {
    Error::system(format!("the Model Exchange solver failed at t={t}: {e}"))
}

/// The solver's own failure of a step, with what it means. diffsol treats a Newton iteration
/// that does not converge as CVODE treats a recoverable failure of its linear solver: it
/// re-evaluates the Jacobian, then cuts the step to 0.3 times and refactorises, up to its
/// limit of failures or of the smallest step.
/// A Newton matrix singular to working precision (a singular LU yields non-finite
/// corrections, which fail the iteration) ends here, as does a right-hand side that is not
/// finite. faer's sparse LU panics (diffsol `expect`s its result) only on a structurally
/// singular pattern or when out of memory; the first diffsol's Newton matrix I − c J cannot
/// have: its pattern always holds the whole diagonal.
fn step_error(t: f64, e: &DiffsolError) -> Error {
    let why = match e {
        DiffsolError::OdeSolverError(
            OdeSolverError::TooManyNonlinearSolverFailures { .. }
            | OdeSolverError::StepSizeTooSmall { .. },
        ) => {
            " (the Newton iteration failed at every step size tried: the Newton matrix \
             I - h*gamma*J is singular to working precision, or the right-hand side is not \
             finite)"
        }
        _ => "",
    };
    solver_error(t, format!("{e}{why}"))
}

/// Integrate `model` from (t0, x0) to `t_end`, calling `at_point` at every communication point
/// `t0 + k h` (the last one `t_end`), with the states there. `first_event` is the time event
/// the initialization scheduled, if any. `stop_at_points`: the solver stops (and may restart)
/// at every point, for inputs that `at_point` changes; else points between its steps are
/// interpolated.
#[allow(clippy::too_many_arguments)]
// `emit!` forgets the stop time after a restart also where the loop ends right after.
#[allow(unused_assignments)]
pub(super) fn integrate<M: Hybrid>(
    model: &RefCell<M>,
    t0: f64,
    x0: &[f64],
    t_end: f64,
    h: f64,
    tol: &Tolerances,
    choice: SolverChoice,
    first_event: Option<f64>,
    stop_at_points: bool,
    at_point: &mut AtPoint<'_, M>,
) -> Result<Counts> {
    // No states: diffsol integrates one dummy state, which no model's pattern covers.
    let has_own = model.borrow().n_states() > 0 && model.borrow().jacobian_pattern().is_some();
    // A sparse factorisation needs the pattern, which only the model's own Jacobian gives
    // (the solver finds it by probing J v with NaN, which a difference quotient does not
    // carry).
    let choice = SolverChoice {
        assembled: choice.assembled && has_own,
        linear: if choice.assembled && has_own {
            choice.linear
        } else {
            LinearAlgebra::Dense
        },
    };
    let args = Args {
        t0,
        x0,
        t_end,
        h,
        tol,
        choice,
        first_event,
        stop_at_points,
    };
    match choice.linear {
        LinearAlgebra::Dense => {
            integrate_with::<M, FaerMat<f64>, FaerLU<f64>>(model, args, at_point)
        }
        LinearAlgebra::Sparse => {
            integrate_with::<M, FaerSparseMat<f64>, FaerSparseLU<f64>>(model, args, at_point)
        }
    }
}

struct Args<'a> {
    t0: f64,
    x0: &'a [f64],
    t_end: f64,
    h: f64,
    tol: &'a Tolerances,
    choice: SolverChoice,
    first_event: Option<f64>,
    stop_at_points: bool,
}

// `emit!` forgets the stop time after a restart also where the loop ends right after.
#[allow(unused_assignments)]
fn integrate_with<M: Hybrid, Mat, LS>(
    model: &RefCell<M>,
    args: Args<'_>,
    at_point: &mut AtPoint<'_, M>,
) -> Result<Counts>
where
    Mat: Matrix<T = f64, V = FaerVec<f64>, C = FaerContext>,
    for<'b> &'b Mat: std::ops::Mul<diffsol::Scale<f64>, Output = Mat>,
    LS: LinearSolver<Mat>,
{
    let Args {
        t0,
        x0,
        t_end,
        h,
        tol,
        choice,
        first_event,
        stop_at_points,
    } = args;
    let (n_model, nz) = {
        let m = model.borrow();
        (m.n_states(), m.n_indicators())
    };
    if x0.len() != n_model || tol.atol.len() != n_model {
        return Err(Error::system(format!(
            "Model Exchange: {} initial states and {} tolerances for {n_model} states",
            x0.len(),
            tol.atol.len()
        )));
    }
    if !(tol.rtol.is_finite() && tol.rtol > 0.0) {
        return Err(Error::system(format!(
            "tolerance {} must be positive",
            tol.rtol
        )));
    }
    let n = n_model.max(1);
    let x_init: Vec<f64> = if n_model == 0 { vec![0.0] } else { x0.to_vec() };
    let atol: Vec<f64> = if n_model == 0 {
        vec![1.0]
    } else {
        tol.atol.clone()
    };
    let shared = Shared {
        model,
        error: RefCell::new(None),
        base: RefCell::new((f64::NAN, Vec::new(), Vec::new())),
        assembled: choice.assembled,
        nominal_scale: atol.iter().map(|a| a / tol.rtol).collect(),
        calls: std::cell::Cell::new(0),
        n: n_model,
    };
    let sh = &shared;
    let problem = OdeBuilder::<Mat>::new()
        .t0(t0)
        .rtol(tol.rtol)
        .atol(atol)
        .rhs_implicit(
            move |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| sh.rhs(t, x, y),
            move |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| sh.jac_mul(t, x, v, y),
        )
        .init(
            move |_p: &[f64], _t: f64, y: &mut [f64]| y.copy_from_slice(&x_init),
            n,
        )
        .root(
            move |x: &[f64], _p: &[f64], t: f64, z: &mut [f64]| sh.roots(t, x, z),
            nz.max(1),
        )
        .build()
        .map_err(|e| solver_error(t0, e))?;
    let mut solver = problem
        .bdf::<LS>()
        .map_err(|e| shared.take_error().unwrap_or_else(|| solver_error(t0, e)))?;
    // diffsol caps the steps of a solver's life (5000 by default); a run's length is the
    // caller's to choose, so no cap here.
    *solver.config_mut().as_base_mut().maximum_number_timesteps = usize::MAX;

    let span = t_end - t0;
    let eps = SAME_TIME_RTOL * span.abs().max(t_end.abs());
    let n_float = span / h;
    let n_points = if (n_float - n_float.round()).abs() <= 1e-9 * n_float.max(1.0) {
        n_float.round() as u64
    } else {
        n_float.ceil() as u64
    };
    let grid = |k: u64| {
        if k >= n_points {
            t_end
        } else {
            t0 + k as f64 * h
        }
    };
    let mut counts = Counts {
        min_step: f64::INFINITY,
        ..Default::default()
    };
    let mut next_event = first_event.filter(|&te| te > t0 + eps);
    let mut stop_set: Option<f64> = None;
    let mut t_last = t0;
    let mut events_here = 0u32;
    let state_vec = |s: &FaerVec<f64>| -> Vec<f64> {
        if n_model == 0 {
            Vec::new()
        } else {
            s.clone_as_vec()
        }
    };
    // Restart the solver at its current time from states `x`: y, dy = f(t, y).
    macro_rules! restart {
        ($x:expr) => {{
            let t = solver.state().t;
            // The model's mode or inputs changed at this (t, x): a Jacobian (or difference
            // base) kept for it is of the old right-hand side.
            *shared.base.borrow_mut() = (f64::NAN, Vec::new(), Vec::new());
            let xs: Vec<f64> = if n_model == 0 { vec![0.0] } else { $x.to_vec() };
            let mut dy = vec![0.0; n];
            shared.rhs(t, &xs, &mut dy);
            let st = solver.state_mut();
            for i in 0..n {
                st.y.set_index(i, xs[i]);
                st.dy.set_index(i, dy[i]);
            }
        }};
    }

    // Emit the communication points up to `limit` (strictly before it with `strict`): at the
    // solver's time from its state, before it from the dense output of the last step. Evaluates
    // to whether the caller asked to stop.
    let mut k: u64 = 1;
    macro_rules! emit {
        ($limit:expr, $strict:expr) => {{
            let limit: f64 = $limit;
            let mut stop = false;
            while k <= n_points {
                let tp = grid(k);
                let due = if $strict {
                    tp < limit - eps
                } else {
                    tp <= limit + eps
                };
                if !due {
                    break;
                }
                let ts = solver.state().t;
                let x = if (tp - ts).abs() <= eps {
                    state_vec(solver.state().y)
                } else {
                    let v = solver.interpolate(tp).map_err(|e| solver_error(tp, e))?;
                    state_vec(&v)
                };
                let end = at_point(model, tp, &x)?;
                counts.end_time = tp;
                k += 1;
                if end.stop {
                    stop = true;
                    break;
                }
                if end.inputs_changed {
                    restart!(&x);
                    stop_set = None;
                    if let Some(e) = shared.take_error() {
                        return Err(e);
                    }
                }
            }
            stop
        }};
    }

    while k <= n_points {
        // With inputs held from outside, the solver stops at every communication point (the
        // inputs jump there); otherwise only at time events and the end, and the points in
        // between come from its dense output, as an ODE importer's output grid does.
        let target = {
            let bound = if stop_at_points { grid(k) } else { t_end };
            match next_event {
                Some(te) if te < bound - eps => te,
                _ => bound,
            }
        };
        if stop_set != Some(target) {
            solver
                .set_stop_time(target)
                .map_err(|e| solver_error(solver.state().t, e))?;
            stop_set = Some(target);
        }
        let reason = solver.step();
        if let Some(e) = shared.take_error() {
            return Err(e);
        }
        let reason = reason.map_err(|e| step_error(solver.state().t, &e))?;
        let t_event = match reason {
            OdeSolverStopReason::InternalTimestep | OdeSolverStopReason::TstopReached => {
                let reached = matches!(reason, OdeSolverStopReason::TstopReached);
                let t = if reached { target } else { solver.state().t };
                if reached {
                    stop_set = None;
                }
                counts.steps += 1;
                let dt = t - t_last;
                if dt > 0.0 {
                    counts.min_step = counts.min_step.min(dt);
                    counts.max_step = counts.max_step.max(dt);
                }
                t_last = t;
                let x = state_vec(solver.state().y);
                let end = model.borrow_mut().completed_step(t, &x)?;
                let time_event = reached && next_event.is_some_and(|te| (te - t).abs() <= eps);
                if end.terminate {
                    counts.terminated_at = Some(t);
                    if !emit!(t, false) && counts.end_time < t {
                        at_point(model, t, &x)?;
                        counts.end_time = t;
                    }
                    break;
                }
                if time_event {
                    counts.time_events += 1;
                    Some(t)
                } else if end.event {
                    counts.step_events += 1;
                    Some(t)
                } else {
                    if emit!(t, false) {
                        break;
                    }
                    None
                }
            }
            OdeSolverStopReason::RootFound(tr, _) => {
                counts.state_events += 1;
                counts.steps += 1;
                t_last = tr;
                Some(tr)
            }
        };
        let Some(te) = t_event else { continue };
        // The points before the event see the states before it.
        if emit!(te, true) {
            break;
        }
        if solver.state().t != te {
            solver.state_mut_back(te).map_err(|e| solver_error(te, e))?;
            if let Some(e) = shared.take_error() {
                return Err(e);
            }
        }
        let mut x = state_vec(solver.state().y);
        let out = model.borrow_mut().event(te, &mut x)?;
        if out.terminate {
            counts.terminated_at = Some(te);
            at_point(model, te, &x)?;
            counts.end_time = te;
            break;
        }
        next_event = match out.next_event_time {
            Some(tn) if tn > te + eps => {
                events_here = 0;
                Some(tn)
            }
            Some(_) => {
                events_here += 1;
                if events_here > MAX_EVENTS_PER_INSTANT {
                    return Err(Error::system(format!(
                        "Model Exchange: more than {MAX_EVENTS_PER_INSTANT} time events \
                         at t={te}: the model schedules its next event at or before now"
                    )));
                }
                Some(te)
            }
            None => None,
        };
        restart!(&x);
        stop_set = None;
        if let Some(e) = shared.take_error() {
            return Err(e);
        }
        // A point at the event instant sees the states after it.
        if emit!(te, false) {
            break;
        }
    }
    counts.rhs_calls = shared.calls.get();
    let stats = solver.get_statistics();
    counts.factorisations = stats.number_of_linear_solver_setups as u64;
    counts.error_test_failures = stats.number_of_error_test_failures as u64;
    counts.jacobians = problem.eqn.rhs().statistics().number_of_matrix_evals as u64;
    counts.solver = Some(choice);
    if counts.min_step == f64::INFINITY {
        counts.min_step = 0.0;
    }
    Ok(counts)
}
