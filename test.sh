#!/usr/bin/env bash
# test.sh -- set up (install packages, configure, build) and run adem's
# unit tests (seconds).  Arguments go to `meson test` instead of the
# default selection, e.g.
#
#   ./test.sh                 # the unit tests (suite 'unit')
#   ./test.sh --suite slow    # the acceptance tests on full depositions (~20 min)
#   ./test.sh jkr             # one suite
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
if [ $# -eq 0 ]; then
  set -- --suite unit
fi
meson test -C "$ADEM_BUILD_DIR" -v --print-errorlogs "$@"
