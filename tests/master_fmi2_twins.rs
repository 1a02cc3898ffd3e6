//! The rotor drop with the FMI 2.0 twins of our FMUs (`target/fmu/fmi2/`, the same models behind
//! the FMI 2.0 ABI) gives the FMI 3.0 result bit for bit: the demo's three cases, a mixed system
//! (FMI 2.0 rotor on FMI 3.0 bearings), and the adaptive master, whose rejected steps roll every
//! FMU back with fmi2GetFMUstate/fmi2SetFMUstate.

mod master_support;

use master_support::*;
use std::path::Path;

fn demo(out: &Path, fmu_dir: &Path) {
    let o = aab()
        .args(["demo", "--out", out.to_str().unwrap()])
        .args(["--fmu-dir", fmu_dir.to_str().unwrap()])
        .args([
            "--scenario",
            "gentle",
            "--failure-time",
            "0.002",
            "--stop-time",
            "0.02",
        ])
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}: {}", fmu_dir.display(), stderr(&o));
}

#[test]
fn demo_with_the_fmi2_twins_is_the_fmi3_demo_bit_for_bit() {
    let d = scratch("fmi2_twins_demo");
    // Both sets of FMUs must be there (the assertion says how to build them).
    project_fmu("RotorAMB");
    project_fmu2("RotorAMB");
    let (d3, d2) = (d.join("fmi3"), d.join("fmi2"));
    demo(&d3, &repo().join("target/fmu"));
    demo(&d2, &repo().join("target/fmu/fmi2"));
    for case in ["rigid", "passive", "pid"] {
        let a = std::fs::read_to_string(d3.join(format!("gentle-{case}.csv"))).unwrap();
        let b = std::fs::read_to_string(d2.join(format!("gentle-{case}.csv"))).unwrap();
        assert_eq!(a.lines().count(), 2002, "{case}");
        assert!(
            a == b,
            "{case}: the FMI 2.0 twins differ from the FMI 3.0 FMUs"
        );
        let (h, rows) = read_csv(&d2.join(format!("gentle-{case}.csv")));
        let f = column(&h, &rows, "rotor.auxBearingA.contactForce.y");
        assert!(
            f.iter().any(|&v| v != 0.0),
            "{case}: the rotor reached bearing A"
        );
    }
}

/// The coupled drop (AMBs fail at t = 0) with the rotor from `rotor` and both bearings from
/// `bearing`; returns the CSV text and aab's closing line.
fn drop_run(d: &Path, tag: &str, rotor: &Path, bearing: &Path, extra: &[&str]) -> (String, String) {
    let out = d.join(format!("{tag}.csv"));
    let mut args: Vec<String> = vec![
        "simulate".into(),
        "--fmu".into(),
        format!("rotor={}", rotor.display()),
        "--fmu".into(),
        format!("A={}", bearing.display()),
        "--fmu".into(),
        format!("B={}", bearing.display()),
        "--set".into(),
        "rotor.amb.failureTime=0".into(),
        "--stop-time".into(),
        "0.016".into(),
        "--output-interval".into(),
        "1e-4".into(),
        "--quiet".into(),
        "--output".into(),
        out.to_string_lossy().into_owned(),
    ];
    for b in ["A", "B"] {
        for ax in ["x", "y"] {
            for (from, to) in [
                (
                    format!("rotor.auxBearing{b}.contactForce.{ax}"),
                    format!("{b}.contactForce.{ax}"),
                ),
                (
                    format!("{b}.displacement.{ax}"),
                    format!("rotor.auxBearing{b}.displacement.{ax}"),
                ),
                (
                    format!("{b}.velocity.{ax}"),
                    format!("rotor.auxBearing{b}.velocity.{ax}"),
                ),
            ] {
                args.push("--connect".into());
                args.push(format!("{from}={to}"));
            }
        }
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    let o = aab().args(&args).output().unwrap();
    let e = stderr(&o);
    assert!(o.status.success(), "{tag}: {e}");
    let line = e
        .lines()
        .find(|l| l.contains("steps accepted"))
        .unwrap_or_default()
        .to_string();
    (std::fs::read_to_string(out).unwrap(), line)
}

#[test]
fn mixed_and_adaptive_drops_with_the_fmi2_twins_are_bit_identical() {
    let d = scratch("fmi2_twins_drop");
    let (r3, b3) = (
        project_fmu("RotorAMB"),
        project_fmu("ActiveAuxiliaryBearing"),
    );
    let (r2, b2) = (
        project_fmu2("RotorAMB"),
        project_fmu2("ActiveAuxiliaryBearing"),
    );
    let gs = ["--step", "1e-6"];
    let (reference, _) = drop_run(&d, "gs33", &r3, &b3, &gs);
    let (mixed, _) = drop_run(&d, "gs23", &r2, &b3, &gs);
    assert!(mixed == reference, "FMI 2.0 rotor on FMI 3.0 bearings");
    let (mixed, _) = drop_run(&d, "gs32", &r3, &b2, &gs);
    assert!(mixed == reference, "FMI 3.0 rotor on FMI 2.0 bearings");

    // Adaptive steps with rejections: every rollback goes through the FMU-state functions of
    // each FMU's own ABI.
    let adaptive = [
        "--algorithm",
        "adaptive",
        "--step",
        "1e-4",
        "--min-step",
        "1e-8",
        "--tolerance",
        "3e-3",
    ];
    let (a3, line3) = drop_run(&d, "ad33", &r3, &b3, &adaptive);
    let (a2, line2) = drop_run(&d, "ad22", &r2, &b2, &adaptive);
    let rejected = |l: &str| -> u64 {
        let before = &l[..l.find(" rejected").unwrap()];
        before.rsplit(' ').next().unwrap().parse().unwrap()
    };
    assert!(
        rejected(&line3) > 0,
        "the adaptive run rejected steps: {line3}"
    );
    assert_eq!(rejected(&line2), rejected(&line3), "{line2} vs {line3}");
    assert!(a2 == a3, "adaptive drop: FMI 2.0 twins differ from FMI 3.0");
}
