//! The demo's system as a standard SSP: `aab demo --out DIR` writes `DIR/drop.ssp`, the `pid`
//! case (RotorAMB `rotor` with ActiveAuxiliaryBearing `A` and `B`, PID on, the demo's failure
//! time and `--set` values) with its default experiment (stop time, communication step, output
//! interval), so that `aab simulate DIR/drop.ssp` repeats `DIR/pid.csv` bit for bit (with
//! `--record` of the demo's columns) and any SSP 1.0 tool opens it. The passive case is the same
//! archive with `--set A.pid.enabled=false --set B.pid.enabled=false`.

use std::path::{Path, PathBuf};

use crate::demo::{case_spec, Case, DemoArgs};
use crate::error::{Error, Result};
use crate::ssp_write::{describe, write_ssp, Experiment, SspFiles};
use crate::system::VarRef;

/// The SSD's system name.
pub const NAME: &str = "drop";

/// The SSD, SSVs and FMUs of the demo's `pid` case.
pub fn files(args: &DemoArgs, rotor: &Path, bearing: &Path) -> Result<SspFiles> {
    let mut spec = case_spec(Case::Pid, rotor, bearing, args.failure_time);
    // The demo's --set values, as its runs take them (NAME rotor, A or B).
    for s in &args.sets {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| Error::system(format!("`{s}` is not NAME.VAR=VALUE")))?;
        spec.parameters.push((VarRef::parse(k)?, v.to_string()));
    }
    let exp = Experiment {
        start_time: 0.0,
        stop_time: args.stop_time,
        step: Some(args.step),
        output_interval: Some(args.output_interval),
    };
    describe(NAME, &spec, &exp)
}

/// Write `out/drop.ssp`; returns its path.
pub fn write(args: &DemoArgs, rotor: &Path, bearing: &Path) -> Result<PathBuf> {
    let path = args.out.join(format!("{NAME}.ssp"));
    write_ssp(&path, &files(args, rotor, bearing)?)?;
    Ok(path)
}
