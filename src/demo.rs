//! The main job: a rotor drop on two active auxiliary bearings.
//!
//! Three cases side by side, each a co-simulation of the RotorAMB FMU (component `rotor`):
//! - `rigid`: no bearing FMUs; the rotor's bearing inputs stay at their start value 0, i.e. the
//!   auxiliary bearings are fixed (a rigid, infinitely heavy housing);
//! - `passive`: two ActiveAuxiliaryBearing instances `A` and `B` wired per the contract, with
//!   `pid.enabled=false` (voltages held at v_max/2: the hydraulic bearing is a passive
//!   spring-damper);
//! - `pid`: the same with `pid.enabled=true`.
//!
//! The AMBs fail at `amb.failureTime`; the rotor drops onto the auxiliary bearings.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;

use crate::error::{Error, Result};
use crate::master::{self, Algorithm, Options, Recording, Tee};
use crate::metrics::{
    drop_metrics, DropMetrics, BACKWARD_WHIRL_RATE, BEARINGS, SUSTAINED_RUB_SHARE, TAIL_SHARE,
};
use crate::output::CsvSink;
use crate::plot::{render_grid, Figure, Series};
use crate::summary::DropSetup;
use crate::system::{System, SystemSpec, VarRef};

#[derive(Args, Debug, Clone)]
pub struct DemoArgs {
    /// Output directory.
    #[arg(long, default_value = "out/demo")]
    pub out: PathBuf,
    /// Directory with RotorAMB.fmu and ActiveAuxiliaryBearing.fmu.
    #[arg(long = "fmu-dir", default_value = "target/fmu")]
    pub fmu_dir: PathBuf,
    /// When the AMBs stop acting [s].
    #[arg(long = "failure-time", default_value_t = 0.01)]
    pub failure_time: f64,
    #[arg(long = "stop-time", default_value_t = 0.1)]
    pub stop_time: f64,
    /// Communication step (adaptive: the largest step).
    #[arg(long, default_value_t = 1e-6)]
    pub step: f64,
    #[arg(long, default_value = "gauss-seidel", value_parser = |s: &str| s.parse::<Algorithm>())]
    pub algorithm: Algorithm,
    /// Adaptive: relative tolerance.
    #[arg(long, default_value_t = 1e-3)]
    pub tolerance: f64,
    /// Record every DT seconds (a multiple of the step).
    #[arg(long = "output-interval", default_value_t = 1e-5)]
    pub output_interval: f64,
    /// Extra parameter values, NAME.VAR=VALUE with NAME rotor, A or B (repeatable).
    #[arg(long = "set", value_name = "NAME.VAR=VALUE")]
    pub sets: Vec<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The auxiliary-bearing cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    Rigid,
    Passive,
    Pid,
}

impl Case {
    pub const ALL: [Case; 3] = [Case::Rigid, Case::Passive, Case::Pid];
    pub fn name(self) -> &'static str {
        match self {
            Case::Rigid => "rigid",
            Case::Passive => "passive",
            Case::Pid => "pid",
        }
    }
    pub fn title(self) -> &'static str {
        match self {
            Case::Rigid => "rigid auxiliary bearings",
            Case::Passive => "passive active-bearings (PID off)",
            Case::Pid => "PID-controlled active bearings",
        }
    }
}

fn r(s: &str) -> VarRef {
    VarRef::parse(s).expect("a well-formed NAME.VAR literal")
}

/// The system of one case, per the contract's wiring.
pub fn case_spec(
    case: Case,
    rotor_fmu: &Path,
    bearing_fmu: &Path,
    failure_time: f64,
) -> SystemSpec {
    let mut spec = SystemSpec::default();
    spec.components
        .push(("rotor".into(), rotor_fmu.to_path_buf()));
    spec.parameters
        .push((r("rotor.amb.failureTime"), format!("{failure_time:?}")));
    if case == Case::Rigid {
        return spec;
    }
    for b in BEARINGS {
        spec.components.push((b.into(), bearing_fmu.to_path_buf()));
        spec.parameters.push((
            r(&format!("{b}.pid.enabled")),
            (case == Case::Pid).to_string(),
        ));
        for ax in ["x", "y"] {
            spec.connections.push((
                r(&format!("rotor.auxBearing{b}.contactForce.{ax}")),
                r(&format!("{b}.contactForce.{ax}")),
            ));
            spec.connections.push((
                r(&format!("{b}.displacement.{ax}")),
                r(&format!("rotor.auxBearing{b}.displacement.{ax}")),
            ));
            spec.connections.push((
                r(&format!("{b}.velocity.{ax}")),
                r(&format!("rotor.auxBearing{b}.velocity.{ax}")),
            ));
        }
    }
    spec
}

/// The signals recorded in every case (bearing ones only where the bearings exist).
pub fn case_record(case: Case) -> Vec<VarRef> {
    let mut v = Vec::new();
    for b in BEARINGS {
        for ax in ["x", "y"] {
            v.push(r(&format!("rotor.rotor{b}.{ax}")));
        }
        for ax in ["x", "y"] {
            v.push(r(&format!("rotor.auxBearing{b}.contactForce.{ax}")));
        }
    }
    if case != Case::Rigid {
        for b in BEARINGS {
            for ax in ["x", "y"] {
                v.push(r(&format!("{b}.displacement.{ax}")));
            }
            for ax in ["x", "y"] {
                v.push(r(&format!("{b}.controlForce.{ax}")));
            }
        }
    }
    v
}

/// What the summary table reports for one case.
#[derive(Debug, Clone)]
pub struct CaseSummary {
    pub case: String,
    pub metrics: DropMetrics,
    pub steps: u64,
    pub rejected: u64,
    pub seconds: f64,
}

fn mag(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x.hypot(*y)).collect()
}

fn summary_markdown(rows: &[CaseSummary], args: &DemoArgs) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Rotor drop on two active auxiliary bearings\n");
    let _ = writeln!(
        md,
        "AMB failure at t = {} s, simulated to {} s, {} communication step {} s.\n",
        args.failure_time,
        args.stop_time,
        match args.algorithm {
            Algorithm::Jacobi => "Jacobi",
            Algorithm::GaussSeidel => "Gauss-Seidel",
            Algorithm::Adaptive => "adaptive (largest)",
        },
        args.step
    );
    let _ = writeln!(
        md,
        "| case | peak contact force [N] | contact time fraction | peak bearing displacement [µm] | sustained rub | backward whirl | whirl rate [rad/s] | steps | wall time [s] |"
    );
    let _ = writeln!(
        md,
        "| --- | ---: | ---: | ---: | --- | --- | ---: | ---: | ---: |"
    );
    for s in rows {
        let m = &s.metrics;
        let _ = writeln!(
            md,
            "| {} | {:.1} | {:.3} | {:.2} | {} | {} | {:.0} | {} | {:.1} |",
            s.case,
            m.peak_contact_force,
            m.contact_fraction,
            m.peak_bearing_displacement * 1e6,
            if m.sustained_rub { "yes" } else { "no" },
            if m.backward_whirl { "yes" } else { "no" },
            m.whirl_rate,
            s.steps,
            s.seconds
        );
    }
    let _ = writeln!(
        md,
        "\nContact time fraction: share of the time after the failure with a non-zero contact force \
         at either bearing. Sustained rub: contact at one bearing during at least {:.0} % of the \
         last {:.0} % of the time after the failure. Backward whirl: a sustained rub whose orbit about \
         the bearing turns against the spin (whirl rate below {} rad/s). Rigid: bearing \
         displacement inputs held at 0.",
        SUSTAINED_RUB_SHARE * 100.0,
        TAIL_SHARE * 100.0,
        BACKWARD_WHIRL_RATE
    );
    md
}

fn summary_csv(rows: &[CaseSummary]) -> String {
    let mut s = String::from(
        "case,peak_contact_force_N,contact_time_fraction,peak_bearing_displacement_m,sustained_rub,backward_whirl,whirl_rate_rad_s,steps,rejected_steps,wall_time_s\n",
    );
    for r in rows {
        let m = &r.metrics;
        let _ = writeln!(
            s,
            "{},{:?},{:?},{:?},{},{},{:?},{},{},{:?}",
            r.case,
            m.peak_contact_force,
            m.contact_fraction,
            m.peak_bearing_displacement,
            m.sustained_rub,
            m.backward_whirl,
            m.whirl_rate,
            r.steps,
            r.rejected,
            r.seconds
        );
    }
    s
}

/// Run one case; returns the recording and the run statistics.
pub fn run_case(
    case: Case,
    args: &DemoArgs,
    rotor: &Path,
    bearing: &Path,
    csv: Option<&Path>,
) -> Result<(Recording, master::Stats, DropSetup)> {
    let mut spec = case_spec(case, rotor, bearing, args.failure_time);
    for s in &args.sets {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| Error::system(format!("`{s}` is not NAME.VAR=VALUE")))?;
        let vr = VarRef::parse(k)?;
        if vr.component == "rotor" || case != Case::Rigid {
            spec.parameters.push((vr, v.to_string()));
        }
    }
    let mut sys = System::build(&spec, false)?;
    let drop = DropSetup::of(&sys).ok_or_else(|| {
        Error::system(format!(
            "{}: not a rotor drop (no amb.failureTime or speed)",
            rotor.display()
        ))
    })?;
    let record = case_record(case);
    let opts = Options {
        algorithm: args.algorithm,
        start_time: 0.0,
        stop_time: args.stop_time,
        step: args.step,
        min_step: None,
        tolerance: args.tolerance,
        output_interval: Some(args.output_interval),
        event_signals: Vec::new(),
        contact_events: true,
        checkpoint_interval: crate::master::CHECKPOINT_INTERVAL,
        progress: !args.quiet,
    };
    let mut rec = Recording::default();
    let stats = match csv {
        Some(p) => {
            let mut sink = CsvSink::create(p)?;
            let mut tee = Tee(&mut rec, &mut sink);
            master::run(&mut sys, &record, &opts, &mut tee)?
        }
        None => master::run(&mut sys, &record, &opts, &mut rec)?,
    };
    Ok((rec, stats, drop))
}

fn series(rec: &Recording, label: &str, x: &str, y: &str, scale: f64) -> Series {
    let get = |n: &str| -> Vec<f64> {
        if n == "time" {
            rec.time.clone()
        } else {
            rec.column(n)
                .map(|c| c.iter().map(|v| v * scale).collect())
                .unwrap_or_default()
        }
    };
    let xs = if x == "time" {
        rec.time.clone()
    } else {
        get(x)
    };
    Series {
        label: label.into(),
        x: xs,
        y: get(y),
    }
}

fn plots(out: &Path, results: &[(Case, Recording)], clearance: Option<f64>) -> Result<()> {
    let um = 1e6;
    let mut orbits = Vec::new();
    let mut forces = Vec::new();
    let mut disps = Vec::new();
    for (case, rec) in results {
        let mut s = Vec::new();
        for b in BEARINGS {
            s.push(series(
                rec,
                &format!("rotor at {b}"),
                &format!("rotor.rotor{b}.x"),
                &format!("rotor.rotor{b}.y"),
                um,
            ));
        }
        if let Some(c) = clearance {
            let n = 361;
            s.push(Series {
                label: "clearance".into(),
                x: (0..n)
                    .map(|i| c * um * (i as f64 / (n - 1) as f64 * std::f64::consts::TAU).cos())
                    .collect(),
                y: (0..n)
                    .map(|i| c * um * (i as f64 / (n - 1) as f64 * std::f64::consts::TAU).sin())
                    .collect(),
            });
        }
        orbits.push(Figure {
            id: format!("orbit_{}", case.name()),
            title: format!("Rotor orbits, {}", case.title()),
            x_label: "x [µm]".into(),
            y_label: "y [µm]".into(),
            series: s,
            equal_axes: true,
            ..Default::default()
        });
        let mut f = Vec::new();
        for b in BEARINGS {
            let fx = rec
                .column(&format!("rotor.auxBearing{b}.contactForce.x"))
                .unwrap_or(&[]);
            let fy = rec
                .column(&format!("rotor.auxBearing{b}.contactForce.y"))
                .unwrap_or(&[]);
            f.push(Series {
                label: format!("|F| at {b}"),
                x: rec.time.clone(),
                y: mag(fx, fy),
            });
        }
        forces.push(Figure {
            id: format!("contact_{}", case.name()),
            title: format!("Contact force, {}", case.title()),
            x_label: "t [s]".into(),
            y_label: "contact force [N]".into(),
            series: f,
            ..Default::default()
        });
        if *case != Case::Rigid {
            let mut d = Vec::new();
            for b in BEARINGS {
                for ax in ["x", "y"] {
                    d.push(series(
                        rec,
                        &format!("{b}.{ax}"),
                        "time",
                        &format!("{b}.displacement.{ax}"),
                        um,
                    ));
                }
            }
            disps.push(Figure {
                id: format!("bearing_{}", case.name()),
                title: format!("Bearing displacement, {}", case.title()),
                x_label: "t [s]".into(),
                y_label: "displacement [µm]".into(),
                series: d,
                ..Default::default()
            });
        }
    }
    let n = orbits.len();
    render_grid(&orbits, n, (600, 600), &out.join("orbits.png"))?;
    render_grid(&forces, 1, (1400, 380), &out.join("contact_forces.png"))?;
    if !disps.is_empty() {
        render_grid(
            &disps,
            1,
            (1400, 380),
            &out.join("bearing_displacements.png"),
        )?;
    }
    Ok(())
}

/// `aab demo`.
pub fn run(args: &DemoArgs) -> Result<()> {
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
    let mut results = Vec::new();
    let mut rows = Vec::new();
    let mut clearance = None;
    for case in Case::ALL {
        let started = std::time::Instant::now();
        let csv = args.out.join(format!("{}.csv", case.name()));
        eprintln!("aab demo: {} ...", case.title());
        let (rec, stats, drop) = run_case(case, args, &rotor, &bearing, Some(&csv))?;
        let s = CaseSummary {
            case: case.name().into(),
            metrics: drop_metrics(&rec, drop.failure_time, drop.spin),
            steps: stats.accepted_steps,
            rejected: stats.rejected_steps,
            seconds: started.elapsed().as_secs_f64(),
        };
        for n in &stats.notes {
            eprintln!("aab demo: note: {n}");
        }
        eprintln!(
            "aab demo: {}: peak contact force {:.1} N, contact fraction {:.3}, peak bearing displacement {:.2} µm, {} steps, {:.1} s",
            case.name(),
            s.metrics.peak_contact_force,
            s.metrics.contact_fraction,
            s.metrics.peak_bearing_displacement * 1e6,
            s.steps,
            s.seconds
        );
        rows.push(s);
        results.push((case, rec));
        if clearance.is_none() {
            clearance = crate::fmu::instance::Unpacked::open(&rotor)
                .ok()
                .and_then(|u| u.md.variable("clearance").and_then(|v| v.start.clone()))
                .and_then(|s| s.parse::<f64>().ok());
        }
    }
    if let Some(c) = args
        .sets
        .iter()
        .find_map(|s| s.strip_prefix("rotor.clearance="))
        .and_then(|v| v.parse::<f64>().ok())
    {
        clearance = Some(c);
    }
    plots(&args.out, &results, clearance)?;
    let md = summary_markdown(&rows, args);
    let p = args.out.join("summary.md");
    std::fs::write(&p, &md).map_err(|e| Error::write(&p, e))?;
    let p = args.out.join("summary.csv");
    std::fs::write(&p, summary_csv(&rows)).map_err(|e| Error::write(&p, e))?;
    print!("{md}");
    eprintln!(
        "aab demo: wrote {}/{{rigid,passive,pid}}.csv, orbits.png, contact_forces.png, bearing_displacements.png, summary.md, summary.csv",
        args.out.display()
    );
    Ok(())
}
