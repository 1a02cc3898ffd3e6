//! The command line as a Unix filter.

use std::io::Read;
use std::process::{Command, Stdio};

/// Regression: `aab info FMU | head -2` made aab panic ("failed printing to stdout: Broken
/// pipe") when the reader closed the pipe early.
#[test]
fn info_into_a_closed_pipe_ends_quietly() {
    let fmu = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/RotorAMB.fmu");
    assert!(fmu.exists(), "run `bash scripts/build-fmus.sh` first");
    let mut child = Command::new(env!("CARGO_BIN_EXE_aab"))
        .arg("info")
        .arg(&fmu)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    out.read_exact(&mut first).unwrap();
    drop(out); // the reader goes away while aab still has lines to print
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
}

/// `--algorithm` was silently ignored for a system with a Model Exchange component (the ME
/// path has no coupling algorithm): now refused with the reason.
#[test]
fn an_algorithm_for_a_model_exchange_system_is_refused() {
    let fmu = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu/ActiveAuxiliaryBearing.fmu");
    assert!(fmu.exists(), "run `bash scripts/build-fmus.sh` first");
    let o = Command::new(env!("CARGO_BIN_EXE_aab"))
        .arg("simulate")
        .arg("--fmu")
        .arg(format!("A={}", fmu.display()))
        .args(["--interface", "A=me", "--algorithm", "jacobi"])
        .args(["--stop-time", "1e-3", "--step", "1e-4", "--quiet"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.contains("--algorithm jacobi applies to Co-Simulation systems"),
        "{err}"
    );
}

/// Issue 27: the models' warnings reach the run without `--log` (the master asks an FMU made
/// with `loggingOn = false` for its status categories): a bearing whose xPos stack is pushed
/// with 20 kN, past its free stroke, says so once, on stderr and in the summary's `warnings`,
/// in Co-Simulation and through Model Exchange; unpushed, it says nothing.
#[test]
fn the_fmus_warnings_reach_stderr_and_the_summary_without_log() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for fmi2 in [false, true] {
        let fmu = if fmi2 {
            root.join("target/fmu/fmi2/ActiveAuxiliaryBearing.fmu")
        } else {
            root.join("target/fmu/ActiveAuxiliaryBearing.fmu")
        };
        assert!(fmu.exists(), "run `bash scripts/build-fmus.sh` first");
        for (push, interface) in [(2e4, "cs"), (2e4, "me"), (0.0, "cs")] {
            let dir = std::env::temp_dir().join(format!(
                "aab-cli-warnings-{}-{fmi2}-{interface}-{push}",
                std::process::id()
            ));
            std::fs::create_dir_all(&dir).unwrap();
            let summary = dir.join("summary.json");
            let o = Command::new(env!("CARGO_BIN_EXE_aab"))
                .arg("simulate")
                .arg(format!("--fmu=B={}", fmu.display()))
                .arg(format!("--set=B.actuatorDisturbance.xPos={push}"))
                .arg(format!("--interface=B={interface}"))
                .args(["--stop-time", "0.003", "--step", "1e-5", "--quiet"])
                .arg("--summary-json")
                .arg(&summary)
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            assert!(o.status.success(), "{err}");
            let s: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
            let warnings = s["warnings"].as_array().expect("a warnings list");
            let case = format!("fmi2 {fmi2}, {interface}, push {push}");
            if push > 0.0 {
                assert_eq!(warnings.len(), 1, "{case}: {s}");
                assert_eq!(warnings[0]["component"], "B", "{case}");
                let said = warnings[0]["messages"].to_string();
                assert!(said.contains("validity.stroke.xPos"), "{case}: {said}");
                assert!(err.contains("validity.stroke.xPos"), "{case}: {err}");
            } else {
                assert!(warnings.is_empty(), "{case}: {s}");
                assert!(!err.contains("Warning"), "{case}: {err}");
            }
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
}
