#!/usr/bin/env bash
# bench/steps.sh -- cost of a time step against N on a settled adhesive
# packing: the Table S2 packing (N = 1000, L = 20 r_p) tiled K x K in the
# periodic plane, K = 1, 3, 10 (N = 1e3, 9e3, 1e5), timed over STEPS steps
# after 2000 settling steps, with 1 and 2 OpenMP threads.  The per-step
# cost per particle should be flat in N (the neighbour search is O(N)).
#
#   bench/steps.sh [RESULT.h5]     (default: bench/results/table_s2/L20_s1.h5,
#                                   made by bench/table_s2.sh or here)
#   ORDER=morton bench/steps.sh    # the spheres stored along a Morton curve
#                                    (bench_steps.c) instead of tile by tile
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/steps}
STEPS=${STEPS:-2000}
ORDER=${ORDER:-tiles}
mkdir -p "$OUT"
packing=${1:-bench/results/table_s2/L20_s1.h5}
if [ ! -s "$packing" ]; then
  packing="$OUT/packing.h5"
  [ -s "$packing" ] || "$DEPOSIT" -q -o "$packing" > /dev/null
fi
echo "# bench/steps.sh on $packing, $STEPS timed steps, order $ORDER; adem $("$DEPOSIT" --version | awk '{print $3}')"
echo "#        N thr   steps    wall_s particle-st/s   ns/p-st Z_ends  RSS_kB   B/part pairs/part"
for K in 1 3 10; do
  for threads in 1 2; do
    "$ADEM_BUILD_DIR/bench/bench_steps" "$packing" "$K" "$STEPS" "$threads" "$ORDER"
  done
done
