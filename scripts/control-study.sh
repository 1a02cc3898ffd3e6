#!/usr/bin/env bash
# Controller study (docs/control.md): builds the FMUs and the master, then runs the rotor drop,
# the 20 g shock and the whirl map for rigid, passive and every controller through `aab
# simulate`, writing docs/img/control-*.{csv,md,png}.
#   scripts/control-study.sh [--quick]
# AAB, ROTOR_FMU, BEARING_FMU override the binaries (default: a fresh build under target/).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${AAB:-}" ] || [ -z "${ROTOR_FMU:-}" ] || [ -z "${BEARING_FMU:-}" ]; then
    bash scripts/build-fmus.sh
fi
AAB=${AAB:-target/release/aab}
ROTOR_FMU=${ROTOR_FMU:-target/fmu/RotorAMB.fmu}
BEARING_FMU=${BEARING_FMU:-target/fmu/ActiveAuxiliaryBearing.fmu}
PY=python3
[ -x .venv/bin/python ] && PY=.venv/bin/python
"$PY" scripts/control-study.py "$AAB" "$ROTOR_FMU" "$BEARING_FMU" docs/img "$@"
