#!/usr/bin/env bash
# The main job on a fresh machine: build the FMUs and the master, then co-simulate the rotor
# drop on two active auxiliary bearings (results and plots in out/demo).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-fmus.sh
cargo build --release --quiet --bin aab
exec target/release/aab demo --out "${1:-out/demo}"
