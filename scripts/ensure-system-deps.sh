#!/usr/bin/env bash
# System packages the build needs on a fresh Debian machine: libclang for fmi-sys's bindgen
# (the FMI 3.0 headers), binutils for strip. Installs only what is missing.
set -euo pipefail
missing=()
# libclang itself, not libclang-cpp (which some images carry alone and bindgen cannot use).
ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* >/dev/null 2>&1 \
    || missing+=(libclang-dev)
command -v strip >/dev/null 2>&1 || missing+=(binutils)
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO=sudo
    $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null 2>&1 \
        || { $SUDO apt-get update >/dev/null && $SUDO apt-get install -y --no-install-recommends "${missing[@]}" >/dev/null; }
fi
