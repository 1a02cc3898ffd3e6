#!/usr/bin/env bash
# The main job on a fresh machine: build the FMUs and the master (build-fmus.sh builds both),
# then co-simulate three rotor drops on two active auxiliary bearings, rigid, passive and
# controlled, a line per case (tables, figures and the page index.html in out/demo).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-fmus.sh
exec target/release/aab demo --out "${1:-out/demo}"
