#!/usr/bin/env bash
# run.sh -- set up (install packages, configure, build) and run adem's main
# job with its default parameters.  Extra arguments go to the tool.
#
# Until the deposition tool exists, the main job is adem-table: it builds
# the JKR look-up table, measures its error and prints the curve's key
# points.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
exec "$ADEM_BUILD_DIR/tools/adem-table" "$@"
