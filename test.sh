#!/usr/bin/env bash
# test.sh -- set up (install packages, configure, build) and run adem's
# unit tests.  Extra arguments go to `meson test` (e.g. a suite name).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
meson test -C "$ADEM_BUILD_DIR" -v --print-errorlogs "$@"
