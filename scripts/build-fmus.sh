#!/usr/bin/env bash
# Builds every FMU in release mode and packs it into target/fmu/<modelIdentifier>.fmu
# (modelDescription.xml, binaries/x86_64-linux/<modelIdentifier>.so stripped,
# documentation/index.html). Each FMU crate has its own packing binary (`src/bin/pack.rs`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
TARGET=${CARGO_TARGET_DIR:-target}
cargo build --release --quiet -p active-auxiliary-bearing-fmu -p rotor-amb-fmu
STRIPPED="$TARGET/fmu-stripped"
mkdir -p "$STRIPPED" target/fmu
for pair in active_auxiliary_bearing:active-auxiliary-bearing-pack rotor_amb:rotor-amb-pack; do
    lib=${pair%%:*}
    pack=${pair##*:}
    strip --strip-unneeded -o "$STRIPPED/lib$lib.so" "$TARGET/release/lib$lib.so"
done
"$TARGET/release/active-auxiliary-bearing-pack" --pack "$STRIPPED/libactive_auxiliary_bearing.so" target/fmu/ActiveAuxiliaryBearing.fmu
"$TARGET/release/rotor-amb-pack" --pack "$STRIPPED/librotor_amb.so" target/fmu/RotorAMB.fmu
ls target/fmu/*.fmu
