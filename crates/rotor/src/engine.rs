//! The stepping engine: the rotor's own time integration, what Co-Simulation runs (Model
//! Exchange integrates the same state as an ODE in the importer's solver, [`crate::ode`]).
//!
//! Integration scheme (see `docs/rotor.md` for the accuracy discussion):
//! * The linear part (modal rotor + AMB PID + roll-off) is integrated **exactly** over every
//!   substep for piecewise-linear (first-order-hold) forces: `s1 = Φ s0 + Γ0 u0 + Γ1 (u1 - u0)`.
//! * The contact forces at A and B are the only stiff non-linearity. They enter as the FOH end
//!   value `F1`, found **implicitly** by Newton iteration on the 4 unknowns
//!   `F1 = F_c(d_pred + S_x F1, v_pred + S_v F1)` (trapezoidal-like, 2nd order).
//! * AMB saturation and the change of the gyroscopic term when the spin slows down are explicit
//!   (zero-order hold over a substep); both are weak compared with the substep length.
//! * A communication step h is cut into `n = ⌈h / solver.maxStep⌉` equal base substeps; each is
//!   refined dyadically (down to 1/32): to locate a contact onset (the free prediction ends, or
//!   passes at mid-step, beyond the clearance), to put events (AMB failure, shock start/end) on
//!   a fine tick, and to keep substeps in contact at most `solver.contactStep`.
//! * The auxiliary-bearing inputs are linearly extrapolated over the step with their own
//!   velocity: `x_b(τ) = x_b(t) + v_b(t) (τ - t)`, `v_b` held.

use crate::analysis::closed_loop_abscissa;
use crate::contact::ContactEval;
use crate::kernel::mat_vec;
use crate::model::{saturate, Ladder, Level, Model, FORCING_CHANNELS, LADDER_LEVELS};
use crate::quiet::{Loads, QuietModel, QuietRungs};
use crate::{RotorError, RotorParams};
use aab_stepping::{canonical_step, snap_count, WorkBound, COUNT_TOL};
use nalgebra::{DMatrix, DVector, Matrix4, Vector4};
use num_complex::Complex64;
use std::sync::Arc;

/// Which discretisation a substep uses: a ladder rung, or the series for a micro step (AMBs on?).
#[derive(Clone, Copy, Debug)]
enum Lv {
    Ladder(usize, usize),
    Micro(bool),
}

/// Terms of the exponential series of a micro step.
const MICRO_TERMS: usize = 12;
/// 1/k! for k = 0..=MICRO_TERMS + 2.
const INV_FACT: [f64; MICRO_TERMS + 3] = {
    let mut a = [1.0; MICRO_TERMS + 3];
    let mut k = 1;
    while k < MICRO_TERMS + 3 {
        a[k] = a[k - 1] / k as f64;
        k += 1;
    }
    a
};

/// Longest stretch of a communication step covered at once [s]: a longer step is cut into
/// equal chunks of at most this, each covered like a step of its own (its base substeps are
/// then at most `solver.maxStep` as always, and the count per chunk stays small).
pub const CHUNK_MAX: f64 = 1.0;
/// Fraction of the finest ladder rung below which a one-off step's remainder is round-off of
/// its decomposition and dropped; a whole step this short is advanced by the series and not
/// recorded as the master's typical step.
const MICRO_MIN: f64 = 1e-9;
/// Newton iterations per start of the contact solve. Two suffice in practice (docs/rotor.md,
/// §5); the rest is room for a line search crawling from a poor start before the restart
/// from F = 0.
const NEWTON_MAX_ITER: usize = 60;
/// Converged when the residual |r| [N] is at most this times 1 + |F|: 1e-9 of the contact
/// force, far below the contact substep's own error (7e-5 of the rebound velocity at the
/// default substep, docs/rotor.md §5 accuracy table).
const NEWTON_TOL: f64 = 1e-9;
/// Halvings of the Newton step tried by the line search (it stops earlier, at
/// [`LINE_SEARCH_MIN`], after 20).
const LINE_SEARCH_HALVINGS: usize = 30;
/// Smallest line-search factor: a step this short is taken even without a decrease of the
/// residual, so that the iteration moves on instead of stalling at a kink of the Hertz law.
const LINE_SEARCH_MIN: f64 = 1e-6;
/// A Newton step below this times 1 + |F| has stalled: nothing more is gained.
const NEWTON_STALL: f64 = 1e-12;
/// Residual accepted from a stalled iteration, relative to 1 + |F|: 1e-6 of the force is
/// still 70× below the contact substep's error.
const NEWTON_ACCEPT: f64 = 1e-6;
/// Spin angle [rad] beyond which it is wrapped into [0, 2π): ulp(1e6) = 1.2e-10 rad keeps the
/// unbalance phase exact to far below the FOH error of the unbalance force.
const SPIN_ANGLE_WRAP: f64 = 1e6;
/// Contact substep bound [s] against a bearing that predicts nothing (extrapolated with its
/// velocity, rigid within the step): 1 µs holds the drop's peak to 0.6 % (docs/benchmarks.md).
pub const CONTACT_STEP_RIGID: f64 = 1.0e-6;
/// Longest contact substep [s]: the upper bound of `solver.contactStep`, and of the automatic
/// one of the interface-Jacobian coupling (beyond it the Newton start by extrapolation and the
/// FOH error of the Hertz force grow with the square of the substep; docs/rotor.md §5).
pub const CONTACT_STEP_MAX: f64 = 1.0e-5;
/// Discretisation ladders kept per instance (oldest evicted; a ladder costs ~1 ms to build).
const MAX_LADDERS: usize = 4;
/// Quiet-substep rungs kept per instance (one per base substep; ~2 ms to build).
const MAX_QUIET_RUNGS: usize = 2;

/// State of one auxiliary bearing as delivered by the bearing FMU (housing frame).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AuxBearingState {
    /// Bearing displacement [x, y] [m].
    pub displacement: [f64; 2],
    /// Bearing velocity [x, y] [m/s].
    pub velocity: [f64; 2],
    /// The bearing's prediction of its motion over the next step (zero: none).
    pub prediction: StepPrediction,
}

/// A bearing's prediction of the next communication step (its `stepPrediction.*` outputs):
/// where it ends with no contact force, and how far a contact force held over the step moves
/// it. Used only when the horizon is the rotor's step; the rotor then solves its contact with
/// the bearing's compliance in series with its own (an interface-Jacobian coupling), instead
/// of the bearing extrapolated with its velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepPrediction {
    /// Step the prediction is for [s] (0: none).
    pub horizon: f64,
    /// Displacement at the end of the step with no contact force [x, y] [m].
    pub displacement: [f64; 2],
    /// Velocity at the end of the step with no contact force [x, y] [m/s].
    pub velocity: [f64; 2],
    /// Displacement at the end of the step per unit force on the bearing held over it [m/N].
    pub compliance: [f64; 2],
    /// Velocity at the end of the step per unit force on the bearing held over it [m/(N s)].
    pub velocity_compliance: [f64; 2],
}

impl AuxBearingState {
    /// Whether every value is finite.
    fn is_finite(&self) -> bool {
        let p = &self.prediction;
        let v = [
            self.displacement[0],
            self.displacement[1],
            self.velocity[0],
            self.velocity[1],
            p.horizon,
            p.displacement[0],
            p.displacement[1],
            p.velocity[0],
            p.velocity[1],
            p.compliance[0],
            p.compliance[1],
            p.velocity_compliance[0],
            p.velocity_compliance[1],
        ];
        v.iter().all(|x| x.is_finite())
    }
}

impl StepPrediction {
    /// Whether this prediction is for the step `h`. The bearing's horizon is the master's step
    /// as the bearing saw it; both come from the same time grid, so they agree to its
    /// round-off.
    pub fn is_for(&self, h: f64) -> bool {
        self.horizon > 0.0 && (self.horizon - h).abs() <= COUNT_TOL * h
    }
}

impl Dynamic {
    /// Magnitude of the contact force at A, B [N].
    pub(crate) fn force_magnitudes(&self) -> [f64; 2] {
        [self.fc[0].hypot(self.fc[1]), self.fc[2].hypot(self.fc[3])]
    }
}

/// A bearing's motion at one instant of a step, as the contact solve sees it.
#[derive(Clone, Copy, Debug, Default)]
struct BearingAt {
    /// Displacement and velocity with no contact force [x, y, vx, vy].
    free: [f64; 4],
    /// Displacement per unit force on the bearing held since the step's start [x, y] [m/N].
    cd: [f64; 2],
    /// Velocity likewise [x, y] [m/(N s)].
    cv: [f64; 2],
}

/// Inputs of one communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RotorInput {
    /// Auxiliary bearings: index 0 = A, 1 = B.
    pub aux: [AuxBearingState; 2],
}

/// Outputs at the current time (end of the last step). Index 0 = A, 1 = B; vectors are [x, y].
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RotorOutput {
    /// Force the rotor exerts ON auxiliary bearing A/B [N] (zero out of contact).
    pub contact_force: [[f64; 2]; 2],
    /// Rotor displacement at the node of auxiliary bearing A/B [m].
    pub rotor_displacement: [[f64; 2]; 2],
    /// Rotor velocity at the node of auxiliary bearing A/B [m/s].
    pub rotor_velocity: [[f64; 2]; 2],
    /// Force of AMB A/B on the rotor [N] (saturated control force plus negative-stiffness
    /// force; zero after the failure time).
    pub amb_force: [[f64; 2]; 2],
    /// Rotor displacement at AMB A/B [m].
    pub amb_displacement: [[f64; 2]; 2],
    /// Sensed rotor displacement at the sensors of AMB A/B [m].
    pub sensor_displacement: [[f64; 2]; 2],
    /// Rotor displacement at mid-span [m].
    pub midspan_displacement: [f64; 2],
    /// Spin speed Ω [rad/s].
    pub spin_speed: f64,
    /// Spin angle [rad] (unbalance phase).
    pub spin_angle: f64,
    /// Penetration δ = |x_r - x_b| - c at A/B, clamped at zero out of contact [m].
    pub penetration: [f64; 2],
    /// Radial excursion |x_r - x_b| of the rotor relative to bearing A/B [m].
    pub eccentricity: [f64; 2],
    /// Normal contact force magnitude f_c at A/B [N], eq. (3)-(4).
    pub normal_force: [f64; 2],
    /// Largest normal contact force at A/B over the internal substeps of the last step [N]
    /// (impacts are much shorter than a large communication step).
    pub peak_normal_force: [f64; 2],
    /// Largest magnitude of the contact force (normal and friction) on auxiliary bearing A/B
    /// within the last communication step [N]. Between substep ends the force is linear in
    /// time (first-order hold) and its magnitude convex, so the largest at a substep end is the
    /// largest within the step: a peak that does not depend on the master's output interval.
    pub peak_contact_force: [f64; 2],
    /// Force the rotor exerts ON auxiliary bearing A/B, mean over the last communication step
    /// (its impulse divided by the step) [N]: held over the next step by a bearing, it passes the
    /// impulse the rotor delivered, where the end value [`RotorOutput::contact_force`] held
    /// over the step shifts the impulse by half a step.
    pub mean_contact_force: [[f64; 2]; 2],
    /// Friction force on the rotor along t = ẑ × n at A/B [N] (signed).
    pub friction_force: [f64; 2],
    /// Friction drag torque on the spin at A/B [N m].
    pub drag_torque: [f64; 2],
    /// Whether the AMBs are acting.
    pub amb_active: bool,
}

/// Dynamic state (what is serialized besides the parameters).
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct Dynamic {
    /// Linear state (modal coordinates, velocities, integrators, filtered forces).
    pub(crate) s: Vec<f64>,
    /// Spin speed [rad/s].
    pub(crate) omega: f64,
    /// Spin angle [rad].
    pub(crate) phi: f64,
    /// Contact force on the rotor [A x, A y, B x, B y] [N].
    pub(crate) fc: [f64; 4],
    /// Contact force one substep earlier (Newton start by extrapolation) [N].
    pub(crate) fc_prev: [f64; 4],
    /// Length of the last substep [s].
    pub(crate) dt_prev: f64,
    /// Base substep (canonical) of the last communication step [s] (0: none yet).
    pub(crate) last_dt0: f64,
    /// Friction drag torque at A, B [N m].
    pub(crate) torque: [f64; 2],
    /// Normal force at A, B [N].
    pub(crate) normal: [f64; 2],
    /// Signed penetration at A, B [m].
    pub(crate) delta: [f64; 2],
    /// Tangential friction force at A, B [N].
    pub(crate) tangential: [f64; 2],
    /// AMBs acting.
    pub(crate) amb_on: bool,
    /// Peak normal force at A, B during the last step [N].
    pub(crate) peak: [f64; 2],
    /// Peak magnitude of the contact force at A, B during the last step [N].
    pub(crate) peak_force: [f64; 2],
    /// Contact force on the rotor [A x, A y, B x, B y], mean over the last step [N] (during a
    /// step: the impulse so far [N s]).
    pub(crate) mean_fc: [f64; 4],
    /// Time of the state [s].
    pub(crate) time: f64,
}

impl Clone for Dynamic {
    fn clone(&self) -> Self {
        Dynamic {
            s: self.s.clone(),
            ..*self
        }
    }

    /// Keeps the allocation of `s`; every other field is a plain value.
    fn clone_from(&mut self, src: &Self) {
        let mut s = std::mem::take(&mut self.s);
        s.clone_from(&src.s);
        *self = Dynamic { s, ..*src };
    }
}

/// Serialized form: parameters plus dynamic state; the model is rebuilt deterministically.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct Snapshot {
    params: RotorParams,
    state: Dynamic,
}

/// Preallocated work vectors (not serialized).
#[derive(Clone, Debug, Default)]
struct Scratch {
    s: DVector<f64>,
    pred: DVector<f64>,
    u0: DVector<f64>,
    u1: DVector<f64>,
    tmp: DVector<f64>,
    h1: DVector<f64>,
    h2: DVector<f64>,
    /// The communication step being taken [s] (the horizon a bearing prediction must have).
    h: f64,
    /// The contact substep bound of the step being taken [s] ([`RotorAmb::contact_step`]).
    contact_step: f64,
    /// The last substeps given to `canonical_step` and its answers (a pure function of the
    /// bits, a logarithm and a power each: a step asks it a few times for the same two).
    canon: [(u64, f64); 2],
    /// The bearings at the end of the substep last predicted, and that end's time (bits):
    /// the contact solve that completes the substep reads them again.
    bearing_end: (u64, [BearingAt; 2]),
    /// The substep count ([`StepStats::substeps`]) at which the step being taken ends at its
    /// next base substep boundary (its work bound).
    stop_at: u64,
    /// A quiet substep's scaled homogeneous state and work vector (length n).
    quiet_y: Vec<f64>,
    quiet_work: Vec<f64>,
}

impl Scratch {
    /// `canonical_step(dt)`, remembered for the last two arguments.
    fn canonical(&mut self, dt: f64) -> f64 {
        let key = dt.to_bits();
        if let Some(&(_, c)) = self.canon.iter().find(|(k, _)| *k == key) {
            return c;
        }
        let c = canonical_step(dt);
        self.canon = [(key, c), self.canon[0]];
        c
    }
}

/// Work counters since construction (not part of the serialized state).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Internal substeps taken.
    pub substeps: u64,
    /// Substeps with the implicit contact solve.
    pub contact_substeps: u64,
    /// Newton iterations of the contact solve.
    pub newton_iterations: u64,
    /// Substeps rejected by the dyadic refinement (onset location, events).
    pub rejected: u64,
    /// Discretisation ladders built (one matrix exponential and 5 doublings each).
    pub ladders_built: u64,
    /// Quiet substeps: long exact substeps out of contact (each also counts in `substeps`).
    pub quiet_substeps: u64,
}

/// The rotor on two AMBs with contact at auxiliary bearings A and B.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "Snapshot", into = "Snapshot")]
pub struct RotorAmb {
    pub(crate) params: RotorParams,
    /// Immutable after `new`; shared so that a clone (the FMI layer keeps one per step and
    /// per FMU state) copies only the dynamic state.
    pub(crate) model: Arc<Model>,
    pub(crate) state: Dynamic,
    /// Discretisation ladders (immutable once built), shared between clones likewise.
    ladders: Vec<Arc<Ladder>>,
    /// The closed loop of `model` was checked stable (a property of the model alone).
    loop_checked: bool,
    /// The linear state `new` starts from (the model's, at these gravity and unbalance).
    initial: Arc<Vec<f64>>,
    scratch: Scratch,
    /// Work space of a micro step's contact sensitivities (only g1c, sx, sv used).
    micro: Level,
    stats: StepStats,
    /// Whether quiet substeps are taken where their bound allows ([`RotorAmb::set_quiet_steps`]).
    quiet_steps: bool,
    /// The model's quiet-substep data, once tried (inner `None`: the model has none).
    quiet: Option<Arc<Option<QuietModel>>>,
    /// Quiet-substep rungs per base substep (a cache like the ladders).
    quiet_rungs: Vec<Arc<QuietRungs>>,
}

impl Clone for RotorAmb {
    fn clone(&self) -> Self {
        RotorAmb {
            params: self.params.clone(),
            model: Arc::clone(&self.model),
            state: self.state.clone(),
            ladders: self.ladders.clone(),
            loop_checked: self.loop_checked,
            initial: Arc::clone(&self.initial),
            scratch: self.scratch.clone(),
            micro: self.micro.clone(),
            stats: self.stats,
            quiet_steps: self.quiet_steps,
            quiet: self.quiet.clone(),
            quiet_rungs: self.quiet_rungs.clone(),
        }
    }

    /// Reuses this rotor's buffers: the FMI layer copies the model into a saved FMU state at
    /// every step of a master that can roll back. The scratch vectors and the micro-step work
    /// space are recomputed before every use, so they are kept (sized alike), not copied.
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        // The ladders are a cache (deterministic in the model and the step size, never in the
        // state): with the same model, this instance keeps its own, so that restoring a state
        // taken before a rejected step keeps the ladder that step built (an adaptive master at
        // its smallest step would otherwise rebuild one, ~1 ms, at every step).
        if Arc::ptr_eq(&self.model, &src.model) {
            self.loop_checked |= src.loop_checked;
            if self.quiet.is_none() {
                self.quiet.clone_from(&src.quiet);
            }
        } else {
            self.model = Arc::clone(&src.model);
            self.ladders.clone_from(&src.ladders);
            self.loop_checked = src.loop_checked;
            self.quiet.clone_from(&src.quiet);
            self.quiet_rungs.clone_from(&src.quiet_rungs);
        }
        self.quiet_steps = src.quiet_steps;
        if !Arc::ptr_eq(&self.initial, &src.initial) {
            self.initial = Arc::clone(&src.initial);
        }
        self.state.clone_from(&src.state);
        if self.scratch.s.len() != src.scratch.s.len()
            || self.micro.g1c.shape() != src.micro.g1c.shape()
        {
            self.scratch = src.scratch.clone();
            self.micro = src.micro.clone();
        }
        self.stats = src.stats;
    }
}

impl From<RotorAmb> for Snapshot {
    fn from(r: RotorAmb) -> Snapshot {
        Snapshot {
            params: r.params,
            state: r.state,
        }
    }
}

impl TryFrom<Snapshot> for RotorAmb {
    type Error = RotorError;
    fn try_from(snap: Snapshot) -> Result<RotorAmb, RotorError> {
        let mut r = RotorAmb::new(&snap.params)?;
        r.state = snap.state;
        r.validate_state()?;
        Ok(r)
    }
}

impl RotorAmb {
    /// Build the model and put it at its initial state: levitated at the static equilibrium
    /// under gravity with the AMBs acting (sensors centred, integrators holding the weight), on
    /// the steady unbalance orbit, spinning at `speed`, spin angle 0.
    pub fn new(params: &RotorParams) -> Result<Self, RotorError> {
        Self::build(params, None, false)
    }

    /// `RotorAmb::new(&RotorParams::default())`, the same to the bit, without solving for the
    /// closed loop's eigenvalues: the default loop is stable (`new` accepts it; the test
    /// `the_default_loop_is_stable` keeps it so). What an FMU instantiates before any
    /// parameter is set; an engine built from it by [`RotorAmb::with_params`] keeps the model
    /// and skips the check only where the model is the default's.
    pub fn with_default_params() -> Result<Self, RotorError> {
        Self::build(&RotorParams::default(), None, true)
    }

    /// `RotorAmb::new(params)`, the same to the bit, reusing this engine's model, its
    /// discretisation ladders and its closed-loop check where `params` differ from this
    /// engine's only in parameters the model does not read ([`Model::same_model`]: loads,
    /// events, limits, substeps), and its initial state where the gravity and the unbalance
    /// are the same too. An FMU whose parameters are set one batch at a time (the
    /// failure time, say) then builds the model once.
    pub fn with_params(&self, params: &RotorParams) -> Result<Self, RotorError> {
        if Model::same_model(&self.params, params) {
            Self::build(params, Some(self), false)
        } else {
            Self::build(params, None, false)
        }
    }

    /// [`RotorAmb::new`], with the model (and what depends on it alone) of `reuse` if given;
    /// `default_loop`: the parameters are the defaults, whose loop is known stable.
    fn build(
        params: &RotorParams,
        reuse: Option<&RotorAmb>,
        default_loop: bool,
    ) -> Result<Self, RotorError> {
        params.validate()?;
        let model = match reuse {
            Some(r) => Arc::clone(&r.model),
            None => Arc::new(Model::new(params)?),
        };
        let n = model.n;
        let amb_on = params.amb_failure_time > 0.0;
        // The loop must be stable while the AMBs act (not checked if they never do; a model
        // that passed is not checked again).
        let loop_checked = default_loop || reuse.is_some_and(|r| r.loop_checked);
        if amb_on && !loop_checked {
            let ab = closed_loop_abscissa(&model);
            if ab.is_nan() || ab > 1e-3 {
                return Err(RotorError::Model {
                    reason: format!(
                        "closed loop rotor/AMB is unstable (largest real part of the eigenvalues {ab:.3e} 1/s)"
                    ),
                });
            }
        }
        // The initial state reads the model, the gravity and the unbalance alone.
        let initial = match reuse {
            Some(r)
                if r.params.gravity.to_bits() == params.gravity.to_bits()
                    && r.params.unbalance.to_bits() == params.unbalance.to_bits() =>
            {
                Arc::clone(&r.initial)
            }
            _ => Arc::new(initial_state(&model, params)?.as_slice().to_vec()),
        };
        let scratch = Scratch {
            s: DVector::zeros(n),
            pred: DVector::zeros(n),
            u0: DVector::zeros(model.nq()),
            u1: DVector::zeros(model.nq()),
            tmp: DVector::zeros(model.nq()),
            h1: DVector::zeros(n),
            h2: DVector::zeros(n),
            h: 0.0,
            contact_step: CONTACT_STEP_RIGID,
            // The bits of a NaN, which no substep has.
            canon: [(f64::NAN.to_bits(), f64::NAN); 2],
            bearing_end: (f64::NAN.to_bits(), [BearingAt::default(); 2]),
            stop_at: u64::MAX,
            quiet_y: vec![0.0; n],
            quiet_work: vec![0.0; n],
        };
        let mut r = RotorAmb {
            params: params.clone(),
            model,
            state: Dynamic {
                s: initial.to_vec(),
                omega: params.speed,
                phi: 0.0,
                fc: [0.0; 4],
                fc_prev: [0.0; 4],
                dt_prev: 0.0,
                last_dt0: 0.0,
                torque: [0.0; 2],
                normal: [0.0; 2],
                delta: [0.0; 2],
                tangential: [0.0; 2],
                amb_on,
                peak: [0.0; 2],
                peak_force: [0.0; 2],
                mean_fc: [0.0; 4],
                time: 0.0,
            },
            ladders: reuse.map_or_else(Vec::new, |r| r.ladders.clone()),
            initial,
            loop_checked: amb_on || loop_checked,
            scratch,
            micro: Level {
                dt: 0.0,
                phi: DMatrix::zeros(0, 0),
                g1c: DMatrix::zeros(n, 4),
                g0f: DMatrix::zeros(0, 0),
                g1f: DMatrix::zeros(0, 0),
                g0s: DMatrix::zeros(0, 0),
                g0g: DMatrix::zeros(0, 0),
                sx: Matrix4::zeros(),
                sv: Matrix4::zeros(),
                active: n,
            },
            stats: StepStats::default(),
            quiet_steps: true,
            quiet: reuse.and_then(|r| r.quiet.clone()),
            quiet_rungs: reuse.map_or_else(Vec::new, |r| r.quiet_rungs.clone()),
        };
        // The eccentricity before the first step: the rotor's offset from a bearing at its
        // centre (the bearing's displacement is an input, set after construction), as the
        // contact solve measures it at every substep end.
        let o = r.output();
        for b in 0..2 {
            let d = o.rotor_displacement[b];
            r.state.delta[b] = d[0].hypot(d[1]) - r.model.law.clearance;
        }
        Ok(r)
    }

    /// Check every field that a corrupted serialised state could get wrong: the parameters,
    /// the state length the model implies, finite values, and the signs a run keeps (normal
    /// and peak forces, substep lengths). Deserialisation calls it; the FMU calls it after
    /// restoring a serialised FMU state.
    pub fn validate_state(&self) -> Result<(), RotorError> {
        self.params.validate()?;
        let bad = |what: String| Err(RotorError::InvalidState(what));
        let st = &self.state;
        if st.s.len() != self.model.n {
            return bad(format!(
                "linear state has {} entries, the model {}",
                st.s.len(),
                self.model.n
            ));
        }
        if let Some(i) = st.s.iter().position(|v| !v.is_finite()) {
            return bad(format!("linear state [{i}] = {} is not finite", st.s[i]));
        }
        let finite: [(&str, &[f64]); 9] = [
            ("spin speed", &[st.omega]),
            ("spin angle", &[st.phi]),
            ("contact force", &st.fc),
            ("previous contact force", &st.fc_prev),
            ("mean contact force", &st.mean_fc),
            ("drag torque", &st.torque),
            ("penetration", &st.delta),
            ("friction force", &st.tangential),
            ("time", &[st.time]),
        ];
        for (what, v) in finite {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return bad(format!("{what} {x} is not finite"));
            }
        }
        let non_negative: [(&str, &[f64]); 5] = [
            ("normal force", &st.normal),
            ("peak normal force", &st.peak),
            ("peak contact force", &st.peak_force),
            ("last substep", &[st.dt_prev]),
            ("last base substep", &[st.last_dt0]),
        ];
        for (what, v) in non_negative {
            if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
                return bad(format!("{what} {x} is not finite and non-negative"));
            }
        }
        Ok(())
    }

    /// Work counters (substeps, contact solves, Newton iterations) since construction.
    pub fn stats(&self) -> StepStats {
        self.stats
    }

    /// The parameters.
    pub fn params(&self) -> &RotorParams {
        &self.params
    }

    /// The linear model (for analysis and tests).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Time of the current state [s] (end of the last step; 0 after `new`).
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Raw linear state (modal coordinates etc., see [`crate::model`]).
    pub fn linear_state(&self) -> &[f64] {
        &self.state.s
    }

    /// Mechanical energy [J]: modal kinetic + strain energy, the AMB negative-stiffness energy
    /// is NOT included (use with the AMBs off), gravity/shock potential of the rotor for the
    /// body acceleration at time `t`, elastic energy of the two contacts (eq. (3) integrated)
    /// for fixed bearings at `aux`, and spin kinetic energy.
    pub fn mechanical_energy(&self, aux: &RotorInput, t: f64) -> f64 {
        let m = &self.model;
        let s = &self.state.s;
        let nq = m.nq();
        let nm = m.nm;
        let mut e = 0.0;
        for pl in 0..2 {
            for i in 0..nm {
                let q = s[pl * nm + i];
                let v = s[nq + pl * nm + i];
                e += 0.5 * v * v + 0.5 * m.omega[i] * m.omega[i] * q * q;
            }
        }
        // Potential of the body load a_y: -a_y Σ (Ψᵀ M r)_i ξ_y,i.
        let ay = body_accel(&self.params, t);
        for i in 0..nm {
            e -= ay * m.body[i] * s[nm + i];
        }
        for (b, a) in aux.aux.iter().enumerate() {
            let d = m.node_disp(&m.row_aux[b], &self.state.s);
            let dx = d[0] - a.displacement[0];
            let dy = d[1] - a.displacement[1];
            let delta = (dx * dx + dy * dy).sqrt() - m.law.clearance;
            e += m.law.hertz.energy(delta);
        }
        e + 0.5 * m.polar_inertia * self.state.omega * self.state.omega
    }

    /// Outputs at the current state.
    pub fn output(&self) -> RotorOutput {
        let m = &self.model;
        let s = self.state.s.as_slice();
        let mut o = RotorOutput {
            spin_speed: self.state.omega,
            spin_angle: self.state.phi,
            amb_active: self.state.amb_on,
            ..Default::default()
        };
        for b in 0..2 {
            o.rotor_displacement[b] = m.node_disp(&m.row_aux[b], s);
            o.rotor_velocity[b] = m.node_vel(&m.row_aux[b], s);
            o.amb_displacement[b] = m.node_disp(&m.row_amb[b], s);
            o.sensor_displacement[b] = m.node_disp(&m.row_sensor[b], s);
            o.contact_force[b] = [-self.state.fc[2 * b], -self.state.fc[2 * b + 1]];
            o.normal_force[b] = self.state.normal[b];
            o.penetration[b] = self.state.delta[b].max(0.0);
            o.eccentricity[b] = self.state.delta[b] + m.law.clearance;
            o.friction_force[b] = self.state.tangential[b];
            o.peak_normal_force[b] = self.state.peak[b];
            o.peak_contact_force[b] = self.state.peak_force[b];
            o.mean_contact_force[b] = [-self.state.mean_fc[2 * b], -self.state.mean_fc[2 * b + 1]];
            o.drag_torque[b] = self.state.torque[b];
            if self.state.amb_on {
                let iff = m.iff();
                let f = saturate(
                    [s[iff + 2 * b], s[iff + 2 * b + 1]],
                    self.params.amb_force_capacity,
                );
                let x = o.amb_displacement[b];
                let ks = self.params.amb_negative_stiffness;
                o.amb_force[b] = [f[0] + ks * x[0], f[1] + ks * x[1]];
            }
        }
        o.midspan_displacement = m.node_disp(&m.row_unb, s);
        o
    }

    /// Advance from time `t` by the communication step `h` with the inputs held (bearing
    /// displacement extrapolated with the bearing velocity). On error the state is unchanged.
    pub fn step(&mut self, input: &RotorInput, t: f64, h: f64) -> Result<(), RotorError> {
        self.step_bounded(input, t, h, WorkBound::UNBOUNDED)
            .map(|_| ())
    }

    /// [`RotorAmb::step`] within a bound on its work: at most `bound.max_substeps` internal
    /// substeps (every substep counts, the refinements at a contact onset and in contact too:
    /// ~2 µs of wall time each at rest, ~5 µs in contact). A step within the bound is the same
    /// to the bit as unbounded. One that needs more, with `bound.stop_early`, ends at the first
    /// base substep boundary at which the bound is used up, and one whose base substeps alone
    /// are more than the bound is taken as the step of `max_substeps · solver.maxStep` (what
    /// the bound covers at rest); without `stop_early` it is refused
    /// ([`RotorError::WorkBound`]) and the state is unchanged. With quiet substeps
    /// ([`RotorAmb::set_quiet_steps`], the default) a substep at rest covers up to
    /// [`CHUNK_MAX`], so such a step is taken up to `max_substeps · CHUNK_MAX` and ends (or is
    /// refused) where the bound is used up. A quiet substep counts as one: its work is one
    /// product of an n × n transition with the state and one quadratic form (the bound), about
    /// twice a base substep's predictor. Returns `None` for a whole step, `Some(time)` for one
    /// that ended early at `time` (the state's time).
    pub fn step_bounded(
        &mut self,
        input: &RotorInput,
        t: f64,
        h: f64,
        bound: WorkBound,
    ) -> Result<Option<f64>, RotorError> {
        if !t.is_finite() {
            return Err(RotorError::NonFinite { what: "t" });
        }
        if !h.is_finite() {
            return Err(RotorError::NonFinite { what: "h" });
        }
        if h <= 0.0 {
            return Err(RotorError::InvalidStep {
                h,
                reason: "must be positive".into(),
            });
        }
        if !input.aux.iter().all(AuxBearingState::is_finite) {
            return Err(RotorError::NonFinite { what: "input" });
        }
        let max_substeps = bound.max_substeps.max(1);
        let max_step = self.params.solver_max_step;
        // Base substeps of the whole step, counted as below without casting (h = 1e300 gives
        // more than usize holds).
        let chunks = snap_count(h / CHUNK_MAX).ceil().max(1.0);
        let base = chunks * snap_count(h / chunks / max_step).ceil().max(1.0);
        let mut hr = h;
        if base > max_substeps as f64 {
            // What the bound covers at rest, never more than the step.
            let per_substep = if self.quiet_steps {
                CHUNK_MAX
            } else {
                max_step
            };
            let reach = (max_substeps as f64 * per_substep).min(h);
            if !bound.stop_early && (!self.quiet_steps || reach < h) {
                return Err(RotorError::WorkBound {
                    t,
                    h,
                    max_substeps,
                    reached: t + reach,
                });
            }
            hr = reach;
        }
        let nchunk = snap_count(hr / CHUNK_MAX).ceil().max(1.0) as usize;
        let hc = hr / nchunk as f64;
        // At most CHUNK_MAX / 1e-7 = 1e7 base substeps per chunk (solver.maxStep ≥ 1e-7 s).
        let nsub = snap_count(hc / max_step).ceil().max(1.0) as usize;
        let dt0 = hc / nsub as f64;
        let dtf = max_step / (1u64 << LADDER_LEVELS) as f64;
        let sub_resolution = hr <= MICRO_MIN * dtf;
        // The linear state is advanced in scratch and copied back only on success; the scalars are
        // restored on failure, so a failed step leaves the state untouched.
        let s_keep = std::mem::take(&mut self.state.s);
        let backup = self.state.clone(); // no allocation: its state vector is empty
        self.state.s = s_keep;
        self.state.peak = self.state.normal;
        self.state.peak_force = self.state.force_magnitudes();
        self.scratch.contact_step = self.contact_step(input, h);
        self.state.mean_fc = [0.0; 4];
        self.scratch.s.as_mut_slice().copy_from_slice(&self.state.s);
        self.scratch.h = hr;
        // The substep count at which the step stops at its next base substep boundary (the
        // first base substep is always taken: the count starts below it).
        self.scratch.stop_at = self.stats.substeps.saturating_add(max_substeps);
        let mut res = Ok(None);
        for j in 0..nchunk {
            res = self.cover(input, t, t + hc * j as f64, hc, nsub, dt0);
            if !matches!(res, Ok(None)) {
                break;
            }
        }
        if let Ok(Some(reached)) = res {
            if !bound.stop_early {
                res = Err(RotorError::WorkBound {
                    t,
                    h,
                    max_substeps,
                    reached,
                });
            }
        }
        if res.is_ok() && !self.finite_after_step() {
            res = Err(RotorError::NonFinite { what: "state" });
        }
        match res {
            Ok(early) => {
                let end = early.unwrap_or(t + hr);
                self.state.s.copy_from_slice(self.scratch.s.as_slice());
                self.state.time = end;
                let covered = if early.is_some() { end - t } else { hr };
                for f in &mut self.state.mean_fc {
                    *f /= covered;
                }
                if !sub_resolution {
                    self.state.last_dt0 = self.scratch.canonical(dt0);
                }
                Ok(if hr < h { Some(end) } else { early })
            }
            Err(e) => {
                let s_keep = std::mem::take(&mut self.state.s);
                self.state = backup;
                self.state.s = s_keep;
                Err(e)
            }
        }
    }

    /// Whether the state a step leaves is finite: the linear state, the spin and the contact
    /// quantities, which a bearing input far beyond any contact (|x_b| near `f64::MAX`) can
    /// overflow without a contact solve noticing (a state [`Self::validate_state`] refuses).
    fn finite_after_step(&self) -> bool {
        let st = &self.state;
        let scalars = [st.omega, st.phi];
        self.scratch.s.iter().all(|v| v.is_finite())
            && scalars
                .iter()
                .chain(&st.fc)
                .chain(&st.mean_fc)
                .chain(&st.torque)
                .chain(&st.normal)
                .chain(&st.delta)
                .chain(&st.tangential)
                .chain(&st.peak)
                .all(|v| v.is_finite())
    }

    /// Cover [t, t + h] of the step that starts at `tc` (where the inputs hold). A step whose
    /// base substep dt0 = h/n repeats the previous step's (or is `solver.maxStep` itself) uses a
    /// ladder built for dt0: n equal base substeps. Any other step (a one-off h of an adaptive
    /// master) avoids building a ladder (≈ 1 ms): full base substeps of `solver.maxStep`, then
    /// the remainder as dyadic pieces of the same ladder, then a last piece shorter than
    /// maxStep/32 by the series of the exponential. Deterministic in the (serialized) state, so
    /// clones and round trips stay bit-identical.
    ///
    /// Returns `Some(time)` when the work bound of the step (`scratch.stop_at`) was used up at
    /// the base substep boundary `time` before the end, `None` when [t, t + h] was covered.
    fn cover(
        &mut self,
        input: &RotorInput,
        tc: f64,
        t: f64,
        h: f64,
        nsub: usize,
        dt0: f64,
    ) -> Result<Option<f64>, RotorError> {
        let base = self.params.solver_max_step;
        let c0 = self.scratch.canonical(dt0);
        if c0.to_bits() == self.state.last_dt0.to_bits()
            || c0.to_bits() == self.scratch.canonical(base).to_bits()
        {
            let mut i = 0;
            while i < nsub {
                let ta = t + dt0 * i as f64;
                if self.stats.substeps >= self.scratch.stop_at {
                    return Ok(Some(ta));
                }
                if let Some(k) = self.quiet_substep(input, tc, t, i, dt0, nsub - i)? {
                    i += k;
                    continue;
                }
                self.base_substep(input, tc, ta, dt0, 1 << LADDER_LEVELS)?;
                i += 1;
            }
            return Ok(None);
        }
        let nfull = snap_count(h / base).floor().max(0.0) as usize;
        let mut i = 0;
        while i < nfull {
            let ta = t + base * i as f64;
            if self.stats.substeps >= self.scratch.stop_at {
                return Ok(Some(ta));
            }
            if let Some(k) = self.quiet_substep(input, tc, t, i, base, nfull - i)? {
                i += k;
                continue;
            }
            self.base_substep(input, tc, ta, base, 1 << LADDER_LEVELS)?;
            i += 1;
        }
        let t1 = t + base * nfull as f64;
        let rem = (h - base * nfull as f64).max(0.0);
        if rem <= COUNT_TOL * h {
            return Ok(None);
        }
        let dtf = base / (1u64 << LADDER_LEVELS) as f64;
        let ticks = ((rem / dtf) * (1.0 + 1e-12))
            .floor()
            .clamp(0.0, ((1u64 << LADDER_LEVELS) - 1) as f64) as u64;
        if ticks > 0 {
            self.base_substep(input, tc, t1, base, ticks)?;
        }
        let ta = t1 + dtf * ticks as f64;
        let eps = rem - dtf * ticks as f64;
        // A whole step below the threshold (an importer's remainder of its time grid) is still
        // advanced, over the representable [ta, ta + eps] that the master's clock moves by too
        // (not at all when ta + eps rounds to ta).
        if eps > MICRO_MIN * dtf {
            self.micro_step(input, tc, ta, ta + eps)?;
        } else if nfull == 0 && ticks == 0 && ta + eps > ta {
            // The Newton start extrapolates over the last substep; one this short would turn
            // the round-off of its force change into a wild guess for the next substep.
            let (fc_prev, dt_prev) = (self.state.fc_prev, self.state.dt_prev);
            self.micro_step(input, tc, ta, ta + eps)?;
            self.state.fc_prev = fc_prev;
            self.state.dt_prev = dt_prev;
        }
        Ok(None)
    }

    /// Whether long exact substeps out of contact are taken where their bound allows
    /// (`crate::quiet`; the default). Off, every substep is at most `solver.maxStep`, as before
    /// they existed. A setting of the engine, not of its serialized state (a deserialised
    /// engine has them on).
    pub fn set_quiet_steps(&mut self, on: bool) {
        self.quiet_steps = on;
    }

    /// Whether quiet substeps are taken ([`RotorAmb::set_quiet_steps`]).
    pub fn quiet_steps(&self) -> bool {
        self.quiet_steps
    }

    /// The model's quiet-substep data, built at the first call.
    fn quiet_model(&mut self) -> Option<Arc<Option<QuietModel>>> {
        if self.quiet.is_none() {
            self.quiet = Some(Arc::new(QuietModel::new(&self.model)));
        }
        self.quiet.clone()
    }

    /// The quiet rungs for the base substep `dt0` (built from its ladder's base rung).
    fn quiet_rungs(&mut self, dt0: f64) -> Arc<QuietRungs> {
        let c = self.scratch.canonical(dt0);
        if let Some(r) = self
            .quiet_rungs
            .iter()
            .find(|r| r.dt0.to_bits() == c.to_bits())
        {
            return Arc::clone(r);
        }
        let li = self.ladder_index(dt0, true);
        let qm = self
            .quiet
            .clone()
            .expect("quiet model built before its rungs");
        let qm = (*qm).as_ref().expect("a model with quiet substeps");
        let rungs = Arc::new(qm.rungs(c, &self.ladders[li].levels[0].phi));
        if self.quiet_rungs.len() >= MAX_QUIET_RUNGS {
            self.quiet_rungs.remove(0);
        }
        self.quiet_rungs.push(Arc::clone(&rungs));
        rungs
    }

    /// A quiet substep from base substep `i` of [t, ...] (base substeps of `dt0`, `left` of
    /// them to the end of the stretch): `2^j` base substeps at once (j ≥ 1, the longest that
    /// fits) by the exact solution of `crate::quiet`, where the AMBs act at the nominal spin,
    /// nothing touches, and the bound proves that neither a contact nor an AMB saturation nor
    /// an event (AMB failure, shock edge) can begin within it. Returns the base substeps
    /// covered, `None` (state untouched) where it does not apply: then the short path goes on.
    fn quiet_substep(
        &mut self,
        input: &RotorInput,
        tc: f64,
        t: f64,
        i: usize,
        dt0: f64,
        left: usize,
    ) -> Result<Option<usize>, RotorError> {
        let st = &self.state;
        if !self.quiet_steps
            || left < 2
            || !st.amb_on
            || self.in_contact()
            || st.torque != [0.0; 2]
            || st.omega.to_bits() != self.model.omega0.to_bits()
        {
            return Ok(None);
        }
        let ta = t + dt0 * i as f64;
        let tf = self.params.amb_failure_time;
        if ta >= tf {
            return Ok(None);
        }
        let Some(qm) = self.quiet_model() else {
            return Ok(None);
        };
        let Some(qm) = (*qm).as_ref() else {
            return Ok(None);
        };
        let om = self.state.omega;
        let p = &self.params;
        let loads = Loads {
            ay: body_accel(p, ta),
            fu: p.unbalance * om * om,
            phi: self.state.phi,
        };
        let fmax = p.amb_force_capacity;
        let mut y = std::mem::take(&mut self.scratch.quiet_y);
        let root = qm.start(self.scratch.s.as_slice(), loads, fmax, &mut y);
        let Some(root) = root else {
            self.scratch.quiet_y = y;
            return Ok(None);
        };
        let rungs = self.quiet_rungs(dt0);
        let p = &self.params;
        let c = self.model.law.clearance;
        let shock = p.shock_duration > 0.0 && p.shock_acceleration != 0.0;
        let (ts0, ts1) = (p.shock_start, p.shock_start + p.shock_duration);
        let start = Self::bearing_at(input, tc, self.scratch.h, ta);
        let top = rungs.top().min(left.ilog2() as usize);
        let mut taken = None;
        for j in (1..=top).rev() {
            let k = 1usize << j;
            let tb = t + dt0 * (i + k) as f64;
            // The AMBs act over the whole substep; the body load is constant over it.
            if tb > tf
                || body_accel(p, tb).to_bits() != loads.ay.to_bits()
                || (shock && [ts0, ts1].iter().any(|&te| te > ta && te < tb))
            {
                continue;
            }
            let end = Self::bearing_at(input, tc, self.scratch.h, tb);
            let dt = tb - ta;
            let clear = (0..2).all(|b| {
                let (a, e) = (start[b].free, end[b].free);
                let points = [
                    [a[0], a[1]],
                    [a[0] + a[2] * dt / 3.0, a[1] + a[3] * dt / 3.0],
                    [e[0] - e[2] * dt / 3.0, e[1] - e[3] * dt / 3.0],
                    [e[0], e[1]],
                ];
                qm.clear_of(b, loads, root, &points, c)
            });
            if clear {
                taken = Some((j, k, tb, end));
                break;
            }
        }
        let Some((j, k, tb, end)) = taken else {
            self.scratch.quiet_y = y;
            return Ok(None);
        };
        let dt = tb - ta;
        let phi1 = self.state.phi + dt * om;
        let mut work = std::mem::take(&mut self.scratch.quiet_work);
        let end_loads = Loads { phi: phi1, ..loads };
        qm.advance(
            &rungs,
            j,
            &y,
            end_loads,
            self.scratch.s.as_mut_slice(),
            &mut work,
        );
        self.scratch.quiet_y = y;
        self.scratch.quiet_work = work;
        self.stats.substeps += 1;
        self.stats.quiet_substeps += 1;
        // What the short path's `finish` leaves out of contact.
        let st = &mut self.state;
        st.phi = phi1;
        if st.phi.abs() > SPIN_ANGLE_WRAP {
            st.phi = st.phi.rem_euclid(2.0 * core::f64::consts::PI);
        }
        st.fc_prev = st.fc;
        st.dt_prev = dt0;
        let m = &self.model;
        let since = tb - tc;
        for b in 0..2 {
            let d = m.node_disp(&m.row_aux[b], self.scratch.s.as_slice());
            let mut r = [0.0; 2];
            for jj in 0..2 {
                let known = st.mean_fc[2 * b + jj] / since;
                r[jj] = d[jj] - end[b].free[jj] + end[b].cd[jj] * known;
            }
            st.delta[b] = r[0].hypot(r[1]) - m.law.clearance;
            st.torque[b] = 0.0;
            st.normal[b] = 0.0;
            st.tangential[b] = 0.0;
        }
        st.amb_on = tb < tf;
        Ok(Some(k))
    }

    /// A substep shorter than dt0/32 by the series of the matrix exponential (no ladder).
    fn micro_step(
        &mut self,
        input: &RotorInput,
        tc: f64,
        ta: f64,
        tb: f64,
    ) -> Result<(), RotorError> {
        let tf = self.params.amb_failure_time;
        let amb_on = 0.5 * (ta + tb) < tf;
        let pen = self.predict(Lv::Micro(amb_on), input, tc, ta, tb);
        let contact = pen || self.in_contact();
        self.stats.substeps += 1;
        self.finish(Lv::Micro(amb_on), input, tc, ta, tb, contact)?;
        self.state.amb_on = amb_on && tb < tf;
        Ok(())
    }

    /// Γ1(ε)Ψ_c and the contact-node sensitivities for a micro step, into `self.micro`.
    fn micro_sensitivities(&mut self, amb_on: bool, eps: f64) {
        let m = &self.model;
        let a = if amb_on { &m.a_on } else { &m.a_off };
        let nq = m.nq();
        let sc = &mut self.scratch;
        for j in 0..4 {
            let mut f = [0.0; 4];
            f[j] = 1.0;
            sc.tmp.fill(0.0);
            m.aux_modal_force(&f, &mut sc.tmp);
            // Γ1 B u = ε Σ (εA)^k B u/(k+2)!
            sc.h2.fill(0.0);
            for kk in (0..=MICRO_TERMS).rev() {
                sc.h1.gemv(eps, a, &sc.h2, 0.0);
                sc.h2.copy_from(&sc.h1);
                for i in 0..nq {
                    sc.h2[nq + i] += eps * sc.tmp[i] * INV_FACT[kk + 2];
                }
            }
            self.micro.g1c.set_column(j, &sc.h2);
        }
        for j in 0..4 {
            for b in 0..2 {
                let col = self.micro.g1c.column(j);
                let d = m.node_disp(&m.row_aux[b], col.as_slice());
                let v = m.node_vel(&m.row_aux[b], col.as_slice());
                self.micro.sx[(2 * b, j)] = d[0];
                self.micro.sx[(2 * b + 1, j)] = d[1];
                self.micro.sv[(2 * b, j)] = v[0];
                self.micro.sv[(2 * b + 1, j)] = v[1];
            }
        }
    }

    fn ladder_index(&mut self, dt0: f64, amb_on: bool) -> usize {
        let dt0 = self.scratch.canonical(dt0);
        if let Some(i) = self
            .ladders
            .iter()
            .position(|l| l.dt0.to_bits() == dt0.to_bits() && l.amb_on == amb_on)
        {
            return i;
        }
        if self.ladders.len() >= MAX_LADDERS {
            self.ladders.remove(0);
        }
        self.stats.ladders_built += 1;
        self.ladders
            .push(Arc::new(Ladder::new(&self.model, dt0, amb_on)));
        self.ladders.len() - 1
    }

    /// One base substep [t0, t0 + dt0 · end/32] (end = 32: a full one), refined dyadically.
    fn base_substep(
        &mut self,
        input: &RotorInput,
        tc: f64,
        t0: f64,
        dt0: f64,
        end: u64,
    ) -> Result<(), RotorError> {
        let kmax = LADDER_LEVELS;
        let ticks: u64 = 1 << kmax;
        let mut kc = 0;
        while kc < kmax && dt0 / (1u64 << kc) as f64 > self.scratch.contact_step * (1.0 + 1e-12) {
            kc += 1;
        }
        let tf = self.params.amb_failure_time;
        let ts0 = self.params.shock_start;
        let ts1 = self.params.shock_start + self.params.shock_duration;
        let mut tick: u64 = 0;
        let mut kpref = if self.in_contact() { kc } else { 0 };
        while tick < end {
            let mut k = kpref;
            while !tick.is_multiple_of(ticks >> k) || tick + (ticks >> k) > end {
                k += 1;
            }
            loop {
                let size = ticks >> k;
                let ta = t0 + dt0 * tick as f64 / ticks as f64;
                let tb = t0 + dt0 * (tick + size) as f64 / ticks as f64;
                let shock =
                    self.params.shock_duration > 0.0 && self.params.shock_acceleration != 0.0;
                let event_inside = (tf > ta && tf < tb)
                    || (shock && [ts0, ts1].iter().any(|&te| te > ta && te < tb));
                if event_inside && k < kmax {
                    k += 1;
                    continue;
                }
                let in_contact = self.in_contact();
                if in_contact && k < kc {
                    k += 1;
                    continue;
                }
                let amb_on = 0.5 * (ta + tb) < tf;
                let li = self.ladder_index(dt0, amb_on);
                let pen = self.predict(Lv::Ladder(li, k), input, tc, ta, tb);
                if (pen && !in_contact && k < kmax) || (pen && k < kc) {
                    self.stats.rejected += 1;
                    k += 1;
                    continue;
                }
                self.stats.substeps += 1;
                match self.finish(Lv::Ladder(li, k), input, tc, ta, tb, pen || in_contact) {
                    // A contact solve that fails is retried on a shorter substep.
                    Err(RotorError::ContactSolve { .. }) if k < kmax => {
                        self.stats.rejected += 1;
                        k += 1;
                        continue;
                    }
                    r => r?,
                }
                self.state.amb_on = amb_on && tb < tf;
                tick += size;
                kpref = if self.in_contact() { kc } else { 0 };
                break;
            }
        }
        Ok(())
    }

    /// The bound on the substeps in contact over the step `h` [s]: `solver.contactStep` where
    /// it is set (positive); else, when both bearings predict this step (the interface-Jacobian
    /// coupling), the step itself up to [`CONTACT_STEP_MAX`], since the contact solve then
    /// follows the bearing's own exact motion over the step and a shorter substep buys no
    /// accuracy the coupling keeps (docs/coupling.md); else [`CONTACT_STEP_RIGID`].
    fn contact_step(&self, input: &RotorInput, h: f64) -> f64 {
        let set = self.params.solver_contact_step;
        if set > 0.0 {
            set
        } else if input.aux.iter().all(|a| a.prediction.is_for(h)) {
            h.min(CONTACT_STEP_MAX)
        } else {
            CONTACT_STEP_RIGID
        }
    }

    fn in_contact(&self) -> bool {
        self.state.fc.iter().any(|&f| f != 0.0)
    }

    /// Both bearings at time t of the step [tc, tc + h]. With a prediction for h: the cubic
    /// Hermite between the state at tc and the predicted end, and the compliance grown from
    /// zero (no displacement or velocity at tc) to the predicted one at the end, the same
    /// interpolation (exact at both ends; a held force moves a mass-like bearing as s²).
    /// Without: extrapolated with the velocity, rigid.
    fn bearing_at(input: &RotorInput, tc: f64, h: f64, t: f64) -> [BearingAt; 2] {
        let mut out = [BearingAt::default(); 2];
        for b in 0..2 {
            let a = &input.aux[b];
            let p = &a.prediction;
            if p.is_for(h) {
                let th = ((t - tc) / h).clamp(0.0, 1.0);
                let (t2, t3) = (th * th, th * th * th);
                let (h00, h10, h01, h11) = (
                    2.0 * t3 - 3.0 * t2 + 1.0,
                    t3 - 2.0 * t2 + th,
                    3.0 * t2 - 2.0 * t3,
                    t3 - t2,
                );
                let (g00, g10, g01, g11) = (
                    6.0 * t2 - 6.0 * th,
                    3.0 * t2 - 4.0 * th + 1.0,
                    6.0 * th - 6.0 * t2,
                    3.0 * t2 - 2.0 * th,
                );
                for j in 0..2 {
                    let (d0, v0, d1, v1) = (
                        a.displacement[j],
                        a.velocity[j],
                        p.displacement[j],
                        p.velocity[j],
                    );
                    out[b].free[j] = h00 * d0 + h10 * h * v0 + h01 * d1 + h11 * h * v1;
                    out[b].free[2 + j] = (g00 * d0 + g10 * h * v0 + g01 * d1 + g11 * h * v1) / h;
                    let (cd, cv) = (p.compliance[j], p.velocity_compliance[j]);
                    out[b].cd[j] = h01 * cd + h11 * h * cv;
                    out[b].cv[j] = (g01 * cd + g11 * h * cv) / h;
                }
            } else {
                out[b].free = [
                    a.displacement[0] + a.velocity[0] * (t - tc),
                    a.displacement[1] + a.velocity[1] * (t - tc),
                    a.velocity[0],
                    a.velocity[1],
                ];
            }
        }
        out
    }

    /// Free prediction (end contact force zero) into `scratch.pred`; returns whether the
    /// prediction penetrates at A or B at the end or at mid-step (cubic Hermite in time).
    fn predict(&mut self, which: Lv, input: &RotorInput, tc: f64, ta: f64, tb: f64) -> bool {
        let p = &self.params;
        let m = &self.model;
        let dt = tb - ta;
        let nq = m.nq();
        let sc = &mut self.scratch;
        let om = self.state.omega;
        let fu = p.unbalance * om * om;
        let (phi0, phi1) = (self.state.phi, self.state.phi + om * dt);
        let ay0 = body_accel(p, ta);
        let ay1 = body_accel(p, tb);
        let amb_on = match which {
            Lv::Ladder(li, _) => self.ladders[li].amb_on,
            Lv::Micro(on) => on,
        };
        // The saturation excess at the AMBs [A x, A y, B x, B y] (explicit, held).
        let excess = if amb_on {
            m.saturation_excess(sc.s.as_slice(), p.amb_force_capacity)
        } else {
            [0.0; 4]
        };
        match which {
            Lv::Ladder(li, k) => {
                let lv = &self.ladders[li].levels[k];
                let (n, k) = (m.n, lv.active);
                // The unbalance, body and contact loads by their amplitudes (FORCING_CHANNELS)
                // at ta and their FOH increment to tb (no contact force at tb: the prediction).
                let fc = self.state.fc;
                let (u0, u1) = (
                    [fu * phi0.cos(), fu * phi0.sin()],
                    [fu * phi1.cos(), fu * phi1.sin()],
                );
                let a0 = [u0[0], u0[1], ay0, fc[0], fc[1], fc[2], fc[3]];
                let da = [
                    u1[0] - u0[0],
                    u1[1] - u0[1],
                    ay1 - ay0,
                    -fc[0],
                    -fc[1],
                    -fc[2],
                    -fc[3],
                ];
                let channels = if fc == [0.0; 4] { 3 } else { FORCING_CHANNELS };
                let (s, pred) = (sc.s.as_slice(), sc.pred.as_mut_slice());
                let mut parts: [(&[f64], &[f64]); 5] = [
                    (lv.phi.as_slice(), &s[..k]),
                    (lv.g0f.as_slice(), &a0[..channels]),
                    (lv.g1f.as_slice(), &da[..channels]),
                    (&[], &[]),
                    (&[], &[]),
                ];
                let mut used = 3;
                if excess != [0.0; 4] {
                    parts[used] = (lv.g0s.as_slice(), &excess);
                    used += 1;
                }
                // The gyroscopic change -(Ω - Ω0) G ξ̇ through Γ0 G (`Level::g0g`).
                let dom = om - m.omega0;
                if dom != 0.0 {
                    for (x, v) in sc.tmp.iter_mut().zip(&s[nq..2 * nq]) {
                        *x = -dom * v;
                    }
                    parts[used] = (lv.g0g.as_slice(), sc.tmp.as_slice());
                    used += 1;
                }
                mat_vec(&mut pred[..k], n, &parts[..used], false);
                pred[k..].copy_from_slice(&s[k..]);
            }
            Lv::Micro(on) => {
                // u0: all the loads at ta; u1: their FOH increment to tb.
                sc.u0.fill(0.0);
                sc.u1.fill(0.0);
                m.aux_modal_force(&self.state.fc, &mut sc.u0);
                m.add_unbalance_and_body(fu, phi0, ay0, sc.u0.as_mut_slice());
                m.add_unbalance_and_body(fu, phi1, ay1, sc.u1.as_mut_slice());
                sc.u1 -= &sc.u0;
                m.add_amb_loads(&excess, sc.u0.as_mut_slice());
                m.add_gyroscopic_change(om, sc.s.as_slice(), sc.u0.as_mut_slice());
                // Horner: Σ_k (εA)^k c_k with c_k = s/k! + ε B u0/(k+1)! + ε B Δu/(k+2)!
                // (the series of Φ, Γ0, Γ1; ε ρ(A) ≤ 0.015 so 12 terms are exact to round-off).
                let a = if on { &m.a_on } else { &m.a_off };
                let eps = dt;
                sc.pred.fill(0.0);
                for kk in (0..=MICRO_TERMS).rev() {
                    // pred <- ε A pred + c_kk
                    sc.h1.gemv(eps, a, &sc.pred, 0.0);
                    sc.pred.copy_from(&sc.h1);
                    let (f0, f1, f2) = (INV_FACT[kk], INV_FACT[kk + 1], INV_FACT[kk + 2]);
                    for i in 0..m.n {
                        sc.pred[i] += sc.s[i] * f0;
                    }
                    for i in 0..nq {
                        sc.pred[nq + i] += eps * (sc.u0[i] * f1 + sc.u1[i] * f2);
                    }
                }
            }
        }
        // Penetration check at the end and at mid-step.
        let end = Self::bearing_at(input, tc, sc.h, tb);
        sc.bearing_end = (tb.to_bits(), end);
        let xb = end.map(|b| b.free);
        let xm = Self::bearing_at(input, tc, sc.h, 0.5 * (ta + tb)).map(|b| b.free);
        let c = m.law.clearance;
        for b in 0..2 {
            let d0 = m.node_disp(&m.row_aux[b], sc.s.as_slice());
            let v0 = m.node_vel(&m.row_aux[b], sc.s.as_slice());
            let d1 = m.node_disp(&m.row_aux[b], sc.pred.as_slice());
            let v1 = m.node_vel(&m.row_aux[b], sc.pred.as_slice());
            let mut end = [0.0; 2];
            let mut mid = [0.0; 2];
            for j in 0..2 {
                end[j] = d1[j] - xb[b][j];
                // Hermite at θ = 1/2: (p0 + p1)/2 + dt (v0 - v1)/8
                mid[j] = 0.5 * (d0[j] + d1[j]) + dt * (v0[j] - v1[j]) / 8.0 - xm[b][j];
            }
            if (end[0] * end[0] + end[1] * end[1]).sqrt() > c
                || (mid[0] * mid[0] + mid[1] * mid[1]).sqrt() > c
            {
                return true;
            }
        }
        false
    }

    /// Complete the substep from the prediction: implicit contact solve if needed, spin update.
    #[allow(clippy::too_many_arguments)]
    fn finish(
        &mut self,
        which: Lv,
        input: &RotorInput,
        tc: f64,
        ta: f64,
        tb: f64,
        contact: bool,
    ) -> Result<(), RotorError> {
        if contact {
            if let Lv::Micro(on) = which {
                self.micro_sensitivities(on, tb - ta);
            }
        }
        let m = &self.model;
        let lv: &Level = match which {
            Lv::Ladder(li, k) => &self.ladders[li].levels[k],
            Lv::Micro(_) => &self.micro,
        };
        let dt = tb - ta;
        let om0 = self.state.omega;
        let sc = &mut self.scratch;
        let bearing = if sc.bearing_end.0 == tb.to_bits() {
            sc.bearing_end.1
        } else {
            Self::bearing_at(input, tc, sc.h, tb)
        };
        let mut dpred = Vector4::zeros();
        let mut vpred = Vector4::zeros();
        // The relative motion's sensitivity to F (force on the rotor): the rotor's own, plus the
        // bearing's compliance (the bearing feels -F, so d = x_r - x_b gains +c F).
        let (mut sx, mut sv) = (lv.sx, lv.sv);
        // A predicting bearing holds the step's mean force (`meanContactForce`, the contract):
        // at tb, the mean so far, (I + dt/2 (F_a + F)) / (tb - tc) with I the impulse since tc
        // and F_a the force at ta, is linear in the unknown end force F.
        let since = tb - tc;
        for b in 0..2 {
            let d = m.node_disp(&m.row_aux[b], sc.pred.as_slice());
            let v = m.node_vel(&m.row_aux[b], sc.pred.as_slice());
            for j in 0..2 {
                let i = 2 * b + j;
                let (cd, cv) = (bearing[b].cd[j], bearing[b].cv[j]);
                let known = (self.state.mean_fc[i] + 0.5 * dt * self.state.fc[i]) / since;
                let per_f = 0.5 * dt / since;
                dpred[i] = d[j] - bearing[b].free[j] + cd * known;
                vpred[i] = v[j] - bearing[b].free[2 + j] + cv * known;
                sx[(i, i)] += cd * per_f;
                sv[(i, i)] += cv * per_f;
            }
        }
        // Initial guess: linear extrapolation of the last two substeps' contact forces.
        let mut f = Vector4::from_column_slice(&self.state.fc);
        if self.state.dt_prev > 0.0 {
            let r = dt / self.state.dt_prev;
            for i in 0..4 {
                if self.state.fc[i] != 0.0 && self.state.fc_prev[i] != 0.0 {
                    f[i] += (self.state.fc[i] - self.state.fc_prev[i]) * r;
                }
            }
        }
        let mut evals = [ContactEval::default(); 2];
        if contact {
            let law = m.law;
            let eval =
                |f: &Vector4<f64>, ev: &mut [ContactEval; 2]| -> (Vector4<f64>, Matrix4<f64>) {
                    let d = dpred + sx * f;
                    let v = vpred + sv * f;
                    let mut r = *f;
                    let mut ld = Matrix4::zeros();
                    let mut lvv = Matrix4::zeros();
                    for b in 0..2 {
                        let e = law.eval([d[2 * b], d[2 * b + 1]], [v[2 * b], v[2 * b + 1]], om0);
                        for i in 0..2 {
                            r[2 * b + i] -= e.force[i];
                            for j in 0..2 {
                                ld[(2 * b + i, 2 * b + j)] = e.dfd[i][j];
                                lvv[(2 * b + i, 2 * b + j)] = e.dfv[i][j];
                            }
                        }
                        ev[b] = e;
                    }
                    let jac = Matrix4::identity() - ld * sx - lvv * sv;
                    (r, jac)
                };
            // Newton with line search; if it fails from the extrapolated start, once more from
            // F = 0 (from below, the normal-force residual converges monotonically).
            let guess = f;
            let mut rn = f64::INFINITY;
            let mut converged = false;
            self.stats.contact_substeps += 1;
            for start in [guess, Vector4::zeros()] {
                f = start;
                let (mut r, mut jac) = eval(&f, &mut evals);
                rn = r.norm();
                for _ in 0..NEWTON_MAX_ITER {
                    self.stats.newton_iterations += 1;
                    let scale = 1.0 + f.norm();
                    if rn <= NEWTON_TOL * scale {
                        converged = true;
                        break;
                    }
                    let step = match jac.try_inverse() {
                        Some(ji) => ji * r,
                        None => r,
                    };
                    let mut lam = 1.0;
                    let mut accepted = false;
                    for _ in 0..LINE_SEARCH_HALVINGS {
                        let fnew = f - step * lam;
                        let mut evn = [ContactEval::default(); 2];
                        let (rnew, jnew) = eval(&fnew, &mut evn);
                        let rnn = rnew.norm();
                        if rnn < rn || lam < LINE_SEARCH_MIN {
                            f = fnew;
                            r = rnew;
                            jac = jnew;
                            rn = rnn;
                            evals = evn;
                            accepted = true;
                            break;
                        }
                        lam *= 0.5;
                    }
                    if !accepted {
                        break;
                    }
                    if (step * lam).norm() <= NEWTON_STALL * scale {
                        converged = rn <= NEWTON_ACCEPT * scale;
                        break;
                    }
                }
                if converged || rn <= NEWTON_ACCEPT * (1.0 + f.norm()) {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(RotorError::ContactSolve {
                    t: tb,
                    residual: rn,
                });
            }
            // Report the forces exactly as evaluated by the law at the converged state.
            for b in 0..2 {
                if evals[b].normal == 0.0 {
                    f[2 * b] = 0.0;
                    f[2 * b + 1] = 0.0;
                } else {
                    f[2 * b] = evals[b].force[0];
                    f[2 * b + 1] = evals[b].force[1];
                }
            }
        } else {
            f = Vector4::zeros();
            for b in 0..2 {
                evals[b].delta =
                    (dpred[2 * b] * dpred[2 * b] + dpred[2 * b + 1] * dpred[2 * b + 1]).sqrt()
                        - m.law.clearance;
            }
        }
        // s1 = pred + Γ1 Ψc F1
        sc.s.copy_from(&sc.pred);
        if f != Vector4::zeros() {
            let k = lv.active;
            let parts = [(lv.g1c.as_slice(), f.as_slice())];
            mat_vec(&mut sc.s.as_mut_slice()[..k], m.n, &parts, true);
        }
        // Spin: trapezoidal torque.
        let tau0 = self.state.torque[0] + self.state.torque[1];
        let tau1 = evals[0].torque + evals[1].torque;
        let om1 = om0 + dt * 0.5 * (tau0 + tau1) / m.polar_inertia;
        self.state.phi += 0.5 * dt * (om0 + om1);
        if self.state.phi.abs() > SPIN_ANGLE_WRAP {
            self.state.phi = self.state.phi.rem_euclid(2.0 * core::f64::consts::PI);
        }
        self.state.omega = om1;
        // The force is piecewise linear in time (FOH), so the trapezoid is its exact impulse.
        for i in 0..4 {
            self.state.mean_fc[i] += 0.5 * dt * (self.state.fc[i] + f[i]);
        }
        self.state.fc_prev = self.state.fc;
        self.state.dt_prev = dt;
        self.state.fc = [f[0], f[1], f[2], f[3]];
        for b in 0..2 {
            self.state.torque[b] = evals[b].torque;
            self.state.normal[b] = evals[b].normal;
            self.state.delta[b] = evals[b].delta;
            self.state.tangential[b] = evals[b].tangential;
            self.state.peak[b] = self.state.peak[b].max(evals[b].normal);
        }
        let mag = self.state.force_magnitudes();
        for b in 0..2 {
            self.state.peak_force[b] = self.state.peak_force[b].max(mag[b]);
        }
        Ok(())
    }
}

/// Body acceleration along y in the housing frame at time t: -g plus the shock pulse.
pub(crate) fn body_accel(p: &RotorParams, t: f64) -> f64 {
    body_accel_in(p, shock_active(p, t))
}

/// Whether the rectangular shock pulse acts at time t (start included, end excluded).
pub(crate) fn shock_active(p: &RotorParams, t: f64) -> bool {
    p.shock_duration > 0.0 && t >= p.shock_start && t < p.shock_start + p.shock_duration
}

/// Body acceleration along y [m/s²] with the shock pulse acting or not.
pub(crate) fn body_accel_in(p: &RotorParams, shock: bool) -> f64 {
    let shock = if shock { p.shock_acceleration } else { 0.0 };
    -p.gravity + shock
}

/// Static equilibrium under gravity with the AMBs acting (integrators make the sensors read
/// zero), plus the steady unbalance orbit at the running speed (phase: spin angle 0 at t = 0).
fn initial_state(model: &Model, p: &RotorParams) -> Result<DVector<f64>, RotorError> {
    let n = model.n;
    let nm = model.nm;
    let nq = model.nq();
    let a = &model.a_on;
    let mut rhs = DVector::zeros(n);
    for i in 0..nm {
        rhs[nq + nm + i] = -model.body[i] * (-p.gravity);
    }
    let mut s = DVector::zeros(n);
    {
        // Drop the integrator states from the solve when k_i = 0 (then they do not act and the
        // equilibrium has the sensors off-centre).
        let keep: Vec<usize> = (0..n)
            .filter(|&i| p.amb_ki != 0.0 || !(model.iz()..model.iz() + 4).contains(&i))
            .collect();
        let ar = a.select_rows(&keep).select_columns(&keep);
        let br = rhs.select_rows(&keep);
        let x = ar.lu().solve(&br).ok_or_else(|| RotorError::Model {
            reason: "no static equilibrium (singular system)".into(),
        })?;
        for (j, &i) in keep.iter().enumerate() {
            s[i] = x[j];
        }
        let om = p.speed;
        let fu = p.unbalance * om * om;
        if fu > 0.0 {
            let mut mat = a.map(|v| Complex64::new(-v, 0.0));
            for i in 0..n {
                mat[(i, i)] += Complex64::new(0.0, om);
            }
            let mut b = nalgebra::DVector::from_element(n, Complex64::new(0.0, 0.0));
            for i in 0..nm {
                b[nq + i] = Complex64::new(model.row_unb[i] * fu, 0.0);
                b[nq + nm + i] = Complex64::new(0.0, -model.row_unb[i] * fu);
            }
            if let Some(x) = mat.lu().solve(&b) {
                for i in 0..n {
                    if x[i].re.is_finite() {
                        s[i] += x[i].re;
                    }
                }
            }
        }
    }
    if s.iter().any(|v| !v.is_finite()) {
        return Err(RotorError::NonFinite { what: "state" });
    }
    Ok(s)
}

#[cfg(test)]
mod contact_step_tests {
    use super::*;

    fn predicting(h: [f64; 2]) -> RotorInput {
        let mut input = RotorInput::default();
        for (a, h) in input.aux.iter_mut().zip(h) {
            a.prediction.horizon = h;
        }
        input
    }

    /// The contact substep follows the coupling: the step itself (up to the bound) when both
    /// bearings predict it, 1 µs against a bearing that does not, and `solver.contactStep`
    /// whenever it is set.
    #[test]
    fn the_contact_step_follows_the_prediction_unless_set() {
        let auto = RotorAmb::new(&RotorParams::default()).unwrap();
        let h = 5e-6;
        assert_eq!(auto.contact_step(&predicting([h, h]), h), h);
        assert_eq!(
            auto.contact_step(&predicting([4e-5, 4e-5]), 4e-5),
            CONTACT_STEP_MAX
        );
        // A master's round-off in the step still matches the horizon.
        assert_eq!(
            auto.contact_step(&predicting([h, h]), h * (1.0 + 1e-14)),
            h * (1.0 + 1e-14)
        );
        for other in [[h, 0.0], [0.0, 0.0], [2.0 * h, 2.0 * h]] {
            assert_eq!(
                auto.contact_step(&predicting(other), h),
                CONTACT_STEP_RIGID,
                "{other:?}"
            );
        }
        let set = RotorAmb::new(&RotorParams {
            solver_contact_step: 2.5e-7,
            ..Default::default()
        })
        .unwrap();
        assert_eq!(set.contact_step(&predicting([h, h]), h), 2.5e-7);
        assert_eq!(set.contact_step(&predicting([0.0, 0.0]), h), 2.5e-7);
    }
}

#[cfg(test)]
mod with_params_tests {
    use super::*;

    /// An engine built by `with_params` from another is `new`'s to the bit: state, outputs
    /// and the steps after (through the AMB failure and into contact). It shares the model
    /// only where the parameters the model reads are the same.
    #[test]
    fn with_params_is_new_and_shares_the_model_only_when_it_may() {
        let base = RotorAmb::new(&RotorParams::default()).unwrap();
        let cases = [
            ("amb.failureTime", 0.002, true),
            ("gravity", 5.0, true),
            ("unbalance", 1e-4, true),
            ("solver.contactStep", 1e-5, true),
            ("speed", 800.0, false),
            ("friction", 0.3, false),
        ];
        for (name, v, shared) in cases {
            let mut p = RotorParams::default();
            p.set(name, v).unwrap();
            let mut a = base.with_params(&p).unwrap();
            let mut b = RotorAmb::new(&p).unwrap();
            assert_eq!(Arc::ptr_eq(&a.model, &base.model), shared, "{name}");
            assert_eq!(a.state, b.state, "{name}");
            let mut t = 0.0;
            for _ in 0..600 {
                a.step(&RotorInput::default(), t, 1e-5).unwrap();
                b.step(&RotorInput::default(), t, 1e-5).unwrap();
                t += 1e-5;
                assert_eq!(a.output(), b.output(), "{name} at t = {t}");
            }
            assert_eq!(a.state, b.state, "{name}");
        }
        // From the default engine without its check, likewise.
        let fresh = RotorAmb::with_default_params().unwrap();
        assert_eq!(fresh.state, base.state);
        let mut p = RotorParams::default();
        p.set("amb.failureTime", 0.01).unwrap();
        let a = fresh.with_params(&p).unwrap();
        assert!(Arc::ptr_eq(&a.model, &fresh.model));
        assert_eq!(a.state, RotorAmb::new(&p).unwrap().state);
        // An unstable loop is refused whichever way the engine is built.
        let p = RotorParams {
            amb_kp: 0.0,
            ..Default::default()
        };
        assert!(RotorAmb::new(&p).is_err());
        assert!(base.with_params(&p).is_err());
        assert!(fresh.with_params(&p).is_err());
    }

    /// What `with_default_params` relies on: the default loop passes `new`'s check, with a
    /// margin far above the check's round-off (1e-5 1/s, `analysis.rs` tests).
    /// The bug: before the first step the eccentricity output read the clearance (a zero
    /// `delta` read back), as if the rotor touched both bearings, while it sits near their
    /// centres. It is the rotor's offset at the bearing node, the bearing at its centre, to the
    /// round-off of adding the clearance back (a few ulps of 1e-4 m).
    #[test]
    fn the_eccentricity_before_the_first_step_is_the_rotors_offset() {
        let r = RotorAmb::new(&RotorParams::default()).unwrap();
        let o = r.output();
        let c = r.model().law.clearance;
        for b in 0..2 {
            let d = o.rotor_displacement[b];
            let offset = d[0].hypot(d[1]);
            assert!((o.eccentricity[b] - offset).abs() <= 1e-15 * c.max(offset));
            assert!(o.eccentricity[b] < 0.5 * c, "{} m", o.eccentricity[b]);
            assert_eq!(o.penetration[b], 0.0);
        }
    }

    #[test]
    fn the_default_loop_is_stable() {
        let m = Model::new(&RotorParams::default()).unwrap();
        let ab = closed_loop_abscissa(&m);
        assert!(ab < -1e-3, "abscissa {ab:e} 1/s");
        assert!(RotorAmb::new(&RotorParams::default()).is_ok());
    }
}

#[cfg(test)]
mod validate_state_tests {
    use super::*;

    /// Each kind of corruption, applied to a valid state in contact: refused by
    /// `validate_state` with a message naming it, and by deserialisation.
    #[test]
    fn a_valid_state_passes_and_each_corruption_is_refused() {
        let p = RotorParams {
            amb_failure_time: 0.0,
            ..Default::default()
        };
        let mut r = RotorAmb::new(&p).unwrap();
        let mut t = 0.0;
        for _ in 0..1500 {
            r.step(&RotorInput::default(), t, 1e-5).unwrap();
            t += 1e-5;
        }
        r.validate_state().unwrap();
        type Corrupt = fn(&mut RotorAmb);
        let cases: [(&str, Corrupt); 11] = [
            ("parameter", |r| r.params.friction = -0.5),
            ("entries", |r| r.state.s.push(0.0)),
            ("linear state", |r| r.state.s[5] = f64::NAN),
            ("spin speed", |r| r.state.omega = f64::INFINITY),
            ("contact force", |r| r.state.fc[2] = f64::NAN),
            ("time", |r| r.state.time = f64::NAN),
            ("normal force", |r| r.state.normal[0] = -1.0),
            ("peak normal force", |r| r.state.peak[1] = f64::NAN),
            ("mean contact force", |r| r.state.mean_fc[3] = f64::NAN),
            ("last substep", |r| r.state.dt_prev = -1e-6),
            ("last base substep", |r| r.state.last_dt0 = f64::INFINITY),
        ];
        for (what, corrupt) in cases {
            let mut c = r.clone();
            corrupt(&mut c);
            let e = c.validate_state().unwrap_err().to_string();
            assert!(e.contains(what), "{what}: {e}");
            let bytes = postcard::to_allocvec(&c).unwrap();
            assert!(
                postcard::from_bytes::<RotorAmb>(&bytes).is_err(),
                "{what}: deserialised"
            );
        }
        let bytes = postcard::to_allocvec(&r).unwrap();
        postcard::from_bytes::<RotorAmb>(&bytes)
            .unwrap()
            .validate_state()
            .unwrap();
    }
}

#[cfg(test)]
mod work_bound_tests {
    use super::*;

    fn bytes(r: &RotorAmb) -> Vec<u8> {
        postcard::to_allocvec(r).unwrap()
    }

    /// Within its bound a step is the unbounded one to the bit. Beyond it at rest, allowed to
    /// end early, it is the step of what the bound covers (bound · solver.maxStep), to the
    /// bit; not allowed, it is refused with the state unchanged.
    #[test]
    fn a_bounded_step_is_the_unbounded_one_or_the_step_the_bound_covers() {
        let p = RotorParams::default();
        let mut base = RotorAmb::new(&p).unwrap();
        base.set_quiet_steps(false);
        let input = RotorInput::default();
        let bound = WorkBound {
            max_substeps: 1000,
            stop_early: false,
        };
        let (mut a, mut b) = (base.clone(), base.clone());
        assert_eq!(a.step_bounded(&input, 0.0, 0.01, bound).unwrap(), None);
        b.step(&input, 0.0, 0.01).unwrap();
        assert_eq!(bytes(&a), bytes(&b));

        let reach = 1000.0 * p.solver_max_step;
        let early = WorkBound {
            stop_early: true,
            ..bound
        };
        for h in [1e300, 100.0, 0.0105] {
            let (mut a, mut b) = (base.clone(), base.clone());
            assert_eq!(a.step_bounded(&input, 0.0, h, early).unwrap(), Some(reach));
            b.step(&input, 0.0, reach).unwrap();
            assert_eq!(bytes(&a), bytes(&b), "h = {h}");

            let mut c = base.clone();
            let e = c.step_bounded(&input, 0.0, h, bound).unwrap_err();
            assert!(matches!(e, RotorError::WorkBound { .. }), "{e}");
            assert_eq!(bytes(&c), bytes(&base), "h = {h}");
        }
    }

    /// With quiet substeps a step at rest covers up to a second per substep: one of 100 s
    /// within a bound of 1000 substeps is taken whole in far fewer; one of 1e300 s, allowed
    /// to end early, ends at the base substep where the bound is used up, beyond what short
    /// substeps cover, with a valid state; not allowed, it is refused unchanged.
    #[test]
    fn a_bounded_step_at_rest_with_quiet_substeps_ends_where_its_bound_is_used_up() {
        let p = RotorParams::default();
        let base = RotorAmb::new(&p).unwrap();
        let input = RotorInput::default();
        let bound = WorkBound {
            max_substeps: 1000,
            stop_early: false,
        };
        let mut a = base.clone();
        assert_eq!(a.step_bounded(&input, 0.0, 100.0, bound).unwrap(), None);
        assert!(a.stats().substeps < 1000, "{:?}", a.stats());
        let early = WorkBound {
            stop_early: true,
            ..bound
        };
        let mut b = base.clone();
        let end = b.step_bounded(&input, 0.0, 1e300, early).unwrap().unwrap();
        assert_eq!(b.stats().substeps, 1000);
        assert!(
            end > 1000.0 * p.solver_max_step && end <= 1000.0 * CHUNK_MAX,
            "{end}"
        );
        let k = end / p.solver_max_step;
        assert!((k - k.round()).abs() < 1e-6 * k, "{k} base substeps");
        assert_eq!(b.time(), end);
        b.validate_state().unwrap();
        let mut c = base.clone();
        let e = c.step_bounded(&input, 0.0, 1e300, bound).unwrap_err();
        assert!(matches!(e, RotorError::WorkBound { .. }), "{e}");
        assert_eq!(bytes(&c), bytes(&base));
    }

    /// In contact the substeps are refined (16 per base substep at the defaults), so a step
    /// whose base substeps are within the bound can use it up: it ends at the first base
    /// substep boundary where it is used up (at most one base substep, 32 substeps, beyond),
    /// with a valid state at that time; not allowed to end early, it is refused unchanged.
    #[test]
    fn a_step_in_contact_ends_at_the_base_substep_where_its_bound_is_used_up() {
        let p = RotorParams {
            amb_failure_time: 0.0,
            ..Default::default()
        };
        let mut base = RotorAmb::new(&p).unwrap();
        let input = RotorInput::default();
        // Dropped at t = 0, the rotor rests on both auxiliary bearings after 0.1 s.
        let mut t = 0.0;
        for _ in 0..100 {
            base.step(&input, t, 1e-3).unwrap();
            t += 1e-3;
        }
        assert!(base.output().normal_force.iter().all(|f| *f > 0.0));
        let bound = WorkBound {
            max_substeps: 3000,
            stop_early: true,
        };
        // 1000 base substeps: within the bound, were there no refinement.
        let h = 0.01;
        let mut a = base.clone();
        let before = a.stats().substeps;
        let end = a
            .step_bounded(&input, t, h, bound)
            .unwrap()
            .expect("the step ends early");
        let used = a.stats().substeps - before;
        assert!((3000..3000 + 32).contains(&used), "{used} substeps");
        assert!(end > t && end < t + h);
        let k = (end - t) / p.solver_max_step;
        assert!((k - k.round()).abs() < 1e-6, "{k} base substeps");
        assert_eq!(a.time(), end);
        a.validate_state().unwrap();
        a.step(&input, end, 1e-5).unwrap();

        let mut c = base.clone();
        let refused = WorkBound {
            stop_early: false,
            ..bound
        };
        let e = c.step_bounded(&input, t, h, refused).unwrap_err();
        assert!(matches!(e, RotorError::WorkBound { .. }), "{e}");
        assert_eq!(bytes(&c), bytes(&base));
    }
}
