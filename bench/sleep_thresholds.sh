#!/usr/bin/env bash
# bench/sleep_thresholds.sh -- what sleeping's speed threshold buys and
# costs (doc chapter 7, "Sleeping"): the Table S2 case (w = 30 mJ/m^2,
# U0 = 0.5 m/s, N = 1000) with sleep=1 at sleep_speed = 0.05 (the
# default), 0.02 and 0.01, SEEDS seeds each (default 5).  The cost is
# counted without a clock: moved_per_step, the spheres moved per step on
# average (adem_world_particle_steps()).  Compare phi and Z with exact
# stepping (bench/sleep_equivalence_w30.sweep, group exact).  Writes
# $OUT/sleep_thresholds.csv, one row per run, and prints the means.
#
#   SEEDS=5 JOBS=2 bench/sleep_thresholds.sh
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/sleep_thresholds}
SEEDS=${SEEDS:-5}
SPEEDS=${SPEEDS:-0.05 0.02 0.01}
mkdir -p "$OUT"
specs=()
for v in $SPEEDS; do
  for seed in $(seq 1 "$SEEDS"); do
    specs+=("v${v}_s${seed}:sleep=1 sleep_speed=${v} seed=${seed}")
  done
done
echo "running ${#specs[@]} depositions, $JOBS at a time, into $OUT" >&2
run_all "${specs[@]}"
csv="$OUT/sleep_thresholds.csv"
{
  echo "sleep_speed,seed,packing,phi,Z,steps,moved_per_step,wall_s,adem_commit"
  for spec in "${specs[@]}"; do
    name=${spec%%:*}; f="$OUT/$name.json"
    [ -s "$f" ] || continue
    v=${name%_s*}; v=${v#v}; seed=${name##*_s}
    packing=$(sed -n 's/^ *"packing": *\([a-z]*\),*$/\1/p' "$f")
    commit=$(sed -n 's/^ *"adem_commit": *"\([^"]*\)",*$/\1/p' "$f")
    printf '%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$v" "$seed" "$packing" "$(json_value "$f" phi)" \
      "$(json_value "$f" Z)" "$(json_value "$f" steps)" "$(json_value "$f" moved_per_step)" \
      "$(json_value "$f" wall_time)" "$commit"
  done
} > "$csv"
echo "# sleeping's speed threshold at U0 = 0.5 m/s, w = 30 mJ/m^2, N = 1000"
echo "# command: SEEDS=$SEEDS bench/sleep_thresholds.sh   (adem $("$DEPOSIT" -V | awk '{print $3, $5}'), $(date -u +%F))"
awk -F, 'NR > 1 { n[$1]++; p[$1] += $4; pp[$1] += $4 * $4; z[$1] += $5; zz[$1] += $5 * $5; m[$1] += $7 }
  END {
    printf "%-12s %5s %18s %18s %16s\n", "sleep_speed", "runs", "phi", "Z", "moved_per_step"
    for (v in n) {
      k = n[v]; mp = p[v] / k; mz = z[v] / k
      sp = k > 1 ? sqrt((pp[v] - k * mp * mp) / (k - 1) / k) : 0
      sz = k > 1 ? sqrt((zz[v] - k * mz * mz) / (k - 1) / k) : 0
      printf "%-12s %5d %10.4f+-%.4f %10.3f+-%.3f %16.1f\n", v, k, mp, sp, mz, sz, m[v] / k
    }
  }' "$csv"
