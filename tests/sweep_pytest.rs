//! The parameter-sweep tests (Python, Dask): `tests/sweep/`, run with the venv's pytest against
//! the `aab` built with these tests and the FMUs in `target/fmu` (scripts/test.sh builds both).

use std::path::Path;
use std::process::Command;

#[test]
fn sweep_pytest() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let py = root.join(".venv/bin/python");
    assert!(
        py.is_file(),
        "{} is missing: run `bash scripts/setup-venv.sh`",
        py.display()
    );
    let status = Command::new(&py)
        .args([
            "-m",
            "pytest",
            "tests/sweep",
            "-q",
            "-p",
            "no:cacheprovider",
        ])
        .current_dir(root)
        .env("AAB_BIN", env!("CARGO_BIN_EXE_aab"))
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .status()
        .expect("run pytest");
    assert!(status.success(), "tests/sweep failed: {status}");
}
