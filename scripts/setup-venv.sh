#!/usr/bin/env bash
# Creates .venv with the Python tools the tests use (fmpy, the reference FMI tool for Python;
# pythonfmu3 and pythonfmu, third-party FMI 3.0 and FMI 2.0 exporters). Idempotent: does nothing when already set up.
set -euo pipefail
cd "$(dirname "$0")/.."
REQ=scripts/requirements.txt
STAMP=.venv/.requirements.sha
want=$(sha256sum "$REQ" | cut -d' ' -f1)
if [ -x .venv/bin/python ] && [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ]; then
    exit 0
fi
PY=${PYTHON:-python3}
"$PY" -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -r "$REQ"
echo "$want" > "$STAMP"
