//! Master algorithms, connections, SSP and CSV on the from-scratch oscillator FMU (two instances
//! of one FMU): refusals, unconnected inputs, fmi3Discard retries, convergence, adaptive steps.

mod master_support;

use master_support::*;
use std::path::{Path, PathBuf};

fn sim(args: &[String]) -> (std::process::Output, String) {
    let o = aab().args(args).output().unwrap();
    let e = stderr(&o);
    (o, e)
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

fn pair_args(fmu: &Path, out: &Path, extra: &[&str]) -> Vec<String> {
    let mut a = s(&[
        "simulate",
        "--fmu",
        &format!("A={}", fmu.display()),
        "--fmu",
        &format!("B={}", fmu.display()),
        "--connect",
        "A.springForce=B.F",
        "--set",
        "A.x0=0.01",
        "--set",
        "B.k=400",
        "--output",
        out.to_str().unwrap(),
        "--summary-json",
        out.with_extension("json").to_str().unwrap(),
    ]);
    a.extend(s(extra));
    a
}

/// What a run said: its standard error (for messages) and its run summary (for numbers).
struct Ran {
    stderr: String,
    summary: serde_json::Value,
}

impl Ran {
    /// A count of the run summary (`steps`, `rejected_steps`, `discarded_steps`, ...).
    fn stat(&self, key: &str) -> u64 {
        self.summary[key]
            .as_u64()
            .unwrap_or_else(|| panic!("no count `{key}` in {}", self.summary))
    }
}

impl std::fmt::Display for Ran {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.stderr)
    }
}

/// The run summary written next to the result file `out` (`pair_args`).
fn summary_of(out: &Path) -> serde_json::Value {
    let p = out.with_extension("json");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).unwrap()
}

fn osc(name: &str) -> (PathBuf, PathBuf) {
    let d = scratch(name);
    let f = osc_fmu(&d);
    (d, f)
}

#[test]
fn refuses_bad_connections_and_settings() {
    let (_d, f) = osc("refusals");
    let fa = format!("A={}", f.display());
    let fb = format!("B={}", f.display());
    let cases: &[(&[&str], &str)] = &[
        (&["--connect", "A.x=B.F"], "unit m does not match unit N"),
        (&["--connect", "A.springForce=B.x"], "B.x is not an input"),
        (&["--connect", "A.F=B.F"], "A.F is not an output"),
        (
            &["--connect", "A.steps=B.F"],
            "type Int32 does not match type Float64",
        ),
        (
            &[
                "--connect",
                "A.springForce=B.F",
                "--connect",
                "B.springForce=B.F",
            ],
            "B.F is already driven by A.springForce",
        ),
        (&["--connect", "A.nothing=B.F"], "has no variable `nothing`"),
        (&["--connect", "C.x=B.F"], "no component `C`"),
        (&["--set", "A.x=1"], "cannot set `A.x`"),
        (&["--set", "A.m=-1"], "below its min"),
        (&["--set", "A.flag=maybe"], "not a valid Boolean"),
        (
            &["--connect", "A.springForce"],
            "not of the form NAME.VAR=NAME.VAR",
        ),
    ];
    for (extra, want) in cases {
        let mut a = s(&[
            "simulate",
            "--fmu",
            &fa,
            "--fmu",
            &fb,
            "--stop-time",
            "0.1",
            "--step",
            "0.01",
        ]);
        a.extend(s(extra));
        let (o, e) = sim(&a);
        assert!(!o.status.success(), "{extra:?} was accepted");
        assert!(e.contains(want), "{extra:?}: expected `{want}`, got {e}");
        assert_eq!(e.lines().count(), 1, "one line: {e}");
    }
    let (o, e) = sim(&s(&["simulate", "--fmu", &fa, "--step", "0.01"]));
    assert!(!o.status.success() && e.contains("no stop time"), "{e}");
}

#[test]
fn unconnected_input_keeps_its_start_value_and_csv_is_exact() {
    let (d, f) = osc("unconnected");
    let out = d.join("b.csv");
    let (o, e) = sim(&s(&[
        "simulate",
        "--fmu",
        &format!("B={}", f.display()),
        "--set",
        "B.F=2",
        "--set",
        "B.c=20",
        "--set",
        "B.label=with,comma",
        "--stop-time",
        "2",
        "--step",
        "0.01",
        "--output",
        out.to_str().unwrap(),
    ]));
    assert!(o.status.success(), "{e}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with("time,B.x,B.v,B.springForce,B.steps\n"),
        "{text:.80}"
    );
    let (h, rows) = read_csv(&out);
    assert_eq!(rows.len(), 201, "one row per communication point incl. t0");
    assert_eq!(column(&h, &rows, "time")[200], 2.0);
    // damped to rest at the static deflection F/k
    let x = column(&h, &rows, "B.x");
    assert!((x[200] - 0.02).abs() < 1e-5, "x(end) = {}", x[200]);
    let steps = column(&h, &rows, "B.steps");
    assert_eq!(steps[200], 200.0);
    // full precision: every float cell reads back to a double that prints the same
    for line in text.lines().skip(1).take(50) {
        let cells: Vec<&str> = line.split(',').collect();
        // time and the Float64 columns; B.steps is an Int32 and prints as an integer
        for cell in &cells[..4] {
            let v: f64 = cell.parse().unwrap();
            assert_eq!(&format!("{v:?}"), cell);
        }
        assert!(cells[4].parse::<i64>().is_ok(), "{}", cells[4]);
    }
}

fn run_pair(f: &Path, d: &Path, name: &str, extra: &[&str]) -> (Vec<String>, Vec<Vec<f64>>, Ran) {
    let out = d.join(format!("{name}.csv"));
    let (o, e) = sim(&pair_args(f, &out, extra));
    assert!(o.status.success(), "{name}: {e}");
    let (h, r) = read_csv(&out);
    let ran = Ran {
        stderr: e,
        summary: summary_of(&out),
    };
    (h, r, ran)
}

fn final_value(h: &[String], r: &[Vec<f64>], name: &str) -> f64 {
    *column(h, r, name).last().unwrap()
}

#[test]
fn fixed_step_converges_at_first_order() {
    let (d, f) = osc("convergence");
    let stop = "1";
    let reference = {
        let (h, r, _) = run_pair(
            &f,
            &d,
            "ref",
            &[
                "--stop-time",
                stop,
                "--step",
                "1e-4",
                "--algorithm",
                "jacobi",
            ],
        );
        final_value(&h, &r, "B.x")
    };
    for alg in ["jacobi", "gauss-seidel"] {
        let mut errs = Vec::new();
        for hstep in ["8e-3", "4e-3", "2e-3"] {
            let (h, r, _) = run_pair(
                &f,
                &d,
                &format!("{alg}{hstep}"),
                &["--stop-time", stop, "--step", hstep, "--algorithm", alg],
            );
            errs.push((final_value(&h, &r, "B.x") - reference).abs());
        }
        let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        eprintln!("{alg}: errors {errs:?}, observed orders {orders:?}");
        for p in orders {
            assert!(
                (0.7..1.4).contains(&p),
                "{alg}: observed order {p}, errors {errs:?}"
            );
        }
    }
}

#[test]
fn discard_is_retried_from_a_saved_state() {
    let (d, f) = osc("discard");
    let (h1, r1, e1) = run_pair(
        &f,
        &d,
        "coarse",
        &[
            "--stop-time",
            "0.2",
            "--step",
            "0.01",
            "--set",
            "B.maxStep=0.003",
            "--algorithm",
            "jacobi",
        ],
    );
    assert!(e1.stat("discarded_steps") > 0, "{e1}");
    assert_eq!(r1.len(), 21, "the output grid stays that of --step");
    let (h2, r2, _) = run_pair(
        &f,
        &d,
        "fine",
        &[
            "--stop-time",
            "0.2",
            "--step",
            "0.0025",
            "--output-interval",
            "0.01",
            "--algorithm",
            "jacobi",
        ],
    );
    assert_eq!(r2.len(), 21);
    // B stepped in quarters either way; A stepped 0.01 (coarse) vs 0.0025 with the same
    // internal steps, so the B trajectories agree to rounding.
    for name in ["A.x", "B.x"] {
        let a = column(&h1, &r1, name);
        let b = column(&h2, &r2, name);
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(1e-6),
                "{name}: {x} vs {y}"
            );
        }
    }
    // Without FMU state the master cannot retry: a clear error, not a crash.
    let nostate = d.join("NoState.fmu");
    let so = build_osc_so(&d, &[]);
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation").replace(
        "canGetAndSetFMUState=\"true\"",
        "canGetAndSetFMUState=\"false\"",
    );
    zip_entries(
        &nostate,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    let out = d.join("ns.csv");
    let (o, e) = sim(&pair_args(
        &nostate,
        &out,
        &[
            "--stop-time",
            "0.2",
            "--step",
            "0.01",
            "--set",
            "B.maxStep=0.003",
        ],
    ));
    assert!(!o.status.success());
    assert!(
        e.contains("discarded the step") && e.contains("cannot be rolled back"),
        "{e}"
    );
    assert!(
        e.contains("[B]"),
        "the FMU's log line is routed with the instance name: {e}"
    );
}

#[test]
fn adaptive_steps_follow_the_tolerance_and_roll_back() {
    let (d, f) = osc("adaptive");
    let (hr, rr, _) = run_pair(
        &f,
        &d,
        "ref",
        &[
            "--stop-time",
            "1",
            "--step",
            "1e-4",
            "--algorithm",
            "gauss-seidel",
        ],
    );
    let reference = final_value(&hr, &rr, "B.x");
    let mut last_err = f64::INFINITY;
    for tol in ["1e-1", "1e-2", "1e-3"] {
        let (h, r, e) = run_pair(
            &f,
            &d,
            &format!("ad{tol}"),
            &[
                "--stop-time",
                "1",
                "--step",
                "0.05",
                "--algorithm",
                "adaptive",
                "--tolerance",
                tol,
            ],
        );
        let err = (final_value(&h, &r, "B.x") - reference).abs();
        let steps = e.stat("steps");
        eprintln!(
            "tolerance {tol}: error {err:e}, {steps} steps, {} rejected",
            e.stat("rejected_steps")
        );
        assert_eq!(
            *column(&h, &r, "time").last().unwrap(),
            1.0,
            "lands on the stop time"
        );
        assert!(
            err < last_err,
            "tighter tolerance, smaller error: {err} vs {last_err}"
        );
        assert!(
            e.stat("rejected_steps") > 0,
            "steps were rejected and rolled back: {e}"
        );
        last_err = err;
    }
    // An FMU without state: the master says so and adapts without rejecting.
    let nostate = d.join("NoState.fmu");
    let so = build_osc_so(&d, &[]);
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation").replace(
        "canGetAndSetFMUState=\"true\"",
        "canGetAndSetFMUState=\"false\"",
    );
    zip_entries(
        &nostate,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    let out = d.join("ns.csv");
    let (o, e) = sim(&pair_args(
        &nostate,
        &out,
        &[
            "--stop-time",
            "1",
            "--step",
            "0.05",
            "--algorithm",
            "adaptive",
            "--tolerance",
            "1e-2",
        ],
    ));
    assert!(o.status.success(), "{e}");
    let summary = summary_of(&out);
    let notes = summary["notes"].to_string();
    assert!(notes.contains("cannot reject a step"), "{notes}");
    assert!(
        e.contains("aab: note: not every FMU"),
        "the CLI prints the note: {e}"
    );
    assert_eq!(summary["rejected_steps"], 0);
}

#[test]
fn ssd_and_ssp_give_the_same_result_as_flags() {
    let (d, f) = osc("ssp");
    let ssd_text = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="pair">
  <ssd:System name="pair">
    <ssd:Elements>
      <ssd:Component name="A" type="application/x-fmu-sharedlibrary" source="resources/Oscillator.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="a"><ssv:Parameters>
            <ssv:Parameter name="x0"><ssv:Real value="0.01"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="B" type="application/x-fmu-sharedlibrary" source="resources/Oscillator.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/b.ssv"/></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="springForce" endElement="B" endConnector="F"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5"/>
</ssd:SystemStructureDescription>
"#;
    let ssv = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="b">
  <ssv:Parameters><ssv:Parameter name="k"><ssv:Real value="400"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#;
    let fmu_bytes = std::fs::read(&f).unwrap();
    std::fs::create_dir_all(d.join("resources")).unwrap();
    std::fs::write(d.join("resources/Oscillator.fmu"), &fmu_bytes).unwrap();
    std::fs::write(d.join("resources/b.ssv"), ssv).unwrap();
    let ssd = d.join("pair.ssd");
    std::fs::write(&ssd, ssd_text).unwrap();
    let ssp = d.join("pair.ssp");
    zip_entries(
        &ssp,
        &[
            ("SystemStructure.ssd", ssd_text.as_bytes()),
            ("resources/Oscillator.fmu", &fmu_bytes),
            ("resources/b.ssv", ssv.as_bytes()),
        ],
    );
    let mut outs = Vec::new();
    for (name, sys) in [("ssd", &ssd), ("ssp", &ssp)] {
        let out = d.join(format!("{name}.csv"));
        let (o, e) = sim(&s(&[
            "simulate",
            sys.to_str().unwrap(),
            "--step",
            "0.01",
            "--output",
            out.to_str().unwrap(),
        ]));
        assert!(o.status.success(), "{name}: {e}");
        outs.push(std::fs::read_to_string(&out).unwrap());
    }
    let flags_out = d.join("flags.csv");
    let (o, e) = sim(&pair_args(
        &f,
        &flags_out,
        &["--stop-time", "0.5", "--step", "0.01"],
    ));
    assert!(o.status.success(), "{e}");
    let flags = std::fs::read_to_string(&flags_out).unwrap();
    assert_eq!(outs[0], flags, "ssd == flags");
    assert_eq!(outs[1], flags, "ssp == flags");
    assert!(flags.lines().count() == 52);
    // A connection to a non-input in an SSD is refused like on the command line.
    let bad = ssd_text.replace("endConnector=\"F\"", "endConnector=\"x\"");
    std::fs::write(&ssd, bad).unwrap();
    let (o, e) = sim(&s(&["simulate", ssd.to_str().unwrap(), "--step", "0.01"]));
    assert!(
        !o.status.success() && e.contains("B.x is not an input"),
        "{e}"
    );
}

/// Fixed-step checkpointing: B discards steps longer than 3 ms from t = 0.1 s on, so the first
/// discard comes at step 11. With a checkpoint every 64 (or 4) steps the master restores the
/// checkpoint, replays the steps since and halves; the result must be bit-identical to saving
/// every FMU state at every step (`--checkpoint-interval 1`).
#[test]
fn a_late_discard_replays_from_the_checkpoint_like_saving_every_step() {
    let (d, f) = osc("late-discard");
    for alg in ["jacobi", "gauss-seidel"] {
        let run = |k: &str| {
            run_pair(
                &f,
                &d,
                &format!("{alg}-cp{k}"),
                &[
                    "--stop-time",
                    "0.2",
                    "--step",
                    "0.01",
                    "--set",
                    "B.maxStep=0.003",
                    "--set",
                    "B.discardAfter=0.1",
                    "--algorithm",
                    alg,
                    "--checkpoint-interval",
                    k,
                ],
            )
        };
        let (h1, r1, e1) = run("1");
        assert!(e1.stat("discarded_steps") > 0, "{e1}");
        assert_eq!(r1.len(), 21);
        for k in ["4", "64"] {
            let (h, r, e) = run(k);
            assert_eq!(h, h1);
            assert_eq!(
                e.stat("discarded_steps"),
                e1.stat("discarded_steps"),
                "{alg} k={k}: {e}"
            );
            assert_eq!(r, r1, "{alg} k={k}: differs from saving every step");
        }
    }
}

/// The master reads a recorded-only output (one no connection needs) only at output points:
/// the rows at an output interval are those of the run that records every step, bit for bit,
/// coupled or not (A.springForce is coupled, A.x and B.x only recorded).
#[test]
fn recorded_only_outputs_read_at_output_points_are_those_of_every_step() {
    let (d, f) = osc("recorded-only");
    for alg in ["gauss-seidel", "jacobi"] {
        let common = ["--stop-time", "0.2", "--step", "0.001", "--algorithm", alg];
        let (h1, r1, _) = run_pair(&f, &d, &format!("every-{alg}"), &common);
        let mut sparse = common.to_vec();
        sparse.extend(["--output-interval", "0.01"]);
        let (h2, r2, _) = run_pair(&f, &d, &format!("sparse-{alg}"), &sparse);
        assert_eq!(h1, h2);
        assert!(h1.iter().any(|c| c == "A.x") && h1.iter().any(|c| c == "A.springForce"));
        assert_eq!(r1.len(), 201, "{alg}");
        assert_eq!(r2.len(), 21, "{alg}");
        for (k, row) in r2.iter().enumerate() {
            assert_eq!(row, &r1[10 * k], "{alg}: row {k}");
        }
    }
}

/// `--record-peak`: at an output interval of ten steps, a peak signal's row is the largest of
/// its values at the ten steps since the row before (those of the run that records every
/// step, bit for bit), and every other column is its value at the row as before.
#[test]
fn a_peak_signal_is_recorded_as_the_largest_since_the_last_row() {
    let (d, f) = osc("record-peak");
    for alg in ["gauss-seidel", "jacobi"] {
        let common = ["--stop-time", "0.2", "--step", "0.001", "--algorithm", alg];
        let (h1, r1, _) = run_pair(&f, &d, &format!("peak-every-{alg}"), &common);
        let mut sparse = common.to_vec();
        sparse.extend(["--output-interval", "0.01", "--record-peak", "A.x"]);
        let (h2, r2, _) = run_pair(&f, &d, &format!("peak-sparse-{alg}"), &sparse);
        assert_eq!(h1, h2);
        let x = h1.iter().position(|c| c == "A.x").unwrap();
        let mut held_differs = false;
        for (k, row) in r2.iter().enumerate() {
            let window = if k == 0 {
                &r1[..1]
            } else {
                &r1[10 * k - 9..=10 * k]
            };
            let largest = window
                .iter()
                .map(|r| r[x])
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(row[x], largest, "{alg}: row {k}");
            held_differs |= row[x] != r1[10 * k][x];
            for (c, v) in row.iter().enumerate().filter(|&(c, _)| c != x) {
                assert_eq!(*v, r1[10 * k][c], "{alg}: row {k}, column {}", h1[c]);
            }
        }
        // A.x moves within a window (it falls from its start value), so the hold is seen.
        assert!(
            held_differs,
            "{alg}: no row where the hold differs from the sample"
        );
    }
}

/// The adaptive master's dyadic ladder (`--max-step`) on a system whose answer is known: A a
/// free oscillator (x = 0.01 cos 10t, zero crossings at t = π/20 + kπ/10), B driven by it,
/// C at rest (its `springForce` is 0 throughout: an idle coupling).
///
/// - Idle (ladder signal C.springForce): the step climbs rung by rung to the top, every step is
///   the base times a power of two and starts on the grid of its own length, and an event
///   signal (A.x) sends the step in which it changes sign back to the base rung: each of the
///   two crossings in [0, 0.5] s (0.157 s, 0.471 s) lies in a base step, within two steps of
///   the analytic time (semi-implicit Euler at 1 ms). The grid is checked on the recorded
///   times (a row at every step).
/// - Active throughout (ladder signal A.springForce, never 0) with the active top at the base:
///   the ladder is the fixed base step, value for value.
#[test]
fn ladder_steps_climb_when_idle_and_fall_to_the_base_at_an_event() {
    let (d, f) = osc("ladder");
    let c = format!("C={}", f.display());
    let base = 1e-3;
    let (h, r, ran) = run_pair(
        &f,
        &d,
        "idle",
        &[
            "--fmu",
            &c,
            "--stop-time",
            "0.5",
            "--step",
            "1e-3",
            "--algorithm",
            "adaptive",
            "--max-step",
            "0.016",
            "--ladder-signal",
            "C.springForce",
            "--event",
            "A.x",
        ],
    );
    let t = column(&h, &r, "time");
    let x = column(&h, &r, "A.x");
    assert_eq!(*t.last().unwrap(), 0.5, "lands on the stop time");
    let largest = ran.summary["max_step_taken"].as_f64().unwrap();
    assert!((largest - 0.016).abs() < 1e-12, "the top rung: {ran}");
    assert_eq!(ran.stat("events_located"), 2, "{ran}");
    assert!(ran.stat("rejected_steps") >= 2, "{ran}");
    let mut crossings = 0;
    for i in 1..t.len() {
        let step = t[i] - t[i - 1];
        let units = step / base;
        let rung = units.round();
        // a power of two of the base (to the rounding of the times), starting on its grid,
        // save the last, cut to the stop time
        if i + 1 < t.len() {
            assert!((units - rung).abs() < 1e-6, "step {step} at t={}", t[i - 1]);
            assert!(
                rung >= 1.0 && (rung as u64).is_power_of_two(),
                "step {step}"
            );
            let start = t[i - 1] / base;
            assert!(
                ((start / rung).round() * rung - start).abs() < 1e-6,
                "step {step} off its grid at t={}",
                t[i - 1]
            );
        }
        if (x[i - 1] > 0.0) != (x[i] > 0.0) {
            crossings += 1;
            assert!((step - base).abs() < 1e-9, "a crossing in a step of {step}");
            let k = ((t[i] - std::f64::consts::PI / 20.0) / (std::f64::consts::PI / 10.0)).round();
            let analytic = std::f64::consts::PI / 20.0 + k * std::f64::consts::PI / 10.0;
            assert!((t[i] - analytic).abs() < 2.0 * base, "crossing at {}", t[i]);
        }
    }
    assert_eq!(crossings, 2);

    let fixed_args = ["--stop-time", "0.2", "--step", "1e-3"];
    let (hf, rf, _) = run_pair(&f, &d, "fixed", &fixed_args);
    let (ha, ra, ran) = run_pair(
        &f,
        &d,
        "active",
        &[
            "--stop-time",
            "0.2",
            "--step",
            "1e-3",
            "--algorithm",
            "adaptive",
            "--max-step",
            "0.016",
            "--ladder-signal",
            "A.springForce",
        ],
    );
    assert_eq!(ha, hf);
    assert_eq!(ra, rf, "the active ladder at its base is the fixed step");
    assert_eq!(ran.stat("rejected_steps"), 0);
}
