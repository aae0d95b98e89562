#!/usr/bin/env bash
# test_adem_sweep.sh -- tests of adem-sweep, the parameter-study runner.
#
#     test_adem_sweep.sh ADEM_SWEEP ADEM_DEPOSIT
#
# Checks, in this order: --help and --version; bad command lines; a table
# of bad sweep files, each refused with exit 2, a message naming FILE:LINE,
# the key and the value, and nothing written; the expansion (--list:
# lists, linspace, logspace, seeds, groups and their overrides); the
# aggregate's arithmetic against hand-computed values, with a stand-in
# adem-deposit (a script printing chosen JSON), which also provides a
# failing case, a run that is no packing, a rerun that runs only what is
# not done, a second sweep refused while one runs, SIGTERM, and the
# progress line on a terminal; a small real sweep (4 cases, -j 2): the
# tables' rows and columns, the aggregate recomputed from summary.csv,
# well-formed CSV, summary.h5, run.cfg read back; runs stopped
# at their time limit (packing 0, never averaged); a changed sweep file
# refused; kill -9 of the whole process group mid-sweep, then the same
# command again: every case done once, the rows identical to an
# uninterrupted sweep; and with MPI, mpirun -n 2 gives the rows of -j 1.
# Ends with "N passed, M failed"; exits nonzero on any failure.  About
# 15 s on two busy cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

tool=$(readlink -f "$1")
deposit=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

source "$here/lib.sh"

# trim TEXT: TEXT without blanks at either end.
trim() {
  local s=$1
  s=${s#"${s%%[![:space:]]*}"}
  printf '%s' "${s%"${s##*[![:space:]]}"}"
}

# The tables are read with awk alone (the tables have no quoted cells:
# checked below).  These helpers are never piped: under `meson test
# --setup valgrind` bash itself runs under memcheck, and a shell function
# in a pipeline runs in a forked bash whose exit memcheck reports.
#
# column FILE NAME: the values of column NAME of the CSV FILE, each followed
# by a blank ("0.5 0.5 1 1 ").
column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        { printf "%s ", (c ? $c : "NO_SUCH_COLUMN") }' "$1"
}

# distinct FILE NAME: the different values of column NAME, in order of
# first appearance, separated by blanks ("done").
distinct() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        !seen[$c]++ { printf "%s%s", (n++ ? " " : ""), (c ? $c : "NO_SUCH_COLUMN") }' "$1"
}

# cell FILE ROW NAME: column NAME of data row ROW (1 = the first after the header).
cell() {
  awk -F, -v name="$3" -v row="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                                    NR == row + 1 { print (c ? $c : "NO_SUCH_COLUMN") }' "$1"
}

# --- help and version ---------------------------------------------------
run --help
expect "--help" 0
stdout_has "--help" "Usage: adem-sweep [options] FILE" "linspace(" "logspace(" \
  "seeds = 3" "[group" "-j, --jobs N" "--deposit PATH" "summary.csv" "aggregate.csv" \
  "summary.h5" "Resuming" "mpirun -n K" "Exit status"
[ -s "$work/err" ] && fail "--help: stderr not empty" || pass "--help: stderr empty"

run --version
expect "--version" 0
if grep -qE '^adem-sweep \(adem\) [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+\+?|unknown)\)$' "$work/out"; then
  pass "--version: 'adem-sweep (adem) X.Y.Z (commit C)'"
else
  fail "--version: printed '$(cat "$work/out")'"
fi

# --- bad command lines --------------------------------------------------
printf 'N = 30\nH = 20e-6\n' >ok.cfg
# EXIT | ARGUMENTS | FRAGMENT [| FRAGMENT ...] of stderr
while IFS='|' read -r code args fragments; do
  code=$(trim "$code")
  case $code in '' | '#'*) continue ;; esac
  args=$(trim "$args")
  read -ra argv <<<"$args"
  run "${argv[@]}"
  expect "$args" "$code"
  IFS='|' read -ra frags <<<"$fragments"
  for f in "${frags[@]}"; do
    stderr_has "$args" "$(trim "$f")"
  done
done <<'EOF'
2 | --list                       | no sweep file given
2 | --list ok.cfg ok.cfg         | 'ok.cfg' is one too many
2 | -j 0 ok.cfg                  | -j/--jobs: '0' is out of range | [1, 4096]
2 | -j two ok.cfg                | -j/--jobs: 'two' is not a whole number
2 | --frobnicate ok.cfg          | --frobnicate
2 | --deposit /no/such/file ok.cfg | --deposit: cannot run adem-deposit '/no/such/file' | No such file
1 | no-such.cfg                  | cannot read the sweep file 'no-such.cfg' | No such file or directory
EOF
[ ! -e ok.results ] && pass "bad command lines: nothing written" || fail "bad command lines wrote ok.results"
ADEM_DEPOSIT=/no/such/deposit run ok.cfg
expect "ADEM_DEPOSIT naming nothing" 2
stderr_has "ADEM_DEPOSIT naming nothing" "ADEM_DEPOSIT: cannot run adem-deposit '/no/such/deposit'"
printf 'N = 30\n' >x.results
run x.results
expect "FILE.results (the default OUT would be FILE)" 2
stderr_has "FILE.results" "would be the sweep file itself" "give -o DIR"

# --- bad sweep files: the table ------------------------------------------
# EXIT | CONTENT (printf %b) | FRAGMENT [| FRAGMENT ...]; F is the file.
# Every run would write bad.results/ if it got that far: it must not.
while IFS='|' read -r code content fragments; do
  code=$(trim "$code")
  case $code in '' | '#'*) continue ;; esac
  content=$(trim "$content")
  printf '%b' "$content" >bad.cfg
  run -q bad.cfg
  expect "sweep '$content'" "$code"
  IFS='|' read -ra frags <<<"$fragments"
  for f in "${frags[@]}"; do
    stderr_has "sweep '$content'" "$(trim "${f//F:/bad.cfg:}")"
  done
  [ -s "$work/out" ] && fail "sweep '$content': stdout not empty" || true
  [ ! -e bad.results ] && pass "sweep '$content': nothing written" \
    || { fail "sweep '$content': bad.results written"; rm -rf bad.results; }
done <<'EOF'
# a key or a line that is wrong
2 | N = 30\nfrobnicate = 3\n            | F:2: unknown key 'frobnicate'
2 | N 30\n                            | F:1: 'N 30' is not 'key = value'
2 | = 3\n                             | F:1: '= 3' has no key
2 | U0 = 1\n\nU0 = 2\n                | F:3: key 'U0' given twice in this file (first on line 1)
2 | [group a]\nU0 = 1\nU0 = 2\n       | F:3: key 'U0' given twice in this group (first on line 2)
2 | U0 = 1\n[group a]\nU0 = 2\n[group b]\nN = 9\nN = 8\n | F:6: key 'N' given twice in this group
2 | seed = 3\n                        | F:1: key 'seed' is not for a sweep file | use seeds
2 | output = x.h5\n                   | F:1: key 'output' is not for a sweep file
2 | checkpoint = x.ckpt.h5\n          | F:1: key 'checkpoint' is not for a sweep file
2 | threads = 2\n                     | F:1: key 'threads' is not for a sweep file
2 | N = 30\x00\n                      | F:1: the line contains a NUL byte
# values, lists and ranges
2 | U0 = fast\n                       | F:1: U0: 'fast' is not a number
2 | U0 = 0.5, abc\n                   | F:1: U0: 'abc' is not a number
2 | N = 20, 30.5\n                    | F:1: N: '30.5' is not a whole number
2 | U0 = 0.5,, 1\n                    | F:1: U0: '0.5,, 1' has an empty item
2 | U0 = 0.5, 1,\n                    | F:1: U0: '0.5, 1,' has an empty item
2 | U0 = 1, 2, 1\n                    | F:1: U0: '1, 2, 1' gives the value '1' twice
2 | rebound = remove, bounce\n        | F:1: rebound: 'bounce' is out of range | 'remove', 'rerelease' or 'lid'
2 | U0 = linspace(0.5, 10, 1)\n       | F:1: U0: 'linspace(0.5, 10, 1)': n = 1 | n >= 2
2 | U0 = linspace(0.5, 10)\n          | F:1: U0: 'linspace(0.5, 10)' is not a range | linspace(a, b, n)
2 | U0 = linspace(0.5, 10, 3, 4)\n    | F:1: U0: 'linspace(0.5, 10, 3, 4)' is not a range
2 | U0 = linspace(0.5, x, 3)\n        | F:1: U0: linspace: 'x' is not a number
2 | U0 = linspace(0.5, 1, 2.5)\n      | F:1: U0: linspace: '2.5' is not a whole number
2 | U0 = logspace(0, 10, 3)\n         | F:1: U0: 'logspace(0, 10, 3)': logspace needs a > 0 and b > 0
2 | U0 = range(1, 10, 3)\n            | F:1: U0: 'range(1, 10, 3)' is not a value, a list or a range
2 | N = linspace(20, 30, 3)\nH = 20e-6\nU0 = linspace(1, 2, 3)\nN = 2\n | F:4: key 'N' given twice
2 | N = linspace(20, 40, 4)\n         | F:1: N: '26.666666666666668' is not a whole number
# seeds
2 | seeds = 0\n                       | F:1: seeds: '0' is out of range | a count of seeds must be in [1,
2 | seeds = 1.5\n                     | F:1: seeds: '1.5' is not a whole number
2 | seeds = -2\n                      | F:1: seeds: '-2' is not a whole number
2 | seeds = 1, x\n                    | F:1: seeds: 'x' is not a whole number
2 | seeds = 1, 5, 1\n                 | F:1: seeds: '1, 5, 1' gives the seed 1 twice
2 | seeds = linspace(1, 3, 3)\n       | F:1: seeds: 'linspace(1, 3, 3)' is not a count or a list
2 | seeds = 2\nseeds = 3\n            | F:2: key 'seeds' given twice
2 | U0 = linspace(1, 2, 1000)\nw = linspace(0.01, 0.02, 101)\n | expands to more than 100000 cases (at group 'all')
# group lines
2 | [grp a]\n                         | F:1: '[grp a]' is not a group line | expected '[group NAME]'
2 | [group a\n                        | F:1: '[group a' is not a group line
2 | [group]\n                         | F:1: '[group]' is not a group line
2 | [group a b]\n                     | F:1: group name 'a b' is not allowed
2 | [group a/b]\n                     | F:1: group name 'a/b' is not allowed
2 | [group a]\nN = 30\n[group a]\n    | F:3: group 'a' already began on line 1
# values out of range, found in the expanded cases (config_resolve)
2 | N = 30\nU0 = 0.5, -1\n            | F:2: U0 = -1 is refused in case 0001 | U0 = -1 is out of range | > 0
2 | N = 30\nH = 1e-6\n                | F:2: H = 1e-6 is refused in case 0000 | H = 1e-06 m is too low
2 | U0 = 1\n[group ok]\n[group slow]\nU0 = 2, -3\n | F:4: U0 = -3 is refused in case 0002 (group 'slow', seed 1) | U0 = -3 is out of range
2 | alpha_n = 0.3\ne_n = 0.5, 0.6\n   | F:1: alpha_n = 0.3 and bad.cfg:2: e_n = 0.5 are together refused | alpha_n and e_n both given
2 | U0 = 1, 1e300\n                   | F:1: U0 = 1e300 is refused in case 0001 | not a usable time scale
EOF

head -c 2097152 /dev/zero | tr '\0' '#' >bad.cfg
run bad.cfg
expect "a 2 MiB sweep file" 2
stderr_has "a 2 MiB sweep file" "'bad.cfg'" "larger than"
mkdir cfgdir
run cfgdir
expect "a directory as the sweep file" 1
stderr_has "a directory as the sweep file" "cannot read the sweep file 'cfgdir'"

# --- the expansion (--list) ----------------------------------------------
# Common keys, two groups; the first key varies slowest, the seed fastest;
# a group's key overrides the common one; linspace and logspace include
# both ends; seeds as a list and as a count.
cat >exp.cfg <<'EOF'
# a sweep with comments, blanks and CRLF
N = 30   # spheres
U0 = linspace(0.5, 10, 6)
H = 20e-6
seeds = 1, 5

[group lid]
rebound = lid, rerelease
[group log]
U0 = logspace(0.1, 10, 3)
seeds = 3
EOF
sed -i 's/^H = 20e-6$/H = 20e-6\r/' exp.cfg
run --list exp.cfg
expect "--list" 0
[ "$(wc -l <"$work/out")" -eq 33 ] && pass "--list: 6 x 2 x 2 + 3 x 3 = 33 cases" \
  || fail "--list: $(wc -l <"$work/out") cases"
sed -n '1p;2p;3p;4p;5p;25p;26p;28p;33p' "$work/out" >got.txt
cat >want.txt <<'EOF'
0000 group=lid seed=1 U0=0.5 rebound=lid
0001 group=lid seed=5 U0=0.5 rebound=lid
0002 group=lid seed=1 U0=0.5 rebound=rerelease
0003 group=lid seed=5 U0=0.5 rebound=rerelease
0004 group=lid seed=1 U0=2.4 rebound=lid
0024 group=log seed=1 U0=0.1
0025 group=log seed=2 U0=0.1
0027 group=log seed=1 U0=1
0032 group=log seed=3 U0=10
EOF
cmp -s got.txt want.txt && pass "--list: order, groups, overrides, ranges and seeds" \
  || fail "--list: $(diff want.txt got.txt | head -6 | tr '\n' ';')"
column_values=$(awk '$2 == "group=lid" && $3 == "seed=1" && $5 == "rebound=lid" { print $4 }' "$work/out" | tr '\n' ' ')
[ "$column_values" = "U0=0.5 U0=2.4 U0=4.3 U0=6.2 U0=8.1 U0=10 " ] \
  && pass "--list: linspace(0.5, 10, 6) is 0.5, 2.4, 4.3, 6.2, 8.1, 10" \
  || fail "--list: linspace gave $column_values"
[ ! -e exp.results ] && pass "--list writes nothing" || fail "--list wrote exp.results"

printf 'N = 30\nH = 20e-6\n' >one.cfg
run --list one.cfg
expect "--list, no lists" 0
[ "$(cat "$work/out")" = "0000 group=all seed=1" ] && pass "one case: group 'all', seed 1" \
  || fail "one case: '$(cat "$work/out")'"

# --- the aggregate's arithmetic, with a stand-in adem-deposit -----------
# fake-deposit prints, for the seed and U0 in its run.cfg, the JSON below;
# it books every run in calls.log.
#
#   U0 = 1: seeds 1, 2, 3 packings: phi 0.30, 0.35, 0.43; Z 3.1, 3.4, 2.9;
#           seed 4 stopped at its time limit (packing false, phi 0.9):
#           never averaged.
#     phi: mean 1.08/3 = 0.36; deviations -0.06, -0.01, 0.07; sum of
#          squares 0.0086; s^2 = 0.0086/2 = 0.0043;
#          stderr = sqrt(0.0043/3) = 0.03785938897200183
#     Z:   mean 9.4/3 = 3.1333333333333333; deviations -1/30, 8/30, -7/30;
#          sum of squares 114/900 = 0.12666...; s^2 = 0.063333...;
#          stderr = sqrt(0.063333.../3) = 0.1452966314513558
#   U0 = 2: no run is a packing: no mean, note no_packing.
#   U0 = 3: seed 1 fails (exit 1, unless FAKE_FIXED is set); seeds 2, 3,
#           4: phi 0.5, Z 4: mean 0.5, stderr 0; note incomplete.
cat >fake-deposit <<'EOF'
#!/usr/bin/env bash
cfg= ; out=
while [ $# -gt 0 ]; do
  case $1 in -c) cfg=$2; shift ;; -o) out=$2; shift ;; esac
  shift
done
seed=$(awk '$1 == "seed" { print $3 }' "$cfg")
U0=$(awk '$1 == "U0" { print $3 }' "$cfg")
echo "$U0 $seed" >>"$(dirname "$0")/calls.log"
if [ -n "${FAKE_SLEEP:-}" ]; then
  trap 'kill "$sleeper"; echo "fake: stopped" >&2; exit 1' TERM
  sleep "$FAKE_SLEEP" &
  sleeper=$!
  wait
fi
packing=true phi=0.5 Z=4
case "$U0 $seed" in
  "1 1") phi=0.30 Z=3.1 ;;
  "1 2") phi=0.35 Z=3.4 ;;
  "1 3") phi=0.43 Z=2.9 ;;
  "1 4") phi=0.9 Z=9 packing=false ;;
  "2 "*) phi=0.2 Z=1 packing=false ;;
  "3 1") if [ -z "${FAKE_FIXED:-}" ]; then
           echo "fake: the run failed at step 42" >&2; exit 1
         fi ;;
esac
cat <<JSON
{
  "adem_version": "fake",
  "output": "$out",
  "Ad": 24,
  "steps": 1000$seed,
  "time": 0.001,
  "end": "at rest (fake)",
  "packing": $packing,
  "released": 30,
  "left": 0,
  "held": 30,
  "phi": $phi,
  "Z": $Z,
  "P_Z": [0, 0.1, 0.2, 0.3, 0.4, 0, 0, 0, 0, 0, 0, 0, 0],
  "wall_time": 0.01,
  "threads": 1
}
JSON
EOF
chmod +x fake-deposit
printf 'N = 30\nH = 20e-6\nU0 = 1, 2, 3\nseeds = 4\n' >arith.cfg
ADEM_DEPOSIT=$work/fake-deposit run -j 2 arith.cfg
expect "fake sweep with a failing case" 1
stderr_has "fake sweep with a failing case" "case 0008 failed (exit status 1)" \
  "fake: the run failed at step 42" "1 of 12 cases failed"
agg=arith.results/aggregate.csv
[ "$(head -1 "$agg")" = "group,U0,n_seeds,n_done,n_packing,n_measured,phi_mean,phi_stderr,Z_mean,Z_stderr,note" ] \
  && pass "aggregate.csv: its columns" || fail "aggregate.csv header: $(head -1 "$agg")"
check_cell() {   # FILE ROW COLUMN WANT [REL]: a number within REL (1e-12), or text
  local got
  got=$(cell "$1" "$2" "$3")
  if [ -n "${5:-}" ] || [[ $4 =~ ^[0-9.e+-]+$ && -n $4 ]]; then
    near "$got" "$4" "${5:-1e-12}" && pass "$1 row $2: $3 = $got (want $4)" \
      || fail "$1 row $2: $3 = '$got', want $4"
  else
    [ "$got" = "$4" ] && pass "$1 row $2: $3 = '$got'" || fail "$1 row $2: $3 = '$got', want '$4'"
  fi
}
check_cell "$agg" 1 n_seeds 4
check_cell "$agg" 1 n_done 4
check_cell "$agg" 1 n_packing 3
check_cell "$agg" 1 n_measured 3
check_cell "$agg" 1 phi_mean 0.36
check_cell "$agg" 1 phi_stderr 0.03785938897200183
check_cell "$agg" 1 Z_mean 3.1333333333333333
check_cell "$agg" 1 Z_stderr 0.1452966314513558
check_cell "$agg" 1 note ""
check_cell "$agg" 2 n_packing 0
check_cell "$agg" 2 phi_mean ""
check_cell "$agg" 2 Z_stderr ""
check_cell "$agg" 2 note no_packing
check_cell "$agg" 3 n_done 3
check_cell "$agg" 3 phi_mean 0.5
check_cell "$agg" 3 phi_stderr 0     # three equal values
check_cell "$agg" 3 note incomplete
sum=arith.results/summary.csv
check_cell "$sum" 4 packing 0
check_cell "$sum" 4 status done
check_cell "$sum" 9 status failed
check_cell "$sum" 9 phi ""
check_cell "$sum" 1 P_Z3 0.3
check_cell "$sum" 1 end "at rest (fake)"
grep -qF "fake: the run failed at step 42" arith.results/failures.txt \
  && pass "failures.txt has the failed case's stderr" || fail "failures.txt: $(cat arith.results/failures.txt)"
[ "$(wc -l <calls.log)" -eq 12 ] && pass "12 cases, 12 runs" || fail "runs: $(wc -l <calls.log)"

# The same command again, the failure fixed: only the failed case runs.
: >calls.log
FAKE_FIXED=1 run --deposit "$work/fake-deposit" -j 2 arith.cfg
expect "rerun after a failure" 0
[ "$(cat calls.log)" = "3 1" ] && pass "rerun: only the failed case ran again" \
  || fail "rerun ran: $(tr '\n' ';' <calls.log)"
check_cell "$sum" 9 status done
check_cell "$agg" 3 n_done 4
check_cell "$agg" 3 note ""
[ ! -e arith.results/failures.txt ] && pass "rerun: no failures.txt left" || fail "failures.txt left"
: >calls.log
ADEM_DEPOSIT=$work/fake-deposit run arith.cfg
expect "rerun of a complete sweep" 0
[ ! -s calls.log ] && pass "complete sweep: nothing runs again" || fail "ran: $(cat calls.log)"

# A second sweep in the same OUT while one runs is refused; SIGTERM stops
# the running cases (they would write a checkpoint) and the rest waits.
printf 'N = 30\nH = 20e-6\nU0 = 1\nseeds = 6\n' >slow.cfg
FAKE_SLEEP=20 ADEM_DEPOSIT=$work/fake-deposit "$tool" -j 2 slow.cfg >slow.out 2>slow.err &
pid=$!
for i in $(seq 1 200); do [ -e slow.results/cases.txt ] && break; sleep 0.02; done
ADEM_DEPOSIT=$work/fake-deposit run slow.cfg
expect "a second sweep in the same OUT" 1
stderr_has "a second sweep in the same OUT" "another adem-sweep (pid $pid) is running the sweep in 'slow.results'"
for i in $(seq 1 200); do [ "$(wc -l <calls.log)" -ge 2 ] && break; sleep 0.02; done
kill -TERM "$pid"
set +e
wait "$pid"
rc=$?
set -e
expect "SIGTERM to the sweep" 1
grep -qF "interrupted by signal 15: 0 of 6 cases done" slow.err \
  && pass "SIGTERM: says it was interrupted and how far it got" || fail "SIGTERM: $(cat slow.err)"
[ "$(column slow.results/summary.csv status)" = "pending pending pending pending pending pending " ] \
  && pass "SIGTERM: the summary says every case is pending" \
  || fail "SIGTERM: statuses $(column slow.results/summary.csv status)"
grep -qF "fake: stopped" slow.results/cases/0000/stderr.log && pass "SIGTERM reached the running cases" \
  || fail "SIGTERM did not reach case 0000: $(cat slow.results/cases/0000/stderr.log)"
ADEM_DEPOSIT=$work/fake-deposit run -q slow.cfg
expect "the interrupted sweep again" 0
[ "$(distinct slow.results/summary.csv status)" = "done" ] \
  && pass "the interrupted sweep completes" || fail "statuses: $(column slow.results/summary.csv status)"
[ ! -s "$work/out" ] && pass "-q: nothing on stdout" || fail "-q: stdout '$(cat "$work/out")'"

# On a terminal (script(1) gives it one): the progress line, rewritten
# in place; -q silences it.
if command -v script >/dev/null 2>&1; then
  printf 'N = 30\nH = 20e-6\nU0 = 1, 3\nseeds = 2, 3\n' >tty.cfg
  ADEM_DEPOSIT=$work/fake-deposit script -qec "'$tool' -j 2 tty.cfg" /dev/null >tty.txt 2>&1 || true
  grep -qF "cases done 0 / total 4, running 2, failed 0, ETA unknown" tty.txt &&
    grep -qF "cases done 4 / total 4, running 0, failed 0, ETA 0 s" tty.txt &&
    ! grep -q "^case 0000 done" tty.txt \
    && pass "on a terminal: one progress line, rewritten as cases finish" \
    || fail "on a terminal: $(tr '\r' '\n' <tty.txt | head -5)"
  rm -rf tty.results
  ADEM_DEPOSIT=$work/fake-deposit script -qec "'$tool' -q -j 2 tty.cfg" /dev/null >tty.txt 2>&1 || true
  [ ! -s tty.txt ] && pass "on a terminal, -q: nothing" || fail "-q on a terminal: $(head -c 200 tty.txt)"
else
  echo "skipped: the progress line on a terminal (no script(1))"
fi

# OUT that is not a sweep's, or not a directory.
mkdir foreign
echo data >foreign/notes.txt
ADEM_DEPOSIT=$work/fake-deposit run -o foreign one.cfg
expect "-o a foreign directory" 2
stderr_has "-o a foreign directory" "'foreign' exists and is not the directory of a sweep"
echo x >afile
ADEM_DEPOSIT=$work/fake-deposit run -o afile one.cfg
expect "-o a file" 1
stderr_has "-o a file" "cannot create the directory 'afile'"

# --- a small real sweep ---------------------------------------------------
# 4 cases of 0.1-0.5 s: N = 30 spheres in a 6 um box (a bed thick enough
# for a bulk slab), U0 = 0.5 and 1 m/s, seeds 1 and 2; adem-deposit found
# beside adem-sweep, OUT by default.
printf '# small\nN = 30\nH = 20e-6\nL = 6e-6\nU0 = 0.5, 1\nseeds = 2\n' >small.cfg
run -j 2 small.cfg
expect "small sweep" 0
stdout_has "small sweep" "4 cases: 4 done, 0 failed, 0 pending"
stderr_has "small sweep" "case 0000 done" "case 0003 done"
only_files "small sweep: OUT" small.results .lock aggregate.csv cases cases.txt summary.csv summary.h5
only_files "small sweep: a case" small.results/cases/0002 result.h5 result.json result.xdmf run.cfg stderr.log
sum=small.results/summary.csv
agg=small.results/aggregate.csv
[ "$(wc -l <"$sum")" -eq 5 ] && pass "summary.csv: a header and 4 rows" || fail "summary.csv: $(wc -l <"$sum") lines"
[ "$(wc -l <"$agg")" -eq 3 ] && pass "aggregate.csv: a header and 2 rows" || fail "aggregate.csv: $(wc -l <"$agg") lines"
header=$(head -1 "$sum")
missing=
for col in case group N U0 H L seed r_p w rebound restructure Ad end packing phi Z P_Z0 P_Z12 phi_bed Z_bed released left \
           held steps time wall_time moved_per_step steps_flight steps_bed_stepped steps_bed_asleep \
           adem_version status; do
  [[ ",$header," == *",$col,"* ]] || missing="$missing $col"
done
[ -z "$missing" ] && pass "summary.csv has every column asked for" || fail "summary.csv lacks$missing"
# the particle-steps by phase of a finished case: numbers, in flight > 0
phase=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
                 NR == 2 { print $col["steps_flight"], $col["steps_bed_stepped"], $col["moved_per_step"] }' "$sum")
read -r fl bed moved <<<"$phase"
awk -v a="$fl" -v b="$bed" -v m="$moved" 'BEGIN { exit !(a > 0 && b > 0 && m > 0) }' \
  && pass "summary.csv: particle-steps by phase of a finished case ($phase)" \
  || fail "summary.csv: particle-steps by phase '$phase'"
[[ ",$header," != *",output,"* && ",$header," != *",checkpoint,"* ]] \
  && pass "summary.csv: no per-case paths" || fail "summary.csv has output or checkpoint"
[ "$(column "$sum" case)" = "0000 0001 0002 0003 " ] && pass "summary: case ids" \
  || fail "summary: cases $(column "$sum" case)"
[ "$(column "$sum" U0)" = "0.5 0.5 1 1 " ] && [ "$(column "$sum" seed)" = "1 2 1 2 " ] \
  && pass "summary: U0 and seed per case" || fail "summary: U0/seed $(column "$sum" U0)"
[ "$(distinct "$sum" status)" = "done" ] && [ "$(distinct "$sum" packing)" = "1" ] \
  && [ "$(distinct "$sum" threads)" = "1" ] \
  && pass "summary: every case done, a packing, on one thread" || fail "summary: status/packing/threads"
[ "$(distinct "$sum" adem_version)" = "$("$deposit" --version | awk '{print $3}')" ] \
  && pass "summary: adem_version is adem-deposit's" || fail "summary: adem_version $(distinct "$sum" adem_version)"
[ "$(head -1 "$agg")" = "group,U0,n_seeds,n_done,n_packing,n_measured,phi_mean,phi_stderr,Z_mean,Z_stderr,note" ] \
  && pass "aggregate: group, the key that varies (U0), the statistics" || fail "aggregate header: $(head -1 "$agg")"
[ "$(column "$agg" n_seeds)" = "2 2 " ] && pass "aggregate: n_seeds 2" \
  || fail "aggregate: n_seeds $(column "$agg" n_seeds)"
# The aggregate recomputed from summary.csv.
for row in 1 2; do
  U0=$(cell "$agg" $row U0)
  for q in phi Z; do
    read -r mean err < <(awk -F, -v U0="$U0" -v q="$q" '
      NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "U0") u = i; if ($i == q) c = i }; next }
      $u == U0 { x[n++] = $c; s += $c }
      END { m = s / n; for (k = 0; k < n; k++) ss += (x[k] - m)^2
            printf "%.17g %.17g\n", m, sqrt(ss / (n - 1)) / sqrt(n) }' "$sum")
    near "$(cell "$agg" $row "${q}_mean")" "$mean" 1e-12 && near "$(cell "$agg" $row "${q}_stderr")" "$err" 1e-9 \
      && pass "aggregate U0 = $U0: $q mean and stderr as recomputed ($mean, $err)" \
      || fail "aggregate U0 = $U0: $q $(cell "$agg" $row "${q}_mean") $(cell "$agg" $row "${q}_stderr"), recomputed $mean $err"
  done
done
# CSV that pandas and gnuplot read: one header, the same number of fields
# on every line, no blanks around a comma, no quoted cells.
for f in "$sum" "$agg"; do
  if awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$f" && ! grep -qE ' ,|, |"' "$f"; then
    pass "$f: rectangular, comma-separated, no blanks or quotes"
  else
    fail "$f: not a plain CSV"
  fi
done
if command -v python3 >/dev/null 2>&1; then
  python3 - "$sum" "$agg" <<'EOF' && pass "python3 csv reads both tables as numbers" || fail "python3 csv"
import csv, sys
for path in sys.argv[1:]:
    rows = list(csv.DictReader(open(path)))
    assert rows and all(len(r) == len(rows[0]) for r in rows)
    for r in rows:
        for key in ("phi", "Z") if "phi" in r else ("phi_mean", "Z_mean"):
            float(r[key])
EOF
fi
# summary.h5: an HDF5 file; with h5dump, its columns are the CSV's.
if [ "$(head -c 8 small.results/summary.h5 | od -An -c | tr -d ' ')" = '211HDF\r\n032\n' ]; then
  pass "summary.h5 starts with the HDF5 signature"
else
  fail "summary.h5 is not an HDF5 file"
fi
if command -v h5dump >/dev/null 2>&1; then
  got=$(h5dump -w 0 -d /summary/phi -m %.6g small.results/summary.h5 |
        awk '/^ *\([0-9]+\):/ { sub(/^ *\([0-9]+\): */, ""); printf "%s", $0 }' | tr -d ' ')
  want=$(column "$sum" phi)
  want=${want% }
  want=${want// /,}
  [ "$got" = "$want" ] && pass "summary.h5 /summary/phi is summary.csv's phi" || fail "summary.h5 phi '$got', csv '$want'"
  h5dump -d /summary/group -d /aggregate/phi_mean -a /summary/columns small.results/summary.h5 >h5.txt
  grep -qF '"all", "all", "all", "all"' h5.txt && grep -qF "case,group,N," h5.txt \
    && pass "summary.h5: text columns as strings, the column order as an attribute" \
    || fail "summary.h5: $(head -c 300 h5.txt)"
fi
# run.cfg is an adem-deposit configuration that reads back.
"$deposit" --print-config -c small.results/cases/0001/run.cfg >cfg.txt 2>&1 \
  && grep -qE '^seed += 2$' cfg.txt && grep -qE '^threads += 1$' cfg.txt \
  && grep -qE '^checkpoint_seconds += 3[0e]' cfg.txt \
  && pass "run.cfg: adem-deposit reads it (seed 2, threads 1, checkpoint_seconds 30)" \
  || fail "run.cfg: $(head -c 300 cfg.txt)"

# A comment changes nothing; a changed value is another sweep: refused.
printf '# small, again\nN = 30\nH = 20e-6\nL = 6e-6\nU0 = 0.5, 1\nseeds = 2\n' >small.cfg
run -q small.cfg
expect "the sweep file with another comment" 0
printf '# small\nN = 30\nH = 20e-6\nL = 6e-6\nU0 = 0.5, 2\nseeds = 2\n' >small.cfg
run -q small.cfg
expect "a changed sweep file" 2
stderr_has "a changed sweep file" "'small.results/cases.txt' holds another sweep" "(case 0002)" \
  "has '$(printf '%-20s = 1' U0)" "gives '$(printf '%-20s = 2' U0)" "give another -o DIR"

# --- runs stopped at their time limit -------------------------------------
printf 'N = 30\nH = 20e-6\nL = 6e-6\ntime_limit = 2e-5\nseeds = 2\n' >limit.cfg
run -q limit.cfg
expect "sweep of runs stopped at their time limit" 0
[ "$(column limit.results/summary.csv packing)" = "0 0 " ] \
  && pass "time limit: packing 0 in summary.csv" || fail "time limit: packing $(column limit.results/summary.csv packing)"
[ "$(distinct limit.results/summary.csv end)" = "time limit reached" ] \
  && pass "time limit: end says so" || fail "time limit: end $(distinct limit.results/summary.csv end)"
check_cell limit.results/aggregate.csv 1 n_packing 0
check_cell limit.results/aggregate.csv 1 phi_mean ""
check_cell limit.results/aggregate.csv 1 note no_packing

# --- kill -9 of the whole process group, then the same command ----------
# 4 cases of about a second each (N = 100), a checkpoint every 10000 steps;
# killed as soon as the first checkpoint exists, so mid-run.
kill_cfg='N = 100\nH = 30e-6\nL = 8e-6\nU0 = 0.5, 1\nseeds = 2\ncheckpoint_every = 10000\n'
printf "$kill_cfg" >killed.cfg
printf "$kill_cfg" >whole.cfg
setsid "$tool" -j 2 -q killed.cfg >killed.out 2>&1 &
pid=$!
for i in $(seq 1 500); do
  ls killed.results/cases/*/result.ckpt.h5 >/dev/null 2>&1 && break
  sleep 0.02
done
sleep "0.0$((RANDOM % 5 + 1))"
kill -9 -- -"$pid" 2>/dev/null || true
set +e
wait "$pid" 2>/dev/null
set -e
ckpts=$(ls killed.results/cases/*/result.ckpt.h5 2>/dev/null | wc -l || true)
[ "$ckpts" -ge 1 ] && pass "kill -9: $ckpts case(s) had a checkpoint" || fail "kill -9: no checkpoint"
[ ! -e killed.results/summary.csv ] && pass "kill -9: no summary yet" || fail "kill -9: summary.csv written"
done_before=$(ls killed.results/cases/*/result.json 2>/dev/null | wc -l || true)
run -j 2 -q killed.cfg
expect "the killed sweep again" 0
[ "$(column killed.results/summary.csv status)" = "done done done done " ] \
  && pass "after kill -9: every case done, once" || fail "after kill -9: $(column killed.results/summary.csv status)"
resumed=$(cat killed.results/cases/*/stderr.log | grep -c -- '--- adem-sweep.*resuming from' || true)
[ "$resumed" -ge 1 ] && pass "after kill -9: $resumed case(s) resumed from a checkpoint" \
  || fail "after kill -9: nothing resumed: $(cat killed.results/cases/*/stderr.log)"
only_files "after kill -9: a case" killed.results/cases/0000 result.h5 result.json result.xdmf run.cfg stderr.log
run -j 2 -q whole.cfg
expect "the same sweep uninterrupted" 0
for q in phi Z steps time held; do
  a=$(column killed.results/summary.csv $q)
  b=$(column whole.results/summary.csv $q)
  [ "$a" = "$b" ] && pass "kill -9 and resume: $q as uninterrupted ($a)" || fail "kill -9: $q '$a', uninterrupted '$b'"
done
starts=$(cat killed.results/cases/*/stderr.log | grep -c -- '--- adem-sweep' || true)
run -j 2 -q killed.cfg
expect "the complete sweep again" 0
[ "$(cat killed.results/cases/*/stderr.log | grep -c -- '--- adem-sweep')" -eq "$starts" ] \
  && pass "a complete sweep runs nothing again" || fail "a complete sweep ran cases again"
echo "  ($done_before case(s) were done before the kill)"

# --- MPI ----------------------------------------------------------------
if ! "$tool" --help | grep -qF "built with MPI"; then
  echo "skipped: MPI (adem-sweep was built without MPI)"
elif ! command -v mpirun >/dev/null 2>&1; then
  echo "skipped: MPI (no mpirun)"
else
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  printf 'N = 30\nH = 20e-6\nL = 6e-6\nU0 = 0.5, 1\nseeds = 2\n' >mpi.cfg
  cp mpi.cfg serial.cfg
  run -j 1 -q serial.cfg
  expect "-j 1 sweep (for MPI)" 0
  set +e
  # Open MPI's own allocations (libmpi, libopen-pal and the components it
  # loads) outlive MPI_Finalize: under AddressSanitizer the leak check
  # would fail every rank at exit, so it is off for this run alone (the
  # address checks stay on; adem-sweep's own leaks are checked by the -j
  # runs above).
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    mpirun -n 2 --oversubscribe "$tool" -q mpi.cfg >mpi.out 2>&1
  rc=$?
  set -e
  expect "mpirun -n 2 adem-sweep" 0
  [ "$rc" -eq 0 ] || echo "$(head -c 600 mpi.out)"
  for q in case phi Z steps status; do
    a=$(column mpi.results/summary.csv $q)
    b=$(column serial.results/summary.csv $q)
    [ "$a" = "$b" ] && pass "MPI: $q as with -j 1 ($a)" || fail "MPI: $q '$a', -j 1 '$b'"
  done
  cmp -s mpi.results/aggregate.csv serial.results/aggregate.csv \
    && pass "MPI: aggregate.csv as with -j 1" || fail "MPI: aggregate.csv differs"
fi

finish
