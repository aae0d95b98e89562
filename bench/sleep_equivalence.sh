#!/usr/bin/env bash
# bench/sleep_equivalence.sh -- is a deposition with sleeping (sleep=1,
# doc chapter 7) statistically the same as exact stepping (sleep=0)?
#
# Cases: U0 = 0.5, 2 and 10 m/s at w = 30 mJ/m^2, and w = 0.1 mJ/m^2 at
# U0 = 1 m/s; N = 1000, L = 20 r_p, SEEDS seeds (default 10) each, with
# sleep off and on.  For each case it prints the means and standard
# errors of phi and Z and the difference of the means against two
# combined standard errors and against the tolerances 0.005 (phi) and
# 0.05 (Z); and the scale of the discretisation error beside it: exact
# stepping at dt = T/100 against the default T/50 (same seeds).  Writes
# $OUT/sleep_equivalence.csv, one row per run.
#
#   JOBS=2 bench/sleep_equivalence.sh   # 10 seeds: five did not resolve
#                                       # sleeping's Z shift at 0.5 m/s (doc
#                                       # chapter 7)
#   EXTRA="N=60 H=25e-6" SEEDS=2 OUT=/tmp/se bench/sleep_equivalence.sh  # a smoke test
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/sleep_equivalence}
SEEDS=${SEEDS:-10}
EXTRA=${EXTRA:-}   # more key=value for every run (a smaller smoke test)
mkdir -p "$OUT"
cases=("w30_U0.5:U0=0.5" "w30_U2:U0=2" "w30_U10:U0=10" "w0.1_U1:U0=1 w=1e-4")

specs=()
for seed in $(seq 1 "$SEEDS"); do
  for c in "${cases[@]}"; do
    name=${c%%:*} args="${c#*:} $EXTRA"
    specs+=("${name}_exact_s${seed}:${args} seed=${seed} sleep=0")
    specs+=("${name}_sleep_s${seed}:${args} seed=${seed} sleep=1")
  done
done
# dt = T/100: the default dt halved
for seed in $(seq 1 "$SEEDS"); do
  for c in "${cases[@]}"; do
    name=${c%%:*} args="${c#*:} $EXTRA"
    dt=$("$DEPOSIT" $args --print-config | sed -n 's/^dt *= *\([^ ]*\).*/\1/p')
    half=$(awk -v d="$dt" 'BEGIN { printf "%.17g", d / 2 }')
    specs+=("${name}_halfdt_s${seed}:${args} seed=${seed} sleep=0 dt=${half}")
  done
done
echo "running ${#specs[@]} depositions, $JOBS at a time, into $OUT" >&2
run_all "${specs[@]}"

csv="$OUT/sleep_equivalence.csv"
{
  echo "case,mode,seed,packing,phi,Z,wall_s"
  for spec in "${specs[@]}"; do
    name=${spec%%:*}; f="$OUT/$name.json"
    [ -s "$f" ] || continue
    seed=${name##*_s}; base=${name%_s*}; mode=${base##*_}; case=${base%_*}
    packing=$(sed -n 's/^ *"packing": *\([a-z]*\),*$/\1/p' "$f")
    printf '%s,%s,%s,%s,%s,%s,%s\n' "$case" "$mode" "$seed" "$packing" \
      "$(json_value "$f" phi)" "$(json_value "$f" Z)" "$(json_value "$f" wall_time)"
  done
} > "$csv"

# P(Z) and the profile phi(z) (bins of r_p/2, adem-analyze), per run, as
# long tables: case,mode,seed,bin,value
pz=$OUT/sleep_equivalence_PZ.csv prof=$OUT/sleep_equivalence_profile.csv
echo "case,mode,seed,Z,P" > "$pz"
echo "case,mode,seed,z_over_r_p,phi" > "$prof"
for spec in "${specs[@]}"; do
  name=${spec%%:*}; f="$OUT/$name.json"
  [ -s "$f" ] && grep -q '"packing": true' "$f" || continue
  seed=${name##*_s}; base=${name%_s*}; mode=${base##*_}; case=${base%_*}
  sed -n 's/^ *"P_Z": \[\(.*\)\],*$/\1/p' "$f" | tr ',' '\n' |
    awk -v c="$case" -v m="$mode" -v s="$seed" '{ printf "%s,%s,%s,%d,%s\n", c, m, s, NR - 1, $1 + 0 }' >> "$pz"
  # (the slab from the substrate: a thin smoke-test bed has no default slab)
  [ -s "$OUT/$name.profile.csv" ] ||
    "$ADEM_BUILD_DIR/tools/adem-analyze" "$OUT/$name.h5" --z-lo-radii 0 \
      --profile-csv "$OUT/$name.profile.csv" > /dev/null || continue
  awk -F, -v c="$case" -v m="$mode" -v s="$seed" 'NR > 1 { printf "%s,%s,%s,%s,%s\n", c, m, s, $3, $4 }' \
    "$OUT/$name.profile.csv" >> "$prof"
done

# the largest difference of the means over P(Z)'s bins and the profile's
# bins, against two combined standard errors of that bin
compare_bins() {
  awk -F, 'NR > 1 && ($2 == "exact" || $2 == "sleep") {
      k = $1 SUBSEP $2 SUBSEP $4; n[k]++; s[k] += $5; q[k] += $5 * $5; bins[$1 SUBSEP $4] = 1 }
    END {
      for (cb in bins) {
        split(cb, x, SUBSEP); e = x[1] SUBSEP "exact" SUBSEP x[2]; t = x[1] SUBSEP "sleep" SUBSEP x[2]
        if (!(e in n) || !(t in n) || n[e] < 2 || n[t] < 2) continue
        me = s[e] / n[e]; mt = s[t] / n[t]
        ve = (q[e] - n[e] * me * me) / (n[e] - 1); vt = (q[t] - n[t] * mt * mt) / (n[t] - 1)
        se = sqrt((ve > 0 ? ve : 0) / n[e] + (vt > 0 ? vt : 0) / n[t])
        d = mt - me; if (d < 0) d = -d
        if (d > worst[x[1]]) { worst[x[1]] = d; at[x[1]] = x[2]; lim[x[1]] = 2 * se }
        if (d > 2 * se) out[x[1]]++
        nb[x[1]]++
      }
      for (c in nb)
        printf "%-9s largest |difference| %.4f at bin %s (2 s.e. there %.4f); %d of %d bins beyond 2 s.e.\n",
               c, worst[c], at[c], lim[c], out[c] + 0, nb[c]
    }' "$1"
}

echo "# sleeping against exact stepping, N = 1000${EXTRA:+ (but $EXTRA)}, $SEEDS seeds per case"
echo "# command: ${EXTRA:+EXTRA=\"$EXTRA\" }SEEDS=$SEEDS bench/sleep_equivalence.sh   (adem $("$DEPOSIT" -V | awk '{print $3}'), $(date -u +%F))"
awk -F, 'NR > 1 && $4 == "true" && $5 != "" {
    k = $1 SUBSEP $2; n[k]++; sp[k] += $5; qp[k] += $5 * $5; sz[k] += $6; qz[k] += $6 * $6
    t[k] += $7; cases[$1] = 1 }
  function mean(s, k) { return s[k] / n[k] }
  function se(s, q, k,   m, v) { m = s[k] / n[k]; v = n[k] > 1 ? (q[k] - n[k] * m * m) / (n[k] - 1) : 0
                                  return sqrt(v > 0 ? v : 0) / sqrt(n[k]) }
  END {
    printf "%-9s %-22s %-22s %-22s %-8s %-8s %s\n", "case", "phi exact", "phi sleep", "phi dt/2",
           "dphi/2se", "pass", "wall exact/sleep"
    for (c in cases) {
      e = c SUBSEP "exact"; s = c SUBSEP "sleep"; h = c SUBSEP "halfdt"
      if (!(e in n) || !(s in n)) continue
      dp = mean(sp, s) - mean(sp, e); dz = mean(sz, s) - mean(sz, e)
      cp = 2 * sqrt(se(sp, qp, s)^2 + se(sp, qp, e)^2); cz = 2 * sqrt(se(sz, qz, s)^2 + se(sz, qz, e)^2)
      ok = (dp <= cp && -dp <= cp && dz <= cz && -dz <= cz && dp < 0.005 && -dp < 0.005 && dz < 0.05 && -dz < 0.05)
      printf "%-9s %.4f+-%.4f (n=%d)  %.4f+-%.4f (n=%d)  %s  %+.4f/%.4f %s  %.1f\n", c,
             mean(sp, e), se(sp, qp, e), n[e], mean(sp, s), se(sp, qp, s), n[s],
             (h in n) ? sprintf("%.4f+-%.4f (n=%d)", mean(sp, h), se(sp, qp, h), n[h]) : "-",
             dp, cp, ok ? "yes" : "NO", t[e] / t[s]
      printf "%-9s Z: %.3f+-%.3f  %.3f+-%.3f  %s  %+.3f/%.3f\n", "", mean(sz, e), se(sz, qz, e),
             mean(sz, s), se(sz, qz, s), (h in n) ? sprintf("%.3f+-%.3f", mean(sz, h), se(sz, qz, h)) : "-",
             dz, cz
    }
  }' "$csv"
echo "# P(Z), sleep against exact ($pz)"
compare_bins "$pz"
echo "# the profile phi(z) in bins of r_p/2 ($prof)"
compare_bins "$prof"
