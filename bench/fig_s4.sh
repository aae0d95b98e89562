#!/usr/bin/env bash
# bench/fig_s4.sh -- the SI's Fig. S4 as adem gives it: one adem-sweep call
# over the grid of bench/fig_s4.sweep (r_p = 1, 5, 10, 50 um x w = 30, 20,
# 10, 5, 0.1 mJ/m^2 x U0 = 0.5 ... 10 m/s x 3 seeds: 360 depositions),
# then
#
#   - the table of phi and Z per condition (mean +- standard error over
#     the runs that came to rest; a condition where some run stopped at
#     its time limit says how many of its runs are packings);
#   - the SI's statements on its figure, each as agrees / disagrees with
#     the measured numbers;
#   - how well the rows collapse onto Ad = w / (2 rho U0^2 r_p): the
#     scatter of phi between conditions of different (r_p, w) whose Ad lie
#     within a factor 10^(1/4) of each other;
#   - with gnuplot, $OUT/fig_s4_U0.png (phi and Z against U0, a panel per
#     r_p, as in the SI) and $OUT/fig_s4_Ad.png (against Ad, log scale);
#     error bars for packings, runs that stopped at their time limit as
#     open grey circles, never averaged in.
#
#   JOBS=2 bench/fig_s4.sh                     # the whole grid, resumable
#   SWEEP=my.sweep OUT=/tmp/t bench/fig_s4.sh  # the same analysis of another grid
#
# Killed, it resumes where it stopped when run again (adem-sweep keeps the
# finished cases and resumes the interrupted ones from their checkpoints).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
SWEEP=${SWEEP:-bench/fig_s4.sweep}
OUT=${OUT:-bench/results/fig_s4}
RHO=2500   # kg/m^3, adem-deposit's default (the grid does not change it)

start=$(date +%s)
"$ADEM_BUILD_DIR/tools/adem-sweep" -j "$JOBS" -o "$OUT" "$SWEEP" || true
elapsed=$(( $(date +%s) - start ))
agg=$OUT/aggregate.csv
sum=$OUT/summary.csv
[ -s "$agg" ] || { echo "fig_s4.sh: no $agg" >&2; exit 1; }

# column NAME FILE: the index of a column of a CSV file's header
column_of() { head -n 1 "$2" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }

# One line per condition: r_p (um) w (mJ/m^2) U0 Ad n_seeds n_packing phi se_phi Z se_Z
table=$OUT/fig_s4.dat
awk -F, -v rho="$RHO" -v cr="$(column_of r_p "$agg")" -v cw="$(column_of w "$agg")" \
    -v cu="$(column_of U0 "$agg")" -v cs="$(column_of n_seeds "$agg")" \
    -v cp="$(column_of n_packing "$agg")" -v cf="$(column_of phi_mean "$agg")" \
    -v cfe="$(column_of phi_stderr "$agg")" -v cz="$(column_of Z_mean "$agg")" \
    -v cze="$(column_of Z_stderr "$agg")" '
  NR == 1 { next }
  { Ad = $cw / (2 * rho * $cu * $cu * $cr)
    printf "%g %g %s %.6g %s %s %s %s %s %s\n", $cr * 1e6, $cw * 1e3, $cu, Ad, $cs, $cp,
           $cf == "" ? "nan" : $cf, $cfe == "" ? "nan" : $cfe,
           $cz == "" ? "nan" : $cz, $cze == "" ? "nan" : $cze }' "$agg" |
  sort -k1,1g -k2,2gr -k3,3g > "$table"

# The runs that are not packings, one line each: r_p (um) w (mJ/m^2) U0 Ad phi Z
unsettled=$OUT/fig_s4_unsettled.dat
awk -F, -v rho="$RHO" -v cr="$(column_of r_p "$sum")" -v cw="$(column_of w "$sum")" \
    -v cu="$(column_of U0 "$sum")" -v cp="$(column_of packing "$sum")" \
    -v cf="$(column_of phi "$sum")" -v cz="$(column_of Z "$sum")" \
    -v cst="$(column_of status "$sum")" '
  NR > 1 && $cst == "done" && $cp == 0 {
    printf "%g %g %s %.6g %s %s\n", $cr * 1e6, $cw * 1e3, $cu, $cw / (2 * rho * $cu * $cu * $cr),
           $cf == "" ? "nan" : $cf, $cz == "" ? "nan" : $cz }' "$sum" > "$unsettled"

echo "# Fig. S4 as adem gives it: $(wc -l < "$sum" | awk '{print $1 - 1}') runs, sweep $SWEEP"
echo "# command: JOBS=$JOBS bench/fig_s4.sh   (adem $("$DEPOSIT" -V | awk '{print $3}'), $(date -u +%F), $elapsed s of wall time in this call)"
echo "# phi, Z: mean +- standard error over the runs that came to rest (n_packing of n_seeds)"
{ echo "r_p_um w_mJ/m^2 U0_m/s Ad n_seeds n_packing phi phi_se Z Z_se"; cat "$table"; } | column -t
echo "# runs that stopped at their time limit (not packings, not in the means): $(wc -l < "$unsettled")"

echo "# the SI's statements on Fig. S4, held against these numbers"
awk '
  $1 ~ /^#/ { next }
  $7 != "nan" { phi[$1, $2, $3] = $7; rows[$1, $2] = 1; rp[$1] = 1; U[$3] = 1 }
  END {
    # 1. phi rises with U0 (from the slowest to the fastest speed measured)
    up = 0; down = 0
    for (r in rows) {
      split(r, k, SUBSEP); lo = ""; hi = ""
      for (u in U) if ((k[1], k[2], u) in phi) {
        if (lo == "" || u + 0 < lo + 0) lo = u; if (hi == "" || u + 0 > hi + 0) hi = u }
      if (lo == "" || lo == hi) continue
      if (phi[k[1], k[2], hi] > phi[k[1], k[2], lo]) up++; else down++
    }
    printf "1. phi rises with U0: %d of %d rows (r_p, w) rise from the slowest to the fastest speed: %s\n",
           up, up + down, (up > 0 && down == 0) ? "agrees" : "disagrees"
    # 2. r_p = 1 um, w = 30 mJ/m^2, U0 = 10 m/s: phi = 0.575
    if (("1", "30", "10") in phi)
      printf "2. r_p = 1 um, w = 30 mJ/m^2, U0 = 10 m/s: phi = %.3f against the SI 0.575 (+-0.02): %s\n",
             phi["1", "30", "10"], ((phi["1", "30", "10"] - 0.575)^2 <= 0.02^2) ? "agrees" : "disagrees"
    # 3. w = 0.1 mJ/m^2: phi hardly changes with U0 (range within 0.03)
    for (r in rp) {
      min = 9; max = -9; n = 0
      for (u in U) if ((r, "0.1", u) in phi) {
        v = phi[r, "0.1", u]; n++; if (v < min) min = v; if (v > max) max = v }
      if (n > 1)
        printf "3. w = 0.1 mJ/m^2, r_p = %s um: phi from %.3f to %.3f over %d speeds (hardly changes: range <= 0.03): %s\n",
               r, min, max, n, (max - min <= 0.03) ? "agrees" : "disagrees"
    }
    # 4. r_p = 50 um: phi nearly flat in U0 and w (range within 0.05)
    min = 9; max = -9; n = 0
    for (key in phi) { split(key, k, SUBSEP); if (k[1] != "50") continue
      v = phi[key]; n++; if (v < min) min = v; if (v > max) max = v }
    if (n > 1)
      printf "4. r_p = 50 um: phi from %.3f to %.3f over %d conditions (nearly flat: range <= 0.05): %s\n",
             min, max, n, (max - min <= 0.05) ? "agrees" : "disagrees"
  }' "$table"

echo "# collapse onto Ad: conditions of different (r_p, w) with Ad within a factor 10^(1/4)"
awk '
  $1 ~ /^#/ || $7 == "nan" { next }
  { n++; Ad[n] = $4; phi[n] = $7; row[n] = $1 " " $2 }
  END {
    pairs = 0; s = 0; worst = 0
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) {
      if (row[i] == row[j]) continue
      r = Ad[i] / Ad[j]; if (r < 1) r = 1 / r
      if (r > 10^0.25) continue
      d = phi[i] - phi[j]; if (d < 0) d = -d
      pairs++; s += d * d; if (d > worst) worst = d
    }
    if (pairs == 0) { print "no two conditions of different rows at comparable Ad"; exit }
    printf "%d pairs: rms difference of phi %.3f, largest %.3f (0 if phi were a function of Ad alone)\n",
           pairs, sqrt(s / pairs), worst
  }' "$table"

if command -v gnuplot > /dev/null; then
  gnuplot <<GP
set terminal pngcairo size 1200,900 font ",10"
set output "$OUT/fig_s4_U0.png"
set multiplot layout 2,2 title "adem: phi against U0 (mean +- s.e. over packings; open grey: runs stopped at their time limit)"
set logscale x; set xlabel "U_0 (m/s)"; set ylabel "{/Symbol f}"; set key bottom right
do for [r in "1 5 10 50"] {
  set title "r_p = ".r." um"
  plot for [w in "30 20 10 5 0.1"] \
       "< awk '\$1 == \"".r."\" && \$2 == \"".w."\"' $table" using 3:7:8 with yerrorlines \
       title "w = ".w." mJ/m^2", \
       "< awk '\$1 == \"".r."\"' $unsettled" using 3:5 with points pt 6 lc rgb "gray60" notitle
}
unset multiplot
set output "$OUT/fig_s4_Ad.png"
set multiplot layout 1,2 title "adem: phi and Z against Ad = w / (2 rho U0^2 r_p)"
set xlabel "Ad"; set key top right
set title "volume fraction"; set ylabel "{/Symbol f}"
plot for [r in "1 5 10 50"] "< awk '\$1 == \"".r."\"' $table" using 4:7:8 \
     with yerrorbars title "r_p = ".r." um", \
     "$unsettled" using 4:5 with points pt 6 lc rgb "gray60" title "not at rest"
set title "coordination number"; set ylabel "Z"
plot for [r in "1 5 10 50"] "< awk '\$1 == \"".r."\"' $table" using 4:9:10 \
     with yerrorbars title "r_p = ".r." um", \
     "$unsettled" using 4:6 with points pt 6 lc rgb "gray60" title "not at rest"
unset multiplot
GP
  echo "# plots: $OUT/fig_s4_U0.png, $OUT/fig_s4_Ad.png"
fi
