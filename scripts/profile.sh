#!/usr/bin/env bash
# Where the time of the rotor drop goes: callgrind (instruction counts, repeatable whatever the
# host's load) on `aab simulate` of the demo's gentle drop with the paper's PID (drop.ssp), over
# the landing window, with the FMUs and the master built with line tables (their own target
# dir, so the release build is untouched). Prints the inclusive share of the master, each FMU's
# DoStep and the hottest functions; docs/profile.md holds a run of it.
#   PROFILE_STOP   simulated stop time [s] (default 0.022: 12 ms before the landing at ~20.1 ms,
#                  2 ms of contact)
#   PROFILE_STEP   communication step [s] (default 1e-6, the 1 %-accurate step)
#   PROFILE_TARGET_DIR  where the profiling build goes (default target/profile-build)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
command -v valgrind >/dev/null || { apt-get update -q >/dev/null && apt-get install -y -q valgrind >/dev/null; }
STOP=${PROFILE_STOP:-0.022}
STEP=${PROFILE_STEP:-1e-6}
T=${PROFILE_TARGET_DIR:-target/profile-build}
export CARGO_TARGET_DIR=$T CARGO_PROFILE_RELEASE_DEBUG=line-tables-only
cargo build --release --quiet -p active-auxiliary-bearing-fmu -p rotor-amb-fmu -p aab-fmu-pack -p aab
OUT=$T/profile
mkdir -p "$OUT/fmu"
for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
    IFS=: read -r crate lib id <<< "$fmu"
    "$T/release/$crate-pack" --pack "$T/release/lib$lib.so" "$OUT/fmu/$id.fmu"
done
"$T/release/aab" demo --quiet --scenario gentle --fmu-dir "$OUT/fmu" --out "$OUT/demo" >/dev/null
valgrind --tool=callgrind --callgrind-out-file="$OUT/callgrind.out" \
    "$T/release/aab" simulate "$OUT/demo/drop.ssp" --stop-time "$STOP" --step "$STEP" \
    --output "$OUT/drop.csv" 2> "$OUT/valgrind.log"
total=$(grep -m1 '^summary:' "$OUT/callgrind.out" | awk '{print $2}')
echo "instructions: $total (stop $STOP s, step $STEP s)"
callgrind_annotate --inclusive=yes "$OUT/callgrind.out" 2>/dev/null \
    | grep -E 'fmi3DoStep|fmi3GetFloat64|fmi3SetFloat64|fmi3GetFMUState|step_gauss_seidel|Coupler|::step|matvec|axpy|contact|finish|predict' \
    | head -n 25
echo "--- hottest functions (self)"
callgrind_annotate "$OUT/callgrind.out" 2>/dev/null | sed -n '/file:function/,$p' | sed -n 3,22p \
    | sed -E 's/ \[[^]]*\]$//' | cut -c1-140
