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
