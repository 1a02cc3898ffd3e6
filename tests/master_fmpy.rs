//! The same single FMU run by `aab` and by fmpy (the reference FMI tool for Python) with the same
//! communication step gives the same outputs (relative 1e-12), FMI 3.0 and FMI 2.0 alike.

mod master_support;

use master_support::*;
use std::path::Path;

const FMPY_SCRIPT: &str = r#"
import sys, fmpy
fmu, out, stop, step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
starts = {}
for kv in sys.argv[5:]:
    k, v = kv.split('=', 1)
    starts[k] = (v == 'true') if v in ('true', 'false') else float(v)
md = fmpy.read_model_description(fmu)
outputs = [v.name for v in md.modelVariables if v.causality == 'output']
res = fmpy.simulate_fmu(fmu, fmi_type='CoSimulation', start_time=0.0, stop_time=stop,
                        output_interval=step, start_values=starts, output=outputs)
with open(out, 'w') as f:
    f.write(','.join(['time'] + outputs) + '\n')
    for row in res:
        f.write(','.join(repr(float(x)) for x in row) + '\n')
"#;

/// Run `fmu` in aab and in fmpy; compare every output at every communication point.
fn compare(fmu: &Path, dir: &Path, stop: &str, step: &str, sets: &[(&str, &str)]) {
    let py = venv_python();
    let ours = dir.join("aab.csv");
    let theirs = dir.join("fmpy.csv");
    let fmu_spec = format!("M={}", fmu.display());
    let mut args = vec![
        "simulate".to_string(),
        "--fmu".into(),
        fmu_spec,
        "--stop-time".into(),
        stop.into(),
        "--step".into(),
        step.into(),
        "--algorithm".into(),
        "jacobi".into(),
        "--output".into(),
        ours.to_string_lossy().into_owned(),
    ];
    for (k, v) in sets {
        args.push("--set".into());
        args.push(format!("M.{k}={v}"));
    }
    let o = aab().args(&args).output().unwrap();
    assert!(o.status.success(), "aab failed: {}", stderr(&o));
    let mut cmd = std::process::Command::new(&py);
    cmd.arg("-c")
        .arg(FMPY_SCRIPT)
        .arg(fmu)
        .arg(&theirs)
        .arg(stop)
        .arg(step);
    for (k, v) in sets {
        cmd.arg(format!("{k}={v}"));
    }
    let o = cmd.output().unwrap();
    assert!(
        o.status.success(),
        "fmpy failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let (ha, ra) = read_csv(&ours);
    let (hb, rb) = read_csv(&theirs);
    assert_eq!(ra.len(), rb.len(), "same number of communication points");
    assert!(ra.len() > 10);
    let mut compared = 0;
    for (j, name) in hb.iter().enumerate() {
        let col_a = column(&ha, &ra, &format!("M.{name}").replace("M.time", "time"));
        let col_b: Vec<f64> = rb.iter().map(|r| r[j]).collect();
        let scale = col_b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, (a, b)) in col_a.iter().zip(&col_b).enumerate() {
            let tol = 1e-12 * a.abs().max(b.abs()).max(1e-9 * scale);
            assert!(
                (a - b).abs() <= tol,
                "{name} at row {i}: aab {a:e} vs fmpy {b:e}"
            );
            compared += 1;
        }
    }
    // the run did something: some output moved
    let moved = hb.iter().enumerate().skip(1).any(|(j, _)| {
        let first = rb[0][j];
        rb.iter().any(|r| (r[j] - first).abs() > 0.0)
    });
    assert!(moved, "no output changed; the comparison would be vacuous");
    eprintln!("compared {compared} values with fmpy");
}

#[test]
fn oscillator_matches_fmpy() {
    let d = scratch("fmpy_osc");
    let fmu = osc_fmu(&d);
    compare(
        &fmu,
        &d,
        "0.5",
        "0.001",
        &[("x0", "0.01"), ("c", "0.5"), ("F", "2")],
    );
}

#[test]
fn active_auxiliary_bearing_matches_fmpy() {
    let d = scratch("fmpy_aab");
    let fmu = project_fmu("ActiveAuxiliaryBearing");
    // a static push on the bearing with the PID on, then the passive bearing
    compare(
        &fmu,
        &d,
        "0.01",
        "1e-5",
        &[
            ("contactForce.y", "-200"),
            ("contactForce.x", "50"),
            ("pid.enabled", "true"),
        ],
    );
    compare(&fmu, &d, "0.005", "2e-5", &[("contactForce.y", "-100")]);
}

#[test]
fn fmi2_oscillator_matches_fmpy() {
    let d = scratch("fmpy_osc2");
    let fmu = osc2_fmu(&d, "Oscillator2.fmu");
    compare(
        &fmu,
        &d,
        "0.5",
        "0.001",
        &[("x0", "0.01"), ("c", "0.5"), ("F", "2")],
    );
}

/// A third-party FMI 2.0 FMU, exported by pythonfmu from PyPI: the rotor falls onto the fixed
/// bearing (its inputs stay 0), bounces and settles; the Real, Integer and Boolean outputs
/// agree with fmpy's at every communication point. Both run the same Python arithmetic in the
/// same order, so the 1e-12 of `compare` only absorbs the text round trip of the CSVs.
#[test]
fn pythonfmu_rotor_matches_fmpy() {
    let d = scratch("fmpy_pythonfmu");
    let fmu = pythonfmu_rotor(&d);
    compare(&fmu, &d, "0.02", "1e-4", &[("contactDamping", "5000")]);
}
