#!/usr/bin/env bash
# bench/fig_s4.sh -- Fig. S4 of the SI as adem gives it: phi and Z against
# U0 (and Ad) for r_p = 1 um, w = 30 mJ/m^2, U0 = 0.5, 1, 2, 4, 6, 10 m/s;
# the nearly non-adhesive row (w = 0.1 mJ/m^2); and the r_p = 50 um row.
# One seed each, N = 1000, L = 20 r_p, every other parameter the default.
# Prints a table and, if gnuplot is installed, plots it to $OUT/fig_s4.png.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/fig_s4}
mkdir -p "$OUT"
speeds="0.5 1 2 4 6 10"
specs=()
for U in $speeds; do
  specs+=("w30_r1_U${U}:U0=${U}")
  specs+=("w0.1_r1_U${U}:U0=${U} w=1e-4")
  specs+=("w30_r50_U${U}:U0=${U} r_p=50e-6")
done
echo "running ${#specs[@]} depositions, $JOBS at a time, into $OUT" >&2
run_all "${specs[@]}"

table="$OUT/fig_s4.dat"
{
  echo "# case U0_m/s Ad phi Z wall_s"
  for row in w30_r1 w0.1_r1 w30_r50; do
    for U in $speeds; do
      f="$OUT/${row}_U${U}.json"
      [ -s "$f" ] || continue
      printf '%s %s %s %s %s %s\n' "$row" "$U" "$(json_value "$f" Ad)" \
        "$(json_value "$f" phi)" "$(json_value "$f" Z)" "$(json_value "$f" wall_time)"
    done
    printf '\n\n'
  done
} > "$table"
echo "# Fig. S4 as adem gives it (N = 1000, one seed each); command: bench/fig_s4.sh"
cat "$table"
if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,420
set output "$OUT/fig_s4.png"
set multiplot layout 1,2
set logscale x; set xlabel "U_0 (m/s)"; set key top left
set ylabel "volume fraction {/Symbol f}"
plot "$table" index 0 using 2:4 with linespoints title "r_p = 1 um, w = 30 mJ/m^2", \
     "" index 1 using 2:4 with linespoints title "r_p = 1 um, w = 0.1 mJ/m^2", \
     "" index 2 using 2:4 with linespoints title "r_p = 50 um, w = 30 mJ/m^2"
set ylabel "coordination number Z"
plot "$table" index 0 using 2:5 with linespoints notitle, "" index 1 using 2:5 with linespoints notitle, \
     "" index 2 using 2:5 with linespoints notitle
GP
  echo "# plot: $OUT/fig_s4.png"
fi
