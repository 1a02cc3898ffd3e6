//! The demo's gentle drop (the paper's PID, AMBs off at 10 ms) with the project's FMUs as Model
//! Exchange: all three integrated together by the master's BDF, and the rotor as ME with the
//! two bearings as Co-Simulation, against the Co-Simulation drop at 0.25 µs.
//!
//! The reference is the Co-Simulation drop extrapolated to step zero: its coupling error is of
//! first order in the step (zero-order hold of the exchanged signals), so 2 F(h) - F(2h) removes
//! the first-order term and |F(h) - F(2h)| bounds what is left (the second-order rest is smaller
//! than the first-order term it corrects). Measured (25 ms): CS 783.82 N at 0.25 µs, 782.30 N at
//! 0.5 µs, extrapolated 785.35 N; all-ME at rtol 1e-6 785.41 N; mixed 786.62 N at 0.25 µs and
//! 790.80 N at 0.5 µs (extrapolated 782.43 N); first contact at 20.1085 ms in all.

mod master_support;

use master_support::*;
use std::path::Path;

/// Stop after the first impact and its rebound (contact at 20.1 ms, peak at 20.13 ms).
const STOP: &str = "0.025";

fn drop_run(dir: &Path, tag: &str, step: &str, extra: &[&str]) -> (f64, f64) {
    let rotor = project_fmu("RotorAMB");
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let out = dir.join(format!("{tag}.csv"));
    let mut a: Vec<String> = vec![
        "simulate".into(),
        "--fmu".into(),
        format!("rotor={}", rotor.display()),
    ];
    for b in ["A", "B"] {
        a.push("--fmu".into());
        a.push(format!("{b}={}", bearing.display()));
        a.push("--set".into());
        a.push(format!("{b}.pid.enabled=true"));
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
                a.push("--connect".into());
                a.push(format!("{from}={to}"));
            }
            a.push("--record".into());
            a.push(format!("rotor.auxBearing{b}.contactForce.{ax}"));
        }
    }
    for s in [
        "--set",
        "rotor.amb.failureTime=0.01",
        "--stop-time",
        STOP,
        "--step",
        step,
        "--quiet",
        "--output",
    ] {
        a.push(s.into());
    }
    a.push(out.to_string_lossy().into_owned());
    a.extend(extra.iter().map(|s| s.to_string()));
    let o = aab().args(&a).output().unwrap();
    assert!(o.status.success(), "{tag}: {}", stderr(&o));
    let (h, rows) = read_csv(&out);
    let t = column(&h, &rows, "time");
    let f: Vec<Vec<f64>> = ["A", "B"]
        .iter()
        .flat_map(|b| {
            ["x", "y"]
                .map(|ax| column(&h, &rows, &format!("rotor.auxBearing{b}.contactForce.{ax}")))
        })
        .collect();
    let (mut first, mut peak) = (None, 0.0_f64);
    for k in 0..t.len() {
        let m = f[0][k].hypot(f[1][k]).max(f[2][k].hypot(f[3][k]));
        if m > 0.0 && first.is_none() {
            first = Some(t[k]);
        }
        peak = peak.max(m);
    }
    (first.unwrap_or_else(|| panic!("{tag}: no contact")), peak)
}

#[test]
fn model_exchange_drops_agree_with_the_co_simulation_drop() {
    let d = scratch("me-drop");
    let (t_cs, f_cs) = drop_run(&d, "cs", "2.5e-7", &[]);
    let (_, f_cs2) = drop_run(&d, "cs2", "5e-7", &[]);
    let f_ref = 2.0 * f_cs - f_cs2;
    let cs_err = (f_cs - f_cs2).abs();
    // One 0.25 µs output step: the output grid's resolution of the first contact.
    let grid = 2.5e-7;

    let rtol = 1e-6;
    let (t_me, f_me) = drop_run(
        &d,
        "me",
        "2.5e-7",
        &["--interface", "*=me", "--tolerance", "1e-6"],
    );
    // The solver's error on the peak: 100 rtol of it, the margin BDF's local control leaves to
    // the global error over the few hundred steps of an impact (measured 0.06 N, 0.1 rtol).
    let me_err = 100.0 * rtol * f_ref;
    assert!(
        (f_me - f_ref).abs() <= cs_err + me_err,
        "all-ME peak {f_me} N vs CS {f_ref} N (extrapolated) ± {cs_err} + {me_err}"
    );
    // The CS drop sees a contact at the end of the step that starts it (zero-order hold): the
    // same instant up to one step and the grid.
    assert!(
        (t_me - t_cs).abs() <= 2.0 * grid,
        "first contact {t_me} vs {t_cs}"
    );

    let (t_mx, f_mx) = drop_run(&d, "mixed", "2.5e-7", &["--interface", "rotor=me"]);
    let (_, f_mx2) = drop_run(&d, "mixed2", "5e-7", &["--interface", "rotor=me"]);
    // The mixed drop holds the bearings' signals over a step as the CS drop does: first order
    // in the step, its error estimate |F(h) - F(2h)| (4.2 N measured), twice that as margin,
    // plus the reference's own.
    let mx_err = 2.0 * (f_mx - f_mx2).abs() + cs_err;
    assert!(
        (f_mx - f_ref).abs() <= mx_err,
        "mixed peak {f_mx} N vs CS {f_ref} N (extrapolated) ± {mx_err}"
    );
    assert!(
        (t_mx - t_cs).abs() <= 2.0 * grid,
        "first contact {t_mx} vs {t_cs}"
    );
}

#[test]
fn the_drop_ssd_runs_as_model_exchange_by_its_annotation_or_the_flag() {
    // examples/drop (the demo's gentle PID drop) with the FMUs beside it; the annotation
    // `aab:Interface` and `--interface` select the same run, byte for byte.
    let d = scratch("me-drop-ssd");
    let res = d.join("resources");
    std::fs::create_dir_all(&res).unwrap();
    for f in std::fs::read_dir(repo().join("examples/drop/resources")).unwrap() {
        let f = f.unwrap().path();
        std::fs::copy(&f, res.join(f.file_name().unwrap())).unwrap();
    }
    for name in ["RotorAMB", "ActiveAuxiliaryBearing"] {
        std::fs::copy(project_fmu(name), res.join(format!("{name}.fmu"))).unwrap();
    }
    let ssd = std::fs::read_to_string(repo().join("examples/drop/SystemStructure.ssd")).unwrap();
    let tag = r#"<aab:Experiment xmlns:aab="urn:aab:master:1""#;
    assert!(ssd.contains(tag));
    let annotated = ssd.replacen(
        tag,
        &format!(
            r#"<aab:Interface xmlns:aab="urn:aab:master:1" component="rotor" interface="me"/>{tag}"#
        ),
        1,
    );
    std::fs::write(d.join("plain.ssd"), &ssd).unwrap();
    std::fs::write(d.join("me.ssd"), &annotated).unwrap();
    let run_ssd = |file: &str, extra: &[&str], out: &str| {
        let mut a = vec![
            "simulate".to_string(),
            d.join(file).to_string_lossy().into_owned(),
            "--stop-time".into(),
            "0.021".into(),
            "--quiet".into(),
            "--output".into(),
            d.join(out).to_string_lossy().into_owned(),
        ];
        a.extend(extra.iter().map(|s| s.to_string()));
        let o = aab().args(&a).output().unwrap();
        assert!(o.status.success(), "{file}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("Model Exchange: 1 component(s)"),
            "{}",
            stderr(&o)
        );
        std::fs::read(d.join(out)).unwrap()
    };
    let by_annotation = run_ssd("me.ssd", &[], "a.csv");
    let by_flag = run_ssd("plain.ssd", &["--interface", "rotor=me"], "f.csv");
    assert!(
        by_annotation == by_flag,
        "the annotated SSD and the flag differ"
    );
    // The first contact (20.1 ms) lies inside the run: the rotor met a bearing.
    let (h, rows) = read_csv(&d.join("a.csv"));
    let f = column(&h, &rows, "rotor.auxBearingA.contactForce.y");
    assert!(f.iter().any(|v| *v != 0.0));
}

#[test]
fn the_fmi2_twins_as_model_exchange_give_the_fmi3_drop_byte_for_byte() {
    // The same models behind the other ABI: fmi2SetTime/SetContinuousStates/GetDerivatives/
    // GetEventIndicators/NewDiscreteStates where FMI 3.0 has its calls. Until just after the
    // first contact (20.1 ms), every component as Model Exchange.
    let d = scratch("me-drop-fmi2");
    let run = |rotor: &Path, bearing: &Path, out: &str| {
        let mut a: Vec<String> = vec![
            "simulate".into(),
            "--fmu".into(),
            format!("rotor={}", rotor.display()),
            "--interface".into(),
            "*=me".into(),
        ];
        for b in ["A", "B"] {
            a.push("--fmu".into());
            a.push(format!("{b}={}", bearing.display()));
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
                    a.push("--connect".into());
                    a.push(format!("{from}={to}"));
                }
            }
        }
        for s in [
            "--set",
            "rotor.amb.failureTime=0.01",
            "--stop-time",
            "0.021",
            "--step",
            "1e-6",
            "--tolerance",
            "1e-6",
            "--quiet",
            "--output",
        ] {
            a.push(s.into());
        }
        a.push(d.join(out).to_string_lossy().into_owned());
        let o = aab().args(&a).output().unwrap();
        assert!(o.status.success(), "{out}: {}", stderr(&o));
        std::fs::read_to_string(d.join(out)).unwrap()
    };
    let v3 = run(
        &project_fmu("RotorAMB"),
        &project_fmu("ActiveAuxiliaryBearing"),
        "fmi3.csv",
    );
    let v2 = run(
        &project_fmu2("RotorAMB"),
        &project_fmu2("ActiveAuxiliaryBearing"),
        "fmi2.csv",
    );
    assert!(v3.lines().count() > 21000);
    assert!(v2 == v3, "the FMI 2.0 and FMI 3.0 ME drops differ");
}
