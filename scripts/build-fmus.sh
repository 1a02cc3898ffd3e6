#!/usr/bin/env bash
# Builds every FMU in release mode and packs it into target/fmu/<modelIdentifier>.fmu
# (modelDescription.xml, binaries/x86_64-linux/<modelIdentifier>.so stripped,
# documentation/index.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
TARGET=${CARGO_TARGET_DIR:-target}
cargo build --release --quiet -p active-auxiliary-bearing-fmu -p rotor-amb-fmu -p fmu-package
STRIPPED="$TARGET/fmu/stripped"
mkdir -p "$STRIPPED"
for lib in "$TARGET"/release/libactive_auxiliary_bearing.so "$TARGET"/release/librotor_amb.so; do
    [ -f "$lib" ] || continue
    strip --strip-unneeded -o "$STRIPPED/$(basename "$lib")" "$lib"
done
"$TARGET/release/fmu-package" --lib-dir "$STRIPPED" --out "target/fmu"
