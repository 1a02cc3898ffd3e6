//! The exchange of values between the master and the components of a Co-Simulation run: one
//! value slot per coupled, recorded or watched variable, the grouped Get/Set calls that move
//! them, the components' steps in Jacobi or Gauss-Seidel [`Order`], state save and restore,
//! and the coupling error of a step. The algorithms ([`crate::algorithm`]) choose the steps.
//!
//!
//! Call order per FMI 3.0 Co-Simulation: set parameters (Instantiated) ->
//! `fmi3EnterInitializationMode` -> propagate outputs to inputs (Get/Set in Initialization Mode)
//! -> `fmi3ExitInitializationMode` -> Get outputs at t0 -> repeat { Set inputs, `fmi3DoStep`,
//! Get outputs } -> `fmi3Terminate`. Outputs are never read between a Set and the next DoStep of
//! the same instance; after a rollback (`fmi3SetFMUState`) the master sets inputs and steps before
//! it reads again, using the outputs it cached at the restored communication point.

use crate::calls::{self, get_into, group_gets, group_sets, set_from};
use crate::error::{Error, Result};
use crate::fmu::{StepOutcome, Value, VarType};
use crate::slots::{SlotKey, Slots};
use crate::system::{System, VarRef};

/// The order in which the components step within one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Order {
    /// Every component from the outputs of the last step: set all inputs, step all, get all.
    Jacobi,
    /// One after another in execution order, each from the outputs its predecessors just gave.
    GaussSeidel,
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
pub(crate) struct SlotValues {
    floats: Vec<f64>,
    others: Vec<Value>,
    /// Per peak signal ([`crate::Options::peak_signals`]), its largest value over the steps since the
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
    pub(crate) fn copy_from(&mut self, other: &SlotValues) {
        self.floats.clone_from(&other.floats);
        self.others.clone_from(&other.others);
        self.held.clone_from(&other.held);
    }
}

/// Initialization propagates every connection: all outputs read, then all inputs set.
impl calls::Exchange for Coupler<'_> {
    type Values = SlotValues;
    fn system(&mut self) -> &mut System {
        self.sys
    }
    fn values(&self) -> &SlotValues {
        &self.values
    }
    fn pass(&mut self) -> Result<()> {
        let n = self.sys.components.len();
        for ci in 0..n {
            self.get_outputs(ci)?;
        }
        for ci in 0..n {
            self.set_inputs(ci)?;
        }
        Ok(())
    }
}

pub(crate) enum Step {
    Done,
    Discard(usize),
    Terminate(usize, f64),
}

/// The master's side of a run: one value slot per coupled, recorded or watched variable, and
/// the grouped Get/Set calls that move values between the slots and the components.
pub(crate) struct Coupler<'s> {
    pub(crate) sys: &'s mut System,
    /// Per component, the Gets of every step: the values a connection or an event test reads.
    gets: Vec<Vec<GetGroup>>,
    /// Per component, the Gets of the values that are only recorded: read at output points.
    /// Only the components that have such values, with their index.
    record_gets: Vec<(usize, Vec<GetGroup>)>,
    sets: Vec<Vec<SetGroup>>,
    pub(crate) values: SlotValues,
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
    /// The slots of the adaptive ladder's signals ([`crate::algorithm::Ladder::signals`]).
    ladder_slots: Vec<usize>,
    order: Order,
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
    pub(crate) fn new(
        sys: &'s mut System,
        record: &[VarRef],
        event_signals: &[VarRef],
        peak_signals: &[VarRef],
        ladder_signals: &[VarRef],
        stepping: Order,
    ) -> Result<Self> {
        let (mut slots, coupled_src, record_slots) = Slots::of(sys, record)?;
        let mut event_slots = Vec::new();
        for r in event_signals {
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
        for r in peak_signals {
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
        let mut ladder_slots = Vec::new();
        for r in ladder_signals {
            let k = sys.resolve(r)?;
            if !k.2.is_float() {
                return Err(Error::system(format!(
                    "ladder signal `{r}` must be a Float variable"
                )));
            }
            ladder_slots.push(slots.slot(k));
        }
        let keys = slots.keys();
        let n = sys.components.len();
        let mut every_step = vec![false; keys.len()];
        for &s in coupled_src
            .iter()
            .chain(&event_slots)
            .chain(&peak_slots)
            .chain(&ladder_slots)
        {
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
            let items = order
                .iter()
                .enumerate()
                .filter(|&(_, &old)| keys[old].0 == ci && every_step[old] == step)
                .map(|(new, &old)| (keys[old].2, keys[old].1, new));
            group_gets(items)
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
            let items = sys
                .connections
                .iter()
                .zip(&coupled_src)
                .filter(|(c, _)| c.to_comp == ci)
                .map(|(c, &s)| (c.ty, c.to_vr, typed(new_of[s])));
            sets.push(
                group_sets(items)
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
        let ladder_slots: Vec<usize> = ladder_slots.iter().map(|&s| new_of[s]).collect();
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
            ladder_slots,
            order: stepping,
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
                    get_into(instance, *ty, vrs, slots, &mut values.others, buf)?;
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
            let instance = &mut sys.components[ci].instance;
            set_from(instance, g.ty, &g.vrs, &g.sources, &values.others, buf)?;
        }
        Ok(())
    }

    pub(crate) fn initialize(&mut self, start: f64, stop: f64) -> Result<()> {
        calls::initialize(self, start, stop)?;
        let n = self.sys.components.len();
        for ci in 0..n {
            self.get_outputs(ci)?;
        }
        for (k, &(s, _)) in self.coupled.iter().enumerate() {
            self.running_max[k] = self.values.as_f64(s).abs();
        }
        Ok(())
    }

    /// One communication step of every component from `t` over `h`.
    pub(crate) fn step(&mut self, t: f64, h: f64, no_prior_set: bool) -> Result<Step> {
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

    pub(crate) fn save(&mut self) -> Result<()> {
        for c in &mut self.sys.components {
            c.instance.save_state(0)?;
        }
        Ok(())
    }
    pub(crate) fn restore(&mut self, values: &SlotValues) -> Result<()> {
        for c in &mut self.sys.components {
            c.instance.restore_state(0)?;
        }
        self.values.copy_from(values);
        Ok(())
    }

    /// The recorded values now (reads the recorded-only ones from the components first).
    pub(crate) fn recorded(&mut self) -> Result<&[Value]> {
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
    pub(crate) fn assess(
        &mut self,
        before: &SlotValues,
        rtol: f64,
        contact_events: bool,
    ) -> (f64, bool) {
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

    /// The ladder's reading of the last step ([`crate::algorithm::Ladder`]) from its signals
    /// (an FMU's in-step peak of its coupling force, 0 while the coupling is idle) alone: whether one rose from 0
    /// or an event signal changed sign (something began inside the step), whether one is
    /// non-zero now (the coupling is active), and the largest relative change of a non-zero
    /// peak over the step against `rtol` (≤ 1: the step follows the peaks' change). The other
    /// coupled signals are left out: what the components report about the step itself (the
    /// bearing's prediction horizon) changes with the step, not with the physics.
    pub(crate) fn assess_peaks(&self, before: &SlotValues, rtol: f64) -> (bool, bool, f64) {
        let (mut rose, mut active, mut err) = (false, false, 0.0f64);
        for &s in &self.ladder_slots {
            let (a, b) = (before.as_f64(s), self.values.as_f64(s));
            if !b.is_finite() {
                return (true, true, f64::INFINITY);
            }
            if a == 0.0 && b != 0.0 {
                rose = true;
            }
            if b != 0.0 {
                active = true;
                err = err.max((b - a).abs() / (rtol * a.abs().max(b.abs())));
            }
        }
        for &s in &self.event_slots {
            let (a, b) = (before.as_f64(s), self.values.as_f64(s));
            if (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0) {
                rose = true;
            }
        }
        (rose, active, err)
    }

    pub(crate) fn accept(&mut self) {
        for (k, &(s, _)) in self.coupled.iter().enumerate() {
            let v = self.values.as_f64(s).abs();
            if v.is_finite() && v > self.running_max[k] {
                self.running_max[k] = v;
            }
        }
    }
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
