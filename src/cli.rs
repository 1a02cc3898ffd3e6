//! The command line: `aab simulate`, `aab info`, `aab demo`, `aab figures`.

use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};

use aab_drop::DropSummary;
use aab_master::{
    Algorithm, CsvSink, Error, Options, Recording, Result, Select, Sink, SummaryExtension, System,
    SystemSpec, Tee, Unpacked, VarRef,
};

#[derive(Parser, Debug)]
#[command(
    name = "aab",
    version = env!("AAB_VERSION"),
    about = "Co-simulation master for FMI 2.0 and FMI 3.0 FMUs (Co-Simulation and Model Exchange), and the rotor drop on active auxiliary bearings"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Co-simulate a system of FMUs (an SSP/SSD file and/or --fmu/--connect/--set).
    Simulate(Box<SimulateArgs>),
    /// Print an FMU's model name, interface, capability flags and variables.
    Info {
        /// The .fmu file (or an unpacked FMU directory).
        fmu: PathBuf,
    },
    /// The main job: rotor drops on two active auxiliary bearings, rigid, passive and controlled.
    Demo(aab_drop::DemoArgs),
    /// Write every figure of the bearing study as <id>.csv and <id>.png.
    Figures {
        #[arg(long, default_value = "out/figures")]
        out: PathBuf,
    },
}

#[derive(Args, Debug, Clone)]
pub struct SimulateArgs {
    /// A system description: SYSTEM.ssp (archive) or SYSTEM.ssd.
    system: Option<PathBuf>,
    /// Add a component NAME, an instance of the FMU at PATH (repeatable).
    #[arg(long = "fmu", value_name = "NAME=PATH")]
    fmus: Vec<String>,
    /// Feed output FROM into input TO, both NAME.VAR (repeatable).
    #[arg(long = "connect", value_name = "NAME.VAR=NAME.VAR")]
    connects: Vec<String>,
    /// Set a parameter or start value before initialization (repeatable).
    #[arg(long = "set", value_name = "NAME.VAR=VALUE")]
    sets: Vec<String>,
    #[arg(long = "start-time", value_name = "T0")]
    start_time: Option<f64>,
    #[arg(long = "stop-time", value_name = "T")]
    stop_time: Option<f64>,
    /// Communication step (adaptive: the initial and largest step; on the ladder of
    /// `--max-step`, the base rung).
    #[arg(long, value_name = "H")]
    step: Option<f64>,
    /// The Co-Simulation algorithm. A system with a Model Exchange component (`--interface`)
    /// runs the Model Exchange path instead, which refuses an algorithm other than the default.
    #[arg(long, default_value = "gauss-seidel", value_parser = parse_algorithm)]
    algorithm: Algorithm,
    /// Adaptive: smallest communication step (default step/1e4).
    #[arg(long = "min-step", value_name = "H")]
    min_step: Option<f64>,
    /// Adaptive: step on the dyadic ladder of steps `--step` × 2^k up to this one (default:
    /// the SSD's `maxStep` when the step is the SSD's, no `--step`; without either, the
    /// error-controlled step of `--tolerance`).
    /// The ladder watches the rotor's in-step contact peaks (docs/coupling.md, "The adaptive
    /// master's ladder").
    #[arg(long = "max-step", value_name = "H")]
    max_step: Option<f64>,
    /// Adaptive ladder: the top rung while a contact is on (default: the SSD's
    /// `activeMaxStep`, else `--step`).
    #[arg(long = "active-max-step", value_name = "H")]
    active_max_step: Option<f64>,
    /// Adaptive ladder: a Float output, NAME.VAR, that is 0 while the coupling is idle
    /// (repeatable; default: the rotor's in-step contact peaks, `rotor.auxBearing{A,B}.
    /// peakContactForce`, where the system has them).
    #[arg(long = "ladder-signal", value_name = "NAME.VAR")]
    ladder_signals: Vec<String>,
    /// Adaptive: relative tolerance on the change of coupled signals per step (default 1e-3;
    /// on the ladder, of its signals while they are non-zero, default 0.1).
    /// Model Exchange: relative tolerance of the solver (default: the ME FMUs'
    /// DefaultExperiment, else 1e-5).
    #[arg(long)]
    tolerance: Option<f64>,
    /// Model Exchange: the Jacobian of the solver's Newton iterations, `assembled` from each
    /// component's blocks (its directional derivatives where it provides them, else
    /// differences of that component alone) or `differenced` over the whole right-hand side.
    #[arg(long = "me-jacobian", value_name = "assembled|differenced", default_value = "assembled",
          value_parser = parse_me_jacobian, action = clap::ArgAction::Set)]
    me_jacobian: bool,
    /// Model Exchange: factorise the Newton matrix `sparse` (on the assembled Jacobian's
    /// pattern) or `dense`.
    #[arg(long = "me-lu", value_name = "sparse|dense", default_value = "sparse",
          value_parser = parse_me_lu)]
    me_lu: aab_master::LinearAlgebra,
    /// Run component NAME through its Model Exchange (`me`) or Co-Simulation (`cs`, the
    /// default) interface (repeatable; `*=me` for every component).
    #[arg(long = "interface", value_name = "NAME=me|cs")]
    interfaces: Vec<String>,
    /// Adaptive: also locate sign changes of this signal, NAME.VAR (repeatable).
    #[arg(long = "event", value_name = "NAME.VAR")]
    events: Vec<String>,
    /// Record this signal, NAME.VAR, as its largest value over the steps since the last row
    /// (read at every step) instead of its value at the row (repeatable). With
    /// `--summary-json` of a rotor drop, and with `--algorithm adaptive` (whose contact events
    /// watch them), RotorAMB's `peakContactForce` outputs are so by themselves.
    #[arg(long = "record-peak", value_name = "NAME.VAR")]
    record_peaks: Vec<String>,
    /// Adaptive: do not locate changes of coupled signals between zero and non-zero.
    #[arg(long = "no-contact-events")]
    no_contact_events: bool,
    /// Fixed steps: save the FMU states every N steps to retry a discarded step (restore,
    /// replay, halve); after a first discard, every step. 1 saves every step.
    #[arg(long = "checkpoint-interval", value_name = "N", default_value_t = aab_master::CHECKPOINT_INTERVAL)]
    checkpoint_interval: u64,
    /// Result file (default: no file, a summary only).
    #[arg(long, value_name = "FILE.csv")]
    output: Option<PathBuf>,
    /// Record this variable instead of every output (repeatable).
    #[arg(long = "record", value_name = "NAME.VAR")]
    records: Vec<String>,
    /// Record only every DT seconds.
    #[arg(long = "output-interval", value_name = "DT")]
    output_interval: Option<f64>,
    /// Write a machine-readable summary (JSON): steps, rejections, discards, events, wall time
    /// and, for a rotor drop (a component `rotor`), the drop metrics of `aab demo`.
    #[arg(long = "summary-json", value_name = "FILE.json")]
    summary_json: Option<PathBuf>,
    /// Pass loggingOn=true to the FMUs and print all their messages.
    #[arg(long)]
    log: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

fn parse_algorithm(s: &str) -> std::result::Result<Algorithm, String> {
    s.parse()
}

fn parse_me_jacobian(s: &str) -> std::result::Result<bool, String> {
    match s.trim() {
        "assembled" => Ok(true),
        "differenced" => Ok(false),
        o => Err(format!("unknown Jacobian `{o}` (assembled, differenced)")),
    }
}

fn parse_me_lu(s: &str) -> std::result::Result<aab_master::LinearAlgebra, String> {
    use aab_master::LinearAlgebra;
    match s.trim() {
        "sparse" => Ok(LinearAlgebra::Sparse),
        "dense" => Ok(LinearAlgebra::Dense),
        o => Err(format!("unknown LU `{o}` (sparse, dense)")),
    }
}

fn split_eq<'a>(s: &'a str, what: &str) -> Result<(&'a str, &'a str)> {
    s.split_once('=')
        .filter(|(a, b)| !a.trim().is_empty() && !b.trim().is_empty())
        .ok_or_else(|| Error::system(format!("`{s}` is not of the form {what}")))
}

/// Build the system spec from the SSP (if any) and the flags; returns the holder of an
/// unpacked SSP archive too.
fn build_spec(args: &SimulateArgs) -> Result<(SystemSpec, Option<aab_master::SspSystem>)> {
    let (mut spec, holder) = match &args.system {
        Some(p) => {
            let s = aab_master::load_ssp(p)?;
            (s.spec.clone(), Some(s))
        }
        None => (SystemSpec::default(), None),
    };
    for f in &args.fmus {
        let (name, path) = split_eq(f, "NAME=PATH")?;
        spec.add_component(name.trim(), Path::new(path.trim()))?;
    }
    for c in &args.connects {
        let (from, to) = split_eq(c, "NAME.VAR=NAME.VAR")?;
        spec.connections
            .push((VarRef::parse(from)?, VarRef::parse(to)?));
    }
    for i in &args.interfaces {
        let (name, kind) = split_eq(i, "NAME=me|cs")?;
        let kind: aab_master::Interface = kind.parse().map_err(Error::system)?;
        if name.trim() == "*" {
            let names: Vec<String> = spec.components.iter().map(|(n, _)| n.clone()).collect();
            spec.interfaces.extend(names.into_iter().map(|n| (n, kind)));
        } else {
            spec.interfaces.push((name.trim().to_string(), kind));
        }
    }
    for s in &args.sets {
        spec.parameters.push(VarRef::parse_assignment(s)?);
    }
    Ok((spec, holder))
}

/// The output interval: the command line's, else the system file's where it is a whole
/// multiple of the step (a system rerun at a longer `--step` than its file's records every
/// step instead of failing), else every step.
fn output_interval(given: Option<f64>, file: Option<f64>, step: f64) -> Option<f64> {
    given.or(file.filter(|&d| {
        let m = d / step;
        m.round() >= 1.0 && (m - m.round()).abs() <= 1e-6 * m
    }))
}

fn simulate(args: &SimulateArgs) -> Result<()> {
    let (spec, _holder) = build_spec(args)?;
    let start = args.start_time.or(spec.start_time).unwrap_or(0.0);
    let stop = args.stop_time.or(spec.stop_time).ok_or_else(|| {
        Error::system("no stop time: give --stop-time T (or a DefaultExperiment in the SSD)")
    })?;
    let step = args.step.or(spec.step).ok_or_else(|| {
        Error::system(
            "no communication step: give --step H (or an org.aab.master annotation in the SSD)",
        )
    })?;
    let mut sys = System::build(&spec, args.log)?;
    let mut record: Vec<VarRef> = if args.records.is_empty() {
        sys.all_outputs()
    } else {
        args.records
            .iter()
            .map(|r| VarRef::parse(r))
            .collect::<Result<_>>()?
    };
    let mut peak_signals = Vec::new();
    for r in &args.record_peaks {
        let r = VarRef::parse(r)?;
        if !record.contains(&r) {
            record.push(r.clone());
        }
        peak_signals.push(r);
    }
    let mut opts = Options {
        algorithm: args.algorithm,
        start_time: start,
        stop_time: stop,
        step,
        min_step: args.min_step,
        tolerance: args.tolerance.unwrap_or(aab_master::DEFAULT_TOLERANCE),
        output_interval: output_interval(args.output_interval, spec.output_interval, step),
        event_signals: args
            .events
            .iter()
            .map(|r| VarRef::parse(r))
            .collect::<Result<_>>()?,
        peak_signals,
        contact_events: !args.no_contact_events,
        checkpoint_interval: args.checkpoint_interval,
        ladder: None,
        progress: !args.quiet,
    };
    // The studies' summary sections (here the drop's metrics) read their own signals, recorded
    // next to the user's and kept apart from the result file.
    let drop = args.summary_json.as_ref().map(|_| DropSummary::of(&sys));
    let mut recorded = record.clone();
    let mut drop_columns = Vec::new();
    for s in drop.iter().flat_map(|d| d.signals()) {
        let i = recorded.iter().position(|r| r == s).unwrap_or_else(|| {
            recorded.push(s.clone());
            recorded.len() - 1
        });
        drop_columns.push(i);
    }
    // The drop's in-step peaks count over every step, whatever the output interval.
    let peaks: Vec<VarRef> = aab_drop::peak_signals()
        .into_iter()
        .chain(aab_drop::validity_signals())
        .collect();
    for s in drop.iter().flat_map(|d| d.signals()) {
        if peaks.contains(s) && !opts.peak_signals.contains(s) {
            opts.peak_signals.push(s.clone());
        }
    }
    // An adaptive run locates a contact that begins and ends inside one step by the rotor's
    // in-step peak rising from zero (a peak signal): a drop's peaks are watched whether or not
    // a summary asks for them, recorded apart from the result file like the summary's signals.
    if opts.algorithm == Algorithm::Adaptive {
        let outputs = sys.all_outputs();
        for s in aab_drop::peak_signals() {
            if outputs.contains(&s) && !opts.peak_signals.contains(&s) {
                if !recorded.contains(&s) {
                    recorded.push(s.clone());
                }
                opts.peak_signals.push(s);
            }
        }
    }
    // The ladder (an SSD's `maxStep`, or --max-step) watches the rotor's in-step contact
    // peaks: 0 out of contact, rising from 0 in the step a contact begins in.
    if opts.algorithm == Algorithm::Adaptive {
        // The SSD's ladder goes with its step: a --step of the user's is the old meaning
        // (the initial and largest step of the error-controlled master) unless --max-step
        // asks for a ladder from it.
        let from_ssd = if args.step.is_none() {
            spec.max_step
        } else {
            None
        };
        if let Some(max_step) = args.max_step.or(from_ssd) {
            let outputs = sys.all_outputs();
            opts.ladder = Some(aab_master::Ladder {
                max_step,
                active_max_step: args
                    .active_max_step
                    .or(spec.active_max_step.filter(|_| args.step.is_none()))
                    .unwrap_or(step),
                tolerance: args
                    .tolerance
                    .unwrap_or(aab_master::DEFAULT_LADDER_TOLERANCE),
                signals: if args.ladder_signals.is_empty() {
                    aab_drop::peak_signals()
                        .into_iter()
                        .filter(|s| outputs.contains(s))
                        .collect()
                } else {
                    args.ladder_signals
                        .iter()
                        .map(|r| VarRef::parse(r))
                        .collect::<Result<_>>()?
                },
            });
        }
    }
    let mut drop_rec = Recording::default();
    let mut to_drop = Select::new(&mut drop_rec, drop_columns);
    let started = std::time::Instant::now();
    let me = sys
        .components
        .iter()
        .any(|c| c.instance.interface() == aab_master::Interface::ModelExchange);
    // The ME path integrates the ME components together and steps the CS ones at its
    // communication points: no coupling algorithm to choose, so an explicit one is refused
    // rather than ignored (the default cannot be told from an explicit gauss-seidel).
    if me && args.algorithm != Algorithm::GaussSeidel {
        return Err(Error::system(format!(
            "--algorithm {} applies to Co-Simulation systems; this one has a Model Exchange \
             component (--interface), which the Model Exchange path runs",
            args.algorithm.name()
        )));
    }
    let me_opts = aab_master::MeOptions {
        start_time: start,
        stop_time: stop,
        step,
        tolerance: args.tolerance.or(spec.tolerance),
        output_interval: opts.output_interval,
        solver: aab_master::SolverChoice {
            assembled: args.me_jacobian,
            linear: args.me_lu,
        },
    };
    let go = |sys: &mut System, sink: &mut dyn Sink| {
        if me {
            aab_master::run_model_exchange(sys, &recorded, &me_opts, sink)
        } else {
            aab_master::run(sys, &recorded, &opts, sink)
        }
    };
    let stats = match &args.output {
        Some(p) => {
            let mut csv = CsvSink::create(p)?;
            let mut to_csv = Select::new(&mut csv, (0..record.len()).collect());
            let mut tee = Tee(&mut to_csv, &mut to_drop);
            go(&mut sys, &mut tee)?
        }
        None => go(&mut sys, &mut to_drop as &mut dyn Sink)?,
    };
    let wall_time = started.elapsed().as_secs_f64();
    for n in &stats.notes {
        eprintln!("aab: note: {n}");
    }
    eprintln!(
        "aab: {} components, {} connections, t={}..{}: {} steps accepted, {} rejected, {} discarded, {} events; step {:.3e}..{:.3e}; {:.2} s{}",
        sys.components.len(),
        sys.connections.len(),
        start,
        stats.end_time,
        stats.accepted_steps,
        stats.rejected_steps,
        stats.discarded_steps,
        stats.events_located,
        stats.min_step_taken,
        stats.max_step_taken,
        wall_time,
        args.output
            .as_ref()
            .map(|p| format!("; wrote {}", p.display()))
            .unwrap_or_default()
    );
    if let Some(p) = &args.summary_json {
        let summary = aab_master::RunSummary {
            format: aab_master::SUMMARY_FORMAT,
            aab_version: env!("AAB_VERSION"),
            components: sys.components.iter().map(|c| c.name.clone()).collect(),
            connections: sys.connections.len(),
            algorithm: if me {
                "model-exchange".into()
            } else {
                args.algorithm.name().into()
            },
            start_time: start,
            stop_time: stop,
            stats,
            wall_time_s: wall_time,
            warnings: aab_master::FmuWarnings::of(&sys),
            sections: drop.as_ref().map(|d| d.section(&drop_rec)),
        };
        summary.write(p)?;
    }
    Ok(())
}

fn info(path: &Path) -> Result<()> {
    let u = Unpacked::open(path)?;
    let md = &u.md;
    let cs = &md.co_simulation;
    let yes = |b: bool| if b { "yes" } else { "no" };
    println!("model name:            {}", md.model_name);
    println!("FMI version:           {}", md.fmi_version);
    if let Some(d) = &md.description {
        println!("description:           {d}");
    }
    if let Some(g) = &md.generation_tool {
        println!("generation tool:       {g}");
    }
    match md.version {
        aab_master::FmiVersion::V2 => {
            println!("guid:                  {}", md.instantiation_token)
        }
        aab_master::FmiVersion::V3 => {
            println!("instantiation token:   {}", md.instantiation_token)
        }
    }
    let mut interfaces = Vec::new();
    if md.has_co_simulation {
        interfaces.push("CoSimulation");
    }
    if let Some(me) = &md.model_exchange {
        interfaces.push("ModelExchange");
        println!(
            "model exchange:        {} continuous states, {} event indicators, \
             needsCompletedIntegratorStep: {}",
            md.n_continuous_states(),
            md.event_indicator_count,
            yes(me.needs_completed_integrator_step)
        );
    }
    if md.has_scheduled_execution {
        interfaces.push("ScheduledExecution");
    }
    println!("interfaces:            {}", interfaces.join(", "));
    println!("model identifier:      {}", md.model_identifier());
    let bin = u.binary_relative();
    println!(
        "binary:                {bin} ({})",
        if u.root.join(&bin).is_file() {
            "present".to_string()
        } else {
            format!("MISSING; platforms: {}", u.platforms().join(", "))
        }
    );
    println!("capabilities:");
    println!(
        "  canGetAndSetFMUState:                   {}",
        yes(cs.can_get_and_set_fmu_state)
    );
    println!(
        "  canSerializeFMUState:                   {}",
        yes(cs.can_serialize_fmu_state)
    );
    println!(
        "  canHandleVariableCommunicationStepSize: {}",
        yes(cs.can_handle_variable_communication_step_size)
    );
    println!(
        "  canBeInstantiatedOnlyOncePerProcess:    {}",
        yes(cs.can_be_instantiated_only_once_per_process)
    );
    println!(
        "  providesDirectionalDerivatives:         {}",
        yes(cs.provides_directional_derivatives)
    );
    println!(
        "  providesIntermediateUpdate:             {}",
        yes(cs.provides_intermediate_update)
    );
    println!(
        "  hasEventMode:                           {}",
        yes(cs.has_event_mode)
    );
    println!(
        "  needsExecutionTool:                     {}",
        yes(cs.needs_execution_tool)
    );
    if let Some(h) = cs.fixed_internal_step_size {
        println!("  fixedInternalStepSize:                  {h}");
    }
    if let Some(de) = &md.default_experiment {
        println!(
            "default experiment:    start={:?} stop={:?} step={:?} tolerance={:?}",
            de.start_time, de.stop_time, de.step_size, de.tolerance
        );
    }
    if !md.units.is_empty() {
        let names: Vec<&str> = md.units.iter().map(|u| u.name.as_str()).collect();
        println!("units:                 {}", names.join(", "));
    }
    println!("variables ({}):", md.variables.len());
    println!(
        "  {:<40} {:<11} {:<20} {:<11} {:<11} {:<10} {:<14} description",
        "name", "type", "causality", "variability", "initial", "unit", "start"
    );
    for v in &md.variables {
        println!(
            "  {:<40} {:<11} {:<20} {:<11} {:<11} {:<10} {:<14} {}",
            v.name,
            format!(
                "{}{}",
                v.ty.name_in(md.version),
                if v.is_array { "[]" } else { "" }
            ),
            v.causality.name(),
            v.variability.name(),
            v.initial.map(|i| i.name()).unwrap_or("-"),
            md.effective_unit(v).unwrap_or_else(|| "-".into()),
            v.start.clone().unwrap_or_else(|| "-".into()),
            v.description.clone().unwrap_or_default()
        );
    }
    Ok(())
}

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Simulate(a) => simulate(&a),
        Command::Info { fmu } => info(&fmu),
        Command::Demo(a) => {
            let md = aab_drop::run_demo(&a, &mut |line| eprintln!("aab demo: {line}"))?;
            print!("{md}");
            Ok(())
        }
        Command::Figures { out } => crate::figures::run(&out, &mut |line| eprintln!("{line}")),
    }
}

#[cfg(test)]
mod tests {
    use super::output_interval;

    /// A system file's output interval holds where it is a whole multiple of the step; a
    /// rerun at a longer step records every step (the demo's drop.ssp at `--step 2e-5`
    /// failed on its 1e-5 s interval); the command line's always holds.
    #[test]
    fn a_file_output_interval_that_the_step_does_not_divide_gives_way() {
        assert_eq!(output_interval(None, Some(1e-5), 1e-6), Some(1e-5));
        assert_eq!(output_interval(None, Some(1e-5), 1e-5), Some(1e-5));
        assert_eq!(output_interval(None, Some(1e-5), 2e-5), None);
        assert_eq!(output_interval(None, Some(1e-5), 3e-6), None);
        assert_eq!(output_interval(Some(4e-5), Some(1e-5), 2e-5), Some(4e-5));
        assert_eq!(output_interval(None, None, 2e-5), None);
    }
}
