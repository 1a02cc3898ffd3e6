//! The main job, `aab demo`: runs every case of the chosen drops ([`crate::cases`]), records
//! each into a CSV, and writes the figures, the tables and page, and the SSP of the `gentle`
//! drop.

use std::path::Path;

use crate::cases::{
    Case, CaseRun, Coupling, DemoArgs, Scenario, ScenarioRun, Settings, StepCheck, CHECK_TAIL,
    SCENARIOS,
};
use crate::demo_figures;
use crate::demo_report;
use crate::metrics::{drop_metrics, peak_force_signals, peak_signals, peak_time, validity_signals};
use crate::summary::DropSetup;
use crate::wiring::{case_record, case_spec, r};
use aab_master::{CsvSink, Error, Options, Recording, Result, System, Tee, VarRef};
use aab_rotor::CONTACT_STEP_RIGID;

/// The system of one case with the scenario's and the command line's parameters.
fn case_system(
    scenario: &Scenario,
    case: Case,
    args: &DemoArgs,
    rotor: &Path,
    bearing: &Path,
    settings: &Settings,
) -> Result<(System, DropSetup)> {
    let mut spec = case_spec(case, rotor, bearing, settings);
    for (k, v) in scenario.rotor {
        spec.parameters.push((
            VarRef {
                component: "rotor".into(),
                variable: k.to_string(),
            },
            v.to_string(),
        ));
    }
    for s in &args.sets {
        let (vr, v) = VarRef::parse_assignment(s)?;
        if vr.component == "rotor" || case != Case::Rigid {
            spec.parameters.push((vr, v));
        }
    }
    let sys = System::build(&spec, false)?;
    let drop = DropSetup::of(&sys).ok_or_else(|| {
        Error::system(format!(
            "{}: not a rotor drop (no amb.failureTime or speed)",
            rotor.display()
        ))
    })?;
    Ok((sys, drop))
}

fn options(settings: &Settings, quiet: bool) -> Options {
    Options {
        algorithm: settings.algorithm,
        start_time: 0.0,
        stop_time: settings.stop_time,
        step: settings.step,
        min_step: None,
        tolerance: settings.tolerance,
        output_interval: Some(settings.output_interval),
        event_signals: Vec::new(),
        peak_signals: peak_signals()
            .into_iter()
            .chain(validity_signals())
            .collect(),
        contact_events: true,
        checkpoint_interval: aab_master::CHECKPOINT_INTERVAL,
        ladder: None,
        progress: !quiet,
    }
}

/// Run one case of `scenario`; records into `csv` when given. With `check`, runs the step
/// check ([`StepCheck`]) too.
pub(crate) fn run_case(
    scenario: &Scenario,
    case: Case,
    args: &DemoArgs,
    rotor: &Path,
    bearing: &Path,
    csv: Option<&Path>,
    check: bool,
) -> Result<CaseRun> {
    let started = std::time::Instant::now();
    let settings = Settings::of(scenario, args);
    settings.check()?;
    let (mut sys, drop) = case_system(scenario, case, args, rotor, bearing, &settings)?;
    let clearance = sys.initial_f64(&r("rotor.clearance"));
    let record = case_record(case);
    let opts = options(&settings, args.quiet);
    let mut rec = Recording::default();
    let stats = match csv {
        Some(p) => {
            let mut sink = CsvSink::create(p)?;
            let mut tee = Tee(&mut rec, &mut sink);
            aab_master::run(&mut sys, &record, &opts, &mut tee)?
        }
        None => aab_master::run(&mut sys, &record, &opts, &mut rec)?,
    };
    let (mut warnings, mut warning_count) = (Vec::new(), 0);
    for c in &sys.components {
        let (said, n) = c.instance.warnings();
        warnings.extend(said.into_iter().map(|w| format!("{}: {w}", c.name)));
        warning_count += n;
    }
    // The FMUs unloaded before the check loads its own.
    std::mem::drop(sys);
    let metrics = drop_metrics(&rec, drop.event_time, drop.spin);
    let seconds = started.elapsed().as_secs_f64();
    let check = if check {
        Some(step_check(
            scenario, case, args, rotor, bearing, &settings, &rec,
        )?)
    } else {
        None
    };
    Ok(CaseRun {
        case,
        recording: rec,
        stats,
        metrics,
        clearance,
        seconds,
        check,
        warnings,
        warning_count,
    })
}

/// The rotor's contact substep bound for the step check where it does not follow the
/// communication step: half of `solver.contactStep` where the user set it, else, against a
/// bearing that predicts nothing (the rigid case, the contract wiring), half of the rotor's
/// [`CONTACT_STEP_RIGID`]. Halving the step alone would leave those runs' contact substeps
/// where they were (the rotor halves its base substep down to the bound either way), and the
/// check would repeat the run instead of measuring its discretisation.
fn check_contact_step(case: Case, args: &DemoArgs, settings: &Settings) -> Option<f64> {
    let set = args
        .sets
        .iter()
        .filter_map(|s| VarRef::parse_assignment(s).ok())
        .filter(|(vr, _)| vr.component == "rotor" && vr.variable == "solver.contactStep")
        .filter_map(|(_, v)| v.trim().parse::<f64>().ok())
        .next_back()
        .filter(|&v| v > 0.0);
    match set {
        Some(v) => Some(v / 2.0),
        None if case == Case::Rigid || settings.coupling != Coupling::InterfaceJacobian => {
            Some(CONTACT_STEP_RIGID / 2.0)
        }
        None => None,
    }
}

/// The case again at half the step, up to [`CHECK_TAIL`] past the peak of `main`, recorded
/// at every step (the rotor's in-step peak is of its last step only).
fn step_check(
    scenario: &Scenario,
    case: Case,
    args: &DemoArgs,
    rotor: &Path,
    bearing: &Path,
    settings: &Settings,
    main: &Recording,
) -> Result<StepCheck> {
    let step = settings.step / 2.0;
    let until = (peak_time(main) + CHECK_TAIL).min(settings.stop_time);
    // On the half step's own grid, so that the check's last step is a whole one.
    let until = ((until / step).ceil() * step).min(settings.stop_time);
    let half = Settings {
        step,
        stop_time: until,
        output_interval: step,
        ..settings.clone()
    };
    let mut args = args.clone();
    if let Some(bound) = check_contact_step(case, &args, settings) {
        args.sets
            .push(format!("rotor.solver.contactStep={bound:?}"));
    }
    let (mut sys, drop) = case_system(scenario, case, &args, rotor, bearing, &half)?;
    let mut rec = Recording::default();
    // Only what the peak reads: the master then gets six values from the rotor per step
    // instead of the case's twenty-odd, and none from the bearings.
    let opts = Options {
        peak_signals: peak_signals(),
        ..options(&half, true)
    };
    aab_master::run(&mut sys, &peak_force_signals(), &opts, &mut rec)?;
    Ok(StepCheck {
        step,
        peak: drop_metrics(&rec, drop.event_time, drop.spin).peak_contact_force,
    })
}

/// The scenarios `args` asks for, in the demo's order.
fn chosen(args: &DemoArgs) -> Result<Vec<&'static Scenario>> {
    for id in &args.scenarios {
        if !SCENARIOS.iter().any(|s| s.id == id) {
            let ids: Vec<&str> = SCENARIOS.iter().map(|s| s.id).collect();
            return Err(Error::system(format!(
                "unknown scenario `{id}` (one of {})",
                ids.join(", ")
            )));
        }
    }
    Ok(SCENARIOS
        .iter()
        .filter(|s| args.scenarios.is_empty() || args.scenarios.iter().any(|id| id == s.id))
        .collect())
}

/// `aab demo`: runs every case, telling `progress` a line before and after each one (the
/// caller shows them), writes the outputs and returns the text of `summary.md`.
pub fn run(args: &DemoArgs, progress: &mut dyn FnMut(String)) -> Result<String> {
    let started = std::time::Instant::now();
    let rotor = args.fmu_dir.join("RotorAMB.fmu");
    let bearing = args.fmu_dir.join("ActiveAuxiliaryBearing.fmu");
    for p in [&rotor, &bearing] {
        if !p.is_file() {
            return Err(Error::system(format!(
                "{} not found: run scripts/build-fmus.sh first (or give --fmu-dir)",
                p.display()
            )));
        }
    }
    std::fs::create_dir_all(&args.out).map_err(|e| Error::write(&args.out, e))?;
    let scenarios = chosen(args)?;
    let total: usize = scenarios.iter().map(|s| s.cases.len()).sum();
    let mut done = 0;
    let mut results = Vec::new();
    for scenario in scenarios {
        let mut runs = Vec::new();
        for &case in scenario.cases {
            done += 1;
            progress(format!(
                "[{done}/{total}] {}: {} ...",
                scenario.id,
                case.title()
            ));
            let csv = args
                .out
                .join(format!("{}-{}.csv", scenario.id, case.name()));
            let run = run_case(
                scenario,
                case,
                args,
                &rotor,
                &bearing,
                Some(&csv),
                !args.no_step_check,
            )?;
            for n in &run.stats.notes {
                progress(format!("note: {n}"));
            }
            let m = &run.metrics;
            progress(format!(
                "[{done}/{total}] {}: {}: peak contact force {:.1} N, peak bearing travel {:.1} µm, backward whirl {}, {} steps, {:.1} s",
                scenario.id,
                case.name(),
                m.peak_contact_force,
                m.peak_bearing_displacement * 1e6,
                if m.backward_whirl { "yes" } else { "no" },
                run.stats.accepted_steps,
                run.seconds
            ));
            runs.push(run);
        }
        let sr = ScenarioRun {
            scenario: *scenario,
            settings: Settings::of(scenario, args),
            runs,
        };
        demo_figures::scenario_plots(&args.out, &sr)?;
        results.push(sr);
    }
    demo_figures::comparison(&args.out.join(demo_report::COMPARISON_PNG), &results)?;
    let ssp = crate::demo_ssp::write(args, &rotor, &bearing)?;
    progress(format!("wrote {}", ssp.display()));
    let md = demo_report::markdown(&results);
    let write = |name: &str, text: &str| {
        let p = args.out.join(name);
        std::fs::write(&p, text).map_err(|e| Error::write(&p, e))
    };
    write("summary.md", &md)?;
    write("summary.csv", &demo_report::csv(&results))?;
    write("index.html", &demo_report::html(&results))?;
    progress(format!(
        "{total} cases in {:.1} s; wrote {}/: a CSV per case, per scenario orbits, contact forces and bearing travel (PNG), {}, summary.md, summary.csv, index.html",
        started.elapsed().as_secs_f64(),
        args.out.display(),
        demo_report::COMPARISON_PNG
    ));
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        demo: DemoArgs,
    }

    fn bound(case: Case, flags: &[&str]) -> Option<f64> {
        let args = Cli::parse_from(std::iter::once("demo").chain(flags.iter().copied())).demo;
        let settings = Settings::of(&SCENARIOS[0], &args);
        check_contact_step(case, &args, &settings)
    }

    /// The rigid cases' step check halved the communication step only, and the rotor, which
    /// halves its base substep down to its 1 µs bound against a bearing that predicts nothing,
    /// took the same 0.625 µs substeps at 10 µs and at 5 µs: the check repeated the run.
    #[test]
    fn rigid_step_check_halves_the_contact_substep_too() {
        assert_eq!(bound(Case::Rigid, &[]), Some(CONTACT_STEP_RIGID / 2.0));
        assert_eq!(
            bound(Case::Passive, &["--coupling", "contract"]),
            Some(CONTACT_STEP_RIGID / 2.0)
        );
        // The interface-Jacobian coupling: the substep follows the step, which the check halves.
        assert_eq!(bound(Case::Passive, &[]), None);
        // A bound the user set is halved, whatever the coupling.
        for case in [Case::Rigid, Case::Pid] {
            assert_eq!(
                bound(case, &["--set", "rotor.solver.contactStep=2e-6"]),
                Some(1e-6)
            );
        }
    }
}
