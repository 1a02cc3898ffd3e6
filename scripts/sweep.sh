#!/usr/bin/env bash
# A parameter study on Dask: sets up the venv, builds the FMUs and the master, then runs
#   python -m aab_sweep run STUDY.toml [options]     (see docs/sweeps.md)
# e.g.  bash scripts/sweep.sh studies/drop-clearance-shock.toml
#       bash scripts/sweep.sh studies/drop-clearance-shock.toml --scheduler tcp://HOST:8786
# Any other aab_sweep command works too:  bash scripts/sweep.sh check STUDY.toml
# AAB_SWEEP_NO_BUILD=1 skips the builds; AAB_BIN picks another master (default
# ${CARGO_TARGET_DIR:-target}/release/aab).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-venv.sh
if [ "${AAB_SWEEP_NO_BUILD:-}" != 1 ]; then
    bash scripts/build-fmus.sh
fi
export AAB_BIN=${AAB_BIN:-${CARGO_TARGET_DIR:-target}/release/aab}
export PYTHONPATH="$PWD/python${PYTHONPATH:+:$PYTHONPATH}"
case "${1:-}" in
    run|check|plot|rerun) exec .venv/bin/python -m aab_sweep "$@" ;;
    -h|--help|"") exec .venv/bin/python -m aab_sweep --help ;;
    *) exec .venv/bin/python -m aab_sweep run "$@" ;;
esac
