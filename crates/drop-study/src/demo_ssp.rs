//! The demo's system as a standard SSP: `aab demo --out DIR` writes `DIR/drop.ssp`, the `pid`
//! case of the `gentle` drop (RotorAMB `rotor` with ActiveAuxiliaryBearing `A` and `B`, PID on,
//! the scenario's failure time and the demo's `--set` values) with its default experiment (stop
//! time, communication step, output interval), so that `aab simulate DIR/drop.ssp` repeats
//! `DIR/gentle-pid.csv` bit for bit (with
//! `--record` of the demo's columns) and any SSP 1.0 tool opens it. The passive case is the same
//! archive with `--set A.pid.enabled=false --set B.pid.enabled=false`.

use std::path::{Path, PathBuf};

use crate::cases::{Case, DemoArgs, Settings, SCENARIOS};
use crate::wiring::case_spec;
use aab_master::{describe, write_ssp, Experiment, Result, SspFiles, VarRef};

/// The SSD's system name.
pub(crate) const NAME: &str = "drop";

/// The SSD, SSVs and FMUs of the `pid` case of the demo's `gentle` drop.
pub fn files(args: &DemoArgs, rotor: &Path, bearing: &Path) -> Result<SspFiles> {
    let gentle = &SCENARIOS[0];
    let settings = Settings::of(gentle, args);
    settings.check()?;
    let mut spec = case_spec(Case::Pid, rotor, bearing, &settings);
    for (k, v) in gentle.rotor {
        spec.parameters
            .push((VarRef::parse(&format!("rotor.{k}"))?, v.to_string()));
    }
    // The demo's --set values, as its runs take them (NAME rotor, A or B).
    for s in &args.sets {
        spec.parameters.push(VarRef::parse_assignment(s)?);
    }
    let exp = Experiment {
        start_time: 0.0,
        stop_time: settings.stop_time,
        step: Some(settings.step),
        output_interval: Some(settings.output_interval),
        // The adaptive master's ladder: contacts begin on the step (the 1 %-step), the idle
        // phases (levitated, in flight) on steps up to 2^LADDER_RUNGS times it, a steady
        // contact on twice the step (docs/coupling.md, "The adaptive master's ladder"; 4 and 8
        // times it gave no less CPU and a rolling contact further from the converged one,
        // docs/benchmarks.md).
        max_step: Some(settings.step * f64::from(1u32 << LADDER_RUNGS)),
        active_max_step: Some(2.0 * settings.step),
    };
    describe(NAME, &spec, &exp)
}

/// Rungs of the adaptive master's ladder above the step in `drop.ssp`: 1.28 ms from the
/// gentle drop's 10 µs. Measured (docs/benchmarks.md, "The adaptive master's ladder"): the
/// levitated phase and the flights between bounces take a few dozen steps per rung, so a
/// higher top rung saves little, and each rejected step in which a contact began costs a
/// step of the top rung.
const LADDER_RUNGS: u32 = 7;

/// Write `out/drop.ssp`; returns its path.
pub(crate) fn write(args: &DemoArgs, rotor: &Path, bearing: &Path) -> Result<PathBuf> {
    let path = args.out.join(format!("{NAME}.ssp"));
    write_ssp(&path, &files(args, rotor, bearing)?)?;
    Ok(path)
}
