#!/usr/bin/env bash
# test_adem_table.sh -- tests of the adem-table command line.
#
#     test_adem_table.sh ADEM_TABLE READ_TABLE_H5
#
# ADEM_TABLE is the tool; READ_TABLE_H5 the independent HDF5 reader
# (tests/read_table_h5.c).  Checks exit statuses (0 ok, 1 failure, 2 usage)
# and that every bad argument is reported on stderr with the option and the
# value; that an output that cannot be created is refused with status 1
# before any work and leaves nothing behind; that -o, --csv and
# --curve-csv produce complete files and no temporaries; and the contents
# of the HDF5 file, read back by READ_TABLE_H5.  Ends with "N passed, M
# failed"; exits nonzero on any failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

tool=$1
reader=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

source "$here/lib.sh"

# --- help and version ---------------------------------------------------
run --help
expect "--help" 0
stdout_has "--help" "Usage: adem-table" "--output FILE" "--csv FILE" \
  "--curve" "--radius R1" "--wall" "default" "Exit status" "Examples"
[ -s "$work/err" ] && fail "--help: stderr not empty" || pass "--help: stderr empty"

run --version
expect "--version" 0
if grep -qE '^adem-table \(adem\) [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+\+?|unknown)\)$' "$work/out"; then
  pass "--version: 'adem-table (adem) X.Y.Z (commit C)'"
else
  fail "--version: printed '$(cat "$work/out")'"
fi

# --- the default run ----------------------------------------------------
run
expect "default run" 0
stdout_has "default run" "max. error, F_ne/F_C" "max. error, a/a0" \
  "zero load" "first touch" "maximum tension" "separation" \
  "-0.888888888888889" "delta_C ="

run -n 16
expect "a coarse table" 0
stdout_has "a coarse table" "less accurate than that"

set +e
"$tool" >/dev/full 2>"$work/err"
rc=$?
set -e
expect "standard output full" 1
stderr_has "standard output full" "standard output"

# --- usage errors: exit 2, message names the option and the value -------
run --frobnicate
expect "unknown long option" 2
stderr_has "unknown long option" "--frobnicate" "--help"

run -z
expect "unknown short option" 2
stderr_has "unknown short option" "'-z'"

run --curve --radius
expect "missing argument" 2
stderr_has "missing argument" "'--radius'" "requires an argument"

run --wall=1
expect "argument to a flag" 2
stderr_has "argument to a flag" "--wall=1"

run stray
expect "positional argument" 2
stderr_has "positional argument" "'stray'"

# malformed numbers: OPTION VALUE
while read -r opt value; do
  [ "$value" = "EMPTY" ] && value=""
  if [ "${opt#--}" = "$opt" ] || [ "$opt" = "--d-max" ]; then
    run "$opt" "$value"
  else
    run --curve "$opt" "$value"
  fi
  expect "malformed $opt '$value'" 2
  stderr_has "malformed $opt '$value'" "$opt" "'$value'"
done <<'EOF'
-n 12x
-n -5
-n 4.5
-n 1e3
-n EMPTY
--d-max abc
--d-max 1e999
--d-max nan
--d-max inf
--radius 1e-6m
--radius EMPTY
--E 1e8Pa
--nu 0.3.3
--points 10.5
EOF

# values out of range: OPTION VALUE
while read -r opt value; do
  if [ "${opt#--}" = "$opt" ] || [ "$opt" = "--d-max" ]; then
    run "$opt" "$value"
  else
    run --curve "$opt" "$value"
  fi
  expect "out of range $opt $value" 2
  stderr_has "out of range $opt $value" "$opt" "'$value' is out of range"
done <<'EOF'
-n 15
-n 10000001
--d-max 0
--d-max -2
--d-max 2e6
--radius -3
--radius 0
--radius2 -1e-6
--E 0
--nu 0.5
--nu -1
--rho -2500
--w 0
--points 1
--delta-max -1
--delta-max-m -1
EOF

run --curve --radius -3
want="adem-table: --radius: '-3' is out of range: the radius (m) must be > 0"
want="$want and finite"
if grep -qxF "$want" "$work/err"; then
  pass "--radius -3: exact message"
else
  fail "--radius -3: message '$(cat "$work/err")'"
fi

# options that do not apply or exclude each other
run --radius 2e-6
expect "--radius without --curve" 2
stderr_has "--radius without --curve" "--radius" "--curve"
run --curve -n 100
expect "-n with --curve only" 2
stderr_has "-n with --curve only" "-n/--knots"
run --curve --wall --radius2 1e-6
expect "--wall with --radius2" 2
stderr_has "--wall with --radius2" "--wall" "--radius2"
run --curve --delta-max 3 --delta-max-m 1e-8
expect "--delta-max with --delta-max-m" 2
run -o "$work/same" --csv "$work/same"
expect "-o and --csv the same file" 2
[ -e "$work/same" ] && fail "same file: created" || pass "same file: nothing created"

# --- outputs that cannot be created: exit 1, before any work ------------
mkdir "$work/bad"
run -o "$work/bad/no-such-dir/t.h5"
expect "-o into a missing directory" 1
stderr_has "-o into a missing directory" "$work/bad/no-such-dir/t.h5" \
  "No such file or directory"
[ -s "$work/out" ] && fail "missing directory: work was done (stdout not empty)" \
  || pass "missing directory: refused before building the table"

touch "$work/bad/plain"
run --csv "$work/bad/plain/t.csv"
expect "--csv below a regular file" 1
stderr_has "--csv below a regular file" "$work/bad/plain/t.csv" "Not a directory"

run -o "$work/bad"
expect "-o naming a directory" 1
stderr_has "-o naming a directory" "$work/bad" "Is a directory"

# One bad output stops the run before the good one is written.
run -o "$work/bad/good.h5" --csv "$work/bad/no-such-dir/t.csv"
expect "good -o with bad --csv" 1
only_files "good -o with bad --csv" "$work/bad" plain

run --curve-csv "$work/bad/no-such-dir/c.csv"
expect "--curve-csv into a missing directory" 1
only_files "failed runs" "$work/bad" plain

mkfifo "$work/bad/fifo"
run -o "$work/bad/fifo"
expect "-o naming a FIFO" 1
stderr_has "-o naming a FIFO" "not a regular file"
rm "$work/bad/fifo"

# A write that fails half-way (here: the file size limit, with SIGXFSZ
# ignored so that write() fails with EFBIG) leaves neither the file nor a
# temporary.
run_small() {
  set +e
  (trap '' XFSZ; ulimit -f 8; exec "$tool" -q "$@") >"$work/out" 2>"$work/err"
  rc=$?
  set -e
  expect "write failing half-way ($1)" 1
  stderr_has "write failing half-way ($1)" "File too large"
}
mkdir "$work/small"
run_small -o "$work/small/t.h5"
run_small --csv "$work/small/t.csv"
run_small --curve-csv "$work/small/c.csv" --points 1000
only_files "writes failing half-way" "$work/small"

# --- successful outputs -------------------------------------------------
mkdir "$work/h5"
run -o "$work/h5/table.h5"
expect "-o" 0
stdout_has "-o" "Wrote the table" "table.h5"
only_files "-o" "$work/h5" table.h5
n=$(sed -n 's/^  knots *\([0-9][0-9]*\),.*/\1/p' "$work/out")
if [ -n "$n" ] && "$reader" "$work/h5/table.h5" "$n" >"$work/reader" 2>&1; then
  pass "HDF5 contents ($n knots): $(head -n 1 "$work/reader")"
else
  fail "HDF5 contents: $(cat "$work/reader" 2>/dev/null)"
fi

run -q -n 300 -o "$work/h5/table.h5"
expect "-o replacing an existing file" 0
[ -s "$work/out" ] && fail "-q: stdout not empty" || pass "-q: stdout empty"
only_files "-o replacing" "$work/h5" table.h5
if "$reader" "$work/h5/table.h5" 300 >"$work/reader" 2>&1; then
  pass "replaced HDF5 has the new 300 knots"
else
  fail "replaced HDF5 (300 knots): $(cat "$work/reader")"
fi

mkdir "$work/csv"
run -q -n 100 --csv "$work/csv/table.csv"
expect "--csv" 0
only_files "--csv" "$work/csv" table.csv
lines=$({ cat "$work/csv/table.csv" 2>/dev/null || true; } | wc -l)
[ "$lines" -eq 101 ] && pass "--csv: n + 1 = 101 lines" \
  || fail "--csv: $lines lines, want 101"
header=$(head -n 1 "$work/csv/table.csv" 2>/dev/null || true)
[ "$header" = "delta_over_delta_c,F_over_F_c,a_over_a0" ] \
  && pass "--csv: header line" || fail "--csv: header '$header'"
row=$(sed -n 2p "$work/csv/table.csv" 2>/dev/null || true)
[ "${row%%,*}" = "-1" ] && pass "--csv: first row at d = -1" \
  || fail "--csv: first row '$row'"

# header_value NAME: the value on the '#   NAME = VALUE unit' line of the
# last run's stdout (7 significant digits).
header_value() {
  awk -v name="$1" '$1 == "#" && $2 == name && $3 == "=" { print $4; exit }' \
    "$work/out"
}

run --curve
expect "--curve" 0
stdout_has "--curve" "F_C     =" "a0      =" "delta_C =" "E*      =" " N " " m "
delta_c=$(header_value delta_C)
rows=$(grep -vc '^#' "$work/out" || true)
[ "$rows" -eq 61 ] && pass "--curve: 61 rows by default" \
  || fail "--curve: $rows rows, want 61"
# columns: delta_m d F_ne_N F_hat a_m x held_only
row=$(grep -v '^#' "$work/out" | head -n 1 || true)
read -r c1 c2 _ _ _ _ c7 <<<"$row" || true
if [ "$c2" = "-1" ] && near "$c1" "-$delta_c" 1e-6 && [ "$c7" = 1 ]; then
  pass "--curve: first row at delta = -delta_C = -$delta_c m, held_only 1"
else
  fail "--curve: first row '$row' (delta_C = $delta_c)"
fi
row=$(grep -v '^#' "$work/out" | awk '$2 == 0' | head -n 1 || true)
read -r c1 c2 _ c4 _ _ c7 <<<"$row" || true
if [ "$c1" = "0.000000e+00" ] && near "$c4" -0.88888889 1e-7 && [ "$c7" = 0 ]
then
  pass "--curve: row at delta = 0 has F_ne = -(8/9) F_C, held_only 0"
else
  fail "--curve: row at delta = 0 is '$row'"
fi

# A sphere on a wall has twice the effective radius of two equal spheres,
# so twice the pull-off force.
run --curve --points 3
F_pair=$(header_value F_C)
run --curve --wall --points 3
F_wall=$(header_value F_C)
near "$F_wall" "$(awk -v f="$F_pair" 'BEGIN { printf "%.10g", 2 * f }')" 1e-6 \
  && pass "--wall: F_C doubles ($F_pair -> $F_wall N)" \
  || fail "--wall: F_C $F_wall N, pair $F_pair N"

mkdir "$work/curve"
run --curve-csv "$work/curve/c.csv" --points 11 --delta-max-m 1e-8
expect "--curve-csv" 0
stdout_has "--curve-csv" "delta_C =" "Wrote the curve"
only_files "--curve-csv" "$work/curve" c.csv
lines=$({ cat "$work/curve/c.csv" 2>/dev/null || true; } | wc -l)
[ "$lines" -eq 12 ] && pass "--curve-csv: 11 rows + header" \
  || fail "--curve-csv: $lines lines, want 12"
row=$(sed -n 2p "$work/curve/c.csv" 2>/dev/null || true)
IFS=, read -r c1 c2 _ <<<"$row" || true
near "$c1" "-$delta_c" 1e-6 && [ "$c2" = "-1" ] \
  && pass "--curve-csv: first row at delta = -delta_C" \
  || fail "--curve-csv: first row '$row'"
row=$(tail -n 1 "$work/curve/c.csv" 2>/dev/null || true)
near "${row%%,*}" 1e-8 1e-12 \
  && pass "--curve-csv: last row at --delta-max-m 1e-8" \
  || fail "--curve-csv: last row '$row'"

finish
