//! A system with Model Exchange components as one hybrid ODE: the states of every ME component
//! in one vector, connections between ME components as algebraic relations evaluated at every
//! right-hand-side call, Co-Simulation components stepped at the communication points with the
//! ME outputs there, and their outputs held as inputs of the ME components over the next
//! interval.
//!
//! Connections between ME components are evaluated in levels: a connection whose source output
//! depends (by the source FMU's `<ModelStructure>` dependencies) on an input fed by another ME
//! connection comes after it. A cycle of such dependencies is an algebraic loop, refused with
//! the loop spelled out: the master has no algebraic solver.

use super::integrator::{EventEnd, Hybrid, StepEnd};
use super::jacobian::SystemJacobian;
use crate::calls::{self, get_into, group_gets, group_sets, set_from};
use crate::error::{Error, Result};
use crate::fmu::{Interface, StepOutcome, Value, VarType};
use crate::slots::Slots;
use crate::system::{System, VarRef};

/// An event iteration that still asks for updates after this many rounds is refused: FMI 3.0
/// 3.2.4 leaves detecting such a loop to the importer. Superdense time of real models settles
/// in a handful of rounds (one per cascaded mode change).
const MAX_EVENT_ROUNDS: u32 = 100;

/// Grouped Get calls: one per (component, type).
struct Gets {
    ci: usize,
    ty: VarType,
    vrs: Vec<u32>,
    slots: Vec<usize>,
}

/// Grouped Set calls: one per (component, type), each value from a slot.
struct Sets {
    ci: usize,
    ty: VarType,
    vrs: Vec<u32>,
    sources: Vec<usize>,
}

/// A group of [`group_gets`] or [`group_sets`] keyed by (component, type).
type Grouped = Vec<((usize, VarType), Vec<u32>, Vec<usize>)>;

/// The Get calls of the grouped `calls`.
fn gets_of(calls: Grouped) -> Vec<Gets> {
    calls
        .into_iter()
        .map(|((ci, ty), vrs, slots)| Gets { ci, ty, vrs, slots })
        .collect()
}

/// The Set calls of the grouped `calls`.
fn sets_of(calls: Grouped) -> Vec<Sets> {
    calls
        .into_iter()
        .map(|((ci, ty), vrs, sources)| Sets {
            ci,
            ty,
            vrs,
            sources,
        })
        .collect()
}

/// Initialization propagates every connection into any component: every slot read, then
/// every connected input set (as the Co-Simulation coupler does).
impl calls::Exchange for Plant<'_> {
    type Values = Vec<Value>;
    fn system(&mut self) -> &mut System {
        self.sys
    }
    fn values(&self) -> &Vec<Value> {
        &self.values
    }
    fn pass(&mut self) -> Result<()> {
        self.run_gets(Which::All)?;
        let Plant {
            sys,
            values,
            buf,
            init_sets,
            ..
        } = self;
        Self::run_sets(sys, values, buf, init_sets)
    }
}

/// One level of ME-to-ME connections: their sources are read, then their targets set.
struct Level {
    gets: Vec<Gets>,
    sets: Vec<Sets>,
}

/// One ME component's place in the state and indicator vectors.
pub(super) struct MePart {
    pub(super) ci: usize,
    pub(super) x0: usize,
    pub(super) nx: usize,
    z0: usize,
    nz: usize,
}

/// The system as the integrator sees it (see the module doc).
pub(crate) struct Plant<'s> {
    pub sys: &'s mut System,
    me: Vec<MePart>,
    /// Co-Simulation components, in system order.
    cs: Vec<usize>,
    nx: usize,
    nz: usize,
    values: Vec<Value>,
    buf: Vec<Value>,
    levels: Vec<Level>,
    /// Every slot of every component, read at communication points.
    all_gets: Vec<Gets>,
    /// Inputs of each CS component (by position in `cs`).
    cs_sets: Vec<Vec<Sets>>,
    /// Inputs of ME components fed by CS components: held over an interval.
    held_sets: Vec<Sets>,
    /// Every connection into any component (initialization).
    init_sets: Vec<Sets>,
    record_slots: Vec<usize>,
    /// (t, x) last given to the ME components, with the ME connections evaluated there.
    pushed: Option<(f64, Vec<f64>)>,
    xbuf: Vec<f64>,
    /// Time of the last communication point.
    t_last: f64,
    /// Number of connections between ME components.
    n_me_connections: usize,
    /// Slots that changed on the last confirming pass (reused buffer).
    confirm: Vec<usize>,
    undeclared_noted: bool,
    /// The Jacobian assembled from the components' blocks.
    pub(super) jac: SystemJacobian,
    /// What the user should know about the run.
    pub notes: Vec<String>,
}

impl<'s> Plant<'s> {
    /// Lay out the states, connections and recording of `sys`; refuses an algebraic loop
    /// among its ME components.
    pub(super) fn new(sys: &'s mut System, record: &[VarRef]) -> Result<Self> {
        let n = sys.components.len();
        let is_me: Vec<bool> = sys
            .components
            .iter()
            .map(|c| c.instance.interface() == Interface::ModelExchange)
            .collect();
        let mut me = Vec::new();
        let (mut nx, mut nz) = (0, 0);
        for (ci, c) in sys.components.iter().enumerate() {
            if is_me[ci] {
                let (a, b) = (
                    c.instance.n_continuous_states(),
                    c.instance.n_event_indicators(),
                );
                me.push(MePart {
                    ci,
                    x0: nx,
                    nx: a,
                    z0: nz,
                    nz: b,
                });
                nx += a;
                nz += b;
            }
        }
        let cs: Vec<usize> = (0..n).filter(|&ci| !is_me[ci]).collect();

        let (slots, src, record_slots) = Slots::of(sys, record)?;
        let slot_list = slots.keys();

        let levels = me_levels(sys, &is_me, &src)?;
        let n_me_connections = sys
            .connections
            .iter()
            .filter(|c| is_me[c.from_comp] && is_me[c.to_comp])
            .count();
        let all_gets = gets_of(group_gets(
            slot_list
                .iter()
                .enumerate()
                .map(|(s, k)| ((k.0, k.2), k.1, s)),
        ));
        let sets_into = |pred: &dyn Fn(usize, usize) -> bool| {
            sets_of(group_sets(
                sys.connections
                    .iter()
                    .zip(&src)
                    .filter(|(c, _)| pred(c.from_comp, c.to_comp))
                    .map(|(c, &s)| ((c.to_comp, c.ty), c.to_vr, s)),
            ))
        };
        let cs_sets = cs.iter().map(|&ci| sets_into(&|_, to| to == ci)).collect();
        let held_sets = sets_into(&|from, to| !is_me[from] && is_me[to]);
        let init_sets = sets_into(&|_, _| true);
        let values = slots.zero_values();
        let me_links: Vec<(usize, u32, usize, u32, usize)> = sys
            .connections
            .iter()
            .zip(&src)
            .filter(|(c, _)| is_me[c.from_comp] && is_me[c.to_comp] && c.ty == VarType::Float64)
            .map(|(c, &s)| (c.from_comp, c.from_vr, c.to_comp, c.to_vr, s))
            .collect();
        let jac = SystemJacobian::new(sys, &me, &me_links);
        Ok(Plant {
            sys,
            me,
            cs,
            nx,
            nz,
            values,
            buf: Vec::new(),
            levels,
            all_gets,
            cs_sets,
            held_sets,
            init_sets,
            record_slots,
            pushed: None,
            xbuf: Vec::new(),
            t_last: 0.0,
            n_me_connections,
            confirm: Vec::new(),
            undeclared_noted: false,
            jac,
            notes: Vec::new(),
        })
    }

    fn run_gets(&mut self, which: Which) -> Result<()> {
        let Plant {
            sys,
            values,
            buf,
            levels,
            all_gets,
            ..
        } = self;
        let gets: &[Gets] = match which {
            Which::Level(l) => &levels[l].gets,
            Which::All => all_gets,
            Which::Component(ci) => {
                for g in all_gets.iter().filter(|g| g.ci == ci) {
                    let instance = &mut sys.components[g.ci].instance;
                    get_into(instance, g.ty, &g.vrs, &g.slots, values, buf)?;
                }
                return Ok(());
            }
        };
        for g in gets {
            let instance = &mut sys.components[g.ci].instance;
            get_into(instance, g.ty, &g.vrs, &g.slots, values, buf)?;
        }
        Ok(())
    }

    fn run_sets(
        sys: &mut System,
        values: &[Value],
        buf: &mut Vec<Value>,
        sets: &[Sets],
    ) -> Result<()> {
        for g in sets {
            let instance = &mut sys.components[g.ci].instance;
            set_from(instance, g.ty, &g.vrs, &g.sources, values, buf)?;
        }
        Ok(())
    }

    /// Evaluate the ME-to-ME connections, level by level, then confirm: read their sources
    /// once more, and while a value changed (an output depends on an input its FMU's
    /// `<ModelStructure>` does not declare), set and read again, so that the right-hand side
    /// is a function of (t, x) whatever the declarations say. A chain of n connections
    /// settles in n passes; one that does not is an undeclared algebraic loop.
    fn propagate(&mut self) -> Result<()> {
        for l in 0..self.levels.len() {
            self.run_gets(Which::Level(l))?;
            let Plant {
                sys,
                values,
                buf,
                levels,
                ..
            } = self;
            Self::run_sets(sys, values, buf, &levels[l].sets)?;
        }
        if self.levels.is_empty() {
            return Ok(());
        }
        let max_passes = self.n_me_connections + 1;
        for pass in 0..=max_passes {
            let before = std::mem::take(&mut self.confirm);
            let mut now = before;
            now.clear();
            for l in 0..self.levels.len() {
                for g in &self.levels[l].gets {
                    self.sys.components[g.ci]
                        .instance
                        .get(g.ty, &g.vrs, &mut self.buf)?;
                    for (k, &s) in g.slots.iter().enumerate() {
                        if self.values[s] != self.buf[k] {
                            now.push(s);
                            self.values[s] = self.buf[k].clone();
                        }
                    }
                }
            }
            let changed = !now.is_empty();
            self.confirm = now;
            if !changed {
                return Ok(());
            }
            if pass == max_passes {
                return Err(Error::system(
                    "Model Exchange: the connections between ME components do not settle: an \
                     algebraic loop that the FMUs' ModelStructure does not declare",
                ));
            }
            if !self.undeclared_noted {
                self.undeclared_noted = true;
                self.notes.push(
                    "an output of a Model Exchange component changed with an input that its \
                     ModelStructure does not list among the output's dependencies; the master \
                     evaluates the connections until they settle (one more pass per such \
                     dependency)"
                        .to_string(),
                );
            }
            for l in 0..self.levels.len() {
                let Plant {
                    sys,
                    values,
                    buf,
                    levels,
                    ..
                } = self;
                Self::run_sets(sys, values, buf, &levels[l].sets)?;
            }
        }
        Ok(())
    }

    /// Give (t, x) to every ME component and evaluate the ME connections there (skipped when
    /// that is where they already are).
    fn push(&mut self, t: f64, x: &[f64]) -> Result<()> {
        if let Some((tp, xp)) = &self.pushed {
            if *tp == t && xp.as_slice() == x {
                return Ok(());
            }
        }
        self.pushed = None;
        for p in &self.me {
            let inst = &mut self.sys.components[p.ci].instance;
            inst.set_time(t)?;
            inst.set_continuous_states(&x[p.x0..p.x0 + p.nx])?;
        }
        self.propagate()?;
        self.pushed = Some((t, x.to_vec()));
        Ok(())
    }

    /// Event iteration of the ME components, in Event Mode: update until no component asks
    /// for another round and the connections between them have settled.
    fn event_iteration(&mut self, t: f64) -> Result<EventEnd> {
        let mut end = EventEnd::default();
        let mut rounds = 0;
        loop {
            rounds += 1;
            if rounds > MAX_EVENT_ROUNDS {
                return Err(Error::system(format!(
                    "Model Exchange: the event iteration at t={t} did not settle in \
                     {MAX_EVENT_ROUNDS} rounds"
                )));
            }
            let mut again = false;
            for i in 0..self.me.len() {
                let ci = self.me[i].ci;
                let info = self.sys.components[ci].instance.update_discrete_states()?;
                again |= info.discrete_states_need_update;
                end.terminate |= info.terminate_simulation;
                if let Some(te) = info.next_event_time {
                    end.next_event_time = Some(end.next_event_time.map_or(te, |m: f64| m.min(te)));
                }
            }
            if end.terminate {
                break;
            }
            let before = self.values.clone();
            self.propagate()?;
            if !again && before == self.values {
                break;
            }
        }
        for p in &self.me {
            self.sys.components[p.ci]
                .instance
                .enter_continuous_time_mode()?;
        }
        Ok(end)
    }

    fn read_states(&mut self, x: &mut [f64]) -> Result<()> {
        for p in &self.me {
            self.sys.components[p.ci]
                .instance
                .get_continuous_states(&mut x[p.x0..p.x0 + p.nx])?;
        }
        Ok(())
    }

    /// Initialize every component (parameters, initialization mode with the connections
    /// propagated until they settle, the ME components' first event iteration): the states,
    /// their nominals and the first time event.
    pub(crate) fn initialize(
        &mut self,
        start: f64,
        stop: f64,
    ) -> Result<(Vec<f64>, Vec<f64>, Option<f64>)> {
        calls::initialize(self, start, stop)?;
        let end = self.event_iteration(start)?;
        if end.terminate {
            return Err(Error::system(format!(
                "a Model Exchange component asked to terminate during initialization (t={start})"
            )));
        }
        let mut x = vec![0.0; self.nx];
        self.read_states(&mut x)?;
        let mut nominals = vec![1.0; self.nx];
        for p in &self.me {
            self.sys.components[p.ci]
                .instance
                .get_nominals(&mut nominals[p.x0..p.x0 + p.nx])?;
        }
        for v in &mut nominals {
            // FMI 3.0 2.4.7.4: a nominal is positive; an FMU that reports 0 or garbage gets 1.
            if !(v.is_finite() && *v > 0.0) {
                *v = 1.0;
            }
        }
        self.jac.set_nominals(&nominals);
        self.push(start, &x)?;
        self.run_gets(Which::All)?;
        self.t_last = start;
        let Plant {
            sys,
            values,
            buf,
            held_sets,
            ..
        } = self;
        Self::run_sets(sys, values, buf, held_sets)?;
        Ok((x, nominals, end.next_event_time))
    }

    /// The recorded values, as last read.
    pub(super) fn recorded(&self) -> Vec<Value> {
        self.record_slots
            .iter()
            .map(|&s| self.values[s].clone())
            .collect()
    }

    /// At a communication point `t` with ME states `x`: read the ME outputs, step the
    /// Co-Simulation components from the last point to `t` with them (Gauss-Seidel: each gets
    /// the latest outputs), hold their outputs as ME inputs. `Err` for a discard (this path
    /// has no rollback); `Ok(Some(name))` when a component asked to terminate;
    /// `Ok(None)` otherwise; the flag says whether ME inputs changed.
    pub(crate) fn communication_point(
        &mut self,
        t: f64,
        x: &[f64],
    ) -> Result<(Option<String>, bool)> {
        self.push(t, x)?;
        for p in 0..self.me.len() {
            let ci = self.me[p].ci;
            self.run_gets(Which::Component(ci))?;
        }
        let h = t - self.t_last;
        let mut stop = None;
        if h > 0.0 {
            for k in 0..self.cs.len() {
                let ci = self.cs[k];
                {
                    let Plant {
                        sys,
                        values,
                        buf,
                        cs_sets,
                        ..
                    } = self;
                    Self::run_sets(sys, values, buf, &cs_sets[k])?;
                }
                match self.sys.components[ci]
                    .instance
                    .do_step(self.t_last, h, true)?
                {
                    StepOutcome::Done => {}
                    StepOutcome::Discard => {
                        let c = &self.sys.components[ci];
                        return Err(Error::system(format!(
                            "{} discarded the step at t={} (h={h}); the Model Exchange master \
                             does not roll Co-Simulation components back: try a smaller --step",
                            c.name, self.t_last
                        )));
                    }
                    StepOutcome::Terminate { time } => {
                        stop = Some(format!("{} at t={time}", self.sys.components[ci].name));
                    }
                }
                self.run_gets(Which::Component(ci))?;
            }
        }
        self.t_last = t;
        // Hold the new Co-Simulation outputs as ME inputs over the next interval.
        let mut changed = false;
        {
            let Plant {
                sys,
                values,
                buf,
                held_sets,
                ..
            } = self;
            for g in held_sets.iter() {
                let mut now = Vec::new();
                sys.components[g.ci].instance.get(g.ty, &g.vrs, &mut now)?;
                buf.clear();
                buf.extend(g.sources.iter().map(|&s| values[s].clone()));
                if now != *buf {
                    changed = true;
                    sys.components[g.ci].instance.set(g.ty, &g.vrs, buf)?;
                }
            }
        }
        if changed {
            self.pushed = None;
        }
        Ok((stop, changed))
    }

    pub(crate) fn n_me(&self) -> usize {
        self.me.len()
    }

    /// Number of Co-Simulation components.
    pub(crate) fn n_cs(&self) -> usize {
        self.cs.len()
    }
}

#[derive(Clone, Copy)]
enum Which {
    Level(usize),
    All,
    Component(usize),
}

/// The levels of the ME-to-ME connections (see the module doc); an algebraic loop is an error.
fn me_levels(sys: &System, is_me: &[bool], src: &[usize]) -> Result<Vec<Level>> {
    let conns: Vec<usize> = (0..sys.connections.len())
        .filter(|&k| {
            let c = &sys.connections[k];
            is_me[c.from_comp] && is_me[c.to_comp]
        })
        .collect();
    // deps[i]: the ME connections (positions in `conns`) that must be evaluated before
    // conns[i]: those into the source component, on an input its source output depends on.
    let var = |ci: usize, name: &str| sys.components[ci].md().variable_index(name);
    let mut deps: Vec<Vec<usize>> = vec![Vec::new(); conns.len()];
    for (i, &k) in conns.iter().enumerate() {
        let c = &sys.connections[k];
        let md = sys.components[c.from_comp].md();
        let Some(out) = var(c.from_comp, &c.from.variable) else {
            continue;
        };
        for (j, &kk) in conns.iter().enumerate() {
            let d = &sys.connections[kk];
            if d.to_comp != c.from_comp {
                continue;
            }
            if let Some(inp) = var(d.to_comp, &d.to.variable) {
                if md.output_depends_on(out, inp) {
                    deps[i].push(j);
                }
            }
        }
    }
    // Depth-first levels; a grey node met again closes a loop.
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done(usize),
    }
    fn visit(
        i: usize,
        deps: &[Vec<usize>],
        mark: &mut [Mark],
        path: &mut Vec<usize>,
    ) -> std::result::Result<usize, Vec<usize>> {
        match mark[i] {
            Mark::Done(l) => return Ok(l),
            Mark::Open => {
                let start = path.iter().position(|&p| p == i).unwrap_or(0);
                return Err(path[start..].to_vec());
            }
            Mark::New => {}
        }
        mark[i] = Mark::Open;
        path.push(i);
        let mut level = 0;
        for &j in &deps[i] {
            level = level.max(visit(j, deps, mark, path)? + 1);
        }
        path.pop();
        mark[i] = Mark::Done(level);
        Ok(level)
    }
    let mut mark = vec![Mark::New; conns.len()];
    let mut level_of = vec![0; conns.len()];
    for (i, level) in level_of.iter_mut().enumerate() {
        let mut path = Vec::new();
        match visit(i, &deps, &mut mark, &mut path) {
            Ok(l) => *level = l,
            Err(cycle) => {
                let names: Vec<String> = cycle
                    .iter()
                    .rev()
                    .map(|&p| {
                        let c = &sys.connections[conns[p]];
                        format!("{} -> {}", c.from, c.to)
                    })
                    .collect();
                return Err(Error::system(format!(
                    "algebraic loop between Model Exchange components: {} (each output depends \
                     directly on the input before it, by the FMUs' ModelStructure); the master \
                     cannot solve it: run one of these components as Co-Simulation \
                     (--interface NAME=cs)",
                    names.join(", ")
                )));
            }
        }
    }
    let n_levels = level_of.iter().map(|l| l + 1).max().unwrap_or(0);
    let mut levels = Vec::with_capacity(n_levels);
    for l in 0..n_levels {
        let members: Vec<usize> = (0..conns.len()).filter(|&i| level_of[i] == l).collect();
        let gets = gets_of(group_gets(members.iter().map(|&i| {
            let c = &sys.connections[conns[i]];
            ((c.from_comp, c.ty), c.from_vr, src[conns[i]])
        })));
        let sets = sets_of(group_sets(members.iter().map(|&i| {
            let c = &sys.connections[conns[i]];
            ((c.to_comp, c.ty), c.to_vr, src[conns[i]])
        })));
        levels.push(Level { gets, sets });
    }
    Ok(levels)
}

impl Hybrid for Plant<'_> {
    fn n_states(&self) -> usize {
        self.nx
    }
    fn n_indicators(&self) -> usize {
        self.nz
    }
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        self.push(t, x)?;
        for p in &self.me {
            self.sys.components[p.ci]
                .instance
                .get_derivatives(&mut dx[p.x0..p.x0 + p.nx])?;
        }
        Ok(())
    }
    fn jacobian_pattern(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        Some((self.jac.row_ptr.clone(), self.jac.cols.clone()))
    }
    fn eval_jacobian(&mut self, t: f64, x: &[f64]) -> Result<()> {
        self.push(t, x)?;
        let Plant {
            sys, values, jac, ..
        } = self;
        jac.evaluate(sys, x, values)
    }
    fn jacobian_times(&self, v: &[f64], y: &mut [f64]) {
        self.jac.mul(v, y);
    }
    fn indicators(&mut self, t: f64, x: &[f64], z: &mut [f64]) -> Result<()> {
        self.push(t, x)?;
        for p in &self.me {
            self.sys.components[p.ci]
                .instance
                .get_event_indicators(&mut z[p.z0..p.z0 + p.nz])?;
        }
        Ok(())
    }
    fn completed_step(&mut self, t: f64, x: &[f64]) -> Result<StepEnd> {
        self.push(t, x)?;
        let mut end = StepEnd::default();
        for p in &self.me {
            // noSetFMUStatePriorToCurrentPoint: this master never restores an FMU state.
            let (event, terminate) = self.sys.components[p.ci]
                .instance
                .completed_integrator_step(true)?;
            end.event |= event;
            end.terminate |= terminate;
        }
        Ok(end)
    }
    fn event(&mut self, t: f64, x: &mut [f64]) -> Result<EventEnd> {
        self.push(t, x)?;
        for p in &self.me {
            self.sys.components[p.ci].instance.enter_event_mode()?;
        }
        let end = self.event_iteration(t)?;
        let mut xs = std::mem::take(&mut self.xbuf);
        xs.resize(self.nx, 0.0);
        self.read_states(&mut xs)?;
        x.copy_from_slice(&xs);
        self.xbuf = xs;
        self.pushed = None;
        Ok(end)
    }
}
