#!/usr/bin/env bash
# bench/steps_ab.sh -- the cost of a time step (bench/steps.sh's settled
# Table S2 packing tiled K x K, K = 1, 3, 10: N = 1e3, 9e3, 1e5) in two
# builds of adem, run alternately (A, B, A, B, ...) so that both see the
# same machine; 1 and 2 threads, REPS rounds.  Prints a table and writes
# $OUT/ab.csv, one row per run, with each build's commit.
#
#   bench/steps_ab.sh BUILD_A BUILD_B [PACKING.h5]
#   REPS=3 OUT=bench/results/steps_fused bench/steps_ab.sh /tmp/old/build build
#
# The packing (default: made with BUILD_B's adem-deposit, sleep=1, into
# $OUT/packing.h5) must be the same for both.  Timing only: nothing here is
# a test.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BUILD_A BUILD_B [PACKING.h5]" >&2; exit 2; }
arg_a=$1 arg_b=$2 arg_p=${3:-}
A=$(readlink -f "$1") B=$(readlink -f "$2")
OUT=${OUT:-bench/results/steps_ab}
REPS=${REPS:-2}
for b in "$A" "$B"; do
  [ -x "$b/bench/bench_steps" ] || { echo "$0: no $b/bench/bench_steps (build it: ninja -C $b bench/bench_steps)" >&2; exit 2; }
done
mkdir -p "$OUT"
packing=${3:-$OUT/packing.h5}
[ -s "$packing" ] || "$B/tools/adem-deposit" -q sleep=1 -o "$packing" > /dev/null
commit() { "$1/tools/adem-deposit" --version | awk '{print $NF}' | tr -d '()'; }
ca=$(commit "$A") cb=$(commit "$B")
csv=$OUT/ab.csv
echo "build,commit,N,threads,steps,wall_s,particle_steps_per_s,ns_per_particle_step" > "$csv"
echo "# bench/steps_ab.sh: A = $A ($ca), B = $B ($cb); $REPS rounds on $packing, $(date -u +%F)"
for K in 1 3 10; do
  steps=$([ "$K" = 10 ] && echo 300 || echo 2000)
  for threads in 1 2; do
    for rep in $(seq 1 "$REPS"); do
      for side in A B; do
        build=$([ $side = A ] && echo "$A" || echo "$B")
        c=$([ $side = A ] && echo "$ca" || echo "$cb")
        line=$("$build/bench/bench_steps" "$packing" "$K" "$steps" "$threads" tiles)
        set -- $line
        echo "$side,$c,$1,$2,$3,$4,$5,$6" >> "$csv"
      done
    done
  done
done
# mean ns per particle-step per build, N and threads, and the ratio A/B
awk -F, 'NR > 1 { k = $3 " " $4; s[$1 " " k] += $8; n[$1 " " k]++; keys[k] = 1 }
  END {
    printf "%8s %3s %10s %10s %7s\n", "N", "thr", "A ns/p-st", "B ns/p-st", "A/B"
    for (k in keys) {
      a = s["A " k] / n["A " k]; b = s["B " k] / n["B " k]
      split(k, f, " ")
      printf "%8d %3d %10.1f %10.1f %7.2f\n", f[1], f[2], a, b, a / b
    }
  }' "$csv" | sort -k1,1n -k2,2n
echo "# command: REPS=$REPS OUT=$OUT bench/steps_ab.sh $arg_a $arg_b${arg_p:+ $arg_p}"
