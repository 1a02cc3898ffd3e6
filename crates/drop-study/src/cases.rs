//! The demo's drops and cases, and what a run of them gave: the types the demo's runs
//! ([`crate::demo`]), figures (`demo_figures`), page (`demo_report`) and SSP
//! ([`crate::demo_ssp`]) share.
//!
//! Each case is a co-simulation of the RotorAMB FMU (component `rotor`):
//! - `rigid`: no bearing FMUs; the rotor's bearing inputs stay at their start value 0, i.e. the
//!   auxiliary bearings are fixed (a rigid, infinitely heavy housing);
//! - `passive`: two ActiveAuxiliaryBearing instances `A` and `B` coupled to the rotor (by
//!   default through their step predictions, docs/coupling.md), with
//!   `pid.enabled=false` (voltages held at v_max/2: the hydraulic bearing is a passive
//!   spring-damper);
//! - `pid`: the same with the paper's PID (`pid.enabled=true`, the FMU's default controller
//!   `paperPid`);
//! - `admittance`, `whirlBreaking`: the contact-force laws of docs/control.md §4b.
//!
//! The AMBs fail at `amb.failureTime`; the rotor drops onto the auxiliary bearings. The
//! scenarios ([`SCENARIOS`]) are the drops of docs/control.md in which each law's effect shows,
//! each at a step whose peak is within 1 % of the converged one, which the step check of every
//! case ([`StepCheck`]) shows in the tables.

use std::path::PathBuf;

use clap::Args;

use aab_master::{Algorithm, Error, Recording, Result};

use crate::metrics::DropMetrics;

#[derive(Args, Debug, Clone)]
pub struct DemoArgs {
    /// Output directory.
    #[arg(long, default_value = "out/demo")]
    pub out: PathBuf,
    /// Directory with RotorAMB.fmu and ActiveAuxiliaryBearing.fmu.
    #[arg(long = "fmu-dir", default_value = "target/fmu")]
    pub fmu_dir: PathBuf,
    /// Run only this scenario (repeatable; default: every one): gentle, rub, whirl.
    #[arg(long = "scenario", value_name = "ID")]
    pub scenarios: Vec<String>,
    /// When the AMBs stop acting [s] (default: each scenario's).
    #[arg(long = "failure-time")]
    pub failure_time: Option<f64>,
    /// Stop time [s] (default: each scenario's).
    #[arg(long = "stop-time")]
    pub stop_time: Option<f64>,
    /// Communication step [s] (default: each scenario's; adaptive: the largest step).
    #[arg(long)]
    pub step: Option<f64>,
    #[arg(long, default_value = "gauss-seidel", value_parser = |s: &str| s.parse::<Algorithm>())]
    pub algorithm: Algorithm,
    /// Adaptive: relative tolerance.
    #[arg(long, default_value_t = aab_master::DEFAULT_TOLERANCE)]
    pub tolerance: f64,
    /// How rotor and bearings exchange the contact: `interface-jacobian` (the bearings' step
    /// predictions into the rotor's contact solve, the rotor's mean contact force into the
    /// bearings: docs/coupling.md; Gauss-Seidel only) or `contract` (the contract's connections
    /// alone). Default: interface-jacobian with Gauss-Seidel, contract with another algorithm.
    #[arg(long, value_parser = |s: &str| s.parse::<Coupling>())]
    pub coupling: Option<Coupling>,
    /// Record every DT seconds (a multiple of the step; default 1e-5 s, or the step if longer).
    #[arg(long = "output-interval")]
    pub output_interval: Option<f64>,
    /// Extra parameter values, NAME.VAR=VALUE with NAME rotor, A or B (repeatable; after the
    /// scenario's).
    #[arg(long = "set", value_name = "NAME.VAR=VALUE")]
    pub sets: Vec<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Skip the step check: each case run again at half its step up to just past its peak,
    /// whose peak the tables give beside the case's.
    #[arg(long = "no-step-check")]
    pub no_step_check: bool,
}

/// How the rotor and the bearings of a case are connected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coupling {
    /// The contract's connections: contact force to the bearing, its displacement and velocity
    /// to the rotor.
    Contract,
    /// The interface-Jacobian coupling of docs/coupling.md: as well the bearing's step
    /// prediction to the rotor, and the rotor's mean contact force over the step (instead of
    /// its end value) to the bearing; the rotor then takes its contact substep as long as the
    /// step (at most its 10 µs bound) by itself.
    InterfaceJacobian,
}

impl Coupling {
    /// Every coupling; the first is the default with Gauss-Seidel (`Settings::of`).
    pub const ALL: [Coupling; 2] = [Coupling::InterfaceJacobian, Coupling::Contract];
    pub fn name(self) -> &'static str {
        match self {
            Coupling::Contract => "contract",
            Coupling::InterfaceJacobian => "interface-jacobian",
        }
    }
}

impl std::str::FromStr for Coupling {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Coupling::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("unknown coupling `{s}` (contract or interface-jacobian)"))
    }
}

/// The auxiliary-bearing cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    Rigid,
    Passive,
    /// The paper's PID, eq. (18).
    Pid,
    Admittance,
    WhirlBreaking,
}

impl Case {
    pub fn name(self) -> &'static str {
        match self {
            Case::Rigid => "rigid",
            Case::Passive => "passive",
            Case::Pid => "pid",
            Case::Admittance => "admittance",
            Case::WhirlBreaking => "whirlBreaking",
        }
    }
    pub fn title(self) -> &'static str {
        match self {
            Case::Rigid => "rigid auxiliary bearings",
            Case::Passive => "active bearings, controller off (passive)",
            Case::Pid => "active bearings, the paper's PID",
            Case::Admittance => "active bearings, admittance law",
            Case::WhirlBreaking => "active bearings, whirl-breaking law",
        }
    }
    /// A short label for the figures.
    pub fn label(self) -> &'static str {
        match self {
            Case::Rigid => "rigid",
            Case::Passive => "passive",
            Case::Pid => "paper's PID",
            Case::Admittance => "admittance",
            Case::WhirlBreaking => "whirl-breaking",
        }
    }
    /// Whether the bearings' controller is on.
    pub(crate) fn controller_on(self) -> bool {
        !matches!(self, Case::Rigid | Case::Passive)
    }
    /// The bearings' `controller` item, when it is not the FMU's default, `paperPid` (the
    /// paper's PID, which the `pid` case runs).
    pub(crate) fn law(self) -> Option<&'static str> {
        match self {
            Case::Admittance => Some("admittance"),
            Case::WhirlBreaking => Some("whirlBreaking"),
            Case::Rigid | Case::Passive | Case::Pid => None,
        }
    }
}

/// One drop and the cases run on it.
#[derive(Debug, Clone, Copy)]
pub struct Scenario {
    pub id: &'static str,
    pub title: &'static str,
    /// What the scenario shows; the demo's test checks each claim on the numbers.
    pub lesson: &'static str,
    /// RotorAMB parameters beyond its defaults (NAME, VALUE).
    pub rotor: &'static [(&'static str, &'static str)],
    /// `amb.failureTime` [s].
    pub failure_time: f64,
    pub stop_time: f64,
    /// Communication step [s]: one whose peak contact force is within 1 % of the converged one
    /// with the default coupling (docs/coupling.md tabulates the convergence).
    pub step: f64,
    pub cases: &'static [Case],
}

/// The demo's drops. `gentle` is the default drop of the FMUs (0.5 mm, 500 rad/s, friction 0.1).
/// `rub` and `whirl` are the drops of docs/control.md §4/§4b:
/// a rub after landing that the admittance law lowers, and a backward whirl that the
/// whirl-breaking law keeps from establishing.
pub const SCENARIOS: [Scenario; 3] = [
    Scenario {
        id: "gentle",
        title: "Gentle drop: 0.5 mm clearance, 500 rad/s, friction 0.1",
        lesson:
            "The peak is the landing spike, tens of µs after first contact: the hydraulic line \
                 halves it against a rigid bearing, and no controller can act that fast (the \
                 paper's PID gives the passive value).",
        rotor: &[],
        failure_time: 0.01,
        stop_time: 0.1,
        step: 1e-5,
        cases: &[Case::Rigid, Case::Passive, Case::Pid],
    },
    Scenario {
        id: "rub",
        title: "Harder drop: 0.4 mm clearance, 2000 rad/s, friction 0.3",
        lesson: "The peak comes from the rub after landing, where a controller can act: the \
                 admittance law lowers it by about a fifth against the passive bearing; the \
                 paper's PID does not.",
        rotor: &[
            ("clearance", "0.0004"),
            ("speed", "2000.0"),
            ("friction", "0.3"),
        ],
        failure_time: 0.01,
        stop_time: 0.04,
        // The peak of the rub after landing converges more slowly than the landing spike:
        // 2.5 µs is within 0.6 % of 1.25 µs in every case, 5 µs 2 % off with the PID.
        step: 2.5e-6,
        cases: &[Case::Rigid, Case::Passive, Case::Pid, Case::Admittance],
    },
    Scenario {
        id: "whirl",
        title: "Unbalanced rotor: 1e-4 kg m, 1500 rad/s, friction 0.3",
        lesson: "The rigid and the passive bearing, and the paper's PID, let backward whirl \
                 establish (tens to hundreds of kN, the bearing on its end stop); the \
                 whirl-breaking law keeps it from establishing, at a few kN and a travel \
                 within the 100 µm stroke.",
        rotor: &[
            ("clearance", "0.0005"),
            ("speed", "1500.0"),
            ("friction", "0.3"),
            ("unbalance", "0.0001"),
        ],
        failure_time: 0.01,
        stop_time: 0.15,
        // Established backward whirl is chaotic: its peaks move by some ten per cent with any
        // step (and with round-off), so no step makes them converge; 10 µs resolves the
        // whirl's turns (hundreds of rad/s) and tells whirl from no whirl, which is the lesson.
        step: 1e-5,
        cases: &[Case::Rigid, Case::Passive, Case::Pid, Case::WhirlBreaking],
    },
];

/// The default output interval [s]: every 10 µs resolves a bounce (hundreds of µs) and the
/// whirl (a turn of several ms), and keeps the CSVs small.
pub(crate) const OUTPUT_INTERVAL: f64 = 1e-5;

/// A scenario as run: its settings after the command line's overrides.
#[derive(Debug, Clone)]
pub struct Settings {
    pub failure_time: f64,
    pub stop_time: f64,
    pub step: f64,
    pub output_interval: f64,
    pub algorithm: Algorithm,
    pub tolerance: f64,
    pub coupling: Coupling,
}

impl Settings {
    pub fn of(scenario: &Scenario, args: &DemoArgs) -> Settings {
        let step = args.step.unwrap_or(scenario.step);
        Settings {
            failure_time: args.failure_time.unwrap_or(scenario.failure_time),
            stop_time: args.stop_time.unwrap_or(scenario.stop_time),
            step,
            output_interval: args.output_interval.unwrap_or(OUTPUT_INTERVAL.max(step)),
            algorithm: args.algorithm,
            tolerance: args.tolerance,
            coupling: args
                .coupling
                .unwrap_or(if args.algorithm == Algorithm::GaussSeidel {
                    Coupling::InterfaceJacobian
                } else {
                    Coupling::Contract
                }),
        }
    }

    /// Refuses what the settings cannot run: the bearing predicts for the last step when it
    /// repeated, and the rotor must step before the bearings within one communication step, so
    /// the interface-Jacobian coupling needs Gauss-Seidel at a fixed step.
    pub fn check(&self) -> Result<()> {
        if self.coupling == Coupling::InterfaceJacobian && self.algorithm != Algorithm::GaussSeidel
        {
            return Err(Error::system(format!(
                "--coupling interface-jacobian needs --algorithm gauss-seidel (fixed step, rotor \
                 first), not {}",
                self.algorithm.name()
            )));
        }
        Ok(())
    }
}

/// One case as run.
pub(crate) struct CaseRun {
    pub case: Case,
    pub recording: Recording,
    pub stats: aab_master::Stats,
    pub metrics: DropMetrics,
    /// The rotor's auxiliary-bearing clearance [m], for the orbit plots.
    pub clearance: Option<f64>,
    /// Wall time of the case, loading the FMUs included [s] (the step check apart).
    pub seconds: f64,
    /// The same case at half the step, when it was run.
    pub check: Option<StepCheck>,
    /// The Warning messages of the FMUs in the run (the step check's apart), each
    /// "component: message" (the first hundred per FMU: aab_master keeps those), and how many
    /// there were: the models' validity flags, said once per episode.
    pub warnings: Vec<String>,
    pub warning_count: usize,
}

/// How far past the main run's peak the check at half the step runs [s]: the peak of the
/// landing and of a rub after it is over within a millisecond (the first impact lasts about
/// 75 µs, a bounce some hundreds), and the check's cost stays below twice the run's up to
/// there.
pub(crate) const CHECK_TAIL: f64 = 2e-3;

/// The step check of a case: the same case at half the step, from the start to
/// [`CHECK_TAIL`] past the main run's peak, recording every step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepCheck {
    /// The check's step [s] (half the case's).
    pub step: f64,
    /// Its peak contact force [N].
    pub peak: f64,
}

impl StepCheck {
    /// The case's peak against the check's, relative: an estimate of the case's error (the
    /// couplings converge at first order or better, so the error of the step is at most about
    /// twice this change).
    pub(crate) fn change(&self, peak: f64) -> f64 {
        if self.peak > 0.0 {
            peak / self.peak - 1.0
        } else {
            0.0
        }
    }
}

/// One scenario as run.
pub(crate) struct ScenarioRun {
    pub scenario: Scenario,
    pub settings: Settings,
    pub runs: Vec<CaseRun>,
}

impl ScenarioRun {
    /// The run of `case`, when the scenario has it.
    pub(crate) fn case(&self, case: Case) -> Option<&CaseRun> {
        self.runs.iter().find(|r| r.case == case)
    }
}
