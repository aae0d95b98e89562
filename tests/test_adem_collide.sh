#!/usr/bin/env bash
# test_adem_collide.sh -- tests of the adem-collide command line.
#
#     test_adem_collide.sh ADEM_COLLIDE
#
# Checks exit statuses (0 ok, 1 failure, 2 usage) and that every bad
# argument is reported on stderr with the option and the value; the
# undamped head-on theory of doc/model.md §1 (stick below v_c, e(v) =
# (1 - v_c^2/v^2)^(1/2) above), read back from the CSV; the wall, an
# oblique frictionless glance and plain Hertz; that --csv, --history and
# --plot produce complete files and no temporaries; and that an output
# that cannot be created is refused with status 1 before any work and
# leaves nothing behind.  --plot is drawn only if gnuplot is on PATH.
# Ends with "N passed, M failed"; exits nonzero on any failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

tool=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Relative file names below land in the scratch directory.
cd "$work"

source "$here/lib.sh"

# field FILE ROW COLUMN: the value in data row ROW (1 = first after the
# header) of CSV FILE, in the column named COLUMN.
field() {
  awk -F, -v row="$2" -v name="$3" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) col = i; next }
    NR == row + 1 && col { print $col; exit }' "$1"
}

# --- help and version ---------------------------------------------------
run --help
expect "--help" 0
stdout_has "--help" "Usage: adem-collide" "--wall" "--speed V" \
  "--speeds V1:V2:N" "--speeds-vc" "--angle DEG" "--radius R1" "--e-n" \
  "--break-rule" "--dt-per-T" "--gravity" "--csv FILE" "--plot FILE" \
  "default" "Exit status" "Examples"
[ -s "$work/err" ] && fail "--help: stderr not empty" || pass "--help: stderr empty"

run --version
expect "--version" 0
if grep -qE '^adem-collide \(adem\) [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+\+?|unknown)\)$' "$work/out"; then
  pass "--version: 'adem-collide (adem) X.Y.Z (commit C)'"
else
  fail "--version: printed '$(cat "$work/out")'"
fi

# --- the default run ----------------------------------------------------
run
expect "default run" 0
stdout_has "default run" "v_c     =" "F_C     =" "delta_C =" "e_JKR" \
  "outcome" "t_contact" "kin_trans" "make_brk" "balance" "(m/s)"
rows=$(grep -vc '^#' "$work/out" || true)
[ "$rows" -eq 2 ] && pass "default run: one row in each of the two tables" \
  || fail "default run: $rows rows that are not '#' lines, want 2"

set +e
"$tool" >/dev/full 2>"$work/err"
rc=$?
set -e
expect "standard output full" 1
stderr_has "standard output full" "standard output"

# --- usage errors: exit 2, message names the option and the value -------
run --frobnicate
expect "unknown option" 2
stderr_has "unknown option" "--frobnicate" "--help"
run --speed
expect "missing argument" 2
stderr_has "missing argument" "'--speed'" "requires an argument"
run --wall=1
expect "argument to a flag" 2
stderr_has "argument to a flag" "--wall=1"
run stray
expect "positional argument" 2
stderr_has "positional argument" "'stray'"

# OPTION VALUE: malformed or out of range
while read -r opt value; do
  run "$opt" "$value"
  expect "bad $opt '$value'" 2
  stderr_has "bad $opt '$value'" "$opt" "'$value'"
done <<'EOF'
--speed -1
--speed 0.5m/s
--speed-vc 0
--speeds 1:0.5:10
--speeds 0.1:1
--speeds 0.1:1:1
--speeds 0.1:1:2.5
--speeds-vc 0.5:5:100000
--angle 90
--angle -5
--radius 0
--radius2 -1e-6
--E 0
--nu 0.5
--rho nan
--w -0.03
--mu-f -0.3
--theta-crit 1
--alpha-n -0.4
--e-n 1.5
--break-rule sideways
--dt 0
--dt-per-T 0.2
--gravity -9.81
--time-limit 0.5
--spacing cubic
EOF

# The library's own rule, in its own words.
run --nu 0.7
want="adem-collide: --nu: '0.7' is out of range: the Poisson ratio must be"
want="$want in (-1, 0.5)"
if grep -qxF "$want" "$work/err"; then
  pass "--nu 0.7: exact message"
else
  fail "--nu 0.7: message '$(cat "$work/err")'"
fi

# A time step is checked against the contact time at every speed.
run --dt 1e-8 --speeds 0.1:10:3
expect "--dt too large at the fastest speed" 2
stderr_has "--dt too large at the fastest speed" "--dt" "'1e-8'" \
  "cannot resolve a contact" "at impact speed 10 m/s"

# options that exclude each other or do not apply
while read -r name args; do
  # shellcheck disable=SC2086
  run $args
  expect "$name" 2
done <<'EOF'
--wall-and-radius2 --wall --radius2 1e-6
--alpha-n-and-e-n --alpha-n 0.2 --e-n 0.5
--dt-and-dt-per-T --dt 1e-10 --dt-per-T 0.01
two-speed-options --speed 1 --speeds 0.5:2:3
--speed-twice --speed 1 --speed 2
--spacing-without-range --spacing lin
--history-with-range --history h.csv --speeds 0.5:2:3
--speed-vc-without-adhesion --w 0 --speed-vc 2
same-file --csv same --plot same
EOF
run --w 0 --speeds-vc 0.5:2:3
stderr_has "--speeds-vc without adhesion" "--speeds-vc" "v_c"
[ -e same ] && fail "same file: created" || pass "same file: nothing created"

# --- the undamped head-on theory (doc/model.md §1) -------------------------
mkdir "$work/theory"
undamped="--alpha-n 0 --mu-f 0"
# shellcheck disable=SC2086
run $undamped --speed-vc 2 --csv "$work/theory/two.csv"
expect "2 v_c, undamped" 0
only_files "2 v_c, undamped" "$work/theory" two.csv
lines=$(wc -l <"$work/theory/two.csv")
[ "$lines" -eq 2 ] && pass "--csv: header + 1 row" \
  || fail "--csv: $lines lines, want 2"
e=$(field "$work/theory/two.csv" 1 e_n)
out=$(field "$work/theory/two.csv" 1 outcome)
if [ "$out" = rebound ] && near "$e" 0.86602540378 0.01; then
  pass "2 v_c: rebound with e = $e, sqrt(3)/2 within 1%"
else
  fail "2 v_c: outcome '$out', e = '$e', want rebound, 0.8660 within 1%"
fi
ejkr=$(field "$work/theory/two.csv" 1 e_n_jkr_undamped)
near "$ejkr" 0.86602540378 1e-9 && pass "2 v_c: e_n_jkr_undamped = $ejkr" \
  || fail "2 v_c: e_n_jkr_undamped = '$ejkr'"
vc=$(field "$work/theory/two.csv" 1 vn_over_vc)
near "$vc" 2 1e-12 && pass "2 v_c: vn_over_vc = 2" || fail "vn_over_vc '$vc'"
# The energy split closes: the fractions sum to 1 + balance error.
sum=$(awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^f_/)
              c[i] = ($i == "f_balance_error") ? -1 : 1; next }
  NR == 2 { s = 0; for (i in c) s += c[i] * $i; printf "%.12g", s }' \
  "$work/theory/two.csv")
near "$sum" 1 1e-9 && pass "2 v_c: energy fractions sum to 1 + balance" \
  || fail "2 v_c: energy fractions - balance sum to '$sum'"
mb=$(field "$work/theory/two.csv" 1 f_make_break)
near "$mb" 0.25 0.1 && pass "2 v_c: make-break loss $mb of K0 (theory 1/4)" \
  || fail "2 v_c: f_make_break = '$mb', want 0.25 within 10%"

# shellcheck disable=SC2086
run $undamped --speed-vc 0.9 --csv "$work/theory/slow.csv"
expect "0.9 v_c, undamped" 0
out=$(field "$work/theory/slow.csv" 1 outcome)
e=$(field "$work/theory/slow.csv" 1 e_n)
[ "$out" = stuck ] && [ "$e" = 0 ] && pass "0.9 v_c: stuck, e = 0" \
  || fail "0.9 v_c: outcome '$out', e '$e', want stuck, 0"
grep -v '^#' "$work/out" | grep -qw stuck && pass "0.9 v_c: table says stuck" \
  || fail "0.9 v_c: table lacks 'stuck'"

# A range: header + one row per speed, ends exact, logarithmic spacing.
# shellcheck disable=SC2086
run $undamped --speeds-vc 0.5:5:5 --csv "$work/theory/range.csv"
expect "--speeds-vc range" 0
lines=$(wc -l <"$work/theory/range.csv")
[ "$lines" -eq 6 ] && pass "range --csv: header + 5 rows" \
  || fail "range --csv: $lines lines, want 6"
x1=$(field "$work/theory/range.csv" 1 v_over_vc)
x3=$(field "$work/theory/range.csv" 3 v_over_vc)
x5=$(field "$work/theory/range.csv" 5 v_over_vc)
if near "$x1" 0.5 1e-12 && near "$x5" 5 1e-12 && near "$x3" 1.58113883 1e-8
then
  pass "range: 0.5 .. 5 v_c, logarithmic (middle $x3)"
else
  fail "range: v/v_c $x1 .. $x3 .. $x5"
fi
outs=$(awk -F, 'NR > 1 { printf "%s ", $6 }' "$work/theory/range.csv")
[ "$outs" = "stuck stuck rebound rebound rebound " ] \
  && pass "range: stuck below v_c, rebound above" || fail "range: outcomes $outs"
e5=$(field "$work/theory/range.csv" 5 e_n)
near "$e5" 0.9797959 0.01 && pass "range: e at 5 v_c = $e5" \
  || fail "range: e at 5 v_c = '$e5', want 0.98"
# shellcheck disable=SC2086
run $undamped --speeds 0.2:1:5 --spacing lin --csv "$work/theory/lin.csv"
x2=$(field "$work/theory/lin.csv" 2 v_in_m_s)
near "$x2" 0.4 1e-12 && pass "--spacing lin: second speed 0.4 m/s" \
  || fail "--spacing lin: second speed '$x2'"

# Just above v_c e converges slowly in dt (--help, "Accuracy"): at T/1000
# it is within 1% of the theory.
# shellcheck disable=SC2086
run $undamped --speed-vc 1.2 --dt-per-T 0.001 --csv "$work/theory/near.csv"
e=$(field "$work/theory/near.csv" 1 e_n)
near "$e" 0.5527708 0.01 && pass "1.2 v_c at T/1000: e = $e" \
  || fail "1.2 v_c at T/1000: e = '$e', want 0.5528 within 1%"

# --- the wall, an oblique glance, Hertz ---------------------------------
# shellcheck disable=SC2086
run --wall $undamped --speed-vc 2 --csv "$work/theory/wall.csv"
expect "--wall" 0
stdout_has "--wall" "against a flat wall"
e=$(field "$work/theory/wall.csv" 1 e_n)
out=$(field "$work/theory/wall.csv" 1 outcome)
[ "$out" = rebound ] && near "$e" 0.86602540378 0.02 \
  && pass "--wall at 2 v_c: rebound, e = $e" \
  || fail "--wall at 2 v_c: outcome '$out', e '$e'"
# shellcheck disable=SC2086
run --wall $undamped --speed-vc 0.9 --csv "$work/theory/wall.csv"
out=$(field "$work/theory/wall.csv" 1 outcome)
[ "$out" = stuck ] && pass "--wall at 0.9 v_c: stuck" \
  || fail "--wall at 0.9 v_c: outcome '$out'"
# The wall's F_C is twice that of two equal spheres (R = r against r/2).
run --speed 1 -q --csv "$work/theory/pair.csv"
run --speed 1 --wall
Fw=$(awk '$2 == "F_C" { print $4; exit }' "$work/out")
run --speed 1
Fp=$(awk '$2 == "F_C" { print $4; exit }' "$work/out")
near "$Fw" "$(awk -v f="$Fp" 'BEGIN { printf "%.10g", 2 * f }')" 1e-6 \
  && pass "--wall: F_C = 2 x the pair's ($Fp -> $Fw N)" \
  || fail "--wall: F_C $Fw N, pair $Fp N"

# Frictionless, undamped and oblique: the tangential velocity is nearly
# untouched (e_t = 1 but for the turn of the line of centres during the
# contact, 0.4 % here) and the normal part follows the theory at
# v_n = V cos(30 deg).
# shellcheck disable=SC2086
run $undamped --angle 30 --speed-vc 2.5 --csv "$work/theory/oblique.csv"
expect "--angle 30" 0
et=$(field "$work/theory/oblique.csv" 1 e_t)
e=$(field "$work/theory/oblique.csv" 1 e_n)
want=$(awk 'BEGIN { x = 2.5 * cos(30 * atan2(1, 1) / 45); printf "%.10g", sqrt(1 - 1 / (x * x)) }')
near "$et" 1 0.01 && pass "--angle 30, mu_f = 0: e_t = $et" \
  || fail "--angle 30, mu_f = 0: e_t = '$et', want 1 within 1%"
near "$e" "$want" 0.01 && pass "--angle 30: e_n = $e, theory $want" \
  || fail "--angle 30: e_n = '$e', want $want within 1%"
run --angle 30 --speed 2 --csv "$work/theory/friction.csv"
et=$(field "$work/theory/friction.csv" 1 e_t)
awk -v x="$et" 'BEGIN { exit !(x < 0.9) }' \
  && pass "--angle 30 with friction: e_t = $et < 1" \
  || fail "--angle 30 with friction: e_t = '$et'"

# Plain Hertz, undamped: perfectly elastic.
run --w 0 --alpha-n 0 --speed 0.73 --csv "$work/theory/hertz.csv"
expect "--w 0" 0
e=$(field "$work/theory/hertz.csv" 1 e_n)
near "$e" 1 1e-3 && pass "--w 0, undamped: e = $e" || fail "--w 0: e = '$e'"

# --- --history ----------------------------------------------------------
mkdir "$work/hist"
run -q --speed-vc 2 --history "$work/hist/h.csv"
expect "--history" 0
only_files "--history" "$work/hist" h.csv
header=$(head -n 1 "$work/hist/h.csv")
[ "$header" = "t_s,delta_m,delta_over_delta_c,F_n_N,F_over_F_c,in_contact" ] \
  && pass "--history: header" || fail "--history: header '$header'"
contact=$(awk -F, 'NR > 1 && $6 == 1' "$work/hist/h.csv" | wc -l)
[ "$contact" -gt 20 ] && pass "--history: $contact steps in contact" \
  || fail "--history: $contact steps in contact"
[ -s "$work/out" ] && fail "-q: stdout not empty" || pass "-q: stdout empty"

# --- outputs that cannot be created: exit 1, before any work ------------
mkdir "$work/bad"
run --speeds 0.5:2:3 --csv "$work/bad/r.csv" --plot "$work/bad/no-such-dir/p.png"
expect "--plot into a missing directory" 1
stderr_has "--plot into a missing directory" "--plot" \
  "$work/bad/no-such-dir/p.png" "No such file or directory"
[ -s "$work/out" ] && fail "bad --plot: work was done (stdout not empty)" \
  || pass "bad --plot: refused before any collision"
only_files "bad --plot: neither the plot nor the CSV" "$work/bad"

touch "$work/bad/plain"
run --csv "$work/bad/plain/r.csv"
expect "--csv below a regular file" 1
stderr_has "--csv below a regular file" "--csv" "Not a directory"
run --history "$work/bad"
expect "--history naming a directory" 1
stderr_has "--history naming a directory" "Is a directory"
only_files "failed runs" "$work/bad" plain

# Without gnuplot on PATH, --plot fails before any work; nothing is written.
mkdir "$work/nognuplot"
set +e
PATH=/nonexistent "$tool" --csv "$work/nognuplot/r.csv" \
  --plot "$work/nognuplot/p.png" >"$work/out" 2>"$work/err"
rc=$?
set -e
expect "--plot without gnuplot" 1
stderr_has "--plot without gnuplot" "--plot" "gnuplot" "PATH"
only_files "--plot without gnuplot" "$work/nognuplot"

# --- --plot, if gnuplot is there ----------------------------------------
if command -v gnuplot >/dev/null 2>&1; then
  mkdir "$work/plot"
  run -q --speeds-vc 0.5:4:6 --alpha-n 0 --plot "$work/plot/e.png"
  expect "--plot of a range" 0
  run -q --speed 1 --angle 20 --plot "$work/plot/loop.png"
  expect "--plot of one collision" 0
  run -q --speed 1 --w 0 --plot "$work/plot/hertz.png"
  expect "--plot of a Hertz collision" 0
  only_files "--plot" "$work/plot" e.png loop.png hertz.png
  for f in e.png loop.png hertz.png; do
    if [ "$(head -c 8 "$work/plot/$f" 2>/dev/null | od -An -tx1 | tr -d ' \n')" \
         = "89504e470d0a1a0a" ]; then
      pass "--plot: $f is a PNG"
    else
      fail "--plot: $f is not a PNG"
    fi
  done
else
  echo "skip --plot drawing: gnuplot is not on PATH"
fi

finish
