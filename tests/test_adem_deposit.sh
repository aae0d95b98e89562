#!/usr/bin/env bash
# test_adem_deposit.sh -- tests of the adem-deposit command line.
#
#     test_adem_deposit.sh ADEM_DEPOSIT
#
# Checks that every bad input is refused with the right exit status (2: bad
# command line or configuration, nothing run; 1: a file cannot be read or
# written) and a message on stderr that names what is wrong and the value;
# that an output that cannot be created is refused before the simulation
# starts and leaves nothing behind; --help, --version, --help-config; the
# --print-config round trip; a tiny real deposition (.h5, .xdmf, no
# temporaries, --json that parses); and SIGINT/SIGTERM.  Ends with "N
# passed, M failed"; exits nonzero on any failure.  About 5 s.
#
# The bad inputs and what adem-deposit 0.1.0 answers (messages shortened
# with "..."; every one starts with "adem-deposit: "):
#
#   input (command line)        exit  message
#   foo=1                        2    command line: unknown key 'foo' (adem-deposit
#                                     --help-config lists the keys)
#   U0=abc                       2    command line: U0: 'abc' is not a number
#                                     (expected e.g. 2.5 or 1e-6)
#   N=-5                         2    command line: N: '-5' is not a whole number
#                                     (digits only, e.g. 4096)
#   N=1.5                        2    command line: N: '1.5' is not a whole number ...
#   dt=                          2    command line: dt: '' is not a number: the
#                                     value is empty
#   seed=1e3                     2    command line: seed: '1e3' is not a whole number ...
#   seed=99999999999999999999999 2    command line: seed: '9999...' is out of range:
#                                     too large
#   rho=nan                      2    command line: rho: 'nan' is not allowed: the
#                                     value must be a finite number
#   E=inf                        2    command line: E: 'inf' is not allowed: ...
#   wall_w=nan                   2    command line: wall_w: 'nan' is not allowed: ...
#   r_p=1e-6m                    2    command line: r_p: '1e-6m' is not a number:
#                                     unexpected 'm' after '1e-6'
#   U0                           2    command line: 'U0' is not key=value
#   threads=5000                 2    command line: threads: '5000' is out of range:
#                                     threads must be in [0, 4096]
#   break_rule=glue              2    command line: break_rule: 'glue' is out of
#                                     range: break_rule must be 'displacement' or 'load'
#   rebound=bounce               2    command line: rebound: 'bounce' is out of
#                                     range: rebound must be 'remove', 'rerelease'
#                                     or 'lid'
#   output=                      2    command line: output: '' is out of range: a
#                                     file name must not be empty
#   -o ' x.h5'                   2    --output: output: ' x.h5' is out of range: a
#                                     file name must not begin or end with a blank ...
#   U0=-1                        2    U0 = -1 is out of range: the impact speed (m/s)
#                                     must be > 0 and finite
#   E=0                          2    material.E = 0 is out of range: Young's modulus
#                                     (Pa) must be > 0 and finite
#   E=1e4                        2    w = 0.03 J/m^2 with E = 10000 Pa ... give a
#                                     neck reach delta_C = 3.9e-06 m = 3.9 r: ...
#                                     raise E or lower w
#   nu=0.5                       2    material.nu = 0.5 is out of range: the Poisson
#                                     ratio must be in (-1, 0.5)
#   nu=-1                        2    material.nu = -1 is out of range: ...
#   rho=-2500                    2    material.rho = -2500 is out of range: the
#                                     density (kg/m^3) must be > 0 and finite
#   theta_crit=1                 2    model.theta_crit = 1 is out of range: the
#                                     critical rolling angle (rad) must be in (0, 1)
#   mu_f=-0.1                    2    model.mu_f = -0.1 is out of range: the sliding
#                                     friction coefficient must be >= 0 and finite
#   w=-0.01                      2    model.w = -0.01 is out of range: the work of
#                                     adhesion (J/m^2) must be >= 0 and finite
#   alpha_n=-1                   2    model.alpha_n = -1 is out of range: the normal
#                                     damping coefficient must be >= 0 and finite
#   e_n=1.5                      2    e_n = 1.5 is out of range: the restitution
#                                     coefficient must be in (0, 1]
#   r_p=0                        2    r_p = 0 is out of range: the radius (m) must be
#                                     in (0, 1)
#   r_p=2                        2    r_p = 2 is out of range: ...
#   L=-1e-5                      2    L = -1e-05 is out of range: the box side (m)
#                                     must be in (0, 1) (or 0: 20 r_p)
#   H=1e-6                       2    H = 1e-06 m is too low: the release height must
#                                     exceed the diameter 2 r_p = 2e-06 m
#   g=-9.81                      2    gravity = -9.81 is out of range: g (m/s^2) must
#                                     be >= 0 and finite
#   N=0                          2    N = 0 is out of range: the number of spheres
#                                     must be in [1, 1e8]
#   release_interval=-1          2    release_interval = -1 is out of range: it must
#                                     be > 0 s (or 0: (H/U0)/50) and finite
#   top_gap=-1                   2    top_gap = -1 is out of range: ...
#   rest_window=-1               2    rest_window = -1 is out of range: ...
#   rest_energy_fraction=-1      2    rest_energy_fraction = -1 is out of range: ...
#   time_limit=-1                2    time_limit = -1 is out of range: ...
#   skin=-1                      2    skin = -1 is out of range: the Verlet skin (m)
#                                     must be >= 0 (0: 0.1 r_max) and finite
#   checkpoint_seconds=-1        2    checkpoint_seconds = -1 is out of range: ...
#   alpha_n=0.3 e_n=0.5          2    alpha_n and e_n both given: give one (e_n is
#                                     mapped to alpha_n)
#   N=200000                     2    N = 200000 spheres of radius 1e-06 m cannot fit
#                                     below the release height H = 8e-05 m in a 2e-05
#                                     x 2e-05 m box: even at random close packing
#                                     (0.64) at most 4889 fit; lower N or raise H or L
#   dt=1e-6                      2    dt = 1e-06 s cannot resolve a contact: the
#                                     contact time is T = 9.25286e-08 s and dt must be
#                                     in (0, T/10] = (0, 9.25286e-09] s (default T/50
#                                     = 1.85057e-09 s)
#   w=0                          2    rest_window = 0 needs adhesion: without it (w =
#                                     0) there is no oscillation period; give
#                                     rest_window in seconds
#   U0=1e300                     2    the contact time T = 0 s of two spheres of r_p =
#                                     1e-06 m (..., U0 = 1e+300 m/s) is not a usable
#                                     time scale in double precision (dt = T/50 = 0
#                                     s): change these values
#   rho=1e-300                   2    two spheres of r_p = 1e-06 m, rho = 1e-300
#                                     kg/m^3, ... are out of the range double
#                                     precision can handle (pair.m_eff = 0 ...)
#   rho=1e302                    2    the same, with pair.m_eff = inf
#   release_interval=1e308 N=2   2    time_limit resolved to inf s from the other
#                                     values, which is not usable ...
#   --frobnicate                 2    --frobnicate: unknown or ambiguous option (see
#                                     --help)
#   -zq                          2    -z: unknown option (see --help)
#   --json=1                     2    --json=1: the option takes no argument (see
#                                     --help)
#   -c (last)                    2    -c: missing argument (see --help)
#
#   input (configuration file)  exit  message
#   unknown key on line 2        2    F:2: unknown key 'frobnicate' (adem-deposit
#                                     --help-config lists the keys)
#   U0 given on lines 1 and 3    2    F:3: key 'U0' given twice in this file
#   "N 40" on line 2             2    F:2: 'N 40' is not 'key = value'
#   "U0 = fast  # m/s"           2    F:1: U0: 'fast' is not a number ...
#   a NUL byte on line 1         2    F:1: the line contains a NUL byte: not a text
#                                     file?
#   a 2 MiB file                 2    cannot read configuration 'F': it is larger
#                                     than 1048576 bytes, so not a configuration file
#   F does not exist             1    cannot read configuration 'F': No such file or
#                                     directory
#   F is a directory             1    cannot read configuration 'F': Is a directory
#
#   output (-o)                 exit  message
#   DIR/missing/x.h5             1    output: cannot write 'DIR/missing/x.h5': cannot
#                                     create a file in directory 'DIR/missing': No
#                                     such file or directory
#   DIR (a directory)            1    output: cannot write 'DIR': Is a directory
#   DIR/x.xdmf                   2    output: 'DIR/x.xdmf' is also the name of its
#                                     XDMF sidecar ...: give another extension
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

tool=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

source "$here/lib.sh"

# trim TEXT: TEXT without blanks at either end.
trim() {
  local s=$1
  s=${s#"${s%%[![:space:]]*}"}
  printf '%s' "${s%"${s##*[![:space:]]}"}"
}

# --- help and version ---------------------------------------------------
run --help
expect "--help" 0
stdout_has "--help" "Usage: adem-deposit" "--config FILE" "--output FILE" \
  "--print-config" "--help-config" "--json" "Exit status"
[ -s "$work/err" ] && fail "--help: stderr not empty" || pass "--help: stderr empty"

run --version
expect "--version" 0
if grep -qE '^adem-deposit \(adem\) [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+\+?|unknown)\)$' "$work/out"; then
  pass "--version: 'adem-deposit (adem) X.Y.Z (commit C)'"
else
  fail "--version: printed '$(cat "$work/out")'"
fi

run --help-config
expect "--help-config" 0
stdout_has "--help-config" "Configuration keys" "theta_crit" "rest_energy_fraction" \
  "snapshot_every" "J/m^2"

# --- bad command lines: the table ---------------------------------------
# EXIT | ARGUMENTS (split at blanks) | FRAGMENT [| FRAGMENT ...] of stderr.
# Every run has --print-config, so an input wrongly accepted prints the
# configuration and exits 0 instead of starting a simulation.
while IFS='|' read -r code args fragments; do
  code=$(trim "$code")
  case $code in '' | '#'*) continue ;; esac
  args=$(trim "$args")
  read -ra argv <<<"$args"
  run --print-config "${argv[@]}"
  expect "$args" "$code"
  IFS='|' read -ra frags <<<"$fragments"
  for f in "${frags[@]}"; do
    stderr_has "$args" "$(trim "$f")"
  done
  [ -s "$work/out" ] && fail "$args: stdout not empty" || true
done <<'EOF'
# malformed values: the key, the value as given, what is wrong
2 | foo=1                        | command line: unknown key 'foo' | --help-config
2 | U0=abc                       | command line: U0: 'abc' is not a number
2 | N=-5                         | N: '-5' is not a whole number
2 | N=1.5                        | N: '1.5' is not a whole number
2 | dt=                          | dt: '' is not a number: the value is empty
2 | seed=1e3                     | seed: '1e3' is not a whole number
2 | seed=99999999999999999999999 | seed: '99999999999999999999999' is out of range
2 | rho=nan                      | rho: 'nan' is not allowed
2 | E=inf                        | E: 'inf' is not allowed
2 | wall_w=nan                   | wall_w: 'nan' is not allowed
2 | r_p=1e-6m                    | r_p: '1e-6m' is not a number
2 | U0                           | 'U0' is not key=value
2 | threads=5000                 | threads: '5000' is out of range | [0, 4096]
2 | break_rule=glue              | break_rule: 'glue' is out of range | 'displacement' or 'load'
2 | rebound=bounce               | rebound: 'bounce' is out of range | 'remove', 'rerelease' or 'lid'
2 | restructure=some             | restructure: 'some' is out of range | 'dynamics' or 'none'
2 | L=4.2e-6                     | L_x = 4.2e-06 m is too small | at least 2 (2 r_max + delta_C + skin) = 4.21682e-06 m
2 | output=                      | output: '' is out of range
# out of range: the field, the value, the allowed range
2 | U0=-1                        | U0 = -1 is out of range | > 0
2 | E=0                          | E = 0 is out of range | Young's modulus
2 | E=1e4                        | neck reach delta_C | raise E or lower w
2 | E=1e-300                     | neck reach delta_C | E = 1e-300 Pa
2 | nu=0.5                       | nu = 0.5 is out of range | (-1, 0.5)
2 | nu=-1                        | nu = -1 is out of range | (-1, 0.5)
2 | rho=-2500                    | rho = -2500 is out of range | density
2 | theta_crit=1                 | theta_crit = 1 is out of range | (0, 1)
2 | mu_f=-0.1                    | mu_f = -0.1 is out of range | >= 0
2 | w=-0.01                      | w = -0.01 is out of range | work of adhesion
2 | alpha_n=-1                   | alpha_n = -1 is out of range | >= 0
2 | e_n=1.5                      | e_n = 1.5 is out of range | (0, 1]
2 | r_p=0                        | r_p = 0 is out of range | (0, 1)
2 | r_p=2                        | r_p = 2 is out of range
2 | L=-1e-5                      | L = -1e-05 is out of range
2 | H=1e-6                       | H = 1e-06 m is too low | 2 r_p
2 | g=-9.81                      | = -9.81 is out of range | g (m/s^2)
2 | N=0                          | N = 0 is out of range | [1, 1e8]
2 | release_interval=-1          | release_interval = -1 is out of range
2 | top_gap=-1                   | top_gap = -1 is out of range
2 | rest_window=-1               | rest_window = -1 is out of range
2 | rest_energy_fraction=-1      | rest_energy_fraction = -1 is out of range
2 | time_limit=-1                | time_limit = -1 is out of range
2 | rest_in_flight=1.5           | rest_in_flight = 1.5 is out of range | [0, 1]
2 | sleep=2                      | sleep = 2 is out of range | 0 (every sphere stepped) or 1
2 | sleep_speed=0                | sleep_speed = 0 is out of range | > 0
2 | sleep_force=-1               | sleep_force = -1 is out of range | > 0
2 | sleep_window=0.5             | sleep_window = 0.5 is out of range | [1, 1e9]
2 | skin=-1                      | skin = -1 is out of range
2 | checkpoint_seconds=-1        | checkpoint_seconds = -1 is out of range
# impossible combinations, and values double precision cannot carry
2 | alpha_n=0.3 e_n=0.5          | alpha_n and e_n both given
2 | N=200000                     | N = 200000 spheres | cannot fit below the release height | at most 4889 fit
2 | dt=1e-6                      | dt = 1e-06 s cannot resolve a contact | contact time is T =
2 | w=0                          | rest_window = 0 needs adhesion | w = 0
2 | U0=1e300                     | U0 = 1e+300 m/s | not a usable time scale
2 | rho=1e-300                   | rho = 1e-300 | out of the range double precision
2 | rho=1e302                    | rho = 1e+302 | out of the range double precision
2 | release_interval=1e308 N=2   | time_limit resolved to inf
# options
2 | --frobnicate                 | --frobnicate: unknown or ambiguous option
2 | -zq                          | -z: unknown option
2 | --json=1                     | --json=1: the option takes no argument
2 | -c                           | -c: missing argument
EOF

run --print-config -o ' x.h5'
expect "-o ' x.h5'" 2
stderr_has "-o ' x.h5'" "' x.h5'" "must not begin or end with a blank"

# --- bad configuration files --------------------------------------------
cfg=$work/run.cfg
# file_case NAME EXIT CONTENT FRAGMENT...: CONTENT (printf %b) as -c FILE.
file_case() {
  local name=$1 code=$2 content=$3
  shift 3
  printf '%b' "$content" >"$cfg"
  run --print-config -c "$cfg"
  expect "$name" "$code"
  stderr_has "$name" "$@"
}
file_case "unknown key in a file" 2 'N = 40\nfrobnicate = 3\n' \
  "$cfg:2: unknown key 'frobnicate'"
file_case "duplicate key in a file" 2 'U0 = 1\n\nU0 = 2\n' \
  "$cfg:3: key 'U0' given twice in this file"
file_case "line without '='" 2 '# a comment\nN 40\n' \
  "$cfg:2: 'N 40' is not 'key = value'"
file_case "malformed value in a file" 2 'U0 = fast  # m/s\n' \
  "$cfg:1: U0: 'fast' is not a number"
file_case "out of range in a file" 2 '# Poisson\nnu = 0.5\n' \
  "nu = 0.5 is out of range"
file_case "NUL byte in a file" 2 'seed = 1\0\n' \
  "$cfg:1: the line contains a NUL byte"
head -c 2097152 /dev/zero | tr '\0' '#' >"$cfg"
run --print-config -c "$cfg"
expect "a 2 MiB file" 2
stderr_has "a 2 MiB file" "'$cfg'" "larger than"

run --print-config -c "$work/no-such.cfg"
expect "missing configuration file" 1
stderr_has "missing configuration file" "cannot read configuration '$work/no-such.cfg'" \
  "No such file or directory"
mkdir "$work/cfgdir"
run --print-config -c "$work/cfgdir"
expect "configuration file is a directory" 1
stderr_has "configuration file is a directory" "'$work/cfgdir'" "Is a directory"

# A file with comments, blanks, CRLF and no final newline; the command
# line overrides it (and is not a duplicate).
printf '# run\r\n\n  U0 = 1.5   # m/s\r\n\tseed=7\nN = 40' >"$cfg"
run --print-config -c "$cfg" U0=2.5
expect "file with comments, command line overriding" 0
if grep -qE '^U0 += 2\.5( |$)' "$work/out" && grep -qE '^seed += 7$' "$work/out" &&
   grep -qE '^N += 40$' "$work/out"; then
  pass "command line overrides the file (U0 = 2.5), the file sets seed and N"
else
  fail "override: $(grep -E '^(U0|seed|N) ' "$work/out" | tr '\n' ';')"
fi

# --- --print-config round trip ------------------------------------------
for extra in "" "e_n=0.8 U0=2 break_rule=load seed=7 L=3e-5 threads=2"; do
  read -ra argv <<<"$extra"
  run --print-config "${argv[@]}"
  cp "$work/out" "$work/first.cfg"
  run --print-config -c "$work/first.cfg"
  expect "round trip '${extra:-defaults}'" 0
  if cmp -s "$work/first.cfg" "$work/out"; then
    pass "round trip '${extra:-defaults}': --print-config re-read prints the same"
  else
    fail "round trip '${extra:-defaults}': $(diff "$work/first.cfg" "$work/out" | head -5)"
  fi
done
keys=$("$tool" --help-config | awk 'NR > 2 && NF { print $1 }' | grep -vx e_n | sort)
printed=$(sed -n 's/^\([A-Za-z_0-9]*\) *= .*/\1/p' "$work/first.cfg" | sort)
[ "$keys" = "$printed" ] && pass "--print-config prints every key but e_n" \
  || fail "--print-config keys differ from --help-config: $(diff <(echo "$keys") <(echo "$printed") | head -4)"

# --- outputs that cannot be created: exit 1, before the simulation ------
# The default run (N = 1000) takes minutes, so finishing within a few
# seconds shows that nothing was simulated.
mkdir "$work/bad"
# timed_run ARGS...: run, and sets secs to the wall time in seconds.
timed_run() {
  local t0 t1
  t0=$(date +%s%N)
  run "$@"
  t1=$(date +%s%N)
  secs=$(( (t1 - t0) / 1000000000 ))
}
timed_run -q -o "$work/bad/missing/x.h5"
expect "-o into a missing directory" 1
stderr_has "-o into a missing directory" "'$work/bad/missing/x.h5'" \
  "No such file or directory"
[ "$secs" -lt 3 ] && pass "missing directory: refused in ${secs} s, before the run" \
  || fail "missing directory: took ${secs} s (a simulation ran?)"
[ -s "$work/out" ] && fail "missing directory: stdout not empty" \
  || pass "missing directory: no summary printed"

timed_run -q -o "$work/bad"
expect "-o naming a directory" 1
stderr_has "-o naming a directory" "'$work/bad'" "Is a directory"
[ "$secs" -lt 3 ] && pass "directory: refused in ${secs} s, before the run" \
  || fail "directory: took ${secs} s"

timed_run -q -o "$work/bad/x.xdmf"
expect "-o naming what would be its XDMF sidecar" 2
stderr_has "-o x.xdmf" "'$work/bad/x.xdmf'" "XDMF sidecar"
only_files "failed outputs" "$work/bad"

# --- a tiny real deposition ---------------------------------------------
mkdir "$work/run"
run -q --json N=40 H=20e-6 -o "$work/run/t.h5"
expect "tiny deposition" 0
only_files "tiny deposition" "$work/run" t.h5 t.xdmf
if [ "$(head -c 8 "$work/run/t.h5" | od -An -c | tr -d ' ')" = '211HDF\r\n032\n' ]; then
  pass "t.h5 starts with the HDF5 signature"
else
  fail "t.h5 is not an HDF5 file"
fi
grep -qF 't.h5:/particles/position' "$work/run/t.xdmf" &&
  grep -qF 'NumberOfElements="40"' "$work/run/t.xdmf" \
  && pass "t.xdmf points at t.h5's 40 positions" || fail "t.xdmf: $(head -c 300 "$work/run/t.xdmf")"
# json_ok FILE KEY...: FILE is JSON (python3 if present) and has each key.
json_ok() {
  local file=$1 key
  shift
  if command -v python3 >/dev/null 2>&1; then
    if python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$file" 2>/dev/null; then
      pass "--json: parses (python3)"
    else
      fail "--json: does not parse: $(head -c 300 "$file")"
    fi
  fi
  for key in "$@"; do
    grep -qF "\"$key\":" "$file" && pass "--json: has \"$key\"" \
      || fail "--json: no \"$key\""
  done
}
json_ok "$work/out" N Ad dt steps end packing rebound released left held in_flight reflected \
  rereleased phi Z contacts particle_steps moved_per_step output
grep -qE '"rebound": "remove",' "$work/out" && pass "--json: the default rebound rule is remove" \
  || fail "--json: rebound is not remove"
grep -qE '"packing": true,' "$work/out" && pass "--json: a run at rest is a packing" \
  || fail "--json: packing is not true: $(grep -E '"(end|packing)"' "$work/out" | tr '\n' ' ')"
grep -qE '"N": 40,' "$work/out" && pass "--json: N = 40" || fail "--json: N is not 40"
# the commit that made the result, in the JSON, as -V says it
commit=$("$tool" -V | sed -n 's/.*(commit \(.*\))$/\1/p')
grep -qF "\"adem_commit\": \"$commit\"," "$work/out" && [ -n "$commit" ] \
  && pass "--json: adem_commit is the commit -V names ($commit)" \
  || fail "--json: adem_commit is not '$commit': $(grep adem_commit "$work/out")"

# restructure=none: the ballistic limit, placed without time steps.
run -q --json N=300 restructure=none -o "$work/run/b.h5"
expect "restructure=none" 0
json_ok "$work/out" restructure phi_bed Z_bed
grep -qE '"restructure": "none",' "$work/out" && grep -qE '"steps": 0,' "$work/out" &&
  grep -qE '"packing": true,' "$work/out" && grep -qF '"end": "placed' "$work/out" \
  && pass "restructure=none: placed, a packing, no steps" \
  || fail "restructure=none: $(grep -E '"(restructure|steps|end|packing)"' "$work/out" | tr '\n' ' ')"
# every sphere touches exactly one thing on landing: contacts = N
grep -qE '"contacts": ([0-9]+),' "$work/out" &&
  c=$(sed -nE 's/.*"contacts": ([0-9]+),.*/\1/p' "$work/out") &&
  cw=$(sed -nE 's/.*"wall_contacts": ([0-9]+),.*/\1/p' "$work/out") &&
  [ $((c + cw)) -eq 300 ] && pass "restructure=none: one contact per sphere ($c + $cw)" \
  || fail "restructure=none: contacts ${c:-?} + wall ${cw:-?} != 300"

# A file name that JSON must escape.
mkdir "$work/we\"ird\\dir"
run -q --json N=40 H=20e-6 -o "$work/we\"ird\\dir/t.h5"
expect "tiny deposition into a name with '\"' and '\\'" 0
json_ok "$work/out" output
if command -v python3 >/dev/null 2>&1; then
  got=$(python3 -c 'import json, sys; print(json.load(sys.stdin)["output"])' <"$work/out" 2>/dev/null || true)
  [ "$got" = "$work/we\"ird\\dir/t.h5" ] && pass "--json: output name read back exactly" \
    || fail "--json: output read back as '$got'"
fi

# A run that stops at its time limit is no packing, and says so.
run -q --json N=40 H=20e-6 time_limit=2e-5 -o "$work/run/limit.h5"
expect "run stopped at its time limit" 0
grep -qE '"packing": false,' "$work/out" && pass "time limit: --json packing false" \
  || fail "time limit: packing is not false"
stderr_has "time limit" "stopped at its time limit" "holds no packing"
run -q N=40 H=20e-6 time_limit=2e-5 -o "$work/run/limit.h5"
stdout_has "time limit" "NOT A PACKING"

# --- SIGINT and SIGTERM -------------------------------------------------
# The run stops at the end of its current steps with a message, exit 1;
# no result (.h5, .xdmf) and no temporary is left; the checkpoint it
# writes to resume from is the one file there.
for sig in INT TERM; do
  dir=$work/sig-$sig
  mkdir "$dir"
  set +e
  "$tool" threads=1 -q -o "$dir/t.h5" >"$work/out" 2>"$work/err" &
  pid=$!
  set -e
  sleep 1
  kill -"$sig" "$pid"
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid"
    fail "SIG$sig: still running 10 s after the signal"
  fi
  set +e
  wait "$pid"
  rc=$?
  set -e
  expect "SIG$sig" 1
  stderr_has "SIG$sig" "interrupted by signal $(kill -l "$sig")" "--resume"
  only_files "SIG$sig" "$dir" t.ckpt.h5
done

finish
