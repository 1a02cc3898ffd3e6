#!/usr/bin/env bash
# Every test, on a fresh machine: system packages, the Python venv with fmpy, release builds
# of the FMUs and the master (one shared target dir), the Rust tests (unit, physics, FFI
# misuse, fmpy, master), formatting and lints.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
bash scripts/setup-venv.sh
bash scripts/build-fmus.sh
cargo build --release --quiet --bin aab
cargo fmt --all -- --check
cargo clippy --release --quiet --workspace --all-targets -- -D warnings
cargo test --release --workspace
echo "all tests passed"
