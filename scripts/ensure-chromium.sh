#!/usr/bin/env bash
# Headless Chromium for the test that renders out/demo/index.html (tests/master_demo.rs), the
# way ensure-system-deps.sh installs system packages: Debian's `chromium`, only when missing.
# Prints the browser's path.
set -euo pipefail
if ! command -v chromium >/dev/null 2>&1; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO=sudo
    $SUDO apt-get install -y --no-install-recommends chromium >/dev/null 2>&1 \
        || { $SUDO apt-get update >/dev/null && $SUDO apt-get install -y --no-install-recommends chromium >/dev/null; }
fi
command -v chromium
