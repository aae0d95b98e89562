#!/usr/bin/env bash
# run.sh -- set up (install packages, configure, build) and run adem's main
# job: a deposition with the default, Table S2, parameters (N = 1000,
# r_p = 1 um, U0 = 0.5 m/s, w = 30 mJ/m^2, L = 20 r_p), about 2.5 minutes
# on one core.  The result goes to adem-deposit.h5 (+ .xdmf for ParaView) and
# the summary (phi, Z, P(Z), ...) to the terminal.  Arguments go to
# adem-deposit (try ./run.sh --help).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
exec "$ADEM_BUILD_DIR/tools/adem-deposit" "$@"
