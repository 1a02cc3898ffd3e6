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
