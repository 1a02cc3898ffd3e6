//! The bench program's tests (Python): `tests/bench/`, run with the venv's pytest. They check
//! the report's table code (`python/aab_bench`) on a recorded run in miniature and read the
//! measurements' command lines from a dry run; they measure nothing and time nothing.

use std::path::Path;
use std::process::Command;

#[test]
fn bench_pytest() {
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
            "tests/bench",
            "-q",
            "-p",
            "no:cacheprovider",
        ])
        .current_dir(root)
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .status()
        .expect("run pytest");
    assert!(status.success(), "tests/bench failed: {status}");
}
