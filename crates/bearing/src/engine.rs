//! The stepping engine: both axes, four actuators, exact ZOH of the piecewise-linear model.
//!
//! Accuracy (docs/physics.md, "Integrator"): within one mode the update is the exact solution
//! of the lumped linear model for inputs held over the step (error = round-off of the matrix
//! exponential, ~1e-12 relative). The step h is split into n = ceil(h / H_SUB_MAX) equal
//! substeps; mode changes (lift-off, re-contact, PID saturation) are checked at each substep
//! end and located by dyadic bisection to h_sub / 2^EVENT_LEVELS, so the switching time error
//! is ≤ 5 µs / 256 ≈ 20 ns.
//!
//! A step is covered by full H_SUB_MAX substeps and the binary digits of the remainder, pieces
//! H_SUB_MAX / 2^k (k ≤ LADDER_LEVELS) of one shared ladder, when that takes at most 4 pieces
//! (dyadic steps: an adaptive master's, 10 µs, 2.5 µs) or when the step is a one-off; new
//! matrix exponentials (~0.3 ms each) for an arbitrary step would cost more than the pieces.
//! A step with more digits that repeats the previous one (a fixed-step master's 1 µs) gets
//! discretisations of its own. What is left below H_SUB_MAX / 2^LADDER_LEVELS ≈ 5 fs is not
//! advanced (relative error ≤ 5e-15 s × the fastest rate, ~1e-8), nor a remainder within 1e-9
//! of the step (a master's round-off of t, [`aab_stepping::COUNT_TOL`]).
//!
//! Every finite h > 0 is a step (FMI 3.0 §4.2.1: `fmi3DoStep` with any positive step). A step
//! shorter than [`H_LADDER_MIN`] (an importer's float remainder of its time grid, 5.2e-18 s)
//! is advanced exactly by the ZOH of its own length, which the matrix exponential gives for any
//! h; the ladder's 5 fs resolution would leave up to 5e-6 of a 1 ns step unadvanced. Such a
//! step is not recorded as the master's typical step, so the steps around it take the path they
//! take without it. A step of any length above H_SUB_MAX is covered by substeps of at most
//! H_SUB_MAX: there is no largest step.

use crate::error::BearingError;
use crate::modal::ModalStep;
use crate::modal_axis::ModalMode;
use crate::model::{AxisModel, Regime, N_INPUTS};
use crate::params::BearingParams;
use crate::prediction::PredictionCache;
use crate::quiet::{QuietMode, QUIET_MAX_LEVEL, QUIET_MIN_LEVEL};
use crate::switch_bound::{regime_at, sure_margin, SwitchBox};
use crate::zoh::Discrete;
use aab_stepping::{canonical_step, snap_count, WorkBound, COUNT_TOL};
use serde::{Deserialize, Serialize};
use std::sync::{Arc, OnceLock};

/// Largest internal substep [s] (event-detection grid; the linear update is exact for any h).
pub const H_SUB_MAX: f64 = 5.0e-6;
/// Dyadic bisection levels for locating a mode switch inside a substep.
pub const EVENT_LEVELS: usize = 8;
/// Shortest communication step covered by the shared ladder [s]; a shorter one is advanced by
/// the exact ZOH of its own length (one matrix exponential per mode on first use).
pub const H_LADDER_MIN: f64 = 1.0e-9;
/// Levels of the shared ladder that covers one-off steps (pieces down to 5 µs / 2^30).
pub const LADDER_LEVELS: usize = 30;
/// Vapour pressure p_v of the fluid [Pa] (absolute; 0 to the model's accuracy: the oil's is a
/// few Pa against a static line pressure of MPa).
pub const VAPOUR_PRESSURE: f64 = 0.0;
/// Discretisation slots per engine: the ladder, the master's typical step and two others.
const CACHE_SLOTS: usize = 4;

/// Inputs held constant over a communication step (ZOH).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BearingInput {
    /// Force the rotor exerts on the bearing, [x, y] [N].
    pub contact_force: [f64; 2],
    /// External force on each piezo stack, positive into its line, order
    /// [xNeg, xPos, yNeg, yPos] [N].
    pub actuator_disturbance: [f64; 4],
}

/// Outputs at the current time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BearingOutput {
    /// Bearing displacement from its centred rest position, [x, y] [m].
    pub displacement: [f64; 2],
    /// Bearing velocity, [x, y] [m/s].
    pub velocity: [f64; 2],
    /// Stack displacement x_a from rest, positive into its line, [xNeg, xPos, yNeg, yPos] [m].
    pub actuator_displacement: [f64; 4],
    /// Applied voltage v_in in [0, v_max], [xNeg, xPos, yNeg, yPos] [V].
    pub voltage: [f64; 4],
    /// PID control signal u_c of eq. (18) (negative-feedback sign), [x, y] [N]; 0 if disabled.
    pub control_force: [f64; 2],
    /// Horizon of the step prediction [s]: the last step when it repeated the one before
    /// (a fixed-step master's), else 0 (no prediction; the fields below then extrapolate
    /// with the velocity, zero compliance). See [`crate::prediction`].
    pub step_prediction_horizon: f64,
    /// Displacement at the end of a step of the horizon with no contact force (the last
    /// step's actuator disturbances held), [x, y] [m].
    pub predicted_displacement: [f64; 2],
    /// Velocity at the end of that step, [x, y] [m/s].
    pub predicted_velocity: [f64; 2],
    /// Displacement at the end of that step per unit contact force held over it, [x, y] [m/N].
    pub step_compliance: [f64; 2],
    /// Velocity at the end of that step per unit contact force held over it, [x, y] [m/(N s)].
    pub step_velocity_compliance: [f64; 2],
}

#[derive(Clone, Debug)]
struct Slot {
    h_bits: u64,
    /// Dyadic levels of this slot: EVENT_LEVELS, or LADDER_LEVELS for the shared ladder.
    levels: usize,
    /// index: mode.index() * (levels + 1) + level; filled on first use and shared by
    /// clones (the FMI layer clones the model at every step and every FMU state), so a clone
    /// costs one reference count, not the matrices.
    disc: Arc<[OnceLock<Box<Discrete>>]>,
    /// The modal steps of the modes that have a modal form, indexed like `disc`.
    modal: Arc<[OnceLock<Box<ModalStep>>]>,
}

/// The modal form of each regime by [`Regime::index`] (None: the dense update), built on first
/// use and shared by clones.
type ModeCache = Arc<[OnceLock<Option<Box<ModalMode>>>]>;

/// The modal form of `mode`, built on first use.
fn modal_mode<'a>(modes: &'a ModeCache, model: &AxisModel, mode: Regime) -> Option<&'a ModalMode> {
    modes[mode.index()]
        .get_or_init(|| ModalMode::new(model, mode).map(Box::new))
        .as_deref()
}

#[derive(Clone, Debug, Default)]
struct Cache {
    slots: Vec<Slot>,
    next_evict: usize,
}

impl Cache {
    /// The slot of step `h` at `levels`, made on first use. When all slots are taken, the next
    /// one in turn is replaced, except the shared ladder and the slot of the step `keep` (the
    /// master's typical one): a one-off step must not cost the regular steps their matrices.
    fn slot_for(&mut self, h: f64, levels: usize, keep: f64) -> usize {
        let bits = h.to_bits();
        if let Some(i) = self
            .slots
            .iter()
            .position(|s| s.h_bits == bits && s.levels == levels)
        {
            return i;
        }
        let slot = Slot {
            h_bits: bits,
            levels,
            disc: (0..Regime::COUNT * (levels + 1))
                .map(|_| OnceLock::new())
                .collect(),
            modal: (0..Regime::COUNT * (levels + 1))
                .map(|_| OnceLock::new())
                .collect(),
        };
        if self.slots.len() < CACHE_SLOTS {
            self.slots.push(slot);
            self.slots.len() - 1
        } else {
            let kept = |s: &Slot| s.levels == LADDER_LEVELS || s.h_bits == keep.to_bits();
            let mut i = self.next_evict;
            // At most two of the CACHE_SLOTS (> 2) slots are kept, so this ends.
            while kept(&self.slots[i]) {
                i = (i + 1) % CACHE_SLOTS;
            }
            self.next_evict = (i + 1) % CACHE_SLOTS;
            self.slots[i] = slot;
            i
        }
    }
}

/// The discretisation of `mode` at substep `hs / 2^level`, built on first use.
fn disc<'a>(
    cache: &'a Cache,
    model: &AxisModel,
    slot: usize,
    mode: Regime,
    level: usize,
    hs: f64,
) -> &'a Discrete {
    let idx = mode.index() * (cache.slots[slot].levels + 1) + level;
    cache.slots[slot].disc[idx].get_or_init(|| {
        let (a, b) = model.continuous(mode);
        let dt = hs / (1u64 << level) as f64;
        Box::new(Discrete::new(&a, &b, dt))
    })
}

/// The modal step of `mode` (whose modal form is `mm`) at substep `hs / 2^level`, built on
/// first use: no matrix exponential, only the blocks' small ones.
fn modal_step<'a>(
    cache: &'a Cache,
    mm: &ModalMode,
    slot: usize,
    mode: Regime,
    level: usize,
    hs: f64,
) -> &'a ModalStep {
    let idx = mode.index() * (cache.slots[slot].levels + 1) + level;
    cache.slots[slot].modal[idx].get_or_init(|| {
        let dt = hs / (1u64 << level) as f64;
        Box::new(mm.basis.step(dt))
    })
}

/// The last two communication steps and the disturbances held over the last one: what the
/// step prediction is made from. Serialised, so that a restored state predicts alike.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct LastSteps {
    /// Last step [s] (0: none yet).
    pub(crate) last: f64,
    /// The step before it [s] (0: none).
    before: f64,
    /// Actuator disturbances of the last step [N].
    disturbance: [f64; 4],
}

/// The dynamic state: everything that defines the future besides the parameters. A step
/// changes it, a failed step restores it (one assignment of the copy saved at the step's
/// start), a clone copies it and serialisation saves it. Everything else in the engine is
/// immutable (the parameters and the model), a cache of this state ([`Derived`]), a shared cache
/// of the model and the step sizes, or work space ([`Scratch`]).
#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "SavedDynamic", from = "SavedDynamic")]
pub(crate) struct Dynamic {
    /// Scaled physical state ξ of each axis: the running state where `modal[axis]` is
    /// false, else stale (read ξ with [`ActiveAuxiliaryBearing::xi`]).
    pub(crate) xi: [Vec<f64>; 2],
    /// Modal coordinates z of each axis in the basis of its mode: the running state where
    /// `modal[axis]` (the mode has a modal form and the dense update is not forced), else
    /// stale.
    pub(crate) z: [Vec<f64>; 2],
    /// Which representation of each axis runs: z (true) or ξ.
    pub(crate) modal: [bool; 2],
    /// Vapour cavity volume at each line node [m³], line L's nodes then line R's, per axis
    /// (all zero while no node has reached the vapour pressure).
    pub(crate) cavity: [Vec<f64>; 2],
    pub(crate) mode: [Regime; 2],
    /// Play-operator output (effective voltage) per axis and side [V].
    pub(crate) hysteresis_voltage: [[f64; 2]; 2],
    /// Canonical substep of the last step [s] (0: none yet): a step that repeats it is a
    /// fixed-step master's, worth discretisations of its own. Saved, so that a restored
    /// state takes the same path (bit-identical futures).
    pub(crate) last_substep: f64,
    pub(crate) steps: LastSteps,
}

impl Dynamic {
    /// The running state of `axis`: z where it runs modal, else ξ.
    fn running(&self, axis: usize) -> &[f64] {
        match self.modal[axis] {
            true => &self.z[axis],
            false => &self.xi[axis],
        }
    }
}

impl Clone for Dynamic {
    fn clone(&self) -> Self {
        Dynamic {
            xi: self.xi.clone(),
            z: self.z.clone(),
            cavity: self.cavity.clone(),
            ..*self
        }
    }

    /// Keeps the allocations (a step saves its start, and the FMI layer copies a state at every
    /// step of a master that can roll back); every other field is a plain value.
    fn clone_from(&mut self, src: &Self) {
        for axis in 0..2 {
            self.xi[axis].clone_from(&src.xi[axis]);
            self.z[axis].clone_from(&src.z[axis]);
            self.cavity[axis].clone_from(&src.cavity[axis]);
        }
        self.modal = src.modal;
        self.mode = src.mode;
        self.hysteresis_voltage = src.hysteresis_voltage;
        self.last_substep = src.last_substep;
        self.steps = src.steps;
    }
}

/// The saved form of [`Dynamic`]: ξ of each axis, and z where that is the running state
/// (restored as is, so that a restored state's future is bit-identical: ξ → z would differ by
/// round-off); the stale representation is not saved. [`Snapshot`]'s conversion makes ξ of a
/// modal axis current before it is saved.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct SavedDynamic {
    state: [Vec<f64>; 2],
    modal: [Option<Vec<f64>>; 2],
    cavity: [Vec<f64>; 2],
    mode: [Regime; 2],
    hysteresis_voltage: [[f64; 2]; 2],
    last_substep: f64,
    steps: LastSteps,
}

impl From<Dynamic> for SavedDynamic {
    fn from(d: Dynamic) -> Self {
        let [z0, z1] = d.z;
        let modal = [(d.modal[0], z0), (d.modal[1], z1)].map(|(m, z)| m.then_some(z));
        SavedDynamic {
            state: d.xi,
            modal,
            cavity: d.cavity,
            mode: d.mode,
            hysteresis_voltage: d.hysteresis_voltage,
            last_substep: d.last_substep,
            steps: d.steps,
        }
    }
}

impl From<SavedDynamic> for Dynamic {
    fn from(s: SavedDynamic) -> Self {
        let modal = s.modal.each_ref().map(Option::is_some);
        // The stale z of a physical axis: a buffer of ξ's length (validate_state checks it).
        let [z0, z1] = s.modal;
        let z = [
            z0.unwrap_or_else(|| vec![0.0; s.state[0].len()]),
            z1.unwrap_or_else(|| vec![0.0; s.state[1].len()]),
        ];
        Dynamic {
            xi: s.state,
            z,
            modal,
            cavity: s.cavity,
            mode: s.mode,
            hysteresis_voltage: s.hysteresis_voltage,
            last_substep: s.last_substep,
            steps: s.steps,
        }
    }
}

/// Serialised form: the parameters and the dynamic state; the model and every cache are
/// rebuilt from them.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Snapshot {
    params: BearingParams,
    state: Dynamic,
}

/// Caches of the dynamic state, derived from it: cleared wherever it changes other than by the
/// step that keeps them, never saved nor restored.
#[derive(Clone, Debug)]
struct Derived {
    /// ξ of a modal axis, built from z on first read after a step.
    xi: [OnceLock<Vec<f64>>; 2],
    /// The smallest absolute node pressure of each modal axis [Pa] where the last cavity
    /// check took the exact rows at the current z (NaN: not known), so that the FMU's
    /// cavitation warning after the step does not take them again.
    node_min: [f64; 2],
    /// p_0 plus the node pressure bound ([`ModalMode::pressure_deviation_bound`]) of each
    /// modal axis at the current z [Pa], where the last cavity check took it (NaN: not
    /// known), so that [`ActiveAuxiliaryBearing::pressure_reaches`] after the step does not
    /// take it again.
    bound_min: [f64; 2],
    /// The switching box of each modal axis at its current z ([`crate::switch_bound`]; None:
    /// not known). Cleared wherever z changes other than by a piece.
    switch_box: [Option<SwitchBox>; 2],
}

impl Default for Derived {
    fn default() -> Self {
        Derived {
            xi: Default::default(),
            node_min: [f64::NAN; 2],
            bound_min: [f64::NAN; 2],
            switch_box: [None; 2],
        }
    }
}

/// Work space: contents never outlive a step (or a call), so clones size it, never copy it.
#[derive(Clone, Debug, Default)]
struct Scratch {
    /// A candidate ξ (the dense update) of axis 0.
    a: Vec<f64>,
    /// A candidate ξ of axis 1, or a candidate z.
    b: Vec<f64>,
    /// Node pressures of the cavity check.
    nodes: Vec<f64>,
    /// `canonical_step` of the last arguments (a pure function of the bits, a logarithm and a
    /// power each: a step asks it for its substep, H_SUB_MAX and the last two steps).
    canon: [(u64, f64); 4],
    /// Every mode takes the dense update during this step (a step below the ladder); outside a
    /// step false. Whether modes take their modal form otherwise is `solver.modal_update`.
    dense_only: bool,
    /// The centre of the quiet bound of each axis ([`crate::quiet`]) and its input image.
    centre_z: [Vec<f64>; 2],
    g: [Vec<f64>; 2],
    /// The radii of the quiet bound, and zeros to measure them against.
    radii: Vec<f64>,
    zeros: Vec<f64>,
    /// Long substeps taken since construction (a work counter, not state).
    long_substeps: u64,
}

/// What the quiet substeps build on first use, per mode, shared by clones.
#[derive(Clone, Debug)]
struct QuietCache {
    /// The bound's data of each mode by [`Regime::index`] (None: no modal form).
    modes: Arc<[OnceLock<Option<Box<QuietMode>>>]>,
    /// The modal step of 2^level event-grid substeps, index mode.index() * (QUIET_MAX_LEVEL + 1)
    /// + level.
    steps: Arc<[OnceLock<Box<ModalStep>>]>,
}

impl Default for QuietCache {
    fn default() -> Self {
        let levels = QUIET_MAX_LEVEL as usize + 1;
        QuietCache {
            modes: (0..Regime::COUNT).map(|_| OnceLock::new()).collect(),
            steps: (0..Regime::COUNT * levels)
                .map(|_| OnceLock::new())
                .collect(),
        }
    }
}

/// The active auxiliary bearing: two identical axes (x, y), each with two opposing
/// piezo-hydraulic actuators.
#[derive(Debug, Serialize, Deserialize)]
#[serde(into = "Snapshot", try_from = "Snapshot")]
pub struct ActiveAuxiliaryBearing {
    pub(crate) params: BearingParams,
    /// Immutable after `new`; shared by clones.
    pub(crate) model: Arc<AxisModel>,
    pub(crate) state: Dynamic,
    /// The state at the start of the step being taken, which a failed step restores (its
    /// contents matter only within a step).
    checkpoint: Dynamic,
    derived: Derived,
    /// The modal form of each mode, shared by clones.
    modes: ModeCache,
    /// Discretisations by step size and mode, shared by clones.
    cache: Cache,
    /// Step rows of the prediction (see [`crate::prediction`]), shared by clones; its horizon
    /// follows `state.steps`.
    pub(crate) prediction: PredictionCache,
    /// The long substeps of quiet phases, shared by clones.
    quiet: QuietCache,
    scratch: Scratch,
}

impl Clone for ActiveAuxiliaryBearing {
    fn clone(&self) -> Self {
        ActiveAuxiliaryBearing {
            params: self.params.clone(),
            model: Arc::clone(&self.model),
            state: self.state.clone(),
            checkpoint: self.checkpoint.clone(),
            derived: self.derived.clone(),
            modes: Arc::clone(&self.modes),
            cache: self.cache.clone(),
            prediction: self.prediction.clone(),
            quiet: self.quiet.clone(),
            scratch: self.scratch.clone(),
        }
    }

    /// Reuses this bearing's buffers: the FMI layer copies the model into a saved FMU state at
    /// every step of a master that can roll back. The work space is sized, not copied.
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        // The discretisation cache depends on the model and the step sizes only: with the same
        // model, this instance keeps its own (restoring an older state must not drop what was
        // built since).
        if !Arc::ptr_eq(&self.model, &src.model) {
            self.model = Arc::clone(&src.model);
            self.cache.clone_from(&src.cache);
            self.modes = Arc::clone(&src.modes);
            self.quiet = src.quiet.clone();
        }
        self.state.clone_from(&src.state);
        // ξ of a modal axis is rebuilt on first read rather than copied.
        self.derived = Derived {
            xi: Default::default(),
            ..src.derived
        };
        self.prediction.clone_from(&src.prediction);
        self.scratch.a.resize(src.scratch.a.len(), 0.0);
        self.scratch.b.resize(src.scratch.b.len(), 0.0);
        let sc = &mut self.scratch;
        let [c0, c1] = &mut sc.centre_z;
        let [g0, g1] = &mut sc.g;
        for v in [c0, c1, g0, g1, &mut sc.radii, &mut sc.zeros] {
            v.resize(src.scratch.a.len(), 0.0);
        }
        self.scratch.dense_only = src.scratch.dense_only;
    }
}

impl From<ActiveAuxiliaryBearing> for Snapshot {
    fn from(b: ActiveAuxiliaryBearing) -> Self {
        let xi = [b.xi(0).to_vec(), b.xi(1).to_vec()];
        let mut state = b.state;
        state.xi = xi;
        Snapshot {
            params: b.params,
            state,
        }
    }
}

impl TryFrom<Snapshot> for ActiveAuxiliaryBearing {
    type Error = BearingError;
    fn try_from(s: Snapshot) -> Result<Self, BearingError> {
        let mut b = ActiveAuxiliaryBearing::new(&s.params)?;
        b.state = s.state;
        b.validate_state()?;
        b.update_prediction_horizon();
        Ok(b)
    }
}

/// `axis` if it names one (0 = x, 1 = y).
fn axis_index(axis: usize) -> Result<usize, BearingError> {
    if axis < 2 {
        Ok(axis)
    } else {
        Err(BearingError::UnknownAxis(axis))
    }
}

/// The first non-finite entry of `v` and its index, if any. The common case, all finite, is
/// decided by one product per entry (x · 0 is NaN exactly where x is not finite) summed in
/// independent lanes, which vectorises; only a non-finite vector is searched entry by entry.
fn first_non_finite(v: &[f64]) -> Option<(usize, &f64)> {
    let mut lanes = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for j in 0..4 {
            lanes[j] += c[j] * 0.0;
        }
    }
    let tail: f64 = rest.iter().map(|x| x * 0.0).sum();
    if (lanes.iter().sum::<f64>() + tail).is_finite() {
        return None;
    }
    v.iter().enumerate().find(|(_, x)| !x.is_finite())
}

/// Whether a cavity of `volumes` is open (V > 0, or not a number). Volumes are never
/// negative (the cavity model's invariant, checked by `validate_state`), so their sum is
/// positive exactly where one is: summed in lanes, without an early exit, which the common
/// case (none open) does not need, it vectorises.
fn any_open(volumes: &[f64]) -> bool {
    let mut lanes = [0.0f64; 4];
    let chunks = volumes.chunks_exact(4);
    let tail: f64 = chunks.remainder().iter().sum();
    for c in chunks {
        for j in 0..4 {
            lanes[j] += c[j];
        }
    }
    let total = (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + tail;
    total > 0.0 || total.is_nan()
}

/// `Err(InvalidState)` naming the first non-finite entry of `v`, if any.
fn check_finite(what: &str, v: &[f64]) -> Result<(), BearingError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(BearingError::InvalidState(format!(
            "{what}[{i}] = {} is not finite",
            v[i]
        ))),
        None => Ok(()),
    }
}

impl ActiveAuxiliaryBearing {
    /// Validate `params` and start at the preloaded static equilibrium, centred, at rest
    /// (all deviation states zero, voltages v_max/2).
    pub fn new(params: &BearingParams) -> Result<Self, BearingError> {
        params.validate()?;
        let model = Arc::new(AxisModel::new(params));
        if let Err(e) = model.reduction() {
            return Err(BearingError::InvalidParameter {
                name: "line.modeCutoff",
                value: params.line.mode_cutoff,
                reason: format!("the line has no modal basis to reduce in: {e}"),
            });
        }
        let n = model.layout.n;
        let nodes = 2 * model.layout.nn;
        let vb = 0.5 * params.piezo.max_voltage;
        let state = Dynamic {
            xi: [vec![0.0; n], vec![0.0; n]],
            z: [vec![0.0; n], vec![0.0; n]],
            modal: [false; 2],
            cavity: [vec![0.0; nodes], vec![0.0; nodes]],
            mode: [Regime::default(); 2],
            hysteresis_voltage: [[vb; 2]; 2],
            last_substep: 0.0,
            steps: LastSteps::default(),
        };
        Ok(ActiveAuxiliaryBearing {
            params: params.clone(),
            model,
            checkpoint: state.clone(),
            state,
            derived: Derived::default(),
            modes: (0..Regime::COUNT).map(|_| OnceLock::new()).collect(),
            cache: Cache::default(),
            prediction: PredictionCache::default(),
            quiet: QuietCache::default(),
            scratch: Scratch {
                a: vec![0.0; n],
                b: vec![0.0; n],
                radii: vec![0.0; n],
                zeros: vec![0.0; n],
                centre_z: [vec![0.0; n], vec![0.0; n]],
                g: [vec![0.0; n], vec![0.0; n]],
                ..Scratch::default()
            },
        })
    }

    /// Check every field that a corrupted serialised state could get wrong: the parameters,
    /// the vector lengths the layout implies, finite values, modes in range, cavities and
    /// play-operator outputs where a run can take them. Deserialisation calls it; the FMU calls
    /// it after restoring a serialised FMU state.
    pub fn validate_state(&self) -> Result<(), BearingError> {
        self.params.validate()?;
        let l = &self.model.layout;
        let vmax = self.params.piezo.max_voltage;
        let r = self.params.piezo.hysteresis_width;
        for axis in 0..2 {
            let name = ["x", "y"][axis];
            let m = self.state.mode[axis];
            if !(-1..=1).contains(&m.sat) || !(-1..=1).contains(&m.stop) {
                return Err(BearingError::InvalidState(format!(
                    "mode of axis {name} out of range: saturation {}, end stop {} (each -1, 0 or 1)",
                    m.sat, m.stop
                )));
            }
            if self.state.modal[axis] && modal_mode(&self.modes, &self.model, m).is_none() {
                return Err(BearingError::InvalidState(format!(
                    "modal coordinates of axis {name} in a mode without a modal form"
                )));
            }
            let running = self.state.running(axis);
            if running.len() != l.n || self.state.xi[axis].len() != l.n {
                return Err(BearingError::InvalidState(format!(
                    "state of axis {name} has {} entries, the model {}",
                    running.len().min(self.state.xi[axis].len()),
                    l.n
                )));
            }
            if self.state.cavity[axis].len() != 2 * l.nn {
                return Err(BearingError::InvalidState(format!(
                    "cavities of axis {name}: {} entries, the lines have {} nodes",
                    self.state.cavity[axis].len(),
                    2 * l.nn
                )));
            }
            check_finite("state", running)?;
            check_finite("state", self.xi(axis))?;
            check_finite("cavity", &self.state.cavity[axis])?;
            if let Some(v) = self.state.cavity[axis].iter().find(|&&v| v < 0.0) {
                return Err(BearingError::InvalidState(format!(
                    "negative cavity volume {v:e} m³ on axis {name}"
                )));
            }
            // The play operator's output stays within r of a voltage in [0, v_max].
            for &y in &self.state.hysteresis_voltage[axis] {
                if !(y.is_finite() && (-r..=vmax + r).contains(&y)) {
                    return Err(BearingError::InvalidState(format!(
                        "hysteresis voltage {y} V of axis {name} outside [{}, {}] V",
                        -r,
                        vmax + r
                    )));
                }
            }
        }
        let st = &self.state.steps;
        if !(st.last.is_finite() && st.last >= 0.0 && st.before.is_finite() && st.before >= 0.0) {
            return Err(BearingError::InvalidState(format!(
                "last steps {} s, {} s are not steps",
                st.last, st.before
            )));
        }
        check_finite("last disturbance", &st.disturbance)?;
        if !(self.state.last_substep.is_finite() && self.state.last_substep >= 0.0) {
            return Err(BearingError::InvalidState(format!(
                "last substep {} s is not a step",
                self.state.last_substep
            )));
        }
        Ok(())
    }

    /// The parameters.
    pub fn params(&self) -> &BearingParams {
        &self.params
    }

    /// The axis model (layout, lumped line) shared by both axes.
    pub fn model(&self) -> &AxisModel {
        &self.model
    }

    /// Scaled state vector ξ of axis 0 (x) or 1 (y), see [`crate::model`] for the layout and
    /// [`AxisModel::ph`] for physical values.
    pub fn axis_state(&self, axis: usize) -> Result<&[f64], BearingError> {
        Ok(self.xi(axis_index(axis)?))
    }

    /// Scaled state ξ of `axis` (0 or 1): the running state, or built from the modal
    /// coordinates on first read after a step.
    pub(crate) fn xi(&self, axis: usize) -> &[f64] {
        if !self.state.modal[axis] {
            return &self.state.xi[axis];
        }
        self.derived.xi[axis].get_or_init(|| {
            let mut x = vec![0.0; self.model.layout.n];
            if let Some(mm) = modal_mode(&self.modes, &self.model, self.state.mode[axis]) {
                mm.basis.to_state(&self.state.z[axis], &mut x);
            }
            x
        })
    }

    /// Make ξ the running state of `axis` (from z where that is it).
    pub(crate) fn make_physical(&mut self, axis: usize) {
        self.derived.switch_box[axis] = None;
        if self.state.modal[axis] {
            if let Some(mm) = modal_mode(&self.modes, &self.model, self.state.mode[axis]) {
                mm.basis
                    .to_state(&self.state.z[axis], &mut self.state.xi[axis]);
            }
            self.state.modal[axis] = false;
        }
        self.derived.xi[axis].take();
    }

    /// Make z the running state of `axis` where its mode has a modal form (and the dense
    /// update is not forced): z = V⁻¹ ξ, one n×n product.
    fn enter_modal(&mut self, axis: usize) {
        if self.state.modal[axis] || self.scratch.dense_only || !self.params.solver.modal_update {
            return;
        }
        if let Some(mm) = modal_mode(&self.modes, &self.model, self.state.mode[axis]) {
            self.derived.switch_box[axis] = None;
            mm.basis
                .to_modal(&self.state.xi[axis], &mut self.state.z[axis]);
            self.state.modal[axis] = true;
            self.derived.xi[axis].take();
        }
    }

    /// Switch `axis` to `next`, mapping its running state into the new mode's basis (or to ξ
    /// where the new mode has no modal form).
    fn set_mode(&mut self, axis: usize, next: Regime) {
        if next != self.state.mode[axis] {
            self.make_physical(axis);
            self.state.mode[axis] = next;
            self.enter_modal(axis);
        }
    }

    /// Take the dense [Φ Γ] update in every mode (`true`), or the modal one where a mode has
    /// it (`false`, the default): sets `solver.modal_update`. The dense path is the reference
    /// the modal one is tested against (the same physics to round-off).
    pub fn use_dense_update(&mut self, dense: bool) {
        self.params.solver.modal_update = !dense;
        if dense {
            for axis in 0..2 {
                self.make_physical(axis);
            }
        }
    }

    /// Whether each axis runs in modal coordinates now.
    pub fn modal_axes(&self) -> [bool; 2] {
        self.state.modal
    }

    /// Physical state vector of axis 0 (x) or 1 (y) (layout in [`crate::model`]).
    pub fn axis_state_physical(&self, axis: usize) -> Result<Vec<f64>, BearingError> {
        let x = self.xi(axis_index(axis)?);
        Ok((0..x.len()).map(|i| self.model.ph(x, i)).collect())
    }

    /// Set the physical state of one axis (e.g. an initial condition for tests); the mode is
    /// re-derived from it.
    pub fn set_axis_state_physical(&mut self, axis: usize, x: &[f64]) -> Result<(), BearingError> {
        let axis = axis_index(axis)?;
        if x.len() != self.model.layout.n {
            return Err(BearingError::Numerical(format!(
                "state length {} does not match the model ({})",
                x.len(),
                self.model.layout.n
            )));
        }
        if let Some((i, &v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(BearingError::NonFinite {
                what: "state",
                index: i,
                value: v,
            });
        }
        self.make_physical(axis);
        for (i, s) in self.state.xi[axis].iter_mut().enumerate() {
            *s = x[i] * self.model.scale[i];
        }
        self.state.cavity[axis].fill(0.0);
        self.state.mode[axis] = self
            .model
            .regime_for(&self.state.xi[axis], Regime::default());
        Ok(())
    }

    /// Current piecewise-linear mode of each axis.
    pub fn regimes(&self) -> [Regime; 2] {
        self.state.mode
    }

    /// Smallest absolute line pressure over all nodes of both axes [Pa] (cavitation monitor).
    pub fn min_abs_pressure(&self) -> f64 {
        (0..2)
            .map(|axis| self.min_abs_pressure_of(axis))
            .fold(f64::INFINITY, f64::min)
    }

    /// [`Self::min_abs_pressure`] of one axis: its node rows of z where it runs modal.
    fn min_abs_pressure_of(&self, axis: usize) -> f64 {
        if self.state.modal[axis] && !self.derived.node_min[axis].is_nan() {
            return self.derived.node_min[axis];
        }
        match modal_mode(&self.modes, &self.model, self.state.mode[axis])
            .filter(|_| self.state.modal[axis])
        {
            Some(mm) => {
                let mut dp = vec![0.0; mm.nodes().len()];
                mm.node_pressures(&self.state.z[axis], &mut dp);
                self.model.static_pressure() + dp.iter().copied().fold(f64::INFINITY, f64::min)
            }
            None => self.model.min_abs_pressure(&self.state.xi[axis]),
        }
    }

    /// Whether a line node's absolute pressure is at or below `p` [Pa]. An axis in modal
    /// coordinates is ruled out by the bound from ‖z‖ at the cost of one norm, and only where
    /// that reaches `p` are its node rows taken.
    pub fn pressure_reaches(&self, p: f64) -> bool {
        let p0 = self.model.static_pressure();
        (0..2).any(|axis| {
            let lower = || {
                if !self.derived.bound_min[axis].is_nan() {
                    return Some(self.derived.bound_min[axis]);
                }
                modal_mode(&self.modes, &self.model, self.state.mode[axis])
                    .map(|mm| p0 + mm.pressure_deviation_bound(&self.state.z[axis]))
            };
            let bounded = self.state.modal[axis] && lower().is_some_and(|b| b > p);
            !bounded && self.min_abs_pressure_of(axis) <= p
        })
    }

    /// Total contact forces plug/bearing [xNeg, xPos, yNeg, yPos] [N] (0 when lifted off).
    pub fn plug_contact_forces(&self) -> [f64; 4] {
        let mut out = [0.0; 4];
        for axis in 0..2 {
            let f = self.model.contact_forces(self.xi(axis));
            out[2 * axis] = f[0].max(0.0);
            out[2 * axis + 1] = f[1].max(0.0);
        }
        out
    }

    /// Energy of the deviation state (both axes) [J], see [`AxisModel::energy`].
    pub fn energy(&self) -> f64 {
        self.model.energy(self.xi(0)) + self.model.energy(self.xi(1))
    }

    /// Outputs at the current time.
    pub fn output(&self) -> BearingOutput {
        let l = &self.model.layout;
        let mut o = BearingOutput::default();
        for axis in 0..2 {
            let m = &self.model;
            let mm = if self.state.modal[axis] {
                modal_mode(&self.modes, m, self.state.mode[axis])
            } else {
                None
            };
            let mode = self.state.mode[axis];
            let dist = [
                self.state.steps.disturbance[2 * axis],
                self.state.steps.disturbance[2 * axis + 1],
            ];
            // A modal axis with a prediction reads everything from z in one pass.
            let readout = mm.and_then(|mm| {
                self.prediction
                    .modal_readout(mode, mm, &self.state.z[axis], dist)
            });
            let (outputs, u, prediction) = match (mm, readout) {
                (_, Some(r)) => {
                    let u = match self.params.control_on {
                        true => ModalMode::u_c_of(m, mode, || r.u_lin),
                        false => 0.0,
                    };
                    (r.outputs, u, Some(r.prediction))
                }
                (Some(mm), None) => (
                    mm.outputs(&self.state.z[axis]),
                    self.control_signal(axis),
                    None,
                ),
                (None, _) => {
                    let x = &self.state.xi[axis];
                    let outputs = [m.ph(x, l.xb), m.ph(x, l.xb + 1), m.ph(x, 0), m.ph(x, l.xar)];
                    let prediction = self.prediction.predict(m, mode, x, dist);
                    (outputs, self.control_signal(axis), prediction)
                }
            };
            let [xb, vb, xal, xar] = outputs;
            o.displacement[axis] = xb;
            o.velocity[axis] = vb;
            o.actuator_displacement[2 * axis] = xal;
            o.actuator_displacement[2 * axis + 1] = xar;
            o.control_force[axis] = u;
            [o.voltage[2 * axis], o.voltage[2 * axis + 1]] = self.stack_voltages(u);
            match prediction {
                Some(p) => {
                    o.predicted_displacement[axis] = p.displacement;
                    o.predicted_velocity[axis] = p.velocity;
                    o.step_compliance[axis] = p.compliance;
                    o.step_velocity_compliance[axis] = p.velocity_compliance;
                }
                None => {
                    o.predicted_displacement[axis] =
                        o.displacement[axis] + o.velocity[axis] * self.state.steps.last;
                    o.predicted_velocity[axis] = o.velocity[axis];
                }
            }
        }
        o.step_prediction_horizon = self.prediction.horizon().unwrap_or(0.0);
        o
    }

    /// `canonical_step(h)`, remembered for the last four arguments.
    fn canonical(&mut self, h: f64) -> f64 {
        let key = h.to_bits();
        if let Some(&(_, c)) = self.scratch.canon.iter().find(|(k, _)| *k == key) {
            return c;
        }
        let c = canonical_step(h);
        self.scratch.canon = [
            (key, c),
            self.scratch.canon[0],
            self.scratch.canon[1],
            self.scratch.canon[2],
        ];
        c
    }

    /// Predict over the last step if it repeated the one before (see [`BearingOutput`]); a
    /// varying step (an adaptive master's) would cost a matrix exponential per step.
    fn update_prediction_horizon(&mut self) {
        // A master's h = t_next - t varies in its last bits: compared, and predicted for, at 9
        // significant digits, as the substeps are.
        let st = self.state.steps;
        let last = self.canonical(st.last);
        if st.last > 0.0 && last.to_bits() == self.canonical(st.before).to_bits() {
            self.prediction.set_horizon(last);
        } else {
            self.prediction = PredictionCache::default();
        }
    }

    /// Advance by the communication step `h` with `input` held constant (ZOH). The caller never
    /// chooses substeps. On error the state is left unchanged.
    pub fn step(&mut self, input: &BearingInput, h: f64) -> Result<(), BearingError> {
        self.step_bounded(input, h, WorkBound::UNBOUNDED)
            .map(|_| ())
    }

    /// [`Self::step`] within a bound on its work: at most `bound.max_substeps` substeps of
    /// [`H_SUB_MAX`] (~3 µs of wall time each; the bisection that locates a mode switch inside
    /// one is bounded by [`EVENT_LEVELS`]). A step within the bound is the same to the bit as
    /// unbounded. A longer one, with `bound.stop_early`, is taken as the step of
    /// `max_substeps · H_SUB_MAX` (what the bound covers), and `Some` of that length is
    /// returned; without, it is refused ([`BearingError::WorkBound`]) and nothing changes.
    /// `None`: the step was taken whole.
    pub fn step_bounded(
        &mut self,
        input: &BearingInput,
        h: f64,
        bound: WorkBound,
    ) -> Result<Option<f64>, BearingError> {
        if !(h.is_finite() && h > 0.0) {
            return self.step_whole(input, h).map(|()| None);
        }
        let max_substeps = bound.max_substeps.max(1);
        let substeps = snap_count(h / H_SUB_MAX).ceil().max(1.0);
        if substeps <= max_substeps as f64 {
            return self.step_whole(input, h).map(|()| None);
        }
        let reach = max_substeps as f64 * H_SUB_MAX;
        if !bound.stop_early {
            return Err(BearingError::WorkBound {
                h,
                substeps,
                substep: H_SUB_MAX,
                max_substeps,
                reach,
            });
        }
        self.step_whole(input, reach).map(|()| Some(reach))
    }

    fn step_whole(&mut self, input: &BearingInput, h: f64) -> Result<(), BearingError> {
        if !h.is_finite() {
            return Err(BearingError::NonFinite {
                what: "step size",
                index: 0,
                value: h,
            });
        }
        if h <= 0.0 {
            return Err(BearingError::InvalidStep { h });
        }
        for (i, &v) in input.contact_force.iter().enumerate() {
            if !v.is_finite() {
                return Err(BearingError::NonFinite {
                    what: "contact_force",
                    index: i,
                    value: v,
                });
            }
        }
        for (i, &v) in input.actuator_disturbance.iter().enumerate() {
            if !v.is_finite() {
                return Err(BearingError::NonFinite {
                    what: "actuator_disturbance",
                    index: i,
                    value: v,
                });
            }
        }
        let n_sub = snap_count(h / H_SUB_MAX).ceil().max(1.0);
        let n_sub_i = n_sub as u64;
        let hs = self.canonical(h / n_sub);
        self.derived.node_min = [f64::NAN; 2];
        self.derived.bound_min = [f64::NAN; 2];
        self.save_checkpoint();
        // A step below the ladder moves ξ by less than the round-off of reading it from z
        // (cond(V) ε of the state): it takes the dense update, which resolves it per component.
        let below_ladder = h < H_LADDER_MIN;
        let dense_only = self.scratch.dense_only;
        self.scratch.dense_only |= below_ladder;
        for axis in 0..2 {
            if self.scratch.dense_only || !self.params.solver.modal_update {
                self.make_physical(axis);
            } else {
                self.enter_modal(axis);
            }
            self.derived.xi[axis].take();
        }
        let h_max_sub = self.canonical(H_SUB_MAX);
        let n_full = snap_count(h / h_max_sub).floor().max(0.0);
        let rem = (h - n_full * h_max_sub).max(0.0);
        let tick = h_max_sub / (1u64 << LADDER_LEVELS) as f64;
        let ticks = if rem <= COUNT_TOL * h {
            0
        } else {
            (rem / tick)
                .floor()
                .clamp(0.0, ((1u64 << LADDER_LEVELS) - 1) as f64) as u64
        };
        // Dyadic steps (an adaptive master's, or 5 µs·k/2^j) are exact in a few ladder pieces;
        // a step of other digits gets discretisations of its own once it repeats (or on the
        // first step: a fixed-step master's first step is its typical one).
        let repeated =
            hs.to_bits() == self.state.last_substep.to_bits() || self.state.last_substep == 0.0;
        if below_ladder || (ticks.count_ones() > 4 && repeated) {
            let slot = self
                .cache
                .slot_for(hs, EVENT_LEVELS, self.state.last_substep);
            for _ in 0..n_sub_i {
                self.substep(input, slot, hs, EVENT_LEVELS, 1 << EVENT_LEVELS);
            }
        } else {
            let slot = self
                .cache
                .slot_for(h_max_sub, LADDER_LEVELS, self.state.last_substep);
            let quiet = self.quiet_possible();
            let mut left = n_full as u64;
            // Substeps to take on the grid before the next try of a long one.
            let mut wait = 0u64;
            let mut backoff = 1u64 << QUIET_MIN_LEVEL;
            while left > 0 {
                if quiet && wait == 0 && left >= 1 << QUIET_MIN_LEVEL {
                    let top = (63 - left.leading_zeros()).min(QUIET_MAX_LEVEL);
                    if let Some(level) = self.quiet_level(input, h_max_sub, top) {
                        self.quiet_substep(input, h_max_sub, level);
                        left -= 1 << level;
                        backoff = 1 << QUIET_MIN_LEVEL;
                        continue;
                    }
                    // A try costs some ten grid substeps: after each failure in a row, twice as
                    // many grid substeps before the next (a function of the step's start, so a
                    // restored state takes the same path).
                    wait = backoff;
                    backoff = (2 * backoff).min(1 << 10);
                }
                self.substep(input, slot, h_max_sub, LADDER_LEVELS, 1 << LADDER_LEVELS);
                left -= 1;
                wait = wait.saturating_sub(1);
            }
            if ticks > 0 {
                self.substep(input, slot, h_max_sub, LADDER_LEVELS, ticks);
            }
        }
        if !below_ladder {
            self.state.last_substep = hs;
        }
        self.state.steps = LastSteps {
            last: h,
            before: self.state.steps.last,
            disturbance: input.actuator_disturbance,
        };
        for axis in 0..2 {
            let running = self.state.running(axis);
            if let Some((i, &v)) = first_non_finite(running) {
                let err = BearingError::NonFinite {
                    what: "state",
                    index: i,
                    value: v,
                };
                self.roll_back();
                self.scratch.dense_only = dense_only;
                return Err(err);
            }
        }
        self.scratch.dense_only = dense_only;
        self.update_prediction_horizon();
        Ok(())
    }

    /// Saves what [`Self::roll_back`] restores, at the start of a step.
    fn save_checkpoint(&mut self) {
        self.checkpoint.clone_from(&self.state);
    }

    /// A failed step: back to the state saved at its start, the caches of the state dropped.
    fn roll_back(&mut self) {
        self.state.clone_from(&self.checkpoint);
        self.derived = Derived::default();
    }

    /// PID control signal u_c of `axis` (eq. (18)) [N]; 0 with the PID disabled.
    pub(crate) fn control_signal(&self, axis: usize) -> f64 {
        if !self.params.control_on {
            return 0.0;
        }
        let mode = self.state.mode[axis];
        match self.state.modal[axis] {
            true => modal_mode(&self.modes, &self.model, mode)
                .map_or(0.0, |mm| mm.u_c(&self.model, &self.state.z[axis], mode)),
            false => self.model.u_c(&self.state.xi[axis], mode),
        }
    }

    /// Applied voltages v_in of the two stacks of an axis [V]: the bias v_max/2 plus and minus
    /// u_c / T, clamped to the amplifier range [0, v_max] (eq. (18)).
    pub(crate) fn stack_voltages(&self, u: f64) -> [f64; 2] {
        let t = self.params.piezo.transform_ratio;
        let vmax = self.params.piezo.max_voltage;
        let vb = 0.5 * vmax;
        [(vb + u / t).clamp(0.0, vmax), (vb - u / t).clamp(0.0, vmax)]
    }

    /// Play operator on each stack's voltage; returns the extra stack force T (v_eff − v_in)
    /// applied over the next substep (eq. (6) with v_c the operator's lag).
    fn hysteresis_correction(&mut self, axis: usize) -> [f64; 2] {
        let t = self.params.piezo.transform_ratio;
        let r = self.params.piezo.hysteresis_width;
        let vin = self.stack_voltages(self.control_signal(axis));
        let mut out = [0.0; 2];
        for side in 0..2 {
            let y = &mut self.state.hysteresis_voltage[axis][side];
            *y = y.clamp(vin[side] - r, vin[side] + r);
            out[side] = t * (*y - vin[side]);
        }
        out
    }

    /// Discretisations built so far in this engine's cache (a cost diagnostic: a dense one is
    /// a matrix exponential, ~0.3 ms, a modal one the blocks' small exponentials, ~20 µs; a
    /// fixed-step run builds a handful and then none).
    pub fn discretisations_built(&self) -> usize {
        self.cache
            .slots
            .iter()
            .map(|s| {
                s.disc.iter().filter(|d| d.get().is_some()).count()
                    + s.modal.iter().filter(|d| d.get().is_some()).count()
            })
            .sum()
    }

    /// Long substeps of quiet phases taken since construction ([`crate::quiet`]; a work
    /// counter, not part of the state).
    pub fn long_substeps_taken(&self) -> u64 {
        self.scratch.long_substeps
    }

    /// Total vapour cavity volume in the four lines [m³] (zero without column separation).
    pub fn cavity_volume(&self) -> f64 {
        self.state.cavity.iter().flatten().sum()
    }

    /// Discrete vapour cavity model at the line nodes, applied after each substep (first-order
    /// splitting of the node's volume balance). A node's liquid compression C·p and its cavity
    /// volume V obey C ṗ − V̇ = q_in − q_out, so C·p − V is what the linear update advances. Where
    /// the updated absolute pressure is below the vapour pressure p_v, or a cavity is open, the
    /// node holds p_v and V takes up the difference, V ← V + C (p_v − p); a V that would turn
    /// negative has collapsed, and its excess compresses the liquid, p = p_v − V/C. The mode is
    /// re-derived, since the end pressures carry the plug contact.
    fn cavitate(&mut self, axis: usize) {
        if self.state.modal[axis] {
            self.cavitate_modal(axis);
            return;
        }
        let m = &self.model;
        let l = &m.layout;
        let p0 = m.static_pressure();
        let p_v = VAPOUR_PRESSURE;
        let x = &mut self.state.xi[axis];
        let cav = &mut self.state.cavity[axis];
        let mut changed = false;
        for (side, ls) in [l.line_l, l.line_r].into_iter().enumerate() {
            for k in 0..l.nn {
                let i = ls + k;
                let v = &mut cav[side * l.nn + k];
                let p = p0 + x[i] / m.scale[i];
                if *v > 0.0 || p < p_v {
                    let c = m.line.node_c[k];
                    let v_new = *v + c * (p_v - p);
                    let p_new = if v_new > 0.0 {
                        *v = v_new;
                        p_v
                    } else {
                        *v = 0.0;
                        p_v - v_new / c
                    };
                    x[i] = (p_new - p0) * m.scale[i];
                    changed = true;
                }
            }
        }
        if changed {
            let next = m.regime_for(&self.state.xi[axis], self.state.mode[axis]);
            self.set_mode(axis, next);
        }
    }

    /// [`Self::cavitate`] of an axis in modal coordinates. With no cavity open, a bound from
    /// ‖z‖ rules out most substeps at the cost of one norm; otherwise each node's pressure is
    /// its row of V times z, and a node held at p_v changes z by the change of its ξ times
    /// its column of V⁻¹ (which leaves the other nodes' ξ as they were, V V⁻¹ = I).
    fn cavitate_modal(&mut self, axis: usize) {
        let m = &self.model;
        let Some(mm) = modal_mode(&self.modes, m, self.state.mode[axis]) else {
            return;
        };
        let p0 = m.static_pressure();
        let p_v = VAPOUR_PRESSURE;
        let cav = &mut self.state.cavity[axis];
        self.derived.node_min[axis] = f64::NAN;
        // The bound carried through the substep's pieces where it rules a node out; else the
        // bound at z, kept for the pieces to come.
        let carried = self.derived.switch_box[axis].map_or(f64::NAN, |b| b.pressure_low);
        let lower = if carried > p_v {
            carried
        } else {
            let lower = p0 + mm.pressure_deviation_bound(&self.state.z[axis]);
            if let Some(b) = &mut self.derived.switch_box[axis] {
                b.pressure_low = lower;
            }
            lower
        };
        self.derived.bound_min[axis] = lower;
        if lower > p_v && !any_open(cav) {
            return;
        }
        let l = &m.layout;
        let z = &mut self.state.z[axis];
        let dp = &mut self.scratch.nodes;
        dp.resize(mm.nodes().len(), 0.0);
        mm.node_pressures(z, dp);
        let mut changed = false;
        let mut p_min = f64::INFINITY;
        for (node, &(i, _)) in mm.nodes().iter().enumerate() {
            let v = &mut cav[node];
            let p = p0 + dp[node];
            if *v > 0.0 || p < p_v {
                let c = m.line.node_c[node % l.nn];
                let v_new = *v + c * (p_v - p);
                let p_new = if v_new > 0.0 {
                    *v = v_new;
                    p_v
                } else {
                    *v = 0.0;
                    p_v - v_new / c
                };
                let delta = (p_new - p) * m.scale[i];
                for (zk, &wk) in z.iter_mut().zip(mm.basis.w_col(i)) {
                    *zk += delta * wk;
                }
                changed = true;
                p_min = p_min.min(p_new);
            } else {
                p_min = p_min.min(p);
            }
        }
        self.derived.node_min[axis] = p_min;
        if changed {
            self.derived.bound_min[axis] = f64::NAN;
            self.derived.switch_box[axis] = None;
            self.derived.xi[axis].take();
            let next = m.regime_of(&mm.switching(m, &self.state.z[axis]), self.state.mode[axis]);
            self.set_mode(axis, next);
        }
    }

    /// Whether this step may take long substeps at all ([`crate::quiet`]): both axes run modal
    /// and nothing is updated per substep besides the linear update (the play operator is).
    fn quiet_possible(&self) -> bool {
        !self.scratch.dense_only
            && self.params.solver.modal_update
            && !self.params.piezo.hysteresis
            && self.state.modal == [true; 2]
    }

    /// The inputs of `axis` over a substep without the play operator.
    fn axis_input(input: &BearingInput, axis: usize) -> [f64; N_INPUTS] {
        [
            input.contact_force[axis],
            input.actuator_disturbance[2 * axis],
            input.actuator_disturbance[2 * axis + 1],
            1.0,
        ]
    }

    /// The longest rung 2^level · `hs` (level from QUIET_MIN_LEVEL to `top`) over which the
    /// quiet bound proves that neither axis can change its mode nor a node reach the vapour
    /// pressure at any time ([`crate::quiet`]); None where not even the shortest. The centres
    /// are made once; the radii grow with the length, so the levels are bisected.
    fn quiet_level(&mut self, input: &BearingInput, hs: f64, top: u32) -> Option<u32> {
        let modes = Arc::clone(&self.modes);
        let quiet = self.quiet.clone();
        let mut axes = Vec::with_capacity(2);
        for axis in 0..2 {
            let mode = self.state.mode[axis];
            let mm = modal_mode(&modes, &self.model, mode)?;
            let qm = quiet.modes[mode.index()]
                .get_or_init(|| QuietMode::new(mm).map(Box::new))
                .as_deref()?;
            if self.params.line.cavitation && any_open(&self.state.cavity[axis]) {
                return None;
            }
            let u = Self::axis_input(input, axis);
            let (margin, pressure) = self.centre(axis, mode, mm, qm, &u);
            // (NaN fails too.)
            if margin.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            axes.push((mm, qm, margin, pressure));
        }
        let (mut lo, mut hi) = (QUIET_MIN_LEVEL, top);
        let mut best = None;
        while lo <= hi {
            let mid = (lo + hi).div_ceil(2);
            let h = hs * (1u64 << mid) as f64;
            let fits = axes
                .iter()
                .enumerate()
                .all(|(axis, &(mm, qm, margin, pressure))| {
                    let sc = &mut self.scratch;
                    let z = &self.state.z[axis];
                    if !qm.radii(z, &sc.centre_z[axis], &sc.g[axis], h, &mut sc.radii) {
                        return false;
                    }
                    let (w, wp) = mm.changes(&sc.radii, &sc.zeros);
                    let slack = 1.0 + 1e-9;
                    let low = pressure - wp * slack;
                    (w * slack).partial_cmp(&margin) == Some(std::cmp::Ordering::Less)
                        && (!self.params.line.cavitation
                            || low.partial_cmp(&VAPOUR_PRESSURE)
                                == Some(std::cmp::Ordering::Greater))
                });
            if fits {
                best = Some(mid);
                lo = mid + 1;
            } else if mid == QUIET_MIN_LEVEL {
                break;
            } else {
                hi = mid - 1;
            }
        }
        best
    }

    /// Advance both axes by one exact substep of 2^level · `hs`, where [`Self::quiet_level`]
    /// proved it quiet.
    fn quiet_substep(&mut self, input: &BearingInput, hs: f64, level: u32) {
        let h = hs * (1u64 << level) as f64;
        let modes = Arc::clone(&self.modes);
        let quiet = self.quiet.clone();
        for axis in 0..2 {
            let mode = self.state.mode[axis];
            let Some(mm) = modal_mode(&modes, &self.model, mode) else {
                return;
            };
            let idx = mode.index() * (QUIET_MAX_LEVEL as usize + 1) + level as usize;
            let st = quiet.steps[idx].get_or_init(|| Box::new(mm.basis.step(h)));
            let u = Self::axis_input(input, axis);
            st.apply(&self.state.z[axis], &u, &mut self.scratch.b);
            std::mem::swap(&mut self.state.z[axis], &mut self.scratch.b);
            self.derived.xi[axis].take();
            self.derived.switch_box[axis] = None;
            self.derived.node_min[axis] = f64::NAN;
            self.derived.bound_min[axis] = f64::NAN;
        }
        self.scratch.long_substeps += 1;
    }

    /// The centre of the quiet bound of `axis` in `mode` with inputs `u` from its current z,
    /// into `scratch.centre_z[axis]` with the input image in `scratch.g[axis]`: its sure
    /// margin and a lower bound of every absolute node pressure there [Pa].
    fn centre(
        &mut self,
        axis: usize,
        mode: Regime,
        mm: &ModalMode,
        qm: &QuietMode,
        u: &[f64; N_INPUTS],
    ) -> (f64, f64) {
        let sc = &mut self.scratch;
        let (c, g) = (&mut sc.centre_z[axis], &mut sc.g[axis]);
        mm.basis.input_image(u, g);
        qm.centre(&self.state.z[axis], g, c);
        let margin = sure_margin(&self.model, mm, mode, c);
        if !self.params.line.cavitation || margin.is_nan() || margin <= 0.0 {
            return (margin, f64::INFINITY);
        }
        let p0 = self.model.static_pressure();
        // The node bound first (n operations); the exact rows only where it is not far above p_v.
        let cheap = p0 + mm.pressure_deviation_bound(c);
        if cheap > VAPOUR_PRESSURE + 0.5 * (p0 - VAPOUR_PRESSURE) {
            return (margin, cheap);
        }
        sc.nodes.resize(mm.nodes().len(), 0.0);
        mm.node_pressures(c, &mut sc.nodes);
        // The exact rows' round-off at ẑ: within the node bound's 1e-12 of Σ c_k |ẑ_k|.
        let pressure = p0
            + sc.nodes.iter().copied().fold(f64::INFINITY, f64::min)
            + 1e-12 * mm.pressure_deviation_bound(c);
        (margin, pressure)
    }

    /// Advance both axes over `ticks` of `hs / 2^levels` (a whole substep when ticks = 2^levels).
    fn substep(&mut self, input: &BearingInput, slot: usize, hs: f64, levels: usize, ticks: u64) {
        let mut us = [[0.0; N_INPUTS]; 2];
        for (axis, u) in us.iter_mut().enumerate() {
            *u = [
                input.contact_force[axis],
                input.actuator_disturbance[2 * axis],
                input.actuator_disturbance[2 * axis + 1],
                1.0,
            ];
            if self.params.piezo.hysteresis {
                let corr = self.hysteresis_correction(axis);
                u[1] += corr[0];
                u[2] += corr[1];
            }
        }
        let full = ticks == 1 << levels;
        let shared = self.state.mode[0] == self.state.mode[1];
        if full && shared && self.state.modal[0] && self.state.modal[1] {
            self.substep_modal_pair(&us, slot, hs, levels);
        } else if full && shared && !self.state.modal[0] && !self.state.modal[1] {
            // Fast path: both axes in the same mode share Φ; try the full substep.
            let mode = self.state.mode[0];
            let d = disc(&self.cache, &self.model, slot, mode, 0, hs);
            {
                let (s0, s1) = self.state.xi.split_at(1);
                d.apply2(
                    &s0[0],
                    &us[0],
                    &mut self.scratch.a,
                    &s1[0],
                    &us[1],
                    &mut self.scratch.b,
                );
            }
            let ok0 = self.model.regime_for(&self.scratch.a, mode) == mode;
            let ok1 = self.model.regime_for(&self.scratch.b, mode) == mode;
            if ok0 {
                std::mem::swap(&mut self.state.xi[0], &mut self.scratch.a);
            } else {
                self.advance_axis(0, slot, hs, &us[0], levels, ticks);
            }
            if ok1 {
                std::mem::swap(&mut self.state.xi[1], &mut self.scratch.b);
            } else {
                self.advance_axis(1, slot, hs, &us[1], levels, ticks);
            }
        } else {
            for (axis, u) in us.iter().enumerate() {
                self.advance_axis(axis, slot, hs, u, levels, ticks);
            }
        }
        if self.params.line.cavitation {
            for axis in 0..2 {
                self.cavitate(axis);
            }
        }
    }

    /// The modal fast path of [`Self::substep`]: both axes in one mode share its modal step and
    /// rows, so the full substep is tried for both in one pass; an axis whose mode would
    /// change takes [`Self::advance_axis`] (which tries the same full piece first, then
    /// bisects), as it would alone.
    fn substep_modal_pair(
        &mut self,
        us: &[[f64; N_INPUTS]; 2],
        slot: usize,
        hs: f64,
        levels: usize,
    ) {
        let mode = self.state.mode[0];
        let Some(mm) = modal_mode(&self.modes, &self.model, mode) else {
            for (axis, u) in us.iter().enumerate() {
                self.advance_axis(axis, slot, hs, u, levels, 1 << levels);
            }
            return;
        };
        let st = modal_step(&self.cache, mm, slot, mode, 0, hs);
        let (z0, z1) = (&self.state.z[0], &self.state.z[1]);
        st.apply2(
            [z0, z1],
            [&us[0], &us[1]],
            [&mut self.scratch.a, &mut self.scratch.b],
        );
        let m = &self.model;
        let (r0, b0) = regime_at(
            m,
            mm,
            mode,
            z0,
            &self.scratch.a,
            self.derived.switch_box[0].as_ref(),
        );
        let (r1, b1) = regime_at(
            m,
            mm,
            mode,
            z1,
            &self.scratch.b,
            self.derived.switch_box[1].as_ref(),
        );
        let ok = [r0 == mode, r1 == mode];
        // Axis 1's candidate first: advance_axis works in scratch2.
        if ok[1] {
            std::mem::swap(&mut self.state.z[1], &mut self.scratch.b);
            self.derived.switch_box[1] = Some(b1);
        }
        if ok[0] {
            std::mem::swap(&mut self.state.z[0], &mut self.scratch.a);
            self.derived.switch_box[0] = Some(b0);
        } else {
            self.advance_axis(0, slot, hs, &us[0], levels, 1 << levels);
        }
        if !ok[1] {
            self.advance_axis(1, slot, hs, &us[1], levels, 1 << levels);
        }
    }

    /// Advance one axis over `total` ticks of `hs / 2^levels` in the largest dyadic pieces that
    /// fit; a piece that changes the mode is bisected until it is at most hs / 2^EVENT_LEVELS.
    fn advance_axis(
        &mut self,
        axis: usize,
        slot: usize,
        hs: f64,
        u: &[f64; N_INPUTS],
        levels: usize,
        total: u64,
    ) {
        let mut remaining = total;
        let mut min_level = 0usize;
        while remaining > 0 {
            // largest piece 2^(levels - level) <= remaining with level >= min_level
            let mut level = min_level;
            while (1u64 << (levels - level)) > remaining {
                level += 1;
            }
            let piece = 1u64 << (levels - level);
            let mode = self.state.mode[axis];
            let modal = if self.state.modal[axis] {
                modal_mode(&self.modes, &self.model, mode)
            } else {
                None
            };
            let mut new_box = None;
            let next = match modal {
                Some(mm) => {
                    let st = modal_step(&self.cache, mm, slot, mode, level, hs);
                    st.apply(&self.state.z[axis], u, &mut self.scratch.b);
                    let old_box = self.derived.switch_box[axis].as_ref();
                    let (next, b) = regime_at(
                        &self.model,
                        mm,
                        mode,
                        &self.state.z[axis],
                        &self.scratch.b,
                        old_box,
                    );
                    new_box = Some(b);
                    next
                }
                None => {
                    let d = disc(&self.cache, &self.model, slot, mode, level, hs);
                    d.apply(&self.state.xi[axis], u, &mut self.scratch.a);
                    self.model.regime_for(&self.scratch.a, mode)
                }
            };
            let modal = modal.is_some();
            let accept = |this: &mut Self| {
                if modal {
                    std::mem::swap(&mut this.state.z[axis], &mut this.scratch.b);
                    this.derived.switch_box[axis] = new_box;
                } else {
                    std::mem::swap(&mut this.state.xi[axis], &mut this.scratch.a);
                }
            };
            if next == mode {
                accept(self);
                remaining -= piece;
            } else if level < EVENT_LEVELS.min(levels) {
                min_level = level + 1;
            } else {
                accept(self);
                remaining -= piece;
                self.set_mode(axis, next);
                min_level = 0;
            }
        }
    }
}

#[cfg(test)]
mod validate_state_tests {
    use super::*;

    impl ActiveAuxiliaryBearing {
        /// The running state of `axis`, z or ξ.
        fn running_mut(&mut self, axis: usize) -> &mut Vec<f64> {
            self.derived.xi[axis].take();
            self.derived.switch_box[axis] = None;
            match self.state.modal[axis] {
                true => &mut self.state.z[axis],
                false => &mut self.state.xi[axis],
            }
        }
    }

    fn running() -> ActiveAuxiliaryBearing {
        let mut p = BearingParams::default();
        p.piezo.hysteresis = true;
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let u = BearingInput {
            contact_force: [1500.0, -700.0],
            actuator_disturbance: [0.0; 4],
        };
        for _ in 0..200 {
            b.step(&u, 1e-5).unwrap();
        }
        b
    }

    /// An axis index other than 0 and 1 is an error, not silently the y axis.
    #[test]
    fn an_unknown_axis_is_an_error() {
        let mut b = running();
        assert!(b.axis_state(1).is_ok());
        assert_eq!(b.axis_state(2), Err(BearingError::UnknownAxis(2)));
        assert!(b.axis_state_physical(7).is_err());
        let n = b.model.layout.n;
        assert_eq!(
            b.set_axis_state_physical(2, &vec![0.0; n]),
            Err(BearingError::UnknownAxis(2))
        );
    }

    /// Each kind of corruption, applied to a valid state: refused by `validate_state` with a
    /// message naming it, and by deserialisation.
    #[test]
    fn a_valid_state_passes_and_each_corruption_is_refused() {
        let b = running();
        b.validate_state().unwrap();
        let n = b.model.layout.n;
        type Corrupt = fn(&mut ActiveAuxiliaryBearing);
        let cases: [(&str, Corrupt); 14] = [
            ("parameter", |b| b.params.seal.stiffness = f64::NAN),
            ("entries", |b| b.running_mut(1).push(0.0)),
            ("entries", |b| {
                b.state.cavity[0].pop();
            }),
            ("not finite", |b| b.running_mut(0)[3] = f64::INFINITY),
            ("not finite", |b| b.state.cavity[1][0] = f64::NAN),
            ("negative cavity", |b| b.state.cavity[0][1] = -1e-12),
            ("mode", |b| b.state.mode[1].sat = 2),
            ("mode", |b| b.state.mode[0].stop = -2),
            ("hysteresis", |b| b.state.hysteresis_voltage[0][1] = 1e9),
            ("hysteresis", |b| {
                b.state.hysteresis_voltage[1][0] = f64::NAN
            }),
            ("last substep", |b| b.state.last_substep = -1e-6),
            ("last steps", |b| b.state.steps.last = f64::NAN),
            ("last steps", |b| b.state.steps.before = -1e-6),
            ("last disturbance", |b| {
                b.state.steps.disturbance[2] = f64::INFINITY
            }),
        ];
        for (what, corrupt) in cases {
            let mut c = b.clone();
            corrupt(&mut c);
            let e = c.validate_state().unwrap_err().to_string();
            assert!(e.contains(what), "{what}: {e}");
            let bytes = postcard::to_allocvec(&c).unwrap();
            assert!(
                postcard::from_bytes::<ActiveAuxiliaryBearing>(&bytes).is_err(),
                "{what}: deserialised"
            );
        }
        assert_eq!(b.xi(0).len(), n);
        let bytes = postcard::to_allocvec(&b).unwrap();
        postcard::from_bytes::<ActiveAuxiliaryBearing>(&bytes)
            .unwrap()
            .validate_state()
            .unwrap();
    }
}

#[cfg(test)]
mod failed_step_tests {
    use super::*;

    /// A step that fails (a state near f64::MAX overflows in its first product) leaves the
    /// engine as it was, byte for byte in its serialised state, also when its length is not
    /// the last step's: the substep it was taken at is not remembered (it was, and chose the
    /// discretisations of the steps after the retry).
    #[test]
    fn a_failed_step_of_another_length_leaves_the_engine_as_it_was() {
        let mut b = ActiveAuxiliaryBearing::new(&BearingParams::default()).unwrap();
        let input = BearingInput {
            contact_force: [500.0, -100.0],
            ..BearingInput::default()
        };
        for _ in 0..50 {
            b.step(&input, 1e-6).unwrap();
        }
        let n = b.model.layout.n;
        b.set_axis_state_physical(1, &vec![1e306; n]).unwrap();
        let before = postcard::to_allocvec(&b).unwrap();
        for h in [3e-6, 1e-6, 7.3e-6] {
            assert!(
                b.step(&input, h).is_err(),
                "a step of {h} s should overflow"
            );
            assert_eq!(postcard::to_allocvec(&b).unwrap(), before, "after {h} s");
        }
    }
}

#[cfg(test)]
mod work_bound_tests {
    use super::*;

    /// Within its bound a step is the unbounded one to the bit; beyond it, allowed to end
    /// early, it is the step the bound covers (bound · H_SUB_MAX), to the bit; not allowed, it
    /// is refused with nothing changed.
    #[test]
    fn a_bounded_step_is_the_unbounded_one_or_the_step_the_bound_covers() {
        let p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        let input = BearingInput {
            contact_force: [300.0, -150.0],
            actuator_disturbance: [0.0; 4],
        };
        let base = ActiveAuxiliaryBearing::new(&p).unwrap();
        let bytes = |b: &ActiveAuxiliaryBearing| postcard::to_allocvec(b).unwrap();
        let bound = WorkBound {
            max_substeps: 1000,
            stop_early: false,
        };
        let (mut a, mut b) = (base.clone(), base.clone());
        assert_eq!(a.step_bounded(&input, 5e-3, bound).unwrap(), None);
        b.step(&input, 5e-3).unwrap();
        assert_eq!(bytes(&a), bytes(&b));

        let reach = 1000.0 * H_SUB_MAX;
        let early = WorkBound {
            stop_early: true,
            ..bound
        };
        for h in [1e300, 100.0, 5.0001e-3] {
            let (mut a, mut b) = (base.clone(), base.clone());
            assert_eq!(a.step_bounded(&input, h, early).unwrap(), Some(reach));
            b.step(&input, reach).unwrap();
            assert_eq!(bytes(&a), bytes(&b), "h = {h}");

            let mut c = base.clone();
            let e = c.step_bounded(&input, h, bound).unwrap_err();
            assert!(matches!(e, BearingError::WorkBound { .. }), "{e}");
            assert_eq!(bytes(&c), bytes(&base), "h = {h}");
        }
    }
}
