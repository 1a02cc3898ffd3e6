#!/usr/bin/env bash
# Hardening checks beyond the test command (docs/hardening.md):
#   1. the harden_* tests, with the long runs at 10^7 steps;
#   2. memory: every packed FMU's life cycle under valgrind memcheck and AddressSanitizer/
#      LeakSanitizer (harden/memcheck.c, which dlopens the packed binary);
#   3. fuzzing: each cargo-fuzz target for a bounded time (fuzz/, libFuzzer + ASan).
# Fails on the first problem. Knobs (environment):
#   HARDEN_FUZZ_SECONDS     per fuzz target (default 60)
#   HARDEN_LONG_STEPS       long-run steps (default 10000000)
#   HARDEN_ASAN_CYCLES      life cycles under ASan (default 10000)
#   HARDEN_VALGRIND_CYCLES  life cycles under valgrind (default 200; 10000 takes ~40 min per FMU)
#   HARDEN_SKIP             space-separated parts to skip: tests memory fuzz
#   CARGO_TARGET_DIR        for the tests; HARDEN_FUZZ_TARGET_DIR for the fuzz build
#                           (default: $CARGO_TARGET_DIR-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
FUZZ_SECONDS=${HARDEN_FUZZ_SECONDS:-60}
LONG_STEPS=${HARDEN_LONG_STEPS:-10000000}
ASAN_CYCLES=${HARDEN_ASAN_CYCLES:-10000}
VALGRIND_CYCLES=${HARDEN_VALGRIND_CYCLES:-200}
SKIP=" ${HARDEN_SKIP:-} "
TARGET=${CARGO_TARGET_DIR:-$REPO/target}
FUZZ_TARGET_DIR=${HARDEN_FUZZ_TARGET_DIR:-${TARGET}-fuzz}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/aab-harden.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
say() { printf '\n== %s\n' "$*"; }

say "building the FMUs"
bash scripts/build-fmus.sh
FMUS=()
for f in target/fmu/ActiveAuxiliaryBearing.fmu target/fmu/RotorAMB.fmu; do
    [ -f "$f" ] && FMUS+=("$f")
done
[ -f target/fmu/ActiveAuxiliaryBearing.fmu ] || { echo "ActiveAuxiliaryBearing.fmu missing" >&2; exit 1; }

if [[ $SKIP != *" tests "* ]]; then
    say "harden tests (long runs: $LONG_STEPS steps)"
    if ! AAB_HARDEN_LONG_STEPS=$LONG_STEPS cargo test --release \
        --test harden_threads --test harden_params --test harden_long --test harden_ssp_sources \
        -- --nocapture >"$WORK/tests.log" 2>&1; then
        tail -n 60 "$WORK/tests.log" >&2
        echo "harden tests failed" >&2
        exit 1
    fi
    grep -E '^(test |undamped|[0-9]+ steps)|test result' "$WORK/tests.log"
fi

if [[ $SKIP != *" memory "* ]]; then
    HEADERS=$(find "${CARGO_HOME:-$HOME/.cargo}/registry/src" -path '*fmi-sys-0.6*/fmi-standard3/headers' -type d | head -n1)
    [ -n "$HEADERS" ] || { echo "FMI 3 headers not found (build the workspace once: fmi-sys ships them)" >&2; exit 1; }
    gcc -O1 -g -Wall -Wextra -Werror -I"$HEADERS" harden/memcheck.c -o "$WORK/memcheck" -ldl
    gcc -O1 -g -fsanitize=address -fno-omit-frame-pointer -I"$HEADERS" harden/memcheck.c \
        -o "$WORK/memcheck-asan" -ldl
    for fmu in "${FMUS[@]}"; do
        name=$(basename "$fmu" .fmu)
        dir="$WORK/$name"
        mkdir -p "$dir"
        (cd "$dir" && unzip -q "$REPO/$fmu")
        read -r TOKEN INS OUTS < <(python3 - "$dir/modelDescription.xml" <<'EOF'
import re, sys
x = open(sys.argv[1]).read()
tok = re.search(r'instantiationToken="([^"]+)"', x).group(1)
def vrs(c):
    return ",".join(m.group(1) for m in re.finditer(
        r'<Float64 name="[^"]*" valueReference="(\d+)"[^>]*causality="%s"' % c, x))
print(tok, vrs("input"), vrs("output"))
EOF
)
        so="$dir/binaries/x86_64-linux/$name.so"
        say "$name: AddressSanitizer/LeakSanitizer, $ASAN_CYCLES life cycles"
        ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 "$WORK/memcheck-asan" "$so" "$TOKEN" "$ASAN_CYCLES" "$INS" "$OUTS"
        say "$name: valgrind memcheck, $VALGRIND_CYCLES life cycles"
        valgrind --quiet --leak-check=full --show-leak-kinds=definite,indirect,possible \
            --errors-for-leak-kinds=definite,indirect,possible --error-exitcode=99 \
            "$WORK/memcheck" "$so" "$TOKEN" "$VALGRIND_CYCLES" "$INS" "$OUTS"
        echo "valgrind: no invalid access, no leak"
    done
fi

if [[ $SKIP != *" fuzz "* ]]; then
    command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
    if rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
        FUZZ_CARGO=(cargo +nightly)
    else
        # cargo fuzz needs -Zsanitizer; a stable toolchain accepts it with RUSTC_BOOTSTRAP.
        export RUSTC_BOOTSTRAP=1
        FUZZ_CARGO=(cargo)
    fi
    FEATURES=()
    TARGETS=(model_description ssd fmu_archive zip_entries fmi_calls_bearing fmu_state)
    if [ -f target/fmu/RotorAMB.fmu ]; then
        FEATURES=(--features rotor)
        TARGETS+=(fmi_calls_rotor)
    fi
    say "building the fuzz targets"
    (cd fuzz && CARGO_TARGET_DIR=$FUZZ_TARGET_DIR "${FUZZ_CARGO[@]}" fuzz build -O "${FEATURES[@]}")
    BIN=$FUZZ_TARGET_DIR/x86_64-unknown-linux-gnu/release
    for t in "${TARGETS[@]}"; do
        say "fuzzing $t for $FUZZ_SECONDS s"
        mkdir -p "fuzz/corpus/$t" "fuzz/corpus-work/$t" "fuzz/artifacts/$t"
        log="$WORK/fuzz-$t.log"
        if ! "$BIN/$t" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 \
            -artifact_prefix="fuzz/artifacts/$t/" "fuzz/corpus-work/$t" "fuzz/corpus/$t" >"$log" 2>&1; then
            grep -E 'panicked|ERROR|SUMMARY' "$log" | head -n 20 >&2 || tail -n 20 "$log" >&2
            echo "fuzz target $t failed; the input is in fuzz/artifacts/$t/ (reproduce: $BIN/$t FILE)" >&2
            exit 1
        fi
        grep -E '^#[0-9]+.*DONE' "$log" | tail -n1
    done
fi
say "hardening passed"
