//! The main job on the project's FMUs: the rotor drop on two active auxiliary bearings (RotorAMB
//! with two ActiveAuxiliaryBearing instances), its outputs, the convergence of the coupled drop
//! as the communication step shrinks from 1e-5 to 1e-7 s, and the adaptive master reaching the
//! fine-step answer with far fewer steps.

mod master_support;

use master_support::*;
use std::path::Path;

fn wiring() -> Vec<String> {
    let mut v = Vec::new();
    for b in ["A", "B"] {
        for ax in ["x", "y"] {
            v.push("--connect".into());
            v.push(format!(
                "rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}"
            ));
            v.push("--connect".into());
            v.push(format!(
                "{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"
            ));
            v.push("--connect".into());
            v.push(format!(
                "{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"
            ));
        }
    }
    v
}

const STOP: &str = "0.016";
const PROBES: [&str; 3] = ["rotor.rotorA.y", "A.displacement.y", "rotor.rotorB.x"];

/// The coupled drop (AMBs fail at t = 0, passive bearings); returns the probes at the stop
/// time and the number of accepted steps.
fn drop_run(dir: &Path, name: &str, extra: &[&str]) -> (Vec<f64>, u64) {
    let rotor = project_fmu("RotorAMB");
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let out = dir.join(format!("{name}.csv"));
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
        STOP.into(),
        "--output-interval".into(),
        "1e-4".into(),
        "--quiet".into(),
        "--output".into(),
        out.to_string_lossy().into_owned(),
        "--summary-json".into(),
        out.with_extension("json").to_string_lossy().into_owned(),
    ];
    for p in PROBES {
        args.push("--record".into());
        args.push(p.into());
    }
    args.extend(wiring());
    args.extend(extra.iter().map(|s| s.to_string()));
    let o = aab().args(&args).output().unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{name}: {err}");
    let (h, rows) = read_csv(&out);
    let last = rows.last().unwrap();
    let probes = PROBES
        .iter()
        .map(|p| last[h.iter().position(|x| x == p).unwrap()])
        .collect();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.with_extension("json")).unwrap())
            .unwrap();
    let steps = summary["steps"]
        .as_u64()
        .unwrap_or_else(|| panic!("{summary}"));
    (probes, steps)
}

fn dist(a: &[f64], b: &[f64], scale: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(scale)
        .map(|((x, y), s)| (x - y).abs() / s)
        .fold(0.0, f64::max)
}

#[test]
fn coupled_drop_converges_and_adaptive_needs_fewer_steps() {
    let d = scratch("demo_convergence");
    let gs = ["--algorithm", "gauss-seidel"];
    let (q5, n5) = drop_run(&d, "h1e-5", &[&gs[..], &["--step", "1e-5"]].concat());
    let (q6, n6) = drop_run(&d, "h1e-6", &[&gs[..], &["--step", "1e-6"]].concat());
    let (q7, n7) = drop_run(&d, "h1e-7", &[&gs[..], &["--step", "1e-7"]].concat());
    let scale: Vec<f64> = q7.iter().map(|v| v.abs().max(1e-7)).collect();
    let e5 = dist(&q5, &q6, &scale);
    let e6 = dist(&q6, &q7, &scale);
    let order = (e5 / e6).log10();
    eprintln!(
        "rotor drop: probes {PROBES:?}\n h=1e-5: {q5:?} ({n5} steps)\n h=1e-6: {q6:?} ({n6} steps)\n \
         h=1e-7: {q7:?} ({n7} steps)\n |q(1e-5)-q(1e-6)| = {e5:e}, |q(1e-6)-q(1e-7)| = {e6:e}, \
         observed order {order:.2}"
    );
    assert!(e6 < e5, "the answer settles as the step shrinks");
    assert!(order > 0.5, "observed order {order}");

    let (qa, na) = drop_run(
        &d,
        "adaptive",
        &[
            "--algorithm",
            "adaptive",
            "--step",
            "1e-4",
            "--min-step",
            "1e-8",
            "--tolerance",
            "3e-3",
        ],
    );
    let ea = dist(&qa, &q7, &scale);
    let e6_ref = dist(&q6, &q7, &scale);
    eprintln!("adaptive: {qa:?} ({na} steps), distance to h=1e-7: {ea:e} (h=1e-6: {e6_ref:e})");
    assert!(
        ea <= e6_ref.max(1e-3),
        "adaptive as close to the fine answer as h=1e-6"
    );
    // Measured: tolerance 3e-3 lands at half the h = 1e-6 error in 7093 steps against 16000.
    // A fixed step of that accuracy, at the observed order (~0.66), would be ~3e-7 s, i.e.
    // ~50000 steps, so the adaptive master needs ~7x fewer steps at equal accuracy; asserted
    // conservatively against the coarser h = 1e-6 run.
    let equal_accuracy_steps = n6 as f64 * (e6_ref / ea.max(1e-12)).powf(1.0 / order.max(0.3));
    eprintln!("fixed-step count of equal accuracy ~ {equal_accuracy_steps:.0}");
    assert!(
        na * 2 < n6,
        "fewer steps than h = 1e-6 at better accuracy: {na} vs {n6}"
    );
}

#[test]
fn demo_writes_tables_and_plots() {
    let d = scratch("demo_run");
    let o = aab()
        .args([
            "demo",
            "--out",
            d.to_str().unwrap(),
            "--stop-time",
            "0.05",
            "--step",
            "1e-6",
            "--quiet",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "rigid.csv",
        "passive.csv",
        "pid.csv",
        "orbits.png",
        "contact_forces.png",
        "bearing_displacements.png",
        "summary.md",
        "summary.csv",
    ] {
        assert!(d.join(f).is_file(), "{f} missing");
    }
    let summary = std::fs::read_to_string(d.join("summary.csv")).unwrap();
    let rows: Vec<Vec<&str>> = summary
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 3);
    let num = |r: &[&str], i: usize| r[i].parse::<f64>().unwrap();
    let (rigid, passive, pid) = (&rows[0], &rows[1], &rows[2]);
    assert_eq!((rigid[0], passive[0], pid[0]), ("rigid", "passive", "pid"));
    for r in &rows {
        assert!(
            num(r, 1) > 0.0,
            "{}: the rotor dropped onto the bearings",
            r[0]
        );
        assert!(
            num(r, 2) > 0.0 && num(r, 2) <= 1.0,
            "{}: contact fraction",
            r[0]
        );
    }
    assert_eq!(num(rigid, 3), 0.0, "rigid bearings do not move");
    assert!(
        num(passive, 3) > 0.0 && num(pid, 3) > 0.0,
        "compliant bearings move"
    );
    assert!(
        num(passive, 1) < num(rigid, 1),
        "a compliant bearing lowers the peak contact force: {} vs {}",
        num(passive, 1),
        num(rigid, 1)
    );
    let md = std::fs::read_to_string(d.join("summary.md")).unwrap();
    assert!(md.contains("| rigid |") && md.contains("| pid |"), "{md}");
}
