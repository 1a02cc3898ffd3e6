#!/usr/bin/env bash
# System packages the build and its tests need on a fresh Debian machine: libclang for fmi-sys's
# bindgen (the FMI 3.0 headers), binutils for strip, and MinGW-w64 for the Windows DLLs that
# tests/fmu_platforms.rs compiles to test `pack --add-binary` with real foreign binaries.
# Installs only what is missing. Elsewhere (the pipeline's Windows and macOS runners, which
# have no apt-get) the runner image provides the toolchain and this script does nothing.
set -euo pipefail
command -v apt-get >/dev/null 2>&1 || exit 0
missing=()
# libclang itself, not libclang-cpp (which some images carry alone and bindgen cannot use).
ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* >/dev/null 2>&1 \
    || missing+=(libclang-dev)
command -v strip >/dev/null 2>&1 || missing+=(binutils)
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || missing+=(gcc-mingw-w64-x86-64)
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO=sudo
    # The package lists first: a fresh image's lists may be stale or absent.
    $SUDO apt-get update >/dev/null
    $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null
fi
