//! fmpy, the reference FMI tool for Python, simulates ActiveAuxiliaryBearing.fmu as Model
//! Exchange with CVode (its default solver: BDF, relative tolerance rtol, absolute tolerance
//! rtol × each state's nominal), in FMI 3.0 and in the FMI 2.0 twin, against our Co-Simulation
//! engine driven directly at a small step: the paper's Fig. 6 pulse, a lift-off, a saturated
//! controller, the play operator and a cavitating pull. `fmpy validate` passes on both.

mod fmu_common;
use fmu_common::{fmu_path, repo};

use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use std::process::Command;

const NAME: &str = "ActiveAuxiliaryBearing";
/// CVode's relative tolerance in these runs.
const RTOL: f64 = 1e-6;
/// The outputs compared.
const OUTPUTS: [&str; 3] = [
    "displacement.x",
    "actuator.xNeg.displacement",
    "actuator.xPos.displacement",
];

/// One load case: a rectangular load `value` on the input `column` from 0 to `until`.
struct Case {
    name: &'static str,
    params: BearingParams,
    start_values: &'static str,
    column: &'static str,
    value: f64,
    until: f64,
    stop: f64,
    /// The Co-Simulation step of the reference [s]: 1 µs where the engine is exact within a
    /// regime (its switches located to 4 ns), 25 ns where its cavity splitting, first order in
    /// the step, needs it.
    h: f64,
    /// Whether CVode's own error is estimated, as |ME(rtol) − ME(rtol/100)|, and allowed for
    /// (twice) in the bound: with the line reduced, CVode's steps are no longer held short by
    /// the line's fastest modes and its global error is no longer a small multiple of rtol.
    me_error: bool,
}

fn cases() -> Vec<Case> {
    let mut lift = BearingParams::default();
    lift.seal.preload = 200.0;
    lift.line.cavitation = false;
    let mut reduced = lift.clone();
    reduced.line.mode_cutoff = 5e3;
    let mut play = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    play.piezo.hysteresis = true;
    play.piezo.hysteresis_width = 0.5;
    let mut saturating = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    saturating.piezo.max_voltage = 2.0;
    saturating.piezo.hysteresis_width = 0.0;
    vec![
        // Fig. 6: 10 kN for 10 µs on the bearing along +x (crates/bearing-studies,
        // PULSE_FORCE and PULSE_DURATION).
        Case {
            name: "Fig. 6 pulse",
            params: BearingParams::default(),
            start_values: "",
            column: "contactForce.x",
            value: 1e4,
            until: 10e-6,
            stop: 3e-3,
            h: 1e-6,
            me_error: false,
        },
        // The same pulse at 200 N preload: the plugs lift off and re-contact.
        Case {
            name: "lift-off",
            params: lift,
            start_values: "seal.preload=200,line.cavitation=false",
            column: "contactForce.x",
            value: 1e4,
            until: 10e-6,
            stop: 2e-3,
            h: 1e-6,
            me_error: false,
        },
        // The same with the line's modes above 5 kHz at their static value
        // (line.modeCutoff): the reduced line through lift-off and re-contact, one kept
        // subspace in every regime.
        Case {
            name: "lift-off, reduced line",
            params: reduced,
            start_values: "seal.preload=200,line.cavitation=false,line.modeCutoff=5000",
            column: "contactForce.x",
            value: 1e4,
            until: 10e-6,
            stop: 2e-3,
            h: 1e-6,
            me_error: true,
        },
        // The paper's PID with an amplifier range of 2 V (U = 10 N): a 3 kN load for 300 µs
        // saturates it, and it leaves saturation after the load.
        Case {
            name: "saturated controller",
            params: saturating,
            start_values: "pid.enabled=true,piezo.maxVoltage=2,piezo.hysteresisWidth=0",
            column: "contactForce.x",
            value: 3e3,
            until: 300e-6,
            stop: 3e-3,
            h: 1e-6,
            me_error: false,
        },
        // The paper's PID with the play operator at r = 0.5 V: a 3 kN load for 100 µs drags the
        // stacks' outputs up and down several times.
        Case {
            name: "play operator",
            params: play,
            start_values: "pid.enabled=true,piezo.hysteresis=true,piezo.hysteresisWidth=0.5",
            column: "contactForce.x",
            value: 3e3,
            until: 100e-6,
            stop: 2e-3,
            h: 2.5e-8,
            me_error: false,
        },
        // A stack pulled out of its line with 20 kN for 2 ms: the line cavitates, the cavities
        // collapse after the pull.
        Case {
            name: "cavitating pull",
            params: BearingParams::default(),
            start_values: "",
            column: "actuatorDisturbance.xNeg",
            value: -2e4,
            until: 2e-3,
            stop: 4e-3,
            h: 2.5e-8,
            me_error: false,
        },
    ]
}

/// fmpy's Model Exchange run of `fmu` (every row: the regular ones every `interval` and one
/// per event).
fn fmpy_me(fmu: &str, case: &Case, interval: f64, rtol: f64) -> Vec<Vec<f64>> {
    let python = repo().join(".venv/bin/python");
    assert!(
        python.exists(),
        "{} is missing: run `bash scripts/setup-venv.sh`",
        python.display()
    );
    let tag = fmu.replace('/', "-");
    let dir = std::env::temp_dir().join(format!(
        "aab-fmpy-me-{tag}-{}-{rtol:e}-{}",
        case.name.replace([' ', ','], "-").replace('.', ""),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("input.csv");
    let (v, u, s) = (case.value, case.until, case.stop);
    std::fs::write(
        &input,
        format!(
            "time,{}\n0.0,{v:?}\n{u:?},{v:?}\n{u:?},0.0\n{s:?},0.0\n",
            case.column
        ),
    )
    .unwrap();
    let output = dir.join("output.csv");
    let st = Command::new(python)
        .arg(repo().join("tests/python/fmpy_me.py"))
        .arg(fmu_path(fmu))
        .arg(case.stop.to_string())
        .arg(interval.to_string())
        .arg(rtol.to_string())
        .arg(&output)
        .args(OUTPUTS)
        .env("AAB_FMPY_START_VALUES", case.start_values)
        .env("AAB_FMPY_INPUT", &input)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}: {}",
        case.name,
        String::from_utf8_lossy(&st.stderr)
    );
    let rows = std::fs::read_to_string(&output)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    rows
}

/// The Co-Simulation engine at step `h`, the outputs every `interval` from 0.
fn cs_reference(case: &Case, h: f64, interval: f64) -> Vec<[f64; 3]> {
    let mut b = ActiveAuxiliaryBearing::new(&case.params).unwrap();
    let per = (interval / h).round() as usize;
    let n = (case.stop / h).round() as usize;
    let mut out = Vec::with_capacity(n / per + 1);
    for k in 0..=n {
        if k % per == 0 {
            let o = b.output();
            out.push([
                o.displacement[0],
                o.actuator_displacement[0],
                o.actuator_displacement[1],
            ]);
        }
        if k < n {
            let t = k as f64 * h;
            let mut input = BearingInput::default();
            // The load acts over [0, until): the steps that start before its end.
            let on = t < case.until - 0.5 * h;
            let v = if on { case.value } else { 0.0 };
            match case.column {
                "contactForce.x" => input.contact_force[0] = v,
                "actuatorDisturbance.xNeg" => input.actuator_disturbance[0] = v,
                other => panic!("{other}"),
            }
            b.step(&input, h).unwrap();
        }
    }
    out
}

/// The rows of an fmpy run on the regular grid k·interval (the first of the rows at one grid
/// time), and the number of event rows.
fn on_grid(rows: &[Vec<f64>], interval: f64) -> (Vec<Vec<f64>>, usize) {
    let mut grid: Vec<Vec<f64>> = Vec::new();
    for r in rows {
        let k = (r[0] / interval).round();
        if (r[0] - k * interval).abs() < 1e-9 * interval && k as usize == grid.len() {
            grid.push(r.clone());
        }
    }
    let events = rows.len() - grid.len();
    (grid, events)
}

/// Model Exchange through fmpy and CVode against the Co-Simulation engine.
///
/// Tolerance. CVode keeps each step's local error below rtol·|x| + rtol·nominal in its
/// weighted RMS norm; the global error is that accumulated over the run, a modest multiple of
/// rtol relative to the response's peak for these damped responses (measured: 15 to 31 rtol
/// at rtol = 1e-6 and at 1e-8 alike, so it scales with rtol). The bound is 100 rtol of the
/// peak plus the reference's own error. The engine is exact within a regime and locates
/// switches to 4 ns at 1 µs (its own error ≤ 1.6e-7 of the peak, docs/physics.md section 7:
/// inside 100 rtol); with cavities its splitting is first order in the step, so the reference
/// error is estimated as |CS(2h) − CS(h)| (first order: the error of CS(h) is that
/// difference) and added twice (the estimate's own uncertainty); measured, ME − CS halves with
/// h from 100 ns to 12.5 ns (4.6e-5, 2.4e-5, 1.2e-5, 6.3e-6 of the peak at rtol = 1e-8).
/// With the line reduced (`line.modeCutoff`) CVode's steps are no longer held short by the
/// line's 10–92 kHz modes, and through the lift-off's events its global error reaches 2.6e-4 of
/// the peak at rtol = 1e-6 (6e-6 at 1e-8: CVode's, not the model's); there its error is
/// estimated as |ME(rtol) − ME(rtol/100)| and added twice, like the engine's.
#[test]
fn model_exchange_in_fmpy_matches_co_simulation() {
    let interval = 1e-5;
    for case in cases() {
        let reference = cs_reference(&case, case.h, interval);
        let peak: [f64; 3] =
            std::array::from_fn(|j| reference.iter().fold(0.0f64, |m, r| m.max(r[j].abs())));
        // The engine's cavities and play operator are applied per substep (first order).
        let split = case.params.line.cavitation || case.params.piezo.hysteresis;
        let reference_error: [f64; 3] = if split {
            let coarse = cs_reference(&case, 2.0 * case.h, interval);
            std::array::from_fn(|j| {
                coarse
                    .iter()
                    .zip(&reference)
                    .fold(0.0f64, |m, (a, b)| m.max((a[j] - b[j]).abs()))
                    / peak[j]
            })
        } else {
            [0.0; 3]
        };
        for fmu in [NAME.to_string(), format!("fmi2/{NAME}")] {
            let rows = fmpy_me(&fmu, &case, interval, RTOL);
            let (grid, events) = on_grid(&rows, interval);
            let me_error: [f64; 3] = if case.me_error {
                let (fine, _) = on_grid(&fmpy_me(&fmu, &case, interval, RTOL / 100.0), interval);
                std::array::from_fn(|j| {
                    fine.iter()
                        .zip(&grid)
                        .fold(0.0f64, |m, (a, b)| m.max((a[1 + j] - b[1 + j]).abs()))
                        / peak[j]
                })
            } else {
                [0.0; 3]
            };
            assert_eq!(grid.len(), reference.len(), "{}: {fmu}", case.name);
            let mut worst = [0.0f64; 3];
            for (row, r) in grid.iter().zip(&reference) {
                for j in 0..3 {
                    worst[j] = worst[j].max((row[1 + j] - r[j]).abs() / peak[j]);
                }
            }
            println!(
                "{} ({fmu}): max |ME - CS| / peak = {:.2e}, {:.2e}, {:.2e} (peaks {:.3e}, {:.3e}, \
                 {:.3e} m; reference error {:.1e}, {:.1e}, {:.1e}; CVode's {:.1e}, {:.1e}, {:.1e}), \
                 {events} event rows",
                case.name,
                worst[0],
                worst[1],
                worst[2],
                peak[0],
                peak[1],
                peak[2],
                reference_error[0],
                reference_error[1],
                reference_error[2],
                me_error[0],
                me_error[1],
                me_error[2]
            );
            for j in 0..3 {
                let bound = 100.0 * RTOL + 2.0 * (reference_error[j] + me_error[j]);
                assert!(
                    worst[j] < bound,
                    "{} ({fmu}): {} differs by {:.3e} of its peak (bound {bound:.2e})",
                    case.name,
                    OUTPUTS[j],
                    worst[j]
                );
            }
        }
    }
}

#[test]
fn fmpy_validate_finds_no_problem_with_model_exchange() {
    for fmu in [NAME.to_string(), format!("fmi2/{NAME}")] {
        let out = Command::new(repo().join(".venv/bin/python"))
            .args(["-m", "fmpy", "validate"])
            .arg(fmu_path(&fmu))
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{fmu}: {text}");
        assert!(text.contains("No problems found"), "{fmu}: {text}");
        let info = Command::new(repo().join(".venv/bin/python"))
            .args(["-m", "fmpy", "info"])
            .arg(fmu_path(&fmu))
            .output()
            .unwrap();
        let info = String::from_utf8_lossy(&info.stdout);
        assert!(info.contains("Model Exchange"), "{fmu}: {info}");
    }
}

/// What the declared ODE cannot take is refused at ExitInitializationMode of a Model Exchange
/// instance (fmpy's run fails there), in both FMI versions: another line discretisation (the
/// state count is fixed by the description).
#[test]
fn model_exchange_refuses_what_its_declaration_cannot_take() {
    for start_values in ["line.segments=6", "line.actuatorChamber.length=0.05"] {
        for fmu in [NAME.to_string(), format!("fmi2/{NAME}")] {
            let dir = std::env::temp_dir().join(format!(
                "aab-fmpy-me-refused-{}-{}",
                fmu.replace('/', "-"),
                std::process::id()
            ));
            std::fs::create_dir_all(&dir).unwrap();
            let input = dir.join("input.csv");
            std::fs::write(&input, "time,contactForce.x\n0.0,0.0\n1e-4,0.0\n").unwrap();
            let st = Command::new(repo().join(".venv/bin/python"))
                .arg(repo().join("tests/python/fmpy_me.py"))
                .arg(fmu_path(&fmu))
                .arg("1e-4")
                .arg("1e-5")
                .arg(RTOL.to_string())
                .arg(dir.join("output.csv"))
                .arg("displacement.x")
                .env("AAB_FMPY_START_VALUES", start_values)
                .env("AAB_FMPY_INPUT", &input)
                .output()
                .unwrap();
            let _ = std::fs::remove_dir_all(&dir);
            let err = String::from_utf8_lossy(&st.stderr);
            assert!(!st.status.success(), "{fmu} with {start_values}: ran");
            assert!(
                err.contains("ExitInitializationMode"),
                "{fmu} with {start_values}: {err}"
            );
        }
    }
}
