#!/usr/bin/env bash
# bench/rebound_rules.sh -- the three rebound rules (adem/deposit.h,
# doc chapter 8) on the weakly adhesive cases of Fig. S4: w = 0.1 mJ/m^2
# at r_p = 1 um and every U0 of the figure, and r_p = 50 um (w = 30
# mJ/m^2) at U0 = 4, 6 and 10 m/s.  N = 1000, L = 20 r_p, SEEDS seeds
# (default 2) per case and rule, every other parameter the default.
#
# remove and lid get a time limit long enough for a sphere to fall from
# the release height under gravity twice over (8 ms at r_p = 1 um, 0.1 s
# at 50 um); rerelease keeps its default limit.  Prints the table (also
# $OUT/rebound_rules.csv: one row per run) and the command.
#
#   SEEDS=2 JOBS=2 bench/rebound_rules.sh
#   RULES="remove lid" bench/rebound_rules.sh    # some rules only
#   CASES="w0.1_r1_U10 w30_r50_U10" bench/rebound_rules.sh   # some cases only
#   CSV_ONLY=1 bench/rebound_rules.sh   # only the csv and table, of the runs there
#   python3 bench/rebound_table.py       # the table of doc chapter 10, from the csv
#   LIMIT=default OUT=bench/results/rebound_rules_default_limit \
#     CASES=w0.1_r1_U1 RULES=remove bench/rebound_rules.sh    # adem's own time limit
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/rebound_rules}
SEEDS=${SEEDS:-2}
RULES=${RULES:-remove lid rerelease}
LIMIT=${LIMIT:-short}   # short: 8 ms / 0.1 s for remove and lid; default: adem's
case $LIMIT in short|default) ;; *) echo "LIMIT = '$LIMIT': must be 'short' or 'default'" >&2; exit 2 ;; esac
mkdir -p "$OUT"

cases=()
for U in 0.5 1 2 4 6 10; do cases+=("w0.1_r1_U${U}:U0=${U} w=1e-4"); done
for U in 4 6 10; do cases+=("w30_r50_U${U}:U0=${U} r_p=50e-6"); done
if [ -n "${CASES:-}" ]; then
  picked=()
  for name in $CASES; do
    for c in "${cases[@]}"; do [ "${c%%:*}" = "$name" ] && picked+=("$c"); done
  done
  cases=("${picked[@]}")
fi

# seed by seed, so that a partial run has every case and rule once first
specs=()
for seed in $(seq 1 "$SEEDS"); do
  for c in "${cases[@]}"; do
    for rule in $RULES; do
      name=${c%%:*} args=${c#*:} limit=""
      if [ "$rule" != rerelease ] && [ "$LIMIT" = short ]; then
        case $name in *_r50_*) limit="time_limit=0.1" ;; *) limit="time_limit=8e-3" ;; esac
      fi
      specs+=("${name}_${rule}_s${seed}:${args} rebound=${rule} seed=${seed} ${limit}")
    done
  done
done
if [ -z "${CSV_ONLY:-}" ]; then
  echo "running ${#specs[@]} depositions, $JOBS at a time, into $OUT" >&2
  run_all "${specs[@]}"
fi
text_value() {
  sed -n "s/^ *\"$2\": *\"\([^\"]*\)\",*$/\1/p" "$1" | head -n 1
}
csv="$OUT/rebound_rules.csv"
{
  # resumed > 0: the run was continued from its checkpoint that many
  # times, and wall_s is of its last process only
  echo "case,rule,seed,U0,Ad,end,packing,time_s,released,left,held,in_flight,reflected,rereleased,phi,Z,wall_s,adem_commit,resumed"
  for f in "$OUT"/*_s*.json; do   # every run there, also of other calls
    [ -s "$f" ] || continue
    name=$(basename "$f" .json)
    base=${name%_*}; seed=${name##*_s}; rule=${base##*_}; case=${base%_*}
    U=${case##*_U}
    packing=$(sed -n 's/^ *"packing": *\([a-z]*\),*$/\1/p' "$f")
    commit=$(cat "$OUT/$name.commit" 2>/dev/null || echo unknown)
    resumed=$( [ -f "$OUT/$name.resumed" ] && grep -c . "$OUT/$name.resumed" || echo 0)
    printf '%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$case" "$rule" "$seed" "$U" \
      "$(json_value "$f" Ad)" "$(text_value "$f" end)" "$packing" "$(json_value "$f" time)" \
      "$(json_value "$f" released)" "$(json_value "$f" left)" "$(json_value "$f" held)" \
      "$(json_value "$f" in_flight)" "$(json_value "$f" reflected)" "$(json_value "$f" rereleased)" \
      "$(json_value "$f" phi)" "$(json_value "$f" Z)" "$(json_value "$f" wall_time)" "$commit" \
      "$resumed"
  done
} > "$csv"
echo "# the rebound rules on the weakly adhesive cases of Fig. S4 (N = 1000)"
echo "# command: SEEDS=$SEEDS RULES=\"$RULES\" bench/rebound_rules.sh   (adem $("$DEPOSIT" -V | awk '{print $3}'), $(date -u +%F))"
column -s, -t < "$csv"
