//! A third-party FMI 2.0 rotor, exported with PyPI's pythonfmu (`master_support/pyrotor2.py`,
//! the arithmetic of the pythonfmu3 rotor `pyrotor.py`), co-simulated with our FMI 3.0
//! ActiveAuxiliaryBearing in one system: the mixed FMI 2.0 + FMI 3.0 system gives the all-FMI 3.0
//! system's numbers bit for bit. pythonfmu answers a refused step (do_step returning False) with
//! fmi2Discard and fmi2Terminated = true: the master ends the run there, as FMI 2.0 (4.2.3) asks.

mod master_support;

use master_support::*;
use std::path::Path;

const RECORD: [&str; 6] = [
    "R.auxBearingA.contactForce.x",
    "R.auxBearingA.contactForce.y",
    "R.rotorA.x",
    "R.rotorA.y",
    "A.displacement.y",
    "A.velocity.y",
];

/// The rotor `rotor` on bearing A, wired per the contract; returns the CSV text and stderr.
fn coupled(dir: &Path, rotor: &Path, tag: &str, extra: &[&str]) -> (bool, String, String) {
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let out = dir.join(format!("{tag}.csv"));
    let mut args: Vec<String> = vec![
        "simulate".into(),
        "--fmu".into(),
        format!("R={}", rotor.display()),
        "--fmu".into(),
        format!("A={}", bearing.display()),
        "--stop-time".into(),
        "0.05".into(),
        "--step".into(),
        "1e-5".into(),
        "--output-interval".into(),
        "5e-4".into(),
        "--quiet".into(),
        "--output".into(),
        out.to_string_lossy().into_owned(),
    ];
    for r in RECORD {
        args.push("--record".into());
        args.push(r.into());
    }
    for ax in ["x", "y"] {
        for (from, to) in [
            (
                format!("R.auxBearingA.contactForce.{ax}"),
                format!("A.contactForce.{ax}"),
            ),
            (
                format!("A.displacement.{ax}"),
                format!("R.auxBearingA.displacement.{ax}"),
            ),
            (
                format!("A.velocity.{ax}"),
                format!("R.auxBearingA.velocity.{ax}"),
            ),
        ] {
            args.push("--connect".into());
            args.push(format!("{from}={to}"));
        }
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    let o = aab().args(&args).output().unwrap();
    let csv = std::fs::read_to_string(&out).unwrap_or_default();
    (o.status.success(), csv, stderr(&o))
}

#[test]
fn pythonfmu_fmi2_rotor_on_the_fmi3_bearing_equals_the_fmi3_system() {
    let d = scratch("pythonfmu_mixed");
    let rotor2 = pythonfmu_rotor(&d);
    let rotor3 = pythonfmu3_rotor(&d);
    let (ok2, csv2, e2) = coupled(&d, &rotor2, "fmi2", &[]);
    assert!(ok2, "FMI 2.0 rotor: {e2}");
    let (ok3, csv3, e3) = coupled(&d, &rotor3, "fmi3", &[]);
    assert!(ok3, "FMI 3.0 rotor: {e3}");
    assert_eq!(
        csv2.lines().count(),
        102,
        "header and t = 0 ... 0.05 every 0.5 ms"
    );
    assert_eq!(
        csv2, csv3,
        "mixed FMI 2.0 + 3.0 system = FMI 3.0 system, bit for bit"
    );
    // The comparison is not vacuous: the rotor dropped onto the bearing and pressed it down
    // harder than its weight (the impact).
    let (h, rows) = read_csv(&d.join("fmi2.csv"));
    let weight = 10.0 * 9.81;
    let peak = column(&h, &rows, "R.auxBearingA.contactForce.y")
        .iter()
        .fold(0.0f64, |m, v| m.max(-v));
    assert!(
        peak > weight,
        "peak contact force {peak} N, weight {weight} N"
    );
    let dy = column(&h, &rows, "A.displacement.y");
    assert!(dy.iter().any(|&y| y < 0.0), "the bearing moved down");
}

#[test]
fn pythonfmu_refused_step_ends_the_run() {
    let d = scratch("pythonfmu_terminate");
    let rotor2 = pythonfmu_rotor(&d);
    let (ok, csv, e) = coupled(&d, &rotor2, "term", &["--set", "R.maxStep=5e-6"]);
    assert!(ok, "a termination request is a regular end: {e}");
    assert!(
        e.contains("R asked to terminate the simulation at t=0"),
        "{e}"
    );
    assert_eq!(
        csv.lines().count(),
        2,
        "header and the initial row only: {csv}"
    );
}
