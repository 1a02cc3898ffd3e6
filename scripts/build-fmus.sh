#!/usr/bin/env bash
# Builds every FMU in release mode and packs it twice around the same stripped library:
# target/fmu/<modelIdentifier>.fmu (FMI 3.0, binaries/x86_64-linux/) and
# target/fmu/fmi2/<modelIdentifier>.fmu (FMI 2.0, binaries/linux64/), each with its own
# modelDescription.xml and documentation/index.html. Each FMU crate has its own packing binary
# (`src/bin/pack.rs`), which names the binaries folder from the target it was built for.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
TARGET=${CARGO_TARGET_DIR:-target}
cargo build --release --quiet -p active-auxiliary-bearing-fmu -p rotor-amb-fmu
STRIPPED="$TARGET/fmu-stripped"
mkdir -p "$STRIPPED" target/fmu/fmi2
for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
    IFS=: read -r crate lib id <<< "$fmu"
    strip --strip-unneeded -o "$STRIPPED/lib$lib.so" "$TARGET/release/lib$lib.so"
    "$TARGET/release/$crate-pack" --pack "$STRIPPED/lib$lib.so" "target/fmu/$id.fmu"
    "$TARGET/release/$crate-pack" --pack-fmi2 "$STRIPPED/lib$lib.so" "target/fmu/fmi2/$id.fmu"
done
ls target/fmu/*.fmu target/fmu/fmi2/*.fmu
