#!/usr/bin/env bash
# Benchmarks, side by side in one run on this machine; writes docs/benchmarks.md.
# Not part of scripts/test.sh (no timed assertions anywhere). About 10-15 minutes.
# Builds what it measures, then runs the bench program python/aab_bench (one module per
# section; `bash scripts/bench.sh --help` lists them):
#   bash scripts/bench.sh [--quick] [--section NAME ...] [--work DIR] [--dry-run] [--no-build]
#   --quick (or BENCH_QUICK=1)  fewer repetitions and shorter criterion runs (a smoke run)
#   --section NAME  only that section (repeatable); the page then goes to WORK/benchmarks.md
#   --dry-run  print the commands instead of running them;  --no-build  use the builds there are
#   BENCH_REPORT_ONLY=DIR  rewrite docs/benchmarks.md from the results of an earlier run in DIR
#   BENCH_BASELINE=REV  the baseline of the routes section (default d8dae56)
#   BENCH_ME_RUNS=N  wall-time repetitions of each fmpy Model Exchange run (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$ROOT/target}
export PYTHONPATH=$ROOT/python${PYTHONPATH:+:$PYTHONPATH}
PY=$ROOT/.venv/bin/python

if [ -n "${BENCH_REPORT_ONLY:-}" ]; then
    exec "$PY" -m aab_bench report "$BENCH_REPORT_ONLY"
fi
build=1; args=()
for a in "$@"; do
    case $a in
        --no-build) build=0 ;;
        --dry-run|-h|--help) build=0; args+=("$a") ;;
        *) args+=("$a") ;;
    esac
done
[ "${BENCH_QUICK:-0}" = 1 ] && args+=(--quick)
if [ $build = 1 ]; then
    if ! command -v hyperfine >/dev/null; then
        (apt-get install -y -qq hyperfine >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq hyperfine >/dev/null; })
    fi
    bash scripts/setup-venv.sh
    bash scripts/build-fmus.sh
    # The benches, and the C-ABI timing driver benches/probe.rs among them.
    cargo bench --no-run --quiet 2>/dev/null || cargo bench --no-run
fi
exec "$PY" -m aab_bench run "${args[@]}"
