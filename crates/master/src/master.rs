//! Master algorithms: fixed-step Jacobi and Gauss-Seidel, and an adaptive communication step
//! with rollback through FMU states.
//!
//! Call order per FMI 3.0 Co-Simulation: set parameters (Instantiated) ->
//! `fmi3EnterInitializationMode` -> propagate outputs to inputs (Get/Set in Initialization Mode)
//! -> `fmi3ExitInitializationMode` -> Get outputs at t0 -> repeat { Set inputs, `fmi3DoStep`,
//! Get outputs } -> `fmi3Terminate`. Outputs are never read between a Set and the next DoStep of
//! the same instance; after a rollback (`fmi3SetFMUState`) the master sets inputs and steps before
//! it reads again, using the outputs it cached at the restored communication point.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use crate::error::{Error, Result};
use crate::fmu::{StepOutcome, Value, VarType};
use crate::slots::{SlotKey, Slots};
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

/// The order in which the components step within one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Order {
    /// Every component from the outputs of the last step: set all inputs, step all, get all.
    Jacobi,
    /// One after another in execution order, each from the outputs its predecessors just gave.
    GaussSeidel,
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
    pub progress: bool,
}

/// Fixed steps: how often a discarded step is halved before the run gives up. 2^-20 of the
/// communication step (1e-6 s of a 1 s step) is far below any step an FMU that accepts small
/// steps at all would need; an FMU that still discards there will discard at any step.
const MAX_HALVINGS: u32 = 20;

/// Adaptive: the default smallest step as a share of the largest ([`Options::min_step`]).
/// Four decades of step adaptation cover a contact event resolved to 1e-4 of the step.
pub(crate) const DEFAULT_MIN_STEP_RATIO: f64 = 1e-4;

/// Adaptive: default relative tolerance on the change of a coupled signal over one step
/// ([`Options::tolerance`]): 0.1 % of the signal's running scale.
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// Relative slack in comparisons of times and step counts: far above the round-off of sums of
/// steps (1e-16 per addition, over up to 1e7 steps) and far below any step ratio that matters.
const TIME_RTOL: f64 = 1e-9;

/// Relative slack of "the output interval is a whole multiple of the step": intervals are
/// given in decimal (1e-5 over 1e-6 is 10.000000000000002 in binary).
const MULTIPLE_RTOL: f64 = 1e-6;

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

/// The progress bar is updated every this many steps (fixed) / accepted steps (adaptive):
/// drawing costs microseconds, a step of the coupled drop about ten.
const PROGRESS_EVERY_FIXED: u64 = 256;
const PROGRESS_EVERY_ADAPTIVE: u32 = 64;
/// Resolution of the progress bar (positions per run).
const PROGRESS_TICKS: u64 = 1000;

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
            progress: true,
        }
    }
}

/// Where recorded rows go.
pub trait Sink {
    fn header(&mut self, names: &[VarRef]) -> Result<()>;
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()>;
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Rows kept in memory as numbers.
#[derive(Debug, Default, Clone)]
pub struct Recording {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

impl Recording {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

impl Sink for Recording {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        self.names = names.iter().map(|n| n.to_string()).collect();
        self.columns = vec![Vec::new(); names.len()];
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.time.push(time);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(v.as_f64());
        }
        Ok(())
    }
}

/// Passes on only some of the recorded columns (by index into the recorded list).
pub struct Select<'a> {
    pub sink: &'a mut dyn Sink,
    pub columns: Vec<usize>,
    buf: Vec<Value>,
}

impl<'a> Select<'a> {
    pub fn new(sink: &'a mut dyn Sink, columns: Vec<usize>) -> Self {
        Select {
            sink,
            columns,
            buf: Vec::new(),
        }
    }
}

impl Sink for Select<'_> {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        let picked: Vec<VarRef> = self.columns.iter().map(|&i| names[i].clone()).collect();
        self.sink.header(&picked)
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.buf.clear();
        self.buf
            .extend(self.columns.iter().map(|&i| values[i].clone()));
        self.sink.row(time, &self.buf)
    }
    fn finish(&mut self) -> Result<()> {
        self.sink.finish()
    }
}

/// Both sinks.
pub struct Tee<'a>(pub &'a mut dyn Sink, pub &'a mut dyn Sink);

impl Sink for Tee<'_> {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        self.0.header(names)?;
        self.1.header(names)
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.0.row(time, values)?;
        self.1.row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        self.0.finish()?;
        self.1.finish()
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

/// One Get call of a component.
enum GetGroup {
    /// Float64 values read straight into the slots `first..first + vrs.len()`.
    Float64 { vrs: Vec<u32>, first: usize },
    /// Values of another type, into the slots `slots` (slot numbers of [`SlotValues::others`]).
    Other {
        ty: VarType,
        vrs: Vec<u32>,
        slots: Vec<usize>,
    },
}

/// One Set call of a component: the source slot of each value, numbered as its type's
/// values in [`SlotValues`] (`floats` for Float64, `others` otherwise).
struct SetGroup {
    ty: VarType,
    vrs: Vec<u32>,
    sources: Vec<usize>,
    /// Float64 sources that are a run of slots `run..run + sources.len()` are set straight
    /// from them. The drop's are: each input group reads the outputs of one Get (slots in
    /// connection order on both sides).
    run: Option<usize>,
}

/// The master's value of every slot. The Float64 slots (every coupling signal of the drop)
/// come first, as plain numbers that the per-step Gets and Sets move without a [`Value`]
/// each, in the order of the Gets, so that a Float64 Get reads into a run of slots; the
/// slots of the other types follow as [`Value`]s. Slot `s` is `floats[s]` below
/// `floats.len()` and `others[s - floats.len()]` from there.
#[derive(Clone, PartialEq)]
struct SlotValues {
    floats: Vec<f64>,
    others: Vec<Value>,
    /// Per peak signal ([`Options::peak_signals`]), its largest value over the steps since the
    /// last row (−∞: none yet); kept here so that a rolled-back step's values leave with it.
    held: Vec<f64>,
}

impl SlotValues {
    fn value(&self, s: usize) -> Value {
        match self.floats.get(s) {
            Some(&x) => Value::Float(x),
            None => self.others[s - self.floats.len()].clone(),
        }
    }

    fn as_f64(&self, s: usize) -> f64 {
        match self.floats.get(s) {
            Some(&x) => x,
            None => self.others[s - self.floats.len()].as_f64(),
        }
    }

    /// A copy into `self`, reusing its buffers.
    fn copy_from(&mut self, other: &SlotValues) {
        self.floats.clone_from(&other.floats);
        self.others.clone_from(&other.others);
        self.held.clone_from(&other.held);
    }
}

enum Step {
    Done,
    Discard(usize),
    Terminate(usize, f64),
}

/// The master's side of a run: one value slot per coupled, recorded or watched variable, and
/// the grouped Get/Set calls that move values between the slots and the components.
struct Coupler<'s> {
    sys: &'s mut System,
    /// Per component, the Gets of every step: the values a connection or an event test reads.
    gets: Vec<Vec<GetGroup>>,
    /// Per component, the Gets of the values that are only recorded: read at output points.
    /// Only the components that have such values, with their index.
    record_gets: Vec<(usize, Vec<GetGroup>)>,
    sets: Vec<Vec<SetGroup>>,
    values: SlotValues,
    /// Scratch of the Gets and Sets: values of any type, and Float64 ones, which take
    /// [`Instance::get_f64`] / [`Instance::set_f64`] without a [`Value`] each.
    buf: Vec<Value>,
    fbuf: Vec<f64>,
    record_slots: Vec<usize>,
    /// Per recorded slot, the index of its peak hold in [`SlotValues::held`], if it is one.
    record_held: Vec<Option<usize>>,
    /// The slot of each peak signal (the order of [`SlotValues::held`]).
    peak_slots: Vec<usize>,
    /// The recorded row handed to the sink, reused from row to row.
    row: Vec<Value>,
    /// (source slot, scale) per connection, for the error estimate
    coupled: Vec<(usize, Option<f64>)>,
    running_max: Vec<f64>,
    event_slots: Vec<usize>,
    order: Order,
}

fn group<T>(items: Vec<(VarType, u32, T)>) -> Vec<(VarType, Vec<u32>, Vec<T>)> {
    let mut out: Vec<(VarType, Vec<u32>, Vec<T>)> = Vec::new();
    for (ty, vr, t) in items {
        match out.iter_mut().find(|g| g.0 == ty) {
            Some(g) => {
                g.1.push(vr);
                g.2.push(t);
            }
            None => out.push((ty, vec![vr], vec![t])),
        }
    }
    out
}

/// The slots renumbered as [`SlotValues`] keeps them, `order[new] = old`, and the number of
/// Float64 slots: the Float64 ones first, by component, each component's every-step ones
/// (`every_step[old]`) before its recorded-only ones, which is the order of the Gets; then the
/// others. Within each of these runs the slots keep their order.
fn slot_order(keys: &[SlotKey], every_step: &[bool], n_components: usize) -> (Vec<usize>, usize) {
    let is_float = |old: usize| keys[old].2 == VarType::Float64;
    let mut order: Vec<usize> = Vec::with_capacity(keys.len());
    for ci in 0..n_components {
        for step in [true, false] {
            order.extend(
                (0..keys.len())
                    .filter(|&old| is_float(old) && keys[old].0 == ci && every_step[old] == step),
            );
        }
    }
    let n_float = order.len();
    order.extend((0..keys.len()).filter(|&old| !is_float(old)));
    (order, n_float)
}

impl<'s> Coupler<'s> {
    fn new(sys: &'s mut System, record: &[VarRef], opts: &Options) -> Result<Self> {
        let (mut slots, coupled_src, record_slots) = Slots::of(sys, record)?;
        let mut event_slots = Vec::new();
        for r in &opts.event_signals {
            let k = sys.resolve(r)?;
            if !k.2.is_float()
                && !matches!(
                    k.2,
                    VarType::Int8 | VarType::Int16 | VarType::Int32 | VarType::Int64
                )
            {
                return Err(Error::system(format!(
                    "event signal `{r}` must be a Float or signed Int variable"
                )));
            }
            event_slots.push(slots.slot(k));
        }
        let mut peak_slots = Vec::new();
        for r in &opts.peak_signals {
            let k = sys.resolve(r)?;
            if !k.2.is_float() {
                return Err(Error::system(format!(
                    "peak signal `{r}` must be a Float variable"
                )));
            }
            let s = slots.slot(k);
            if !record_slots.contains(&s) {
                return Err(Error::system(format!("peak signal `{r}` is not recorded")));
            }
            peak_slots.push(s);
        }
        let keys = slots.keys();
        let n = sys.components.len();
        let mut every_step = vec![false; keys.len()];
        for &s in coupled_src.iter().chain(&event_slots).chain(&peak_slots) {
            every_step[s] = true;
        }
        let (order, n_float) = slot_order(keys, &every_step, n);
        let mut new_of = vec![0; keys.len()];
        for (new, &old) in order.iter().enumerate() {
            new_of[old] = new;
        }
        // Per type, the number of a slot among its type's values.
        let typed = |new: usize| if new < n_float { new } else { new - n_float };
        let gets_of = |ci: usize, step: bool| -> Vec<GetGroup> {
            let items: Vec<(VarType, u32, usize)> = order
                .iter()
                .enumerate()
                .filter(|&(_, &old)| keys[old].0 == ci && every_step[old] == step)
                .map(|(new, &old)| (keys[old].2, keys[old].1, new))
                .collect();
            group(items)
                .into_iter()
                .map(|(ty, vrs, slots)| {
                    if ty == VarType::Float64 {
                        // contiguous by the order above
                        debug_assert!(slots.windows(2).all(|w| w[1] == w[0] + 1));
                        GetGroup::Float64 {
                            vrs,
                            first: slots[0],
                        }
                    } else {
                        GetGroup::Other {
                            ty,
                            vrs,
                            slots: slots.into_iter().map(typed).collect(),
                        }
                    }
                })
                .collect()
        };
        let gets: Vec<Vec<GetGroup>> = (0..n).map(|ci| gets_of(ci, true)).collect();
        let record_gets: Vec<(usize, Vec<GetGroup>)> = (0..n)
            .map(|ci| (ci, gets_of(ci, false)))
            .filter(|(_, groups)| !groups.is_empty())
            .collect();
        let mut sets = Vec::with_capacity(n);
        for ci in 0..n {
            let items: Vec<(VarType, u32, usize)> = sys
                .connections
                .iter()
                .zip(&coupled_src)
                .filter(|(c, _)| c.to_comp == ci)
                .map(|(c, &s)| (c.ty, c.to_vr, typed(new_of[s])))
                .collect();
            sets.push(
                group(items)
                    .into_iter()
                    .map(|(ty, vrs, sources)| {
                        let consecutive = sources.windows(2).all(|w| w[1] == w[0] + 1);
                        let run = (ty == VarType::Float64 && consecutive)
                            .then(|| sources.first().copied())
                            .flatten();
                        SetGroup {
                            ty,
                            vrs,
                            sources,
                            run,
                        }
                    })
                    .collect(),
            );
        }
        let zeros = slots.zero_values();
        let values = SlotValues {
            floats: order[..n_float]
                .iter()
                .map(|&old| zeros[old].as_f64())
                .collect(),
            others: order[n_float..]
                .iter()
                .map(|&old| zeros[old].clone())
                .collect(),
            held: vec![f64::NEG_INFINITY; peak_slots.len()],
        };
        let coupled: Vec<(usize, Option<f64>)> = sys
            .connections
            .iter()
            .zip(&coupled_src)
            .filter(|(c, _)| c.ty != VarType::String)
            .map(|(c, &s)| (new_of[s], c.nominal))
            .collect();
        let record_held: Vec<Option<usize>> = record_slots
            .iter()
            .map(|s| peak_slots.iter().position(|p| p == s))
            .collect();
        let record_slots: Vec<usize> = record_slots.iter().map(|&s| new_of[s]).collect();
        let peak_slots: Vec<usize> = peak_slots.iter().map(|&s| new_of[s]).collect();
        let event_slots: Vec<usize> = event_slots.iter().map(|&s| new_of[s]).collect();
        let running_max = vec![0.0; coupled.len()];
        Ok(Coupler {
            sys,
            gets,
            record_gets,
            sets,
            values,
            buf: Vec::new(),
            fbuf: Vec::new(),
            row: Vec::with_capacity(record_slots.len()),
            record_slots,
            record_held,
            peak_slots,
            coupled,
            running_max,
            event_slots,
            order: opts.algorithm.order(),
        })
    }

    /// The values of component `ci` that the next step needs (connections, event tests).
    fn get_outputs(&mut self, ci: usize) -> Result<()> {
        Self::get_groups(
            self.sys,
            &self.gets[ci],
            ci,
            &mut self.values,
            &mut self.buf,
        )
    }

    /// The recorded-only values of every component, before a row is written (a step does not
    /// need them: reading them at every step cost 13.7 % of the rotor drop, docs/profile.md).
    fn get_recorded(&mut self) -> Result<()> {
        for (ci, groups) in &self.record_gets {
            Self::get_groups(self.sys, groups, *ci, &mut self.values, &mut self.buf)?;
        }
        Ok(())
    }

    fn get_groups(
        sys: &mut System,
        groups: &[GetGroup],
        ci: usize,
        values: &mut SlotValues,
        buf: &mut Vec<Value>,
    ) -> Result<()> {
        let instance = &mut sys.components[ci].instance;
        for g in groups {
            match g {
                GetGroup::Float64 { vrs, first } => {
                    instance.get_f64(vrs, &mut values.floats[*first..*first + vrs.len()])?;
                }
                GetGroup::Other { ty, vrs, slots } => {
                    instance.get(*ty, vrs, buf)?;
                    for (k, &s) in slots.iter().enumerate() {
                        values.others[s] = std::mem::replace(&mut buf[k], Value::Bool(false));
                    }
                }
            }
        }
        Ok(())
    }

    fn set_inputs(&mut self, ci: usize) -> Result<()> {
        let Coupler {
            sys,
            sets,
            values,
            buf,
            fbuf,
            ..
        } = self;
        for g in &sets[ci] {
            if let Some(first) = g.run {
                let run = &values.floats[first..first + g.sources.len()];
                sys.components[ci].instance.set_f64(&g.vrs, run)?;
                continue;
            }
            if g.ty == VarType::Float64 {
                fbuf.clear();
                fbuf.extend(g.sources.iter().map(|&s| values.floats[s]));
                sys.components[ci].instance.set_f64(&g.vrs, fbuf)?;
                continue;
            }
            buf.clear();
            buf.extend(g.sources.iter().map(|&s| values.others[s].clone()));
            sys.components[ci].instance.set(g.ty, &g.vrs, buf)?;
        }
        Ok(())
    }

    fn initialize(&mut self, start: f64, stop: f64) -> Result<()> {
        let params = std::mem::take(&mut self.sys.parameters);
        for (ci, vr, ty, v) in &params {
            self.sys.components[*ci]
                .instance
                .set(*ty, &[*vr], std::slice::from_ref(v))?;
        }
        self.sys.parameters = params;
        for c in &mut self.sys.components {
            c.instance.enter_initialization_mode(start, Some(stop))?;
        }
        // Propagate outputs to inputs until they settle (algebraic loops through
        // initialization): a chain of n components settles in n passes, one more confirms.
        let n = self.sys.components.len();
        for _ in 0..=n {
            let before = self.values.clone();
            for ci in 0..n {
                self.get_outputs(ci)?;
            }
            for ci in 0..n {
                self.set_inputs(ci)?;
            }
            if before == self.values {
                break;
            }
        }
        for c in &mut self.sys.components {
            c.instance.exit_initialization_mode()?;
        }
        for ci in 0..n {
            self.get_outputs(ci)?;
        }
        for (k, &(s, _)) in self.coupled.iter().enumerate() {
            self.running_max[k] = self.values.as_f64(s).abs();
        }
        Ok(())
    }

    /// One communication step of every component from `t` over `h`.
    fn step(&mut self, t: f64, h: f64, no_prior_set: bool) -> Result<Step> {
        let n = self.sys.components.len();
        match self.order {
            Order::Jacobi => {
                for ci in 0..n {
                    self.set_inputs(ci)?;
                }
                for ci in 0..n {
                    match self.sys.components[ci]
                        .instance
                        .do_step(t, h, no_prior_set)?
                    {
                        StepOutcome::Done => {}
                        StepOutcome::Discard => return Ok(Step::Discard(ci)),
                        StepOutcome::Terminate { time } => return Ok(Step::Terminate(ci, time)),
                    }
                }
                for ci in 0..n {
                    self.get_outputs(ci)?;
                }
            }
            Order::GaussSeidel => {
                for ci in 0..n {
                    self.set_inputs(ci)?;
                    match self.sys.components[ci]
                        .instance
                        .do_step(t, h, no_prior_set)?
                    {
                        StepOutcome::Done => {}
                        StepOutcome::Discard => return Ok(Step::Discard(ci)),
                        StepOutcome::Terminate { time } => return Ok(Step::Terminate(ci, time)),
                    }
                    self.get_outputs(ci)?;
                }
            }
        }
        for (k, &s) in self.peak_slots.iter().enumerate() {
            let v = self.values.as_f64(s);
            self.values.held[k] = self.values.held[k].max(v);
        }
        Ok(Step::Done)
    }

    fn save(&mut self) -> Result<()> {
        for c in &mut self.sys.components {
            c.instance.save_state(0)?;
        }
        Ok(())
    }
    fn restore(&mut self, values: &SlotValues) -> Result<()> {
        for c in &mut self.sys.components {
            c.instance.restore_state(0)?;
        }
        self.values.copy_from(values);
        Ok(())
    }

    /// The recorded values now (reads the recorded-only ones from the components first).
    fn recorded(&mut self) -> Result<&[Value]> {
        self.get_recorded()?;
        let Coupler {
            row,
            values,
            record_slots,
            record_held,
            ..
        } = self;
        row.clear();
        row.extend(
            record_slots
                .iter()
                .zip(record_held.iter())
                .map(|(&s, held)| match held {
                    Some(k) => Value::Float(values.held[*k].max(values.as_f64(s))),
                    None => values.value(s),
                }),
        );
        values.held.fill(f64::NEG_INFINITY);
        Ok(row)
    }

    /// Normalised coupling error of the last step (<= 1 is acceptable) and whether the
    /// step crossed an event (contact on/off or a sign change of an event signal).
    fn assess(&mut self, before: &SlotValues, rtol: f64, contact_events: bool) -> (f64, bool) {
        let mut err: f64 = 0.0;
        let mut event = false;
        for (k, &(s, nominal)) in self.coupled.iter().enumerate() {
            let a = before.as_f64(s);
            let b = self.values.as_f64(s);
            if !a.is_finite() || !b.is_finite() {
                err = f64::INFINITY;
                continue;
            }
            let scale = nominal
                .map(f64::abs)
                .unwrap_or(0.0)
                .max(self.running_max[k])
                .max(b.abs());
            if scale > 0.0 {
                err = err.max((b - a).abs() / (rtol * scale));
            }
            if contact_events && ((a == 0.0) != (b == 0.0)) {
                event = true;
            }
        }
        // A contact that begins and ends inside one step leaves every coupled signal at 0 at
        // both ends; an FMU's in-step peak (a peak signal) still rises from the last step's 0.
        // Only the rising edge: the falling one is a coupled signal's, located already, and a
        // peak that falls to 0 a step later says the step before ended out of contact.
        if contact_events {
            for &s in &self.peak_slots {
                if before.as_f64(s) == 0.0 && self.values.as_f64(s) != 0.0 {
                    event = true;
                }
            }
        }
        for &s in &self.event_slots {
            let a = before.as_f64(s);
            let b = self.values.as_f64(s);
            if (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0) {
                event = true;
            }
        }
        (err, event)
    }

    fn accept(&mut self) {
        for (k, &(s, _)) in self.coupled.iter().enumerate() {
            let v = self.values.as_f64(s).abs();
            if v.is_finite() && v > self.running_max[k] {
                self.running_max[k] = v;
            }
        }
    }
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
    let (t0, t1, h) = (opts.start_time, opts.stop_time, opts.step);
    if !(t0.is_finite() && t1.is_finite() && t1 > t0) {
        return Err(Error::system(format!(
            "stop time {t1} must be finite and after start time {t0}"
        )));
    }
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::system(format!("step {h} must be positive")));
    }
    if let Some(d) = opts.output_interval {
        if !(d.is_finite() && d > 0.0) {
            return Err(Error::system(format!(
                "output interval {d} must be positive"
            )));
        }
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
    let mut coupler = Coupler::new(sys, record, opts)?;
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

fn note_step(stats: &mut Stats, h: f64) {
    stats.accepted_steps += 1;
    stats.min_step_taken = stats.min_step_taken.min(h);
    stats.max_step_taken = stats.max_step_taken.max(h);
}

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

fn run_fixed(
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
    let every = match opts.output_interval {
        None => 1,
        Some(d) => {
            let m = d / h;
            if (m - m.round()).abs() > MULTIPLE_RTOL * m.max(1.0) || m.round() < 1.0 {
                return Err(Error::system(format!(
                    "output interval {d} is not a whole multiple of the step {h}"
                )));
            }
            m.round() as u64
        }
    };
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
            let name = coupler.sys.components[ci].name.clone();
            stats.notes.push(format!(
                "{name} asked to terminate the simulation at t={time}"
            ));
            stats.terminated = Some(format!("{name} at t={time}"));
            stats.end_time = t;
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

fn run_adaptive(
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The renumbering is a permutation that puts every Float64 slot first, each
    /// (component, every step or not) Get of them a run in the original order, then the
    /// other types in the original order; the values read back by slot as they were stored.
    #[test]
    fn float_slots_come_first_in_runs_of_their_gets() {
        use VarType::{Boolean, Float64, Int32};
        // (component, vr, type), every step?: interleaved components and types
        let slots: [(SlotKey, bool); 8] = [
            ((1, 10, Float64), true),
            ((0, 20, Float64), true),
            ((1, 11, Int32), true),
            ((0, 21, Float64), false),
            ((1, 12, Float64), true),
            ((0, 22, Float64), true),
            ((0, 23, Boolean), false),
            ((1, 13, Float64), false),
        ];
        let keys: Vec<SlotKey> = slots.iter().map(|s| s.0).collect();
        let every_step: Vec<bool> = slots.iter().map(|s| s.1).collect();
        let (order, n_float) = slot_order(&keys, &every_step, 2);
        assert_eq!(order, [1, 5, 3, 0, 4, 7, 2, 6]);
        assert_eq!(n_float, 6);
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..keys.len()).collect::<Vec<_>>());

        let values = SlotValues {
            floats: (0..n_float).map(|k| k as f64 + 0.5).collect(),
            others: vec![Value::Int(7), Value::Bool(true)],
            held: vec![3.0],
        };
        assert_eq!(values.value(2), Value::Float(2.5));
        assert_eq!(values.as_f64(5), 5.5);
        assert_eq!(values.value(6), Value::Int(7));
        assert_eq!(values.as_f64(7), 1.0);
        let mut copy = SlotValues {
            floats: vec![0.0; n_float],
            others: vec![Value::Int(0), Value::Bool(false)],
            held: vec![f64::NEG_INFINITY],
        };
        copy.copy_from(&values);
        assert!(copy == values);
    }
}
