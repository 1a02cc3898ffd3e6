//! The master's Model Exchange path with third-party FMUs exported by PyPI's pythonfmu3 (FMI 3.0
//! Model Exchange; pythonfmu 0.7.0, the FMI 2.0 exporter, offers Co-Simulation only): a
//! bouncing ball against fmpy's ME result (CVode) and against its closed form, a chain of two
//! lags integrated together against its closed form, the same chain with one lag as
//! Co-Simulation, an algebraic loop refused, an interface the FMU lacks refused, and an SSP
//! file that selects Model Exchange by the master's annotation.

mod master_support;

use master_support::*;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Build a pythonfmu3 model of `tests/master_support/<script>.py` into `dir`.
fn pythonfmu3_build(dir: &Path, script: &str, model: &str) -> PathBuf {
    let file = format!("{script}.py");
    std::fs::copy(
        repo().join("tests/master_support").join(&file),
        dir.join(&file),
    )
    .unwrap();
    let o = Command::new(venv_python())
        .current_dir(dir)
        .args(["-m", "pythonfmu3", "build", "-f", &file, "-d"])
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "pythonfmu3 build failed (is pythonfmu3 in .venv? scripts/setup-venv.sh): {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let p = dir.join(format!("{model}.fmu"));
    assert!(p.is_file());
    p
}

fn simulate(args: &[String]) -> String {
    let o = aab().args(args).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    stderr(&o)
}

fn args(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// The ball's height at `t` from the closed form: free fall from h0, then parabolas between
/// impacts, each starting at e times the impact speed.
fn ball_height(t: f64, h0: f64, g: f64, e: f64) -> f64 {
    let t1 = (2.0 * h0 / g).sqrt();
    if t <= t1 {
        return h0 - 0.5 * g * t * t;
    }
    let (mut start, mut v) = (t1, e * g * t1);
    loop {
        let flight = 2.0 * v / g;
        if t <= start + flight {
            let s = t - start;
            return v * s - 0.5 * g * s * s;
        }
        start += flight;
        v *= e;
    }
}

#[test]
fn bouncing_ball_matches_fmpy_and_the_closed_form() {
    let d = scratch("me-ball");
    let fmu = pythonfmu3_build(&d, "pyball_me", "PyBallMe");
    let rtol = "1e-8";
    let ours = d.join("aab.csv");
    let said = simulate(&args(&[
        "simulate",
        "--fmu",
        &format!("B={}", fmu.display()),
        "--interface",
        "B=me",
        "--stop-time",
        "2",
        "--step",
        "0.01",
        "--tolerance",
        rtol,
        "--quiet",
        "--output",
        ours.to_str().unwrap(),
    ]));
    // 2 s holds four impacts: 0.452, 1.084, 1.526, 1.836 s (e = 0.7).
    assert!(said.contains("4 state"), "{said}");
    let theirs = d.join("fmpy.csv");
    let o = Command::new(venv_python())
        .arg(repo().join("tests/python/fmpy_me.py"))
        .args([fmu.to_str().unwrap(), "2", "0.01", rtol])
        .arg(&theirs)
        .args(["h", "v"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (ha, ra) = read_csv(&ours);
    let (hb, rb) = read_csv(&theirs);
    let (ta, xa, va) = (
        column(&ha, &ra, "time"),
        column(&ha, &ra, "B.h"),
        column(&ha, &ra, "B.v"),
    );
    let (tb, xb, vb) = (
        column(&hb, &rb, "time"),
        column(&hb, &rb, "h"),
        column(&hb, &rb, "v"),
    );
    assert_eq!(ta.len(), 201);
    // fmpy adds rows at the events; compare at the communication points both have.
    let mut compared = 0;
    let (mut dh, mut dv, mut dx) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (k, &t) in ta.iter().enumerate() {
        dx = dx.max((xa[k] - ball_height(t, 1.0, 9.81, 0.7)).abs());
        if let Some(j) = tb.iter().position(|&s| (s - t).abs() < 1e-12) {
            dh = dh.max((xa[k] - xb[j]).abs());
            dv = dv.max((va[k] - vb[j]).abs());
            compared += 1;
        }
    }
    assert!(compared >= 195, "{compared} common points");
    // Both integrate to rtol = 1e-8 with atol = rtol × nominal (1): the global error of each
    // over its ~350 steps is at most ~350 × 1e-8 ≈ 4e-6 m; an impact-time error δ moves v by
    // (1 + e) g δ. 1e-5 m and 1e-4 m/s bound the sum of both errors with a margin of two to
    // three (measured: 1.2e-7 m, 1.0e-6 m/s).
    assert!(dh < 1e-5, "max |h_aab - h_fmpy| = {dh:e}");
    assert!(dv < 1e-4, "max |v_aab - v_fmpy| = {dv:e}");
    assert!(dx < 1e-5, "max |h_aab - h_exact| = {dx:e}");
}

#[test]
fn two_lags_integrated_together_follow_t_exp_minus_t() {
    let d = scratch("me-chain");
    let fmu = pythonfmu3_build(&d, "pydecay_me", "PyDecay");
    let out = d.join("chain.csv");
    let f = fmu.display().to_string();
    simulate(&args(&[
        "simulate",
        "--fmu",
        &format!("A={f}"),
        "--fmu",
        &format!("B={f}"),
        "--interface",
        "*=me",
        "--connect",
        "A.x=B.u",
        "--set",
        "B.x=0",
        "--stop-time",
        "3",
        "--step",
        "0.1",
        "--tolerance",
        "1e-8",
        "--quiet",
        "--output",
        out.to_str().unwrap(),
    ]));
    let (h, rows) = read_csv(&out);
    let (t, a, b) = (
        column(&h, &rows, "time"),
        column(&h, &rows, "A.x"),
        column(&h, &rows, "B.x"),
    );
    assert_eq!(t.len(), 31);
    let mut worst = 0.0_f64;
    for k in 0..t.len() {
        worst = worst
            .max((a[k] - (-t[k]).exp()).abs())
            .max((b[k] - t[k] * (-t[k]).exp()).abs());
    }
    // Held to rtol = 1e-8 with atol = 1e-8 over ~180 steps: the global error stays below
    // 180 × 1e-8 ≈ 2e-6 (measured 3.8e-9); 1e-6 would flag a connection read a step late
    // (that is a lag of h × max|x_A'| = 0.1 at the first point).
    assert!(worst < 1e-6, "max error {worst:e}");
}

#[test]
fn a_co_simulation_lag_feeds_a_model_exchange_lag_held_over_each_step() {
    let d = scratch("me-mixed");
    let fmu = pythonfmu3_build(&d, "pydecay_me", "PyDecay");
    let out = d.join("mixed.csv");
    let f = fmu.display().to_string();
    let h: f64 = 0.1;
    simulate(&args(&[
        "simulate",
        "--fmu",
        &format!("A={f}"),
        "--fmu",
        &format!("B={f}"),
        "--interface",
        "B=me",
        "--connect",
        "A.x=B.u",
        "--set",
        "B.x=0",
        "--stop-time",
        "3",
        "--step",
        "0.1",
        "--tolerance",
        "1e-8",
        "--quiet",
        "--output",
        out.to_str().unwrap(),
    ]));
    let (hd, rows) = read_csv(&out);
    let (a, b) = (column(&hd, &rows, "A.x"), column(&hd, &rows, "B.x"));
    // B integrates x_B' = -x_B + x_A(t_n) over [t_n, t_n+1]: exactly
    // x_B(n+1) = x_B(n) e^-h + x_A(n) (1 - e^-h); A's exact step gives x_A(n) = e^(-n h).
    let (mut xa, mut xb, mut worst) = (1.0_f64, 0.0_f64, 0.0_f64);
    for k in 1..rows.len() {
        xb = xb * (-h).exp() + xa * (1.0 - (-h).exp());
        xa *= (-h).exp();
        worst = worst.max((a[k] - xa).abs()).max((b[k] - xb).abs());
    }
    // The ME lag restarts at every point (order one, a held input that jumps): 30 restarts
    // of an integration held to 1e-8, measured 3.5e-8; 1e-6 is far below the 9.5e-2 a wrong
    // hold (the value at t_n+1 instead of t_n) would make at the first step.
    assert!(worst < 1e-6, "max error {worst:e}");
}

#[test]
fn an_algebraic_loop_and_a_missing_interface_are_refused() {
    let d = scratch("me-refused");
    let decay = pythonfmu3_build(&d, "pydecay_me", "PyDecay");
    let ball = pythonfmu3_build(&d, "pyball_me", "PyBallMe");
    let f = decay.display().to_string();
    // pythonfmu3 declares no dependencies: each output may depend on each input (FMI 3.0
    // 2.4.8), so a ring of two is an algebraic loop the master cannot solve.
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("A={f}"),
        "--fmu",
        &format!("B={f}"),
        "--interface",
        "*=me",
        "--connect",
        "A.x=B.u",
        "--connect",
        "B.x=A.u",
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("algebraic loop") && e.contains("A.x -> B.u"),
        "{e}"
    );
    // The same ring with one of them as Co-Simulation has no algebraic loop.
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("A={f}"),
        "--fmu",
        &format!("B={f}"),
        "--interface",
        "A=me",
        "--connect",
        "A.x=B.u",
        "--connect",
        "B.x=A.u",
        "--stop-time",
        "1",
        "--step",
        "0.1",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // The ball offers Model Exchange only.
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("B={}", ball.display()),
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("does not offer Co-Simulation"),
        "{}",
        stderr(&o)
    );
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("B={}", ball.display()),
        "--interface",
        "C=me",
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no component"), "{}", stderr(&o));
}

#[test]
fn an_ssp_annotation_selects_model_exchange() {
    let d = scratch("me-ssp");
    let fmu = pythonfmu3_build(&d, "pyball_me", "PyBallMe");
    let ssd = d.join("ball.ssd");
    std::fs::write(
        &ssd,
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="ball">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="B" type="application/x-fmu-sharedlibrary" source="{}"/>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="org.aab.master"><aab:Experiment xmlns:aab="urn:aab:master:1" stepSize="0.01" tolerance="1e-8"/><aab:Interface xmlns:aab="urn:aab:master:1" component="B" interface="me"/></ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#,
            fmu.display()
        ),
    )
    .unwrap();
    let out = d.join("ssp.csv");
    let said = simulate(&args(&[
        "simulate",
        ssd.to_str().unwrap(),
        "--quiet",
        "--output",
        out.to_str().unwrap(),
    ]));
    assert!(said.contains("rtol 1e-8"), "{said}");
    let (h, rows) = read_csv(&out);
    let (t, x) = (column(&h, &rows, "time"), column(&h, &rows, "B.h"));
    assert_eq!(t.len(), 101);
    // One impact at 0.4515 s and the rise after it, to the closed form (as above: 1e-5 m).
    let worst = t
        .iter()
        .zip(&x)
        .map(|(&t, &x)| (x - ball_height(t, 1.0, 9.81, 0.7)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-5, "{worst:e}");
}
