#!/usr/bin/env bash
# Benchmarks, side by side in one run on this machine; writes docs/benchmarks.md.
# Not part of scripts/test.sh (no timed assertions anywhere). About 10-15 minutes.
#   BENCH_QUICK=1  fewer repetitions and shorter criterion runs (a smoke run of the script)
#   BENCH_REPORT_ONLY=DIR  rewrite docs/benchmarks.md from the results of an earlier run in DIR
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
export CARGO_TARGET_DIR=$TARGET
QUICK=${BENCH_QUICK:-0}
RUNS=10; FMPY_RUNS=3; CRIT="--warm-up-time 2 --measurement-time 5"
if [ "$QUICK" = 1 ]; then RUNS=2; FMPY_RUNS=1; CRIT="--warm-up-time 1 --measurement-time 1"; fi

if [ -n "${BENCH_REPORT_ONLY:-}" ]; then
    W=$BENCH_REPORT_ONLY; R=$W/results; PY=$ROOT/.venv/bin/python; DROP_STOP=0.05
else
# --- tools -----------------------------------------------------------------------------------
if ! command -v hyperfine >/dev/null; then
    (apt-get install -y -qq hyperfine >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq hyperfine >/dev/null; })
fi
bash scripts/setup-venv.sh
PY=$ROOT/.venv/bin/python
bash scripts/build-fmus.sh
cargo build --release --quiet --bin aab
cargo bench --no-run --quiet 2>/dev/null || cargo bench --no-run
AAB=$TARGET/release/aab
PROBE=$(ls -t "$TARGET"/release/deps/probe-* | grep -v '\.d$' | head -1)
BEARING=$ROOT/target/fmu/ActiveAuxiliaryBearing.fmu
ROTOR=$ROOT/target/fmu/RotorAMB.fmu
W=$(mktemp -d /tmp/aab-bench.XXXXXX)
R=$W/results; mkdir -p "$R"
echo "bench: work dir $W" >&2

# --- the trivial FMU: the C oscillator of the master tests ------------------------------------
mkdir -p "$W/osc/binaries/x86_64-linux"
cc -shared -fPIC -O2 -o "$W/osc/binaries/x86_64-linux/Osc.so" tests/master_support/osc.c -lm
cat > "$W/osc/modelDescription.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{aab-test-oscillator-1}"
  description="mass-spring-damper test model" generationTool="aab bench">
  <CoSimulation modelIdentifier="Osc" canGetAndSetFMUState="true" canSerializeFMUState="false"
    canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="m" valueReference="1" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="100"/>
    <Float64 name="c" valueReference="3" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="x0" valueReference="4" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="v0" valueReference="5" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="maxStep" valueReference="6" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="F" valueReference="7" causality="input" start="0"/>
    <Float64 name="x" valueReference="8" causality="output"/>
    <Float64 name="v" valueReference="9" causality="output"/>
    <Float64 name="springForce" valueReference="13" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8"/><Output valueReference="9"/><Output valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
EOF
OSC=$W/Oscillator.fmu
(cd "$W/osc" && "$PY" -c "
import zipfile,sys
with zipfile.ZipFile(sys.argv[1],'w',zipfile.ZIP_DEFLATED) as z:
    z.write('modelDescription.xml'); z.write('binaries/x86_64-linux/Osc.so')" "$OSC")

cat > "$W/fmpy_run.py" <<'EOF'
import sys
from fmpy import simulate_fmu
fmu, h, stop = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
start = dict(a.split('=', 1) for a in sys.argv[4:])
start = {k: float(v) for k, v in start.items()}
simulate_fmu(fmu, fmi_type='CoSimulation', start_values=start, stop_time=stop,
             step_size=h, output_interval=h)
EOF

# hyperfine NAME CMD... -> results/NAME.json (median, min, max of whole-process wall time)
hf() {
    local name=$1 runs=$2; shift 2
    hyperfine --style none --warmup 1 --runs "$runs" --export-json "$R/$name.json" "$@" >/dev/null 2>&1 \
        || hyperfine --style none --runs "$runs" --export-json "$R/$name.json" "$@" >/dev/null
}

# --- 1. aab vs fmpy, whole process, same FMU, same input, same step, 0.1 s ---------------------
# The per-step figures difference a long and a short run: at 10 µs the long one is 1 s (98 000
# steps between), so that fmpy's start-up noise (~0.1 s) does not swamp its per-step time.
for h in 1e-6 1e-5; do
    stops="0.1 0.02"; [ "$h" = 1e-5 ] && stops="1.0 0.1 0.02"
    for stop in $stops; do
        hf "aab_bearing_${h}_${stop}" $RUNS "$AAB simulate --fmu A=$BEARING --set A.contactForce.y=-100 --stop-time $stop --step $h --quiet"
        hf "fmpy_bearing_${h}_${stop}" $FMPY_RUNS "$PY $W/fmpy_run.py $BEARING $h $stop contactForce.y=-100"
        hf "aab_osc_${h}_${stop}" $RUNS "$AAB simulate --fmu O=$OSC --set O.F=1 --stop-time $stop --step $h --quiet"
        hf "fmpy_osc_${h}_${stop}" $FMPY_RUNS "$PY $W/fmpy_run.py $OSC $h $stop F=1"
    done
    for k in 1 2 3; do
        "$PROBE" single "$BEARING" $h 0.1 contactForce.y=-100 > "$R/probe_bearing_${h}_$k.txt"
        "$PROBE" single "$OSC" $h 0.1 F=1 > "$R/probe_osc_${h}_$k.txt"
    done
done

# --- 1b. aab vs fmpy on a third-party FMU: PyRotor, exported by pythonfmu3 from the master
# tests' tests/master_support/pyrotor.py (a rigid rotor on a fixed bearing, 10 Python substeps
# per 10 µs step); per step = the difference of a long and a short run, so start-up drops out.
mkdir -p "$W/py"
cp tests/master_support/pyrotor.py "$W/py/"
(cd "$W/py" && "$PY" -m pythonfmu3 build -f pyrotor.py -d "$W/py" >/dev/null)
PYROTOR=$W/py/PyRotor.fmu
for stop in 0.2 0.02; do
    hf "aab_pyrotor_$stop" $FMPY_RUNS "$AAB simulate --fmu R=$PYROTOR --stop-time $stop --step 1e-5 --quiet"
    hf "fmpy_pyrotor_$stop" $FMPY_RUNS "$PY $W/fmpy_run.py $PYROTOR 1e-5 $stop"
done

# --- 2. the rotor drop (PID bearings): accuracy of the peak contact force vs step, RTF -------
drop_args() {
    local a="--fmu rotor=$ROTOR --fmu A=$BEARING --fmu B=$BEARING --set rotor.amb.failureTime=0.01"
    for b in A B; do
        a="$a --set $b.pid.enabled=${DROP_PID:-true}"
        for ax in x y; do
            a="$a --connect rotor.auxBearing$b.contactForce.$ax=$b.contactForce.$ax"
            a="$a --connect $b.displacement.$ax=rotor.auxBearing$b.displacement.$ax"
            a="$a --connect $b.velocity.$ax=rotor.auxBearing$b.velocity.$ax"
            a="$a --record rotor.auxBearing$b.contactForce.$ax"
        done
    done
    echo "$a"
}
# The interface-Jacobian coupling (issue 15): each bearing's step prediction into the rotor's
# contact solve, the rotor's mean contact force over the step into the bearing.
drop_args_pred() {
    local a="--fmu rotor=$ROTOR --fmu A=$BEARING --fmu B=$BEARING --set rotor.amb.failureTime=0.01"
    for b in A B; do
        a="$a --set $b.pid.enabled=${DROP_PID:-true}"
        a="$a --connect $b.stepPrediction.horizon=rotor.auxBearing$b.stepPrediction.horizon"
        for ax in x y; do
            a="$a --connect rotor.auxBearing$b.meanContactForce.$ax=$b.contactForce.$ax"
            a="$a --connect $b.displacement.$ax=rotor.auxBearing$b.displacement.$ax"
            a="$a --connect $b.velocity.$ax=rotor.auxBearing$b.velocity.$ax"
            for q in displacement velocity compliance velocityCompliance; do
                a="$a --connect $b.stepPrediction.$q.$ax=rotor.auxBearing$b.stepPrediction.$q.$ax"
            done
            a="$a --record rotor.auxBearing$b.contactForce.$ax"
        done
    done
    echo "$a"
}
DROP_STOP=0.05
# ... and with the rotor's contact substep (solver.contactStep, default 1 µs) as long as the
# communication step (at most its bound of 10 µs): "cdrop".
contact_step() { "$PY" -c "import sys; print(min(float(sys.argv[1]), 1e-5))" "$1"; }
for h in 2e-5 1e-5 5e-6 2e-6 1e-6 5e-7 2.5e-7; do
    /usr/bin/time -f "%e %M" -o "$R/pdrop_time_$h.txt" \
        "$AAB" simulate $(drop_args_pred) --stop-time $DROP_STOP --step $h --quiet --output "$W/pdrop_$h.csv" 2> "$R/pdrop_log_$h.txt" || true
    cs="--set rotor.solver.contactStep=$(contact_step $h)"
    /usr/bin/time -f "%e %M" -o "$R/cdrop_time_$h.txt" \
        "$AAB" simulate $(drop_args_pred) $cs --stop-time $DROP_STOP --step $h --quiet --output "$W/cdrop_$h.csv" 2> "$R/cdrop_log_$h.txt" || true
done
for h in 2e-5 1e-5 5e-6; do
    cs="--set rotor.solver.contactStep=$(contact_step $h)"
    hf "pdrop_$h" 5 "$AAB simulate $(drop_args_pred) --stop-time $DROP_STOP --step $h --quiet"
    hf "pdrop_short_$h" 5 "$AAB simulate $(drop_args_pred) --stop-time 0.02 --step $h --quiet"
    hf "cdrop_$h" 5 "$AAB simulate $(drop_args_pred) $cs --stop-time $DROP_STOP --step $h --quiet"
    hf "cdrop_short_$h" 5 "$AAB simulate $(drop_args_pred) $cs --stop-time 0.02 --step $h --quiet"
done
for h in 1e-5 5e-6 2e-6 1e-6 5e-7 2.5e-7; do
    /usr/bin/time -f "%e %M" -o "$R/drop_time_$h.txt" \
        "$AAB" simulate $(drop_args) --stop-time $DROP_STOP --step $h --quiet --output "$W/drop_$h.csv" 2> "$R/drop_log_$h.txt" || true
done
for tol in 1e-2 1e-3; do
    /usr/bin/time -f "%e %M" -o "$R/adrop_time_$tol.txt" \
        "$AAB" simulate $(drop_args) --stop-time $DROP_STOP --step 1e-4 --algorithm adaptive --tolerance $tol --quiet --output "$W/adrop_$tol.csv" --summary-json "$R/adrop_summary_$tol.json" 2> "$R/adrop_log_$tol.txt" || true
done
DROP_SHORT=0.02
for h in 1e-6 5e-7; do
    hf "drop_$h" 5 "$AAB simulate $(drop_args) --stop-time $DROP_STOP --step $h --quiet"
    hf "drop_short_$h" 5 "$AAB simulate $(drop_args) --stop-time $DROP_SHORT --step $h --quiet"
    for k in 1 2 3; do
        "$PROBE" coupled "$ROTOR" "$BEARING" $h $DROP_STOP > "$R/probe_coupled_${h}_$k.txt"
        "$PROBE" coupled "$ROTOR" "$BEARING" $h $DROP_SHORT > "$R/probe_coupled_short_${h}_$k.txt"
    done
done

# --- 2c. the routes of issue 15 side by side, in this run: the FMUs of BENCH_BASELINE (the
# commit before this round of issue 15: the bearing's dense update, the rotor's earlier update,
# the export layer's binary search) built here in their own target dir, and today's with the
# bearings' dense update (solver.modalUpdate = false) and as they are,
# for the demo's paper-PID case and its passive case. Peak from one recorded run; whole-process
# time to DROP_STOP and of a one-step run (the start-up: unpacking, loading, instantiating,
# initialising three FMUs) by hyperfine.
BASE_REV=${BENCH_BASELINE:-d8dae56}
BASE_T=$TARGET/bench-baseline
rm -rf "$W/base"
git worktree add --detach "$W/base" "$BASE_REV" >/dev/null 2>&1
(cd "$W/base" && CARGO_TARGET_DIR=$BASE_T cargo build --release --quiet -p active-auxiliary-bearing-fmu -p rotor-amb-fmu $([ -d crates/fmu-pack ] && echo -p aab-fmu-pack))
for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
    IFS=: read -r crate lib id <<< "$fmu"
    strip --strip-unneeded -o "$W/base_lib$lib.so" "$BASE_T/release/lib$lib.so"
    "$BASE_T/release/$crate-pack" --pack "$W/base_lib$lib.so" "$W/base_$id.fmu"
done
git worktree remove --force "$W/base"
git rev-parse --short "$BASE_REV" > "$R/baseline_rev.txt"
route_fmus() {  # route -> ROTOR=... BEARING=... of that route
    case $1 in
        gs|ij) echo "$W/base_RotorAMB.fmu $W/base_ActiveAuxiliaryBearing.fmu" ;;
        ijr) echo "$ROOT/target/fmu/RotorAMB.fmu $ROOT/target/fmu/ActiveAuxiliaryBearing.fmu" ;;
        ijrm) echo "$ROOT/target/fmu/RotorAMB.fmu $ROOT/target/fmu/ActiveAuxiliaryBearing.fmu" ;;
    esac
}
route_args() {  # route step -> the drop's arguments of that route (DROP_PID set by the caller)
    local route=$1 h=$2 rf bf args
    read -r rf bf <<< "$(route_fmus $route)"
    if [ $route = gs ]; then args="$(ROTOR=$rf BEARING=$bf drop_args)"
    else args="$(ROTOR=$rf BEARING=$bf drop_args_pred) --set rotor.solver.contactStep=$h"; fi
    # Today's bearing with its earlier, dense update (solver.modalUpdate = false).
    [ $route = ijr ] && args="$args --set A.solver.modalUpdate=false --set B.solver.modalUpdate=false"
    echo "$args"
}
for pid in true false; do
    export DROP_PID=$pid
    "$AAB" simulate $(drop_args_pred) --stop-time $DROP_STOP --step 2.5e-7 --quiet --output "$W/route_${pid}_conv.csv" 2> /dev/null || true
    for rh in gs:1e-6 ij:1e-5 ijr:1e-5 ijrm:1e-5 ijrm:5e-6; do
        route=${rh%%:*}; h=${rh#*:}; key=${route}_$h
        args=$(route_args $route $h)
        echo "$h" > "$R/route_${pid}_${key}_step.txt"
        "$AAB" simulate $args --stop-time $DROP_STOP --step $h --quiet --output "$W/route_${pid}_${key}.csv" 2> "$R/route_${pid}_${key}_log.txt" || true
        hf "route_${pid}_${key}" $RUNS "$AAB simulate $args --stop-time $DROP_STOP --step $h --quiet"
        hf "route_${pid}_${key}_one" $RUNS "$AAB simulate $args --stop-time $h --step $h --quiet"
    done
done
# The start-up again with every archive unpacked afresh, not read from the kept trees.
export DROP_PID=true
hf "route_true_ijrm_1e-5_one_unpacked" $RUNS "env AAB_FMU_CACHE=off $AAB simulate $(route_args ijrm 1e-5) --stop-time 1e-5 --step 1e-5 --quiet"
unset DROP_PID

# --- 2c. the same routes in instructions (callgrind), which do not move with the host's load as
# the wall times above do: a run to DROP_STOP and a one-step run (the start-up) side by side
if ! command -v valgrind >/dev/null; then
    (apt-get install -y -qq valgrind >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq valgrind >/dev/null; }) || true
fi
if command -v valgrind >/dev/null; then
    for rh in true:ij:1e-5 true:ijr:1e-5 true:ijrm:1e-5 false:ij:1e-5 false:ijrm:1e-5; do
        IFS=: read -r pid route h <<< "$rh"; key=${route}_$h
        export DROP_PID=$pid; args=$(route_args $route $h)
        # The two runs side by side on the two cores: an instruction count does not depend on it.
        valgrind --tool=callgrind --callgrind-out-file=/dev/null "$AAB" simulate $args --stop-time $DROP_STOP --step $h --quiet 2> "$R/cg_${pid}_${key}.txt" >/dev/null &
        valgrind --tool=callgrind --callgrind-out-file=/dev/null "$AAB" simulate $args --stop-time $h --step $h --quiet 2> "$R/cg_${pid}_${key}_one.txt" >/dev/null || true
        wait || true
    done
    unset DROP_PID
fi

# --- 2d. where the time goes: perf on the final route (PID case, 10 µs), the FMUs packed from the
# unstripped release libraries and run unpacked so that perf names their functions
if command -v perf >/dev/null && perf record -o /dev/null true >/dev/null 2>&1; then
    for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
        IFS=: read -r crate lib id <<< "$fmu"
        "$TARGET/release/$crate-pack" --pack "$TARGET/release/lib$lib.so" "$W/sym_$id.fmu"
        mkdir -p "$W/sym/$id" && (cd "$W/sym/$id" && unzip -q -o "$W/sym_$id.fmu")
    done
    args="$(ROTOR=$W/sym/RotorAMB BEARING=$W/sym/ActiveAuxiliaryBearing drop_args_pred) --set rotor.solver.contactStep=1e-5"
    perf record -F 20000 -o "$W/perf.data" "$AAB" simulate $args --stop-time 0.3 --step 1e-5 --quiet 2>/dev/null >/dev/null || true
    perf report -i "$W/perf.data" --no-children --sort dso -g none --stdio 2>/dev/null | grep '%' > "$R/perf_dso.txt" || true
    perf report -i "$W/perf.data" --no-children --sort dso,symbol -g none --stdio 2>/dev/null | grep '%' | head -25 > "$R/perf_symbols.txt" || true
fi

# --- 2b. the drop as Model Exchange (issue 18): all three FMUs integrated together by aab's BDF,
# the rotor as ME with CS bearings, and one ME FMU (RotorAMB onto fixed bearings) against fmpy
cat > "$W/fmpy_me.py" <<'EOF'
import sys
from fmpy import simulate_fmu
fmu, stop, dt, rtol = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
simulate_fmu(fmu, fmi_type='ModelExchange', solver='CVode', relative_tolerance=rtol,
             start_values={'amb.failureTime': 0.01}, stop_time=stop, output_interval=dt)
EOF
for tol in 1e-5 1e-6; do
    /usr/bin/time -f "%e %M" -o "$R/medrop_time_$tol.txt" \
        "$AAB" simulate $(drop_args) --interface '*=me' --tolerance $tol --stop-time $DROP_STOP --step 1e-6 --quiet --output "$W/medrop_$tol.csv" --summary-json "$R/medrop_summary_$tol.json" 2> "$R/medrop_log_$tol.txt" || true
done
for h in 1e-6 5e-7; do
    /usr/bin/time -f "%e %M" -o "$R/mxdrop_time_$h.txt" \
        "$AAB" simulate $(drop_args) --interface rotor=me --tolerance 1e-6 --stop-time $DROP_STOP --step $h --quiet --output "$W/mxdrop_$h.csv" --summary-json "$R/mxdrop_summary_$h.json" 2> "$R/mxdrop_log_$h.txt" || true
done
ME_STOP=0.03
hf "aab_rotor_me" $FMPY_RUNS "$AAB simulate --fmu rotor=$ROTOR --interface rotor=me --set rotor.amb.failureTime=0.01 --tolerance 1e-6 --stop-time $ME_STOP --step 1e-5 --quiet"
hf "fmpy_rotor_me" $FMPY_RUNS "$PY $W/fmpy_me.py $ROTOR $ME_STOP 1e-5 1e-6"

# --- 3. scaling: line segments, bearing instances --------------------------------------------
for s in 2 4 8 16; do
    for k in 1 2 3; do
        "$PROBE" single "$BEARING" 1e-6 0.02 line.segments=$s > "$R/probe_segments_${s}_$k.txt"
    done
done
for n in 1 2 4 8; do
    args=""
    for i in $(seq 1 $n); do args="$args --fmu B$i=$BEARING --set B$i.contactForce.y=-100"; done
    hf "instances_$n" $RUNS "$AAB simulate $args --stop-time 0.02 --step 1e-6 --quiet"
    /usr/bin/time -f "%M" -o "$R/instances_rss_$n.txt" "$AAB" simulate $args --stop-time 0.001 --step 1e-6 --quiet 2>/dev/null
done

# --- 4. sizes, memory, snapshots -------------------------------------------------------------
for f in "$BEARING" "$ROTOR"; do
    name=$(basename "$f" .fmu)
    stat -c %s "$f" > "$R/size_$name.txt"
    "$PROBE" snapshot "$f" > "$R/snapshot_$name.txt"
    "$PROBE" memory "$f" 20 > "$R/memory_$name.txt"
done

# --- 5. criterion benches --------------------------------------------------------------------
AAB_LIMITS_REPORT=$R/limits.txt cargo bench --quiet --bench limits -- $CRIT > "$R/criterion_limits.txt" 2>&1
cargo bench --quiet --bench fmu -- $CRIT > "$R/criterion_fmu.txt" 2>&1
# The rotor's substep update on the coupled drop's recorded inputs (free, drop, contact windows)
cargo bench --quiet -p aab-rotor --bench drop_step -- $CRIT > "$R/criterion_rotor.txt" 2>&1

fi

# --- report ----------------------------------------------------------------------------------
"$PY" - "$R" "$TARGET/criterion" "$W" "$ROOT/docs/benchmarks.md" "$DROP_STOP" <<'EOF'
import json, os, sys, glob, statistics, platform, subprocess, csv, math, re
R, CRIT, W, OUT, DROP_STOP = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5])

def hf(name):
    r = json.load(open(f"{R}/{name}.json"))["results"][0]
    t = r["times"]
    return statistics.median(t), min(t), max(t)

def kv(path):
    d = {}
    for line in open(path):
        p = line.split(None, 1)
        if len(p) == 2:
            d[p[0]] = p[1].strip()
    return d

def probe(prefix):
    v = [float(kv(p)["fmu_us_per_step"]) for p in sorted(glob.glob(f"{R}/{prefix}_*.txt"))]
    return statistics.median(v), min(v), max(v)

def crit(group, name):
    d = os.path.join(CRIT, group, name, "new", "sample.json")
    s = json.load(open(d))
    per = [t / i for t, i in zip(s["times"], s["iters"])]
    if group == "coupled_step":
        # slope through the origin-free fit: set-up drops out
        xs, ys = s["iters"], s["times"]
        n = len(xs); mx = sum(xs) / n; my = sum(ys) / n
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        pairs = [(ys[j] - ys[i]) / (xs[j] - xs[i]) for i in range(n) for j in range(i + 1, n) if xs[j] != xs[i]]
        return slope, min(pairs), max(pairs)
    return statistics.median(per), min(per), max(per)

def fmt_t(ns):
    if ns >= 1e9: return f"{ns/1e9:.3g} s"
    if ns >= 1e6: return f"{ns/1e6:.3g} ms"
    if ns >= 1e3: return f"{ns/1e3:.3g} µs"
    return f"{ns:.3g} ns"

def tri(m, lo, hi, f=fmt_t):
    return f"{f(m)} ({f(lo)} – {f(hi)})"

def us(x): return f"{x:.3g} µs"
def s_(x): return f"{x:.3g} s"

out = []
P = out.append
cpu = "unknown"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip(); break
ncpu = os.cpu_count()
mem = int(open("/proc/meminfo").readline().split()[1]) // 1024 // 1024
load = open("/proc/loadavg").read().split()[:3]
rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
fmpyv = subprocess.run([os.path.join(os.path.dirname(sys.executable), "python"), "-c", "import fmpy;print(fmpy.__version__)"], capture_output=True, text=True).stdout.strip()
targets = []

P("# Benchmarks")
P("")
P("Written by `bash scripts/bench.sh` (all figures from one run on one machine). Figures are the")
P("median with (min – max) over the repetitions; whole-process times are `hyperfine` runs.")
P("The machine is shared with other work, so absolute times are noisy; side-by-side figures")
P("were taken in the same run.")
P("")
P(f"- machine: {cpu}, {ncpu} cores, {mem} GiB, Linux {platform.release()}; load average at the end {' '.join(load)}")
P(f"- {rustc}; release profile of Cargo.toml; fmpy {fmpyv}, Python {platform.python_version()}")
P(f"- repetitions: {'BENCH_QUICK=1 (smoke run: 2 aab / 1 fmpy runs, 1 s criterion samples)' if os.environ.get('BENCH_QUICK') == '1' else '10 aab / 3 fmpy hyperfine runs, 3 probe runs, 5 s criterion measurement'}")
P("")

# 1. whole process
P("## aab against fmpy on ActiveAuxiliaryBearing.fmu")
P("")
P("Same FMU, same input (`contactForce.y = -100 N`), same communication step, 0.1 s simulated,")
P("every output recorded in memory (aab without `--output`, fmpy `simulate_fmu`). aab reads the")
P("FMU's unpacked tree kept from its earlier runs (`src/fmu/unpack_cache.rs`), fmpy unpacks the")
P("archive on every run; the per-step figures below difference two runs, which cancels either.")
P("")
P("| step | aab whole process | fmpy whole process | fmpy / aab (medians) | fmpy / aab (fastest runs) |")
P("| --- | ---: | ---: | ---: | ---: |")
ratios = {}
for h in ["1e-6", "1e-5"]:
    a = hf(f"aab_bearing_{h}_0.1"); f = hf(f"fmpy_bearing_{h}_0.1")
    ratios[h] = f[1] / a[1]
    P(f"| {float(h)*1e6:g} µs | {tri(*a, f=s_)} | {tri(*f, f=s_)} | {f[0] / a[0]:.1f}× | {ratios[h]:.1f}× |")
P("")
P("The host's load moves single runs by up to 2× (see the ranges), so every derived figure below")
P("(ratios, per-step times as differences of two runs, overheads) is taken from the fastest run of")
P("each repetition set, the least disturbed estimate of the same work; the medians are shown too.")
P("")
ok = all(r >= 5 for r in ratios.values())
targets.append(("aab ≥ 5× faster than fmpy, whole process", ok,
                ", ".join(f"{r:.1f}× at {float(h)*1e6:g} µs" for h, r in ratios.items())))

# 1b. third-party FMU
if os.path.exists(f"{R}/aab_pyrotor_0.2.json"):
  P("## aab against fmpy on a third-party FMU")
  P("")
  P("PyRotor.fmu, exported by pythonfmu3 from `tests/master_support/pyrotor.py` (FMI 3.0")
  P("Co-Simulation: a rigid rotor on a fixed bearing, penalty contact, 10 Python substeps per")
  P("step), 10 µs step, every output recorded in memory. Per step = (fastest run to 0.2 s −")
  P("fastest run to 0.02 s) / 18000 steps, so both tools' start-up (each embeds a Python interpreter")
  P("for the FMU) drops out.")
  P("")
  P("| tool | whole process, 0.2 s | whole process, 0.02 s | per step |")
  P("| --- | ---: | ---: | ---: |")
  py_per = {}
  for tool in ["aab", "fmpy"]:
      lo, sh = hf(f"{tool}_pyrotor_0.2"), hf(f"{tool}_pyrotor_0.02")
      py_per[tool] = (lo[1] - sh[1]) / 18000
      P(f"| {tool} | {tri(*lo, f=s_)} | {tri(*sh, f=s_)} | {us(py_per[tool] * 1e6)} |")
  P("")
  P(f"fmpy / aab per step: {py_per['fmpy'] / py_per['aab']:.2f}× (the FMU's own Python dominates both).")
  P("")

# overhead per step
P("## The master's own overhead per communication step")
P("")
P("Per-step wall time = (whole-process time at 0.1 s (1 s at 10 µs) − at 0.02 s) / (steps between), so start-up")
P("drops out; time inside the FMU calls = the same call sequence (fmi3DoStep + fmi3GetFloat64 of")
P("every output) from a tight loop over the C ABI (`benches/probe.rs`); overhead = the difference.")
P("The oscillator is the C FMU of the master tests (a few flops per step): there the master is all")
P("the cost.")
P("")
P("| FMU | step | inside FMU calls | aab per step | aab overhead | fmpy per step | fmpy overhead | fmpy / aab overhead |")
P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
ovr = []
for fmu in ["bearing", "osc"]:
    for h in ["1e-6", "1e-5"]:
        long_stop = "1.0" if os.path.exists(f"{R}/aab_{fmu}_{h}_1.0.json") else "0.1"
        steps_between = (float(long_stop) - 0.02) / float(h)
        inside = probe(f"probe_{fmu}_{h}")[1]
        def per(tool):
            L = hf(f"{tool}_{fmu}_{h}_{long_stop}"); S = hf(f"{tool}_{fmu}_{h}_0.02")
            return (L[1] - S[1]) / steps_between * 1e6
        a = per("aab"); f = per("fmpy")
        fo = f - inside
        # The overhead is a difference of two separate measurements; below 5 % of the time
        # inside the FMU it is within their noise: report the bound, and the ratio against it.
        resolution = 0.05 * inside
        if a - inside > resolution:
            ao = a - inside; aos = us(ao); ratio = f"{fo/ao:.0f}×"
        else:
            ao = resolution; aos = f"< {us(resolution)} (below resolution)"; ratio = f"≥ {fo/ao:.0f}×"
        ovr.append((fmu, h, fo / ao))
        P(f"| {'ActiveAuxiliaryBearing' if fmu=='bearing' else 'oscillator (C)'} | {float(h)*1e6:g} µs | {us(inside)} | {us(a)} | {aos} | {us(f)} | {us(fo)} | {ratio} |")
P("")
targets.append(("aab per-step overhead ≥ 20× smaller than fmpy's", all(r >= 20 for _, _, r in ovr),
                ", ".join(f"{r:.0f}× ({'bearing' if f=='bearing' else 'oscillator'}, {float(h)*1e6:g} µs)" for f, h, r in ovr)))

# 2. drop accuracy and RTF
P("## The rotor drop: step for a 1 %-accurate peak contact force, real-time factor")
P("")
P(f"RotorAMB + two ActiveAuxiliaryBearing (PID on), AMB failure at 0.01 s, {DROP_STOP} s simulated,")
P("Gauss-Seidel. Peak = largest |contact force| at A or B over the recorded communication points;")
P("converged value = the one at the smallest step.")
P("")
def peak_force(path):
    """Largest |contact force| at A or B over the rows of a drop's CSV [N]."""
    with open(path) as fh:
        rd = csv.reader(fh); hdr = next(rd)
        ia = [hdr.index(f"rotor.auxBearing{b}.contactForce.{ax}") for b in "AB" for ax in "xy"]
        pk = 0.0
        for row in rd:
            for b in (0, 2):
                pk = max(pk, math.hypot(float(row[ia[b]]), float(row[ia[b+1]])))
    return pk

def drop_sweep(prefix):
    """{step: (peak, wall)} of a sweep's CSVs, the converged value (smallest step), the largest
    step from which every smaller step stays within 1 % of it, and the real-time factor there
    (hyperfine median, min, max when it was timed so, else the single timed run)."""
    peaks = {}
    for path in glob.glob(f"{W}/{prefix}_*.csv"):
        h = os.path.basename(path)[len(prefix) + 1:-4]
        wall = open(f"{R}/{prefix}_time_{h}.txt").read().split()[0]
        peaks[float(h)] = (peak_force(path), float(wall), h)
    if not peaks:
        return peaks, None, None, None
    hs = sorted(peaks)
    conv = peaks[hs[0]][0]
    best = None
    for h in sorted(hs, reverse=True):
        if all(abs(peaks[k][0] - conv) / conv <= 0.01 for k in hs if k <= h):
            best = h; break
    rtf = None
    if best is not None:
        key = peaks[best][2]
        if os.path.exists(f"{R}/{prefix}_{key}.json"):
            med, lo, hi = hf(f"{prefix}_{key}")
            rtf = (DROP_STOP / med, DROP_STOP / hi, DROP_STOP / lo)
        else:
            w = peaks[best][1]; rtf = (DROP_STOP / w, DROP_STOP / w, DROP_STOP / w)
    return peaks, conv, best, rtf

def window_rtf(prefix, h):
    """Real-time factor over 0.02 s .. DROP_STOP (landing and contact), start-up and free flight
    differenced out: fastest long run minus fastest short run, or None."""
    key = {v: k for k, v in [(x, float(x)) for x in ["2e-5", "1e-5", "5e-6", "2e-6", "1e-6", "5e-7", "2.5e-7"]]}.get(h)
    if key is None or not (os.path.exists(f"{R}/{prefix}_{key}.json") and os.path.exists(f"{R}/{prefix}_short_{key}.json")):
        return None
    d = hf(f"{prefix}_{key}")[1] - hf(f"{prefix}_short_{key}")[1]
    return (DROP_STOP - 0.02) / d if d > 0 else None

peaks, conv, best, rtf = drop_sweep("drop")
P("| step | peak contact force | deviation from converged | wall (whole process) | real-time factor |")
P("| --- | ---: | ---: | ---: | ---: |")
for h in sorted(peaks, reverse=True):
    pk, wall, _ = peaks[h]
    dev = abs(pk - conv) / conv if conv else float("nan")
    P(f"| {h*1e6:g} µs | {pk:.1f} N | {dev*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
P("")
ppeaks, pconv, pbest, prtf = drop_sweep("pdrop")
if ppeaks:
    P("The same drop with the interface-Jacobian coupling (issue 15): each bearing offers its step")
    P("prediction (`stepPrediction.*`: where it ends the next step with no contact force, and the")
    P("compliance of that end displacement and velocity to a contact force held over the step, two")
    P("rows of its own exact [Φ Γ] for the step); the rotor adds that compliance to its own in the")
    P("Newton solve of its contact (the bearing's motion within the step, instead of the bearing")
    P("extrapolated with its velocity), and the bearing holds the rotor's mean contact force over the")
    P("step (`meanContactForce.*`, impulse / step) instead of its end value. Still one pass of")
    P("Gauss-Seidel per step, no iteration, no rollback.")
    P("")
    P("| step | peak contact force | deviation from converged | deviation from Gauss-Seidel's converged | wall (whole process) | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    for h in sorted(ppeaks, reverse=True):
        pk, wall, _ = ppeaks[h]
        P(f"| {h*1e6:g} µs | {pk:.1f} N | {abs(pk-pconv)/pconv*100:.2f} % | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
    P("")
    hs = sorted(peaks)
    if len(hs) >= 2:
        # Gauss-Seidel converges at first order: its last two steps extrapolate (Richardson).
        p0, p1 = peaks[hs[0]][0], peaks[hs[1]][0]
        r = hs[1] / hs[0]
        rich = p0 + (p0 - p1) / (r - 1)
        P(f"Both couplings converge to the same peak: Gauss-Seidel's two smallest steps extrapolate")
        P(f"(first order, Richardson) to {rich:.1f} N, the interface-Jacobian coupling's smallest step gives")
        P(f"{pconv:.1f} N; each table's deviations are taken against its own smallest step, as before.")
        P("")
cpeaks, cconv, cbest, crtf = drop_sweep("cdrop")
if cpeaks:
    P("The interface-Jacobian coupling with the rotor's contact substep as long as the communication")
    P("step (`rotor.solver.contactStep` = min(step, 10 µs), its bound; default 1 µs): in contact the rotor")
    P("otherwise takes 1 µs substeps with a Newton solve each, whatever the communication step.")
    P("")
    P("| step | peak contact force | deviation from converged | deviation from Gauss-Seidel's converged | wall (whole process) | real-time factor |")
    P("| --- | ---: | ---: | ---: | ---: | ---: |")
    for h in sorted(cpeaks, reverse=True):
        pk, wall, _ = cpeaks[h]
        P(f"| {h*1e6:g} µs | {pk:.1f} N | {abs(pk-cconv)/cconv*100:.2f} % | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
    P("")
rows = [(n, p, b, r) for n, p, b, r in [("Gauss-Seidel, today's connections", "drop", best, rtf),
                                        ("interface-Jacobian coupling", "pdrop", pbest, prtf),
                                        ("interface-Jacobian coupling, contact substep = step", "cdrop", cbest, crtf)] if b is not None]
if rows:
    P("Real-time factor of each coupling at its 1 %-accurate step: whole process (hyperfine median,")
    P("min – max; start-up included: unpacking and loading three FMUs, the rotor's model and")
    P("discretisations), and over the landing and contact window 0.02 – 0.05 s alone (fastest run")
    P("to 0.05 s minus fastest run to 0.02 s: start-up and free flight drop out):")
    P("")
    P("| coupling | 1 %-accurate step | real-time factor, whole process | real-time factor, 0.02 – 0.05 s |")
    P("| --- | ---: | ---: | ---: |")
    for n, p, b, r in rows:
        w = window_rtf(p, b)
        P(f"| {n} | {b*1e6:g} µs | {r[0]:.3g} ({r[1]:.3g} – {r[2]:.3g}) | {f'{w:.3g}' if w else '–'} |")
    P("")
# What bounds the 1 %-step from below: the peak is read at communication points only, and the
# impact lasts ~75 µs. The converged run (0.25 µs) sampled on coarser grids gives the error of
# the sampling alone, whatever the coupling.
conv_path = f"{W}/pdrop_2.5e-7.csv"
if os.path.exists(conv_path):
    with open(conv_path) as fh:
        rd = csv.reader(fh); hdr = next(rd)
        ia = [hdr.index(f"rotor.auxBearing{b}.contactForce.{ax}") for b in "AB" for ax in "xy"]
        ts, fs = [], []
        for row in rd:
            ts.append(float(row[0]))
            fs.append(max(math.hypot(float(row[ia[0]]), float(row[ia[1]])), math.hypot(float(row[ia[2]]), float(row[ia[3]]))))
    fpk = max(fs); kpk = fs.index(fpk)
    k0 = kpk
    while k0 > 0 and fs[k0 - 1] > 0: k0 -= 1
    k1 = kpk
    while k1 < len(fs) - 1 and fs[k1 + 1] > 0: k1 += 1
    P(f"What bounds the step: the peak is read at the communication points, and the first impact")
    P(f"lasts {(ts[k1] - ts[k0])*1e6:.0f} µs (contact force above zero around the peak of the 0.25 µs run). That run's")
    P("force sampled on coarser grids gives the deviation of the sampling alone, whatever the coupling")
    P("(on the grid from t = 0, as the master's; worst over the grid's offsets):")
    P("")
    def sampled(grid):
        """Deviation of the peak read on a grid of `grid` [s]: from t = 0, and at the worst offset."""
        s = int(round(grid / 2.5e-7))
        return max(fs[0::s]) / fpk - 1, min(max(fs[o::s]) for o in range(s)) / fpk - 1
    P("| grid | deviation, grid from t = 0 | worst offset |")
    P("| ---: | ---: | ---: |")
    for hgrid in (2e-6, 5e-6, 1e-5, 2e-5):
        on, worst = sampled(hgrid)
        P(f"| {hgrid*1e6:g} µs | {on*100:.2f} % | {worst*100:.2f} % |")
    P("")
    (on10, w10), (_, w5) = sampled(1e-5), sampled(5e-6)
    P(f"The 10 µs grid of this drop happens to fall within {abs(on10)*100:.2f} % of the peak; an impact")
    P(f"between its points would lose up to {abs(w10)*100:.1f} % to the sampling alone, so 10 µs is 1 %-accurate")
    P(f"for this drop's phase only, and 5 µs whatever the phase (sampling ≤ {abs(w5)*100:.2f} %).")
    P("Beyond 10 µs no coupling can hold 1 % on this measure, and since the FMUs' cost is per")
    P("internal substep (the bearing's 5 µs event grid, the rotor's 10 µs), a longer communication")
    P("step would not be cheaper either: real time has to come from cheaper substeps.")
    P("")
# Error against step, each coupling, and the sampling alone: docs/img/coupling-error-vs-step.png
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    floor = 1e-5
    for pk, cv, label, mk in ((peaks, conv, "Gauss-Seidel (contract connections)", "o"),
                              (ppeaks, pconv, "interface-Jacobian coupling", "s"),
                              (cpeaks, cconv, "interface-Jacobian, contact substep = step", "^")):
        hs_ = sorted(h for h in pk if h > min(pk))
        if cv and hs_:
            ax.loglog([h * 1e6 for h in hs_], [max(abs(pk[h][0] - cv) / cv, floor) for h in hs_], marker=mk, label=label)
    if os.path.exists(conv_path):
        grids = [2e-6, 5e-6, 1e-5, 2e-5]
        ax.loglog([g * 1e6 for g in grids], [max(abs(sampled(g)[0]), floor) for g in grids],
                  "k--", label="sampling alone, the master's grid")
        ax.loglog([g * 1e6 for g in grids], [max(abs(sampled(g)[1]), floor) for g in grids],
                  "k:", label="sampling alone, worst grid offset")
    ax.axhline(0.01, color="grey", lw=0.8)
    ax.set_xlabel("communication step [µs]")
    ax.set_ylabel("|peak contact force deviation| (relative)")
    ax.set_title("Rotor drop: peak contact force error against step")
    ax.legend(fontsize=7)
    ax.grid(True, which="both", lw=0.3)
    img = os.path.join(os.path.dirname(OUT), "img", "coupling-error-vs-step.png")
    fig.tight_layout(); fig.savefig(img); plt.close(fig)
    P("![Peak contact force error against step](img/coupling-error-vs-step.png)")
    P("")
    P(f"(Deviations below {floor:g} drawn at {floor:g}; the grey line is 1 %.)")
    P("")
except ImportError:
    pass
# 2c. the routes side by side
ROUTES = [("gs_1e-6", "Gauss-Seidel, the contract's connections; the baseline's FMUs"),
          ("ij_1e-5", "interface-Jacobian coupling, contact substep = step; the baseline's FMUs"),
          ("ijr_1e-5", "the same with today's FMUs, the bearings' dense update (`solver.modalUpdate = false`)"),
          ("ijrm_1e-5", "the same with today's FMUs as they are (the bearings' modal update)"),
          ("ijrm_5e-6", "the same at 5 µs (1 % whatever the impact's phase on the grid)")]
if os.path.exists(f"{R}/route_true_gs_1e-6.json"):
    base_rev = open(f"{R}/baseline_rev.txt").read().strip() if os.path.exists(f"{R}/baseline_rev.txt") else "?"
    P("### The routes side by side")
    P("")
    P(f"Each route in the same run and with the same master: the baseline's FMUs (commit {base_rev}, before")
    P("this round: the bearing's dense [Φ Γ] update, the rotor's earlier substep update, the export")
    P("layer's lookups, deflated libraries) built by this run from the repository's history, and today's")
    P("with and without the bearings' modal update, for the demo's paper-PID case and its passive case")
    P("(`pid.enabled = false`). Deviation: of the peak")
    P("contact force from that case's converged value (interface-Jacobian coupling at 0.25 µs).")
    P("Real-time factor = simulated / wall time, one core: whole process (hyperfine median, min – max),")
    P("and of the stepping alone, start-up excluded (fastest run to 0.05 s minus fastest one-step run:")
    P("unpacking, loading, instantiating and initialising three FMUs drop out).")
    P("")
    P("| case | route | step | peak contact force | deviation | start-up | real-time factor, whole process | real-time factor, stepping |")
    P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    route_rtf = {}
    for pid, case in (("true", "paper PID"), ("false", "passive")):
        cpath = f"{W}/route_{pid}_conv.csv"
        rconv = peak_force(cpath) if os.path.exists(cpath) else None
        for key, name in ROUTES:
            path = f"{W}/route_{pid}_{key}.csv"
            if not os.path.exists(f"{R}/route_{pid}_{key}.json") or not os.path.exists(path):
                continue
            h = float(open(f"{R}/route_{pid}_{key}_step.txt").read())
            pk = peak_force(path)
            full = hf(f"route_{pid}_{key}"); one = hf(f"route_{pid}_{key}_one")
            step_rtf = DROP_STOP / (full[1] - one[1]) if full[1] > one[1] else float("nan")
            route_rtf[(pid, key)] = (full, step_rtf, abs(pk - rconv) / rconv if rconv else float("nan"), h)
            P(f"| {case} | {name} | {h*1e6:g} µs | {pk:.1f} N | {abs(pk-rconv)/rconv*100:.2f} % | {s_(one[1])} | "
              f"{DROP_STOP/full[0]:.3g} ({DROP_STOP/full[2]:.3g} – {DROP_STOP/full[1]:.3g}) | {step_rtf:.3g} |")
    if os.path.exists(f"{R}/route_true_ijrm_1e-5_one_unpacked.json") and os.path.exists(f"{R}/route_true_ijrm_1e-5_one.json"):
        kept, fresh = hf("route_true_ijrm_1e-5_one"), hf("route_true_ijrm_1e-5_one_unpacked")
        P("")
        P(f"The start-ups read each FMU's unpacked tree kept from an earlier run (`src/fmu/unpack_cache.rs`;")
        P(f"hyperfine's warm-up run makes it); unpacking every archive afresh (`AAB_FMU_CACHE=off`) takes the")
        P(f"paper-PID case's one-step run from {s_(kept[1])} to {s_(fresh[1])} (fastest runs; medians {s_(kept[0])} and {s_(fresh[0])}).")
    P("")
    def refs(path):
        m_ = re.search(r"I\s+refs:\s+([0-9,]+)", open(path).read()) if os.path.exists(path) else None
        return int(m_.group(1).replace(",", "")) if m_ else None
    cg_rows = []
    for pid, case in (("true", "paper PID"), ("false", "passive")):
        for key, name in ROUTES:
            full, one = refs(f"{R}/cg_{pid}_{key}.txt"), refs(f"{R}/cg_{pid}_{key}_one.txt")
            if full and one:
                h = float(open(f"{R}/route_{pid}_{key}_step.txt").read())
                cg_rows.append((case, name, h, full, one, (full - one) / (round(DROP_STOP / h) - 1)))
    if cg_rows:
        P("The same routes in instructions (callgrind, `I refs` of the whole `aab simulate` process, in")
        P("the same run): unlike the wall times they do not move with the host's load. Start-up = the")
        P("one-step run; per step = the difference of the two over the steps between.")
        P("")
        P("| case | route | step | instructions, whole process | start-up | per step |")
        P("| --- | --- | ---: | ---: | ---: | ---: |")
        for case, name, h, full, one, per in cg_rows:
            P(f"| {case} | {name} | {h*1e6:g} µs | {full/1e6:.0f}e6 | {one/1e6:.0f}e6 | {per/1e3:.1f}e3 |")
        P("")
    best_route = [(k, v) for k, v in route_rtf.items() if v[2] <= 0.01]
    if best_route:
        (pid, key), (full, srtf, dev, h) = max(best_route, key=lambda kv: kv[1][1])
        ok = all(route_rtf.get((p, key), (None, 0, 1))[1] >= 1 and route_rtf.get((p, key), (None, 0, 1))[2] <= 0.01 for p in ("true", "false"))
        targets.append(("rotor drop faster than real time at a 1 %-accurate step (stepping, both cases)", ok,
                        ", ".join(f"{'PID' if p == 'true' else 'passive'}: stepping RTF {route_rtf[(p, key)][1]:.3g}, "
                                  f"whole process {DROP_STOP/route_rtf[(p, key)][0][0]:.3g}, deviation {route_rtf[(p, key)][2]*100:.2f} %"
                                  for p in ("true", "false") if (p, key) in route_rtf) + f" ({dict(ROUTES)[key]}, {h*1e6:g} µs)"))
P("")
# The headline: the best coupling's 1 %-accurate step (a check reads this line's wording), its
# whole-process real-time factor, and the stepping one from the routes table.
cands = [(b, r, name) for b, r, name in [(cbest, crtf, "interface-Jacobian coupling and the contact substep as long as the step, the default of `aab demo` and its `drop.ssp`"), (pbest, prtf, "interface-Jacobian coupling"), (best, rtf, "Gauss-Seidel")] if b is not None and r is not None]
if cands:
    b, r, name = max(cands, key=lambda c: c[1][0])
    gs = f"; Gauss-Seidel with today's connections: {best*1e6:g} µs, real-time factor {rtf[0]:.3g} ({rtf[1]:.3g} – {rtf[2]:.3g})" if best is not None and name != "Gauss-Seidel" else ""
    stepping = ""
    rr = globals().get("route_rtf", {})
    if ("true", f"ijrm_{b:g}") in rr or ("true", "ijrm_1e-5") in rr:
        k = ("true", "ijrm_1e-5") if abs(b - 1e-5) < 1e-12 else ("true", "ijrm_5e-6")
        if k in rr:
            stepping = f", {rr[k][1]:.3g} for the stepping alone (start-up excluded)"
    P(f"1 %-accurate step: {b*1e6:g} µs; real-time factor {r[0]:.3g} ({r[1]:.3g} – {r[2]:.3g}) (simulated s per wall s, one core, whole process){stepping}, with the {name}{gs}.")
    targets.append(("rotor drop faster than real time at the 1 %-accurate step, whole process", r[0] >= 1,
                    f"RTF {r[0]:.3g} at {b*1e6:g} µs ({name})"))
P("")
if os.path.exists(f"{R}/perf_dso.txt") and os.path.getsize(f"{R}/perf_dso.txt") > 0:
    P("### Where the time goes")
    P("")
    P("`perf record` of the last route (paper PID, 10 µs) over 0.3 s simulated (the landing, then")
    P("rolling contact; start-up included but small), by shared object and by function (the FMUs")
    P("packed from the unstripped libraries so that perf names their functions; inlined functions")
    P("count in their caller):")
    P("")
    P("| shared object | share |")
    P("| --- | ---: |")
    for line in open(f"{R}/perf_dso.txt"):
        p_ = line.split()
        if len(p_) >= 2 and p_[0].endswith("%"):
            P(f"| {' '.join(p_[1:])} | {p_[0]} |")
    P("")
    P("| function | shared object | share |")
    P("| --- | --- | ---: |")
    for line in open(f"{R}/perf_symbols.txt"):
        m_ = re.match(r"\s*([0-9.]+%)\s+(\S+)\s+\[[.k]\]\s+(.*?)\s*(-\s+-\s*)?$", line)
        if m_:
            P(f"| `{m_.group(3)[:90]}` | {m_.group(2)} | {m_.group(1)} |")
    P("")
P("The adaptive master on the same drop (`--algorithm adaptive --step 1e-4`, the tolerance on the")
P("change of the coupled signals per step), against the same converged value:")
P("")
P("| tolerance | steps accepted | peak contact force | deviation | wall (whole process) | real-time factor |")
P("| --- | ---: | ---: | ---: | ---: | ---: |")
for tol in ["1e-2", "1e-3"]:
    path = f"{W}/adrop_{tol}.csv"
    if not os.path.exists(path): continue
    pk = peak_force(path)
    wall = float(open(f"{R}/adrop_time_{tol}.txt").read().split()[0])
    sp = f"{R}/adrop_summary_{tol}.json"
    steps = json.load(open(sp))["steps"] if os.path.exists(sp) else "?"
    P(f"| {tol} | {steps} | {pk:.1f} N | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
P("")
P("The same drop as Model Exchange (`--interface '*=me'`: RotorAMB and both bearings integrated")
P("together by aab's BDF, 1 µs output grid; `--interface rotor=me`: the rotor as ME, the bearings")
P("as Co-Simulation at the step), against the same converged value:")
P("")
P("| run | steps | peak contact force | deviation | wall (whole process) | real-time factor |")
P("| --- | ---: | ---: | ---: | ---: | ---: |")
for label, path, tpath, spath in (
        [(f"all ME, rtol {t}", f"{W}/medrop_{t}.csv", f"{R}/medrop_time_{t}.txt", f"{R}/medrop_summary_{t}.json") for t in ("1e-5", "1e-6")]
        + [(f"ME rotor + CS bearings, step {float(h)*1e6:g} µs", f"{W}/mxdrop_{h}.csv", f"{R}/mxdrop_time_{h}.txt", f"{R}/mxdrop_summary_{h}.json") for h in ("1e-6", "5e-7")]):
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        P(f"| {label} | – | failed | | | |"); continue
    pk = peak_force(path)
    wall = float(open(tpath).read().split()[0])
    steps = json.load(open(spath))["steps"] if os.path.exists(spath) else "?"
    P(f"| {label} | {steps} | {pk:.1f} N | {abs(pk-conv)/conv*100:.2f} % | {wall:.2f} s | {DROP_STOP/wall:.3g} |")
if os.path.exists(f"{R}/aab_rotor_me.json") and os.path.exists(f"{R}/fmpy_rotor_me.json"):
    a = hf("aab_rotor_me"); f = hf("fmpy_rotor_me")
    P("")
    P("One ME FMU, RotorAMB dropping onto fixed bearings (0.03 s, rtol 1e-6, 10 µs output), whole")
    P(f"process: aab {a[0]:.2f} s ({a[1]:.2f} – {a[2]:.2f}), fmpy's CVode {f[0]:.2f} s ({f[1]:.2f} – {f[2]:.2f}),")
    P(f"fmpy / aab {f[0]/a[0]:.2f}.")
P("")
P("Master overhead in the coupled run: per-step wall of `aab simulate` between 0.02 s and 0.05 s")
P("(whole-process times of the two runs differenced, so start-up drops out; the window holds the")
P("landing and the contact) against the same call sequence over the same window from a tight loop")
P("(`probe coupled`: rotor set 8/step/get 4, each bearing set 2/step/get 4). aab's share includes the")
P("`fmi3GetFMUState` of every FMU every 64 steps, the checkpoints from which it retries a discarded step.")
P("")
P("| step | aab per step | inside FMU calls | master share |")
P("| --- | ---: | ---: | ---: |")
shares = []
for h in ["1e-6", "5e-7"]:
    if not os.path.exists(f"{R}/drop_{h}.json"): continue
    med, lo, hi = hf(f"drop_{h}")
    steps = DROP_STOP / float(h)
    if os.path.exists(f"{R}/drop_short_{h}.json"):
        short = hf(f"drop_short_{h}")[1]
        steps_s = 0.02 / float(h)
        a = (lo - short) / (steps - steps_s) * 1e6
        inside = (probe(f"probe_coupled_{h}")[1] * steps - probe(f"probe_coupled_short_{h}")[1] * steps_s) / (steps - steps_s)
    else:
        a = lo / steps * 1e6
        inside = probe(f"probe_coupled_{h}")[1]
    share = (a - inside) / a
    shares.append(share)
    # Two differenced whole-process runs against a probe: on a loaded host the probe can come
    # out slower than the whole run, and a negative share is noise, not a measurement.
    cell = f"{share*100:.1f} %" if share >= 0 else "not resolved (the probe ran slower than the run)"
    P(f"| {float(h)*1e6:g} µs | {us(a)} | {us(inside)} | {cell} |")
P("")
if shares:
    resolved = all(s >= 0 for s in shares)
    targets.append(("master overhead ≤ 10 % of a coupled run",
                    (max(shares) <= 0.10) if resolved else None,
                    ", ".join(f"{s*100:.1f} %" if s >= 0 else "not resolved" for s in shares)))

# 3. scaling
P("## Scaling")
P("")
P("ActiveAuxiliaryBearing per step at 1 µs (inside the FMU calls) against `line.segments`:")
P("")
P("| line.segments | per step |")
P("| ---: | ---: |")
for s in [2, 4, 8, 16]:
    P(f"| {s} | {tri(*probe(f'probe_segments_{s}'), f=us)} |")
P("")
P("`aab simulate` with N unconnected bearing instances, 1 µs, 0.02 s, whole process:")
P("")
P("| instances | wall | per instance-step | peak RSS |")
P("| ---: | ---: | ---: | ---: |")
rss = {}
for n in [1, 2, 4, 8]:
    med, lo, hi = hf(f"instances_{n}")
    rss[n] = int(open(f"{R}/instances_rss_{n}.txt").read().split()[0])
    P(f"| {n} | {tri(med, lo, hi, f=s_)} | {us(med / (n * 0.02 / 1e-6) * 1e6)} | {rss[n]/1024:.1f} MiB |")
P("")

# 4. sizes
P("## Sizes and memory")
P("")
P("| FMU | .fmu size | serialized FMU state | memory per extra instance (in-process RSS) |")
P("| --- | ---: | ---: | ---: |")
sizes_ok = True; mem_ok = True; per_inst = []
for name in ["ActiveAuxiliaryBearing", "RotorAMB"]:
    size = int(open(f"{R}/size_{name}.txt").read())
    snap = kv(f"{R}/snapshot_{name}.txt")["snapshot_bytes"]
    m = float(kv(f"{R}/memory_{name}.txt")["kib_per_instance"])
    sizes_ok &= size < 2 * 1024 * 1024; mem_ok &= m < 1024
    per_inst.append(f"{name} {m:.0f} KiB")
    P(f"| {name} | {size/1024:.0f} KiB | {snap} B | {m:.0f} KiB |")
P("")
P(f"Peak RSS of `aab simulate` with 8 bearing instances against 1: {(rss[8]-rss[1])/7:.0f} KiB per extra instance.")
P("")
targets.append(("each .fmu under 2 MB", sizes_ok, ""))
targets.append(("an extra instance under 1 MB of memory", mem_ok, ", ".join(per_inst)))

# 5. criterion
P("## Criterion benches (`cargo bench --bench fmu`, `--bench limits`)")
P("")
P("Per iteration (sample time / iterations), median (min – max) over criterion's samples; `coupled_step` is the slope of")
P("run time against step count (set-up and initialisation drop out), with the range of pairwise slopes.")
P("")
P("| bench | time |")
P("| --- | ---: |")
vals = {}
for d in sorted(glob.glob(f"{CRIT}/*/*/new/sample.json")):
    parts = d.split(os.sep)
    group, name = parts[-4], parts[-3]
    if group == "report": continue
    v = crit(group, name); vals[f"{group}/{name}"] = v
    P(f"| {group}/{name} | {tri(*v)} |")
for d in sorted(glob.glob(f"{CRIT}/*/*/*/new/sample.json")):
    parts = d.split(os.sep)
    group, sub, name = parts[-5], parts[-4], parts[-3]
    v = crit(group, os.path.join(sub, name)); vals[f"{group}/{sub}/{name}"] = v
    P(f"| {group}/{sub}/{name} | {tri(*v)} |")
P("")
lim = kv(f"{R}/limits.txt")
P("### Against the bare arithmetic")
P("")
P(f"The bearing axis has {lim.get('bearing.states_per_axis')} states (default 4 segments), A has {lim.get('bearing.nnz_A')} nonzeros;")
P("the exact discretisation Φ = e^{Ah} is dense. Limit = the bare mat-vecs of one communication step")
P("(one per internal substep of at most 5 µs, both axes), with the engine's own kernel (`dense`: the")
P("column-major axpy form of `zoh.rs`) and with nalgebra's matrix-vector product (`dense_simd`); the")
P("faster of the two is the limit quoted. The rotor's limit is its mat-vecs (free) plus, in contact, the")
P(f"arithmetic of the implicit contact solve at the engine's measured {lim.get('rotor.contact.newton_per_substep', '?')} Newton iterations per")
P("contact substep (law at both bearings, 4×4 Jacobian and inverse, the n×4 end correction).")
P("")
P("| model step | step | bare dense (engine kernel) | bare dense (nalgebra) | step / limit |")
P("| --- | ---: | ---: | ---: | ---: |")
lim_ok = []
for h in ["1us", "10us", "100us"]:
    st = vals.get(f"bearing_step/{h}"); dn = vals.get(f"bearing_limit/dense_{h}"); sd = vals.get(f"bearing_limit/dense_simd_{h}")
    if st and dn and sd:
        r = st[0] / min(dn[0], sd[0]); lim_ok.append(("bearing " + h, r))
        P(f"| ActiveAuxiliaryBearing::step | {h} | {fmt_t(dn[0])} | {fmt_t(sd[0])} | {r:.2f}× |")
st = vals.get("rotor_step/free"); rl = vals.get("rotor_limit/dense")
if st and rl:
    r = st[0] / rl[0]; lim_ok.append(("rotor free 1us", r))
    P(f"| RotorAmb::step, free | 1us | {fmt_t(rl[0])} | – | {r:.2f}× |")
st = vals.get("rotor_step/contact"); rc = vals.get("rotor_limit/contact")
if st and rc:
    r = st[0] / rc[0]; lim_ok.append(("rotor contact 1us", r))
    P(f"| RotorAmb::step, contact | 1us | {fmt_t(rc[0])} (mat-vecs + contact solve) | – | {r:.2f}× |")
P("")
targets.append(("each model step within 2× of its bare-arithmetic limit", all(r <= 2 for _, r in lim_ok),
                ", ".join(f"{n} {r:.2f}×" for n, r in lim_ok)))
P("Cheaper forms of the same bearing update (arithmetic only, same substeps):")
P("")
P("| form | 1 µs | 10 µs | 100 µs | accuracy |")
P("| --- | ---: | ---: | ---: | --- |")
def row(form, acc):
    cells = [fmt_t(vals[f"bearing_limit/{form}_{h}"][0]) if f"bearing_limit/{form}_{h}" in vals else "–" for h in ["1us", "10us", "100us"]]
    P(f"| {form} | {' | '.join(cells)} | {acc} |")
row("dense", "exact ZOH (round-off ~1e-12)")
row("dense_simd", "exact ZOH")
row("sparse_phi", f"Φ with entries below 1e-12 of the largest dropped: {lim.get('bearing.phi_1us.nnz_1e-12')} of {int(lim.get('bearing.states_per_axis','0'))**2} kept at 1 µs, {lim.get('bearing.phi_10us.nnz_1e-12')} at 5 µs; dropped part ‖ΔΦ‖∞/‖Φ‖∞ = {lim.get('bearing.phi_1us.dropped_norm')} per substep")
row("modal", "block-diagonal modal update + input + 4 output rows: exact if A is diagonalisable (error = cond(V) × round-off); a basis change (n×n) at every mode switch; truncating fast modes adds their quasi-static error")
P(f"| trapezoidal (banded solve) | – | – | – | 2nd order, not exact: relative error after 1 ms of a force step {lim.get('bearing.trapezoidal_1us.rel_error_1ms')} at 1 µs, {lim.get('bearing.trapezoidal_5us.rel_error_1ms')} at 5 µs |")
P("")

P("## What was changed, and what bounds each miss")
P("")
P("- Changed, first round: the FMI layer cloned the model before every `fmi3DoStep` and for every FMU")
P("  state, with the engines' discretisations in it (RotorAMB: ~1 MB of ladders per clone). The immutable")
P("  model and the caches are now behind `Arc`, and the engines round the substep to 9 significant digits")
P("  so that `h = t_next − t`, whose last bits vary, does not rebuild matrix exponentials. Rotor drop")
P("  demo with two bearings at 1 µs: 358 µs → ~41 µs per communication step.")
P("- Changed, second round: (1) the ZOH kernel stores [Φ Γ] column-major and sums scaled columns (an axpy")
P("  whose inner loop has no reduction, so the compiler vectorises it); the row-major dot products before")
P("  ran at about half the speed: bearing step at 1 µs 2.45 µs → ~1.2 µs. (2) `Model::STEP_IS_ATOMIC`: both")
P("  FMUs restore themselves when a step fails (tests pin it), so the export layer no longer copies the")
P("  model before each step. (3) `fmi3GetFMUState` into a state taken before copies in place")
P("  (`clone_from` reusing the buffers): the fixed-step master saves every FMU every step so that it can")
P("  halve a discarded step, which had cost ~14 % of the coupled run and now ~2 %. (4) The importer's")
P("  Float64 get/set and the master's input buffer are reused, so a step allocates nothing. (5) The")
P("  fixed-step master saves the FMU states every 64 steps (`--checkpoint-interval`), not every step; a")
P("  discard restores the checkpoint, replays the steps since and halves (bit-identical, tested).")
try:
    inside = probe("probe_bearing_1e-6")[1]
    L = hf("fmpy_bearing_1e-6_0.1"); S = hf("fmpy_bearing_1e-6_0.02")
    fper = (L[1] - S[1]) / 80000 * 1e6
    P(f"- aab against fmpy, whole process: bounded by the FMU itself. At 1 µs, {inside:.3g} µs of every step is spent")
    P(f"  inside the bearing FMU whichever master drives it, so even a master with no cost at all is at most")
    P(f"  {fper:.3g} / {inside:.3g} = {fper/inside:.1f}× faster than fmpy's {fper:.3g} µs per step.")
except Exception as e:
    P(f"- (bound not computed: {e})")
P("- On the trivial FMU, where the state is a few bytes, the overhead ratio to fmpy is the one of the")
P("  masters alone. The single-FMU rows are differences of two whole-process runs on a shared machine:")
P("  sub-microsecond overheads there are within the run-to-run noise (compare the min–max ranges).")
P("- Coupled run: three FMUs per step with the same per-step state save; the master's share is measured")
P("  with start-up included (unzip, dlopen, the rotor's model build and ladders), which over-states it.")
P("- Adaptive master: a new step size costs the FMUs a new discretisation (a matrix exponential, ~0.3 ms")
P("  for the bearing, ~1 ms for a rotor ladder). The bearing now covers a one-off step by 5 µs substeps and")
P("  ladder pieces 5 µs/2^k, and restoring a state no longer drops the discretisations built since (the")
P("  rotor rebuilt a ladder at every step at the smallest step): tol 1e-2 went from 3.55 s to ~1.5 s. It")
P("  needs far fewer steps than a fixed step for the same peak, but each costs ~0.2 ms (up to ~15 ladder")
P("  pieces per axis, the rotor's series micro-steps), so it is still slower than the fixed 1 µs step.")
P("  Quantising the steps to h_max/2^k (so that step sizes repeat) was tried: it stalls at the smallest")
P("  step when a coupled signal is near zero, because the error scale is the signal's own size.")
P("- Changed, issue 15: (1) the interface-Jacobian coupling (docs/coupling.md): each bearing predicts")
P("  its next step (two rows of its exact [Φ Γ]: end displacement and velocity with no contact force,")
P("  and their compliance to a force held over the step), the rotor solves its contact with that")
P("  compliance in series with its own and hands the bearing its mean force over the step. One")
P("  Gauss-Seidel pass per step, no iteration or rollback; the 1 %-accurate step goes from 1 µs to 5 µs,")
P("  and to 10 µs with the rotor's contact substep as long as the step (`rotor.solver.contactStep`,")
P("  default 1 µs, which in contact costs a Newton solve per µs whatever the communication step).")
P("  Left unconnected, the new inputs keep today's results bit for bit. (2) The master reads outputs")
P("  that only are recorded at the output points, not at every step (docs/profile.md: 2.59e9 → 2.44e9")
P("  instructions on the demo's drop, `fmi3GetFloat64` 0.16e9 → 0.058e9). Tried and not kept: the")
P("  mean force alone, without the prediction (the bearing then yields less than the stiff rotor")
P("  expects: +18.6 % at 10 µs against −3.9 %), and the prediction with the end force held (the")
P("  bearing gets the impulse half a step early: −18.8 % at 10 µs); the two only work together.")
P("- Real time, first round: at 10 µs with the interface-Jacobian coupling and a 10 µs contact substep,")
P("  callgrind counted 0.94e9 instructions for the 0.05 s drop, the bearings' dense [Φ Γ] substeps 55 %.")
P("  Second round (callgrind, `aab simulate` of the same drop, PID case, whole process; repeatable")
P("  whatever the host's load): the baseline's FMUs 956e6 instructions (start-up 128e6, the stepping")
P("  165e3 per step), today's with the bearings' dense update 740e6 (start-up 69e6, 134e3 per step),")
P("  today's as they are 444e6 (start-up 104e6, 68e3 per step): 2.4× less work per step. What is left")
P("  per step: the bearings' modal substeps and mode checks, the rotor's kernel and contact solve,")
P("  the Set of the rotor's 26 inputs, the master (perf table above). What is left at start-up: each")
P("  bearing mode's modal basis on first use (~2.2 ms per mode and instance: 51e6 of the 104e6; one")
P("  instance cannot reuse another's without state shared across instances), the rotor's model and")
P("  ladders, reading the descriptions. The wall times of this host vary by up to 2× from run to")
P("  run (the ranges above), so the real-time factors straddle 1 for the stepping and stay below it")
P("  for a whole 0.05 s process, where the start-up is a third of the wall time.")
P("- Changed, issue 15, second round: (1) the export layer finds a variable by the slot its value")
P("  reference has in the (dense) table before any search, and looks in the table before time and")
P("  the Model Exchange ranges: Get/Set were ~15 % of the 10 µs drop (perf), ~5 % after. (2) Loading")
P("  an FMU reads only the ELF tables it needs to tell whether the binary wants the host's libpython")
P("  (the whole 1 MB library before: a tenth of the start-up). (3) Our FMUs store their library")
P("  uncompressed, so no importer inflates ~1 MB per load (user time of the drop's start-up 25 → 14 ms;")
P("  archives 0.39/0.45 → 0.88/1.01 MB). (4) The rotor's substep update (docs/rotor.md, 'The substep")
P("  update'): one register-blocked [Φ Γ0 Γ1] kernel, the controller's states skipped with the AMBs")
P("  off, loads by their few amplitudes through precomputed Γ·shape columns: 3.9 → 2.1 µs per 10 µs")
P("  step in the coupled drop (instructions per step 44.9k → 26.1k), the drop's peak within 2.2e-13.")
P("  (5) The bearing's modal update (docs/physics.md): see the routes table for what it buys.")
P("- Changed, issue 15, third round (callgrind of the same drop, PID case, 10 µs, 0.05 s, whole")
P("  process: 439e6 → 235e6 instructions, the start-up 100e6 → 38e6, each step 67.9e3 → 39.4e3;")
P("  the routes' instruction table above has this run's own count). Start-up: (1) the bearing's")
P("  modal basis from its own real Schur form and a Bavely–Stewart block diagonalisation")
P("  (`crates/bearing/src/real_schur.rs`, docs/physics.md §7) instead of nalgebra's Schur and block")
P("  inverse iteration: 25.6e6 → 6.1e6 instructions per mode and instance, same blocks, cond(V)")
P("  27–638; (2) the rotor builds its model once per instance (`RotorAmb::with_params` for the")
P("  parameters the model does not read) and its ladders by a scaled Taylor series instead of the")
P("  Padé of the 88×88 augmented matrix, which is also exact where the Padé was 1e-10 off")
P("  (docs/rotor.md): the rotor's start-up 28.8e6 → 9.8e6; (3) the master keeps unpacked archives")
P("  between runs (`src/fmu/unpack_cache.rs`, found by their central directory) and reads the")
P("  descriptions with attributes borrowed from the document: 15.3e6 → 10.2e6. Per step: (4) the")
P("  bearing's hot path (fixed-size block kernels, one readout pass, a switching margin that decides")
P("  as the exact rows do, the prediction rows through the modal step): its two instances 42.3e3 →")
P("  23.3e3 per step, bit-identical but for the prediction rows' round-off (≤ 2e-11 of the peak);")
P("  (5) the export layer plans a Set that repeats the last call's references and the Gets of the")
P("  arrays it has read (`set_plan.rs`, `get_plan.rs`): Sets 4.0e3 → 0.7e3, Gets 1.5e3 → 0.5e3 per")
P("  step; the master holds Float64 slots as plain numbers ordered as its Gets: its own code")
P("  ~3.6e3 → ~1.5e3 per step.")
P("  The drop's peak moves by 4.9e-8 (the exact rotor ladders), the bearing's response by ≤ 2e-11.")
P("  Left: the rotor's dense [Φ Γ] product (~5.9e3 per step; its modal form does not pay,")
P("  docs/rotor.md), the bearing's block updates at ~1.6× their SSE2 arithmetic (AVX would need")
P("  run-time dispatch through `unsafe`, which the project keeps to the FFI layers), the readout.")
P("")
P("## Targets of issue 9")
P("")
P("| target | met | figures |")
P("| --- | --- | --- |")
for name, ok, fig in targets:
    verdict = "not resolved in this run (host noise)" if ok is None else ("met" if ok else "**not met**")
    P(f"| {name} | {verdict} | {fig} |")
P("")
open(OUT, "w").write("\n".join(out) + "\n")
print(f"wrote {OUT}")
EOF

# --- Model Exchange in fmpy's CVode (issue 25): its own section, appended to the report -------
if [ -z "${BENCH_REPORT_ONLY:-}" ]; then
    bash scripts/bench-me.sh "$R/me" > "$R/me.md" || echo "bench: bench-me.sh failed" >&2
fi
if [ -s "$R/me.md" ]; then cat "$R/me.md" >> "$ROOT/docs/benchmarks.md"; fi

# --- What a user gets by default (issue 24): the demo, its drop.ssp, the long drop, a sweep ------
if [ -z "${BENCH_REPORT_ONLY:-}" ]; then
    "$PY" scripts/bench_defaults.py --aab "$AAB" --fmu-dir "$ROOT/target/fmu" --runs $((QUICK == 1 ? 1 : 3)) \
        --work "$W/defaults" > "$R/defaults.md" || echo "bench: bench_defaults.py failed" >&2
fi
if [ -s "$R/defaults.md" ]; then { echo; cat "$R/defaults.md"; } >> "$ROOT/docs/benchmarks.md"; fi
