#!/usr/bin/env bash
# Builds every FMU in release mode and packs it twice around the same stripped library:
# target/fmu/<modelIdentifier>.fmu (FMI 3.0, binaries/<platform tuple>/) and
# target/fmu/fmi2/<modelIdentifier>.fmu (FMI 2.0, binaries/<FMI 2.0 platform>/), each with its
# own modelDescription.xml and documentation/index.html. The packers (crate aab-fmu-pack, one
# binary per FMU) name the binaries folder from the target they were built for.
#
# Here (Linux) this is x86_64-linux and linux64. The release pipeline
# (.github/workflows/ci.yml) runs the same script on macOS and on Windows (Git Bash, MSVC),
# where the library is lib<name>.dylib or <name>.dll; on Apple silicon FMI 2.0 has no folder
# for a thin arm64 library, so only the FMI 3.0 archive is packed there (the pipeline's merge
# puts a universal library under darwin64).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-system-deps.sh
TARGET=${CARGO_TARGET_DIR:-target}
case "$(uname -s)" in
    Darwin) prefix=lib ext=dylib ;;
    MINGW* | MSYS* | CYGWIN*) prefix="" ext=dll ;;
    *) prefix=lib ext=so ;;
esac
# The whole workspace (the FMUs, their packers and the master `aab`) in one build: cargo unifies
# the dependencies' features over the packages it builds, so building the FMU crates alone
# compiled nalgebra, serde and everything above them once more for the master and again for
# `cargo test --workspace`; one workspace build serves all three.
cargo build --release --quiet --workspace
STRIPPED="$TARGET/fmu-stripped"
mkdir -p "$STRIPPED" target/fmu/fmi2
for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
    IFS=: read -r crate lib id <<< "$fmu"
    file="$prefix$lib.$ext"
    case "$ext" in
        so) strip --strip-unneeded -o "$STRIPPED/$file" "$TARGET/release/$file" ;;
        # Local symbols only: the FMI functions are the dylib's exports.
        dylib) strip -x -o "$STRIPPED/$file" "$TARGET/release/$file" ;;
        # An MSVC release DLL carries no symbols (they are in the .pdb beside it).
        dll) cp "$TARGET/release/$file" "$STRIPPED/$file" ;;
    esac
    "$TARGET/release/$crate-pack" --pack "$STRIPPED/$file" "target/fmu/$id.fmu"
    if [ "$(uname -s)-$(uname -m)" = Darwin-arm64 ]; then
        echo "FMI 2.0 names no folder for a thin arm64 library: no target/fmu/fmi2/$id.fmu here" >&2
    else
        "$TARGET/release/$crate-pack" --pack-fmi2 "$STRIPPED/$file" "target/fmu/fmi2/$id.fmu"
    fi
done
ls target/fmu/*.fmu target/fmu/fmi2/*.fmu 2>/dev/null || ls target/fmu/*.fmu
