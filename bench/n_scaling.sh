#!/usr/bin/env bash
# bench/n_scaling.sh -- time-to-solution of a deposition against N, with
# sleeping (sleep=1, doc chapter 7) and with exact stepping (sleep=0), the
# Table S2 parameters otherwise, seed 1, one thread each:
#
#   tall  beds in the same box, L = 20 r_p: N = 1000, 4000, 16000, the
#         release interval Table S2's 3.2 us, the release height
#         H = 80 um N / 1000 (Table S2's 4 L per thousand spheres: a bed of
#         16000 cannot fit below 80 um, and adem-deposit refuses it).
#         Exact stepping steps every sphere of a bed that grows with N for
#         a time that grows with N: about N^2.  The spheres in flight fall
#         from a height that grows with N too.
#   wide  beds of the same height: L = 20, 40, 80 r_p with N = 1000, 4000,
#         16000, H = 80 um, the release interval 3.2 us / (N / 1000) (the
#         same spheres per unit area and time).  About N in both modes.
# N = 1000 (L = 20 r_p, H = 80 um, 3.2 us) is the same run in both.
#
# Exact stepping runs only up to EXACT_TALL (default 4000) and EXACT_WIDE
# (default 16000) spheres: a tall bed of 16000 takes hours.  Prints per
# geometry and mode the processor time, the time per deposited sphere and
# the spheres moved per step, with the growth exponent fitted to
# log(time) against log(N) by least squares; writes $OUT/n_scaling.csv.
# Processor times are those of one process on a shared machine: compare
# the two modes' exponents and ratios, not the absolute seconds, with
# another machine's.
#
#   JOBS=2 bench/n_scaling.sh
#   NS="1000 4000" GEOMETRIES=tall bench/n_scaling.sh   # a part
#   EXTRA="time_limit=2e-6" OUT=/tmp/ns bench/n_scaling.sh  # a smoke test
#   CSV_ONLY=1 NS="1000 4000" bench/n_scaling.sh   # the table of the runs
#                                    # finished so far, running nothing
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/n_scaling}
NS=${NS:-1000 4000 16000}
GEOMETRIES=${GEOMETRIES:-tall wide}
EXACT_TALL=${EXACT_TALL:-4000}
EXACT_WIDE=${EXACT_WIDE:-16000}
EXTRA=${EXTRA:-}   # more key=value for every run
mkdir -p "$OUT"

specs=()
for N in $NS; do
  k=$(( N / 1000 ))
  for mode in sleep exact; do
    s=$([ $mode = sleep ] && echo 1 || echo 0)
    if [ "$N" = 1000 ]; then
      specs+=("base_N1000_${mode}:N=1000 H=80e-6 release_interval=3.2e-6 sleep=$s seed=1 $EXTRA")
      continue
    fi
    for g in $GEOMETRIES; do
      if [ $mode = exact ]; then
        limit=$([ $g = tall ] && echo "$EXACT_TALL" || echo "$EXACT_WIDE")
        [ "$N" -le "$limit" ] || continue
      fi
      case $g in
        tall) specs+=("tall_N${N}_${mode}:N=$N H=$(( 80 * k ))e-6 release_interval=3.2e-6 sleep=$s seed=1 $EXTRA") ;;
        wide)
          # L = 20 r_p sqrt(N / 1000): N = 4000 -> 40 r_p, 16000 -> 80 r_p
          L=$(awk -v k="$k" 'BEGIN { printf "%.17g", 20e-6 * sqrt(k) }')
          iv=$(awk -v k="$k" 'BEGIN { printf "%.17g", 3.2e-6 / k }')
          specs+=("wide_N${N}_${mode}:N=$N L=$L H=80e-6 release_interval=$iv sleep=$s seed=1 $EXTRA") ;;
        *) echo "GEOMETRIES: '$g' is not tall or wide" >&2; exit 2 ;;
      esac
    done
  done
done
if [ -z "${CSV_ONLY:-}" ]; then
  echo "running ${#specs[@]} depositions, $JOBS at a time, into $OUT" >&2
  run_all "${specs[@]}"
fi

csv="$OUT/n_scaling.csv"
{
  echo "geometry,N,L_over_r_p,mode,packing,phi,Z,steps,moved_per_step,cpu_s,wall_s,cpu_s_per_sphere,adem_commit,resumed"
  for spec in "${specs[@]}"; do
    name=${spec%%:*}; f="$OUT/$name.json"
    [ -s "$f" ] && [ -s "$OUT/$name.time" ] || continue
    g=${name%%_*}; rest=${name#*_N}; N=${rest%%_*}; mode=${rest#*_}
    packing=$(sed -n 's/^ *"packing": *\([a-z]*\),*$/\1/p' "$f")
    commit=$(cat "$OUT/$name.commit" 2>/dev/null || echo unknown)
    # resumed > 0: cpu_s, wall_s and moved_per_step are of the last process only
    resumed=$( [ -f "$OUT/$name.resumed" ] && grep -c . "$OUT/$name.resumed" || echo 0)
    read -r _ wall user sys < "$OUT/$name.time"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    Lr=$(awk -v n="$N" 'BEGIN { printf "%g", 20 * sqrt(n / 1000) }')
    for geo in tall wide; do
      [ "$g" = base ] || [ "$g" = "$geo" ] || continue
      [ "$g" = base ] && ! [[ " $GEOMETRIES " == *" $geo "* ]] && continue
      L=$([ "$geo" = tall ] && echo 20 || echo "$Lr")
      printf '%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$geo" "$N" "$L" "$mode" "$packing" \
        "$(json_value "$f" phi)" "$(json_value "$f" Z)" "$(json_value "$f" steps)" \
        "$(json_value "$f" moved_per_step)" "$cpu" "$wall" \
        "$(awk -v c="$cpu" -v n="$N" 'BEGIN { printf "%.4g", c / n }')" "$commit" "$resumed"
    done
  done
} > "$csv"

echo "# time-to-solution against N (seed 1, one thread; processor time of one process)"
echo "# command: NS=\"$NS\" GEOMETRIES=\"$GEOMETRIES\" bench/n_scaling.sh   (adem $("$DEPOSIT" -V | awk '{print $3}'), $(uname -n), $(date -u +%F))"
column -s, -t < "$csv"
echo
echo "# growth exponent b of cpu_s ~ N^b (least squares on log-log), per geometry and mode,"
echo "# over the runs that were not resumed (resumed = 0: their cpu_s is the whole run's)"
awk -F, 'NR > 1 && $14 == 0 { k = $1 " " $4; n[k]++; x = log($2); y = log($10);
                  sx[k] += x; sy[k] += y; sxx[k] += x * x; sxy[k] += x * y; lo[k] = lo[k] ? lo[k] : $2; hi[k] = $2 }
  END { for (k in n) if (n[k] > 1) {
          b = (n[k] * sxy[k] - sx[k] * sy[k]) / (n[k] * sxx[k] - sx[k] * sx[k]);
          printf "%-12s exponent %.2f over N = %s .. %s (%d sizes)\n", k, b, lo[k], hi[k], n[k] } }' "$csv" | sort
