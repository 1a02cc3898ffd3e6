#!/usr/bin/env bash
# Merges the libraries built on other platforms into one archive per FMU and FMI version:
#   bash scripts/merge-fmus.sh LIBS OUT
# LIBS/<platform>/ holds one platform's stripped libraries as scripts/build-fmus.sh leaves them
# in target/fmu-stripped/ (lib<name>.so, lib<name>.dylib, <name>.dll), the folder named by its
# FMI 3.0 tuple; LIBS/darwin64/ may hold universal macOS libraries for the FMI 2.0 twins. This
# machine's own library (from build-fmus.sh, run first) goes in as usual; the others through
# `--add-binary`, which checks each (format, architecture, every promised FMI function).
# Writes OUT/<modelIdentifier>.fmu (FMI 3.0) and OUT/fmi2/<modelIdentifier>.fmu (FMI 2.0).
# The release pipeline (.github/workflows/ci.yml) runs it on Linux.
set -euo pipefail
cd "$(dirname "$0")/.."
LIBS=${1:?usage: merge-fmus.sh LIBS OUT}
OUT=${2:?usage: merge-fmus.sh LIBS OUT}
TARGET=${CARGO_TARGET_DIR:-target}
mkdir -p "$OUT/fmi2"
# FMI 2.0's folder for an FMI 3.0 tuple, where it has one (§2.5; none for arm64 macOS, whose
# twin goes into darwin64 as a universal library).
fmi2_folder() {
    case "$1" in
        x86_64-windows) echo win64 ;;
        x86-windows) echo win32 ;;
        x86_64-darwin) [ -d "$LIBS/darwin64" ] || echo darwin64 ;;
        darwin64) echo darwin64 ;;
    esac
}
for fmu in active-auxiliary-bearing:active_auxiliary_bearing:ActiveAuxiliaryBearing rotor-amb:rotor_amb:RotorAMB; do
    IFS=: read -r crate lib id <<< "$fmu"
    fmi3=() fmi2=()
    for dir in "$LIBS"/*/; do
        platform=$(basename "$dir")
        # This machine's platform: its library is the one just built here.
        [ "$platform" = x86_64-linux ] && continue
        file=""
        for f in "lib$lib.so" "lib$lib.dylib" "$lib.dll"; do
            [ -f "$dir/$f" ] && file="$dir/$f"
        done
        [ -n "$file" ] || { echo "merge-fmus.sh: no library of $lib in $dir" >&2; exit 1; }
        [ "$platform" = darwin64 ] || fmi3+=(--add-binary "$platform=$file")
        twin=$(fmi2_folder "$platform")
        [ -z "$twin" ] || fmi2+=(--add-binary "$twin=$file")
    done
    "$TARGET/release/$crate-pack" --pack "$TARGET/fmu-stripped/lib$lib.so" "$OUT/$id.fmu" "${fmi3[@]}"
    "$TARGET/release/$crate-pack" --pack-fmi2 "$TARGET/fmu-stripped/lib$lib.so" "$OUT/fmi2/$id.fmu" "${fmi2[@]}"
done
ls "$OUT"/*.fmu "$OUT"/fmi2/*.fmu
