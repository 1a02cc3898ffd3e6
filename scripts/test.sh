#!/usr/bin/env bash
# Every test, on a fresh machine: system packages, the Python venv with fmpy, release builds
# of the FMUs and the master (one shared target dir), the Rust tests (unit, physics, FFI
# misuse, fmpy, master), formatting and lints. Each phase prints its wall time, so that a CI
# log shows where the time goes.
set -euo pipefail
cd "$(dirname "$0")/.."
phase() {
    local name=$1 start=$SECONDS
    shift
    "$@"
    echo "phase $name: $((SECONDS - start)) s (total $SECONDS s)"
}
phase system-deps bash scripts/ensure-system-deps.sh
phase venv bash scripts/setup-venv.sh
# build-fmus.sh builds the whole workspace (FMUs, packers, master), so that the tests below
# reuse its dependencies instead of building them again with another feature set.
phase build bash scripts/build-fmus.sh
phase fmt cargo fmt --all -- --check
phase clippy cargo clippy --release --quiet --workspace --all-targets -- -D warnings
phase test cargo test --release --workspace
echo "all tests passed"
