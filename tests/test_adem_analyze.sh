#!/usr/bin/env bash
# test_adem_analyze.sh -- tests of adem-analyze (tools/adem-analyze.c).
#
#     test_adem_analyze.sh ADEM_ANALYZE ADEM_DEPOSIT H5_MUTATE
#
# Makes a small packing with ADEM_DEPOSIT (about a second) and checks that
# adem-analyze gives exactly adem-deposit's phi, Z and P(Z) in the default
# slab, that a custom slab and --profile-csv and --forces work, that bad
# options exit 2 before the file is read, and that hostile inputs -- a
# missing file, a directory, an empty file, random bytes, truncated copies,
# an HDF5 file from another program, and copies damaged one way each by
# H5_MUTATE (tests/h5_mutate.c: a dataset or attribute missing, of the
# wrong shape or type, or holding values that make no sense) -- are each
# refused with exit status 1 and a message naming the problem, never a
# crash (status >= 128) and never HDF5's own error dump.  Ends with
# "N passed, M failed"; exits nonzero on any failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Under AddressSanitizer, ASan's own SEGV handler would turn HDF5's crash
# on a damaged file (see 'attribute header that crashes HDF5' below) into
# an ordinary exit, hiding the crash that adem-analyze's isolation must
# catch; let the crash be a crash.  (Instrumented checks are unaffected.)
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0"

# Absolute paths: adem-deposit runs in the work directory.
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
tool=$(abs "$1")
deposit=$(abs "$2")
mutate=$(abs "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

source "$here/lib.sh"

# json KEY [FILE]: the value of "KEY": in a JSON summary, as printed.
json() {
  sed -n "s/^ *\"$1\": \\(.*\\)\$/\\1/p" "${2:-$work/out}" | head -n 1 | sed 's/,$//'
}

# same NAME GOT WANT: two strings are equal.
same() {
  if [ "$2" = "$3" ]; then
    pass "$1: $2"
  else
    fail "$1: got '$2', want '$3'"
  fi
}

# ---------------------------------------------------------------------
# A small packing: 60 spheres in a 10 r_p box, so that the bed is thick
# enough to have a bulk slab (with the default L = 20 r_p it has none).
# ---------------------------------------------------------------------
result=$work/r.h5
set +e
(cd "$work" && "$deposit" N=60 H=25e-6 L=10e-6 threads=1 -q --json -o "$result") \
  >"$work/deposit.json" 2>"$work/deposit.err"
drc=$?
set -e
if [ "$drc" -ne 0 ] || [ "$(json phi "$work/deposit.json")" = null ]; then
  fail "adem-deposit made no usable packing (exit $drc): $(head -c 300 "$work/deposit.err")"
  echo "$passed passed, $failed failed"
  exit 1
fi
pass "adem-deposit made a packing with a bulk slab"

# ---------------------------------------------------------------------
# The default slab: exactly adem-deposit's numbers.
# ---------------------------------------------------------------------
run --json "$result"
expect "default slab" 0
for key in phi Z; do
  mine=$(json "$key")
  same "default slab: $key as adem-deposit prints it (%.6g)" \
    "$(printf '%.6g' "$mine")" "$(json "$key" "$work/deposit.json")"
done
for key in n_in_slab contacts wall_contacts; do
  same "default slab: $key" "$(json "$key")" "$(json "$key" "$work/deposit.json")"
done
same "default slab: the limits" \
  "$(json slab | tr -d '[] ' | tr ',' '\n' | xargs printf '%.6g\n' | paste -sd,)" \
  "$(json slab "$work/deposit.json" | tr -d '[] ')"
# P(Z): adem-deposit prints 13 entries (the last is Z >= 12), adem-analyze
# Z_max + 1; the common entries agree and the rest of adem-deposit's are 0.
mine=$(json P_Z | tr -d '[] ' | tr ',' '\n' | xargs printf '%.6g\n' | paste -sd,)
theirs=$(json P_Z "$work/deposit.json" | tr -d '[] ')
if [[ "$theirs" == "$mine"* ]] && [ -z "$(echo "${theirs#"$mine"}" | tr -d ',0')" ]; then
  pass "default slab: P(Z) = [$mine]"
else
  fail "default slab: P(Z) [$mine], adem-deposit [$theirs]"
fi
# All digits: the file's own /analysis, written from the same doubles.
stored=$(json stored_analysis)
same "default slab: phi identical to the file's /analysis" \
  "$(echo "$stored" | sed 's/.*"phi": \([^,]*\),.*/\1/')" "$(json phi)"
same "default slab: Z identical to the file's /analysis" \
  "$(echo "$stored" | sed 's/.*"Z": \([^}]*\)}.*/\1/')" "$(json Z)"
same "default slab: slab_default" "$(json slab_default)" true
default_phi=$(json phi)
default_Z=$(json Z)
z_top=$(json z_top)

run "$result"
expect "text output" 0
if grep -q "volume fraction phi *$(printf '%.6g' "$default_phi")\$" "$work/out" &&
   grep -q "(identical)" "$work/out" && grep -q "P(Z)" "$work/out"; then
  pass "text output: phi, P(Z) and 'identical' to the file's analysis"
else
  fail "text output: $(cat "$work/out")"
fi

# The default ends given explicitly go through other code (GSL's quantile
# called here, not in the library) and must give the same doubles.
run --json --z-lo-radii 4 --z-hi-quantile 0.9 "$result"
expect "--z-lo-radii 4 --z-hi-quantile 0.9" 0
same "explicit default ends: phi" "$(json phi)" "$default_phi"
same "explicit default ends: Z" "$(json Z)" "$default_Z"
same "explicit default ends: slab_default" "$(json slab_default)" false

# ---------------------------------------------------------------------
# A custom slab.
# ---------------------------------------------------------------------
run --json --z-lo 2e-6 --z-hi 6e-6 "$result"
expect "--z-lo 2e-6 --z-hi 6e-6" 0
same "custom slab: limits" "$(json slab)" "[2e-06, 6e-06]"
same "custom slab: limits in r_p" "$(json slab_over_r_p)" "[2, 6]"
if awk -v p="$(json phi)" -v d="$default_phi" -v n="$(json n_in_slab)" \
     'BEGIN { exit !(p > 0 && p < 1 && p != d && n > 0) }'; then
  pass "custom slab: phi = $(json phi) in (0, 1), not the default's; $(json n_in_slab) particles"
else
  fail "custom slab: phi $(json phi), n_in_slab $(json n_in_slab)"
fi
run --json --z-hi 5e-6 "$result"
expect "--z-hi alone (default bottom)" 0
same "--z-hi alone: limits" "$(json slab)" "[4e-06, 5e-06]"

# A slab above the bed, and a slab with nothing in it: exit 1.
run --z-lo 1e-3 "$result"
expect "slab above the bed (empty)" 1
stderr_has "slab above the bed" "the slab is empty"
run --z-lo 1e-3 --z-hi 2e-3 "$result"
expect "slab without particles" 1
stderr_has "slab without particles" "no particle"

# ---------------------------------------------------------------------
# The profile.
# ---------------------------------------------------------------------
mkdir "$work/p"
run --json --profile-csv "$work/p/phi.csv" "$result"
expect "--profile-csv" 0
bins=$(json profile | sed 's/.*"bins": \([0-9]*\),.*/\1/')
if [ -f "$work/p/phi.csv" ] &&
   [ "$(head -n 1 "$work/p/phi.csv")" = "z_lo_m,z_hi_m,z_mid_over_r_p,phi" ] &&
   [ "$(($(wc -l <"$work/p/phi.csv") - 1))" = "$bins" ]; then
  pass "--profile-csv: header and $bins rows"
else
  fail "--profile-csv: file $(head -n 2 "$work/p/phi.csv" 2>/dev/null), bins $bins"
fi
# phi in [0, 1]; bins of r_p/2 from the substrate, contiguous, the last
# reaching above the highest sphere; sum(phi) dz L^2 is the volume of the
# 60 spheres of r_p = 1 um less the small lenses of the ones pressed into
# the substrate (below it, in no bin): 0 <= 1 - V / V_60 < 1e-3.
if awk -F, -v top="$z_top" 'NR == 1 { next }
     { if ($4 < 0 || $4 > 1 || $4 != $4 + 0) bad = bad " phi " $4
       if (NR == 2 && $1 != 0) bad = bad " first z_lo " $1
       if (NR > 2 && $1 != prev) bad = bad " gap at " $1
       if ($2 - $1 < 0.4999e-6 || $2 - $1 > 0.5001e-6) bad = bad " width " $2 - $1
       prev = $2; last_lo = $1; last_hi = $2; sum += $4 * ($2 - $1) }
     END { V = sum * 1e-5 * 1e-5; want = 60 * 4 / 3 * 3.141592653589793 * 1e-18
           if (!(last_lo < top && last_hi >= top)) bad = bad " last bin " last_lo "-" last_hi " top " top
           if (!(1 - V / want >= 0 && 1 - V / want < 1e-3)) bad = bad " volume " V " want " want
           if (bad != "") { print bad; exit 1 } }' "$work/p/phi.csv" >"$work/awk"; then
  pass "--profile-csv: phi in [0, 1], bins cover the bed, volume of the 60 spheres"
else
  fail "--profile-csv: $(cat "$work/awk")"
fi
# The mean of phi over all bins is the phi of the slab they cover.
profile_top=$(tail -n 1 "$work/p/phi.csv" | cut -d, -f2)
mean=$(awk -F, 'NR > 1 { s += $4; n++ } END { printf "%.15g", s / n }' "$work/p/phi.csv")
run --json --z-lo 0 --z-hi "$profile_top" "$result"
if awk -v a="$mean" -v b="$(json phi)" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-12 * b) }'; then
  pass "--profile-csv: mean phi of the bins = slab phi of [0, $profile_top] ($mean)"
else
  fail "--profile-csv: mean phi of the bins $mean, slab phi $(json phi)"
fi
if [ "$(ls -A "$work/p")" = "phi.csv" ]; then
  pass "--profile-csv: no temporaries left"
else
  fail "--profile-csv: directory holds $(ls -A "$work/p")"
fi
run --json --profile-csv "$work/p/fine.csv" --bin 2.5e-7 "$result"
expect "--bin 2.5e-7" 0
if [ "$(json profile | sed 's/.*"bins": \([0-9]*\),.*/\1/')" -ge $((2 * bins - 1)) ]; then
  pass "--bin 2.5e-7: twice the bins"
else
  fail "--bin 2.5e-7: $(json profile)"
fi
run --profile-csv "$work/no-such-dir/phi.csv" "$result"
expect "--profile-csv into a missing directory" 1
stderr_has "--profile-csv into a missing directory" "no-such-dir/phi.csv"

# ---------------------------------------------------------------------
# Forces.
# ---------------------------------------------------------------------
run --json --forces "$result"
expect "--forces" 0
forces=$(sed -n '/"forces"/,/]}/p' "$work/out" | tr -d '\n ')
pairs=$(echo "$forces" | sed 's/.*"pair_contacts":\([0-9]*\),.*/\1/')
counted=$(echo "$forces" | sed 's/.*"counts":\[\([^]]*\)\].*/\1/' | tr ',' '+')
same "--forces: every particle-particle contact in a bin" "$((counted))" "$pairs"
same "--forces: pair contacts = contacts" "$pairs" "$(json contacts)"
run --forces --force-bin 0.05 "$result"
expect "--forces --force-bin 0.05" 0

# ---------------------------------------------------------------------
# A contact not held (in_contact = 0) does not count.
# ---------------------------------------------------------------------
cp "$result" "$work/held.h5"
"$mutate" "$work/held.h5" set /contacts/in_contact 0 0
run --json "$work/held.h5"
expect "one contact not held" 0
same "one contact not held: one contact fewer" \
  "$(($(json contacts) + $(json wall_contacts)))" \
  "$(($(json contacts "$work/deposit.json") + $(json wall_contacts "$work/deposit.json") - 1))"

# ---------------------------------------------------------------------
# Help, version, bad options: exit 2, before the file is read.
# ---------------------------------------------------------------------
run --help
expect "--help" 0
grep -q "Usage: adem-analyze" "$work/out" && pass "--help: usage" || fail "--help: $(head -n 2 "$work/out")"
run --version
expect "--version" 0

nofile=$work/does-not-exist.h5
bad() {  # bad NAME TEXT ARGS...: exit 2 and TEXT on stderr
  local name=$1 text=$2
  shift 2
  run "$@"
  expect "$name" 2
  stderr_has "$name" "$text"
}
bad "no file" "no RESULT.h5" --json
bad "two files" "one RESULT.h5 only" "$result" "$result"
bad "--z-lo abc" "--z-lo: 'abc'" --z-lo abc "$nofile"
bad "--z-hi nan" "--z-hi: 'nan'" --z-hi nan "$nofile"
bad "--z-hi 1e999" "--z-hi: '1e999'" --z-hi 1e999 "$nofile"
bad "--z-lo above --z-hi" "--z-lo must be below --z-hi" --z-lo 5e-6 --z-hi 3e-6 "$nofile"
bad "--z-lo with --z-lo-radii" "give one" --z-lo 1e-6 --z-lo-radii 2 "$nofile"
bad "--z-hi with --z-hi-quantile" "give one" --z-hi 1e-6 --z-hi-quantile 0.5 "$nofile"
bad "--z-lo-radii -1" "--z-lo-radii: '-1' is out of range" --z-lo-radii -1 "$nofile"
bad "--z-hi-quantile 0" "--z-hi-quantile: '0' is out of range" --z-hi-quantile 0 "$nofile"
bad "--z-hi-quantile 1.5" "--z-hi-quantile: '1.5' is out of range" --z-hi-quantile 1.5 "$nofile"
bad "--bin 0" "--bin: '0' is out of range" --profile-csv "$work/x.csv" --bin 0 "$nofile"
bad "--bin without --profile-csv" "applies only to --profile-csv" --bin 1e-7 "$nofile"
bad "--force-bin -1" "--force-bin: '-1' is out of range" --forces --force-bin -1 "$nofile"
bad "--force-bin without --forces" "applies only to --forces" --force-bin 0.1 "$nofile"
bad "--profile-csv ''" "not a file name" --profile-csv "" "$nofile"
bad "unknown option" "--frobnicate" --frobnicate "$nofile"
bad "missing argument" "requires an argument" "$nofile" --z-lo
bad "--forces=1" "does not take an argument" --forces=1 "$nofile"

# ---------------------------------------------------------------------
# Hostile inputs: exit 1 with a message, never a crash.
# ---------------------------------------------------------------------
hostile() {  # hostile NAME FILE TEXT...: exit 1, each TEXT on stderr
  local name=$1 file=$2
  shift 2
  run "$file"
  if [ "$rc" -ge 128 ]; then
    fail "$name: crashed (exit $rc, signal $((rc - 128)))"
    return
  fi
  expect "$name" 1
  stderr_has "$name" "$@"
  if grep -q "HDF5-DIAG" "$work/err"; then
    fail "$name: HDF5 printed its own error stack"
  fi
}

# damaged NAME TEXT OPERATION...: a copy of the result damaged by
# h5_mutate, refused with TEXT.
n_damaged=0
damaged() {
  local name=$1 text=$2
  shift 2
  n_damaged=$((n_damaged + 1))
  local copy=$work/damaged$n_damaged.h5
  cp "$result" "$copy"
  if ! "$mutate" "$copy" "$@" 2>"$work/mutate.err"; then
    fail "$name: h5_mutate $*: $(cat "$work/mutate.err")"
    return
  fi
  hostile "$name" "$copy" "$text"
}

size=$(wc -c <"$result")
: >"$work/empty.h5"
head -c 4096 /dev/urandom >"$work/random.h5"
{ printf '\211HDF\r\n\032\n'; head -c 4088 /dev/urandom; } >"$work/signature-then-noise.h5"
head -c $((size / 2)) "$result" >"$work/half.h5"
head -c 100 "$result" >"$work/head100.h5"
head -c $((size - 1)) "$result" >"$work/one-byte-short.h5"
mkdir "$work/dir.h5"
"$mutate" "$work/foreign.h5" new

hostile "missing file" "$nofile" "does-not-exist.h5" "No such file"
hostile "a directory" "$work/dir.h5" "is a directory"
hostile "empty file" "$work/empty.h5" "empty.h5" "is empty"
hostile "random bytes" "$work/random.h5" "is not an HDF5 file"
hostile "HDF5 signature then noise" "$work/signature-then-noise.h5" "not a readable HDF5 file"
hostile "truncated to half" "$work/half.h5" "truncated"
hostile "truncated to 100 bytes" "$work/head100.h5" "truncated"
hostile "one byte short" "$work/one-byte-short.h5" "truncated"
hostile "HDF5 from another program" "$work/foreign.h5" \
  "attribute 'configuration' of / is missing" "no 'creator' attribute"
if [ "$(id -u)" -ne 0 ]; then
  cp "$result" "$work/unreadable.h5"
  chmod 000 "$work/unreadable.h5"
  hostile "unreadable file" "$work/unreadable.h5" "Permission denied"
fi

damaged "no /particles/radius" "dataset /particles/radius is missing" \
  delete /particles/radius
damaged "no /particles/position" "dataset /particles/position is missing" \
  delete /particles/position
damaged "no group /contacts" "there is no group /contacts" delete /contacts
damaged "no /contacts/in_contact" "dataset /contacts/in_contact is missing" \
  delete /contacts/in_contact
damaged "no configuration" "attribute 'configuration' of / is missing" \
  delete @configuration
damaged "position n x 2" "/particles/position has shape 60 x 2; expected n x 3" \
  replace /particles/position f64 60 2
damaged "position 1-D" "/particles/position has shape 180; expected n x 3" \
  replace /particles/position f64 180 1
damaged "radius too short" "/particles/radius has 59 rows; expected 60" \
  replace /particles/radius f64 59 1
damaged "radius of integers" \
  "/particles/radius holds integers; expected floating-point numbers" \
  replace /particles/radius i32 60 1
damaged "contact indices as floats" \
  "/contacts/i holds floating-point numbers; expected integers" \
  replace /contacts/i f64 "$(($(json contacts "$work/deposit.json") + $(json wall_contacts "$work/deposit.json")))" 1
damaged "radius is a group" "/particles/radius is a group, not a dataset" \
  mkgroup /particles/radius
damaged "/particles is a dataset" "/particles is a dataset, not a group" \
  replace /particles f64 3 1
damaged "NaN position" "/particles/position[1]" set /particles/position 5 nan
damaged "negative radius" "/particles/radius[3] = -1e-06 is not a radius" \
  set /particles/radius 3 -1e-6
damaged "zero radius" "/particles/radius[7] = 0 is not a radius" \
  set /particles/radius 7 0
damaged "centre below the substrate" "below the substrate" \
  set /particles/position 2 -1e-6
damaged "contact index out of range" "/contacts/i[0] = 1000 is out of range" \
  set /contacts/i 0 1000
damaged "contact partner out of range" "/contacts/j[1] = 60 is out of range" \
  set /contacts/j 1 60
damaged "in_contact 0.5" "/contacts/in_contact[0] = 0.5: expected 0 or 1" \
  set /contacts/in_contact 0 0.5
damaged "configuration without L" "has no 'L = ...' line" \
  text configuration "r_p = 1e-06"
damaged "configuration without r_p" "has no 'r_p = ...' line" \
  text configuration "L = 1e-05"
damaged "L not a number" "'L = 1e-5m' is not a number" \
  text configuration "L = 1e-5m
r_p = 1e-06"
damaged "L negative" "'L = -1e-05' is out of range" \
  text configuration "L = -1e-05
r_p = 1e-06"
damaged "configuration a number" \
  "attribute 'configuration' of / holds floating-point numbers; expected strings" \
  number configuration 3.5

# A contact joining a particle to itself (two changes).
cp "$result" "$work/self.h5"
"$mutate" "$work/self.h5" set /contacts/i 0 5
"$mutate" "$work/self.h5" set /contacts/j 0 5
hostile "contact of a particle with itself" "$work/self.h5" "joins particle 5 to itself"
# A contact listed twice: contact 1 made a copy of contact 0, ends swapped.
cp "$result" "$work/twice.h5"
"$mutate" "$work/twice.h5" set /contacts/i 0 3
"$mutate" "$work/twice.h5" set /contacts/j 0 4
"$mutate" "$work/twice.h5" set /contacts/i 1 4
"$mutate" "$work/twice.h5" set /contacts/j 1 3
hostile "a contact listed twice" "$work/twice.h5" "contacts 0 and 1" "both join particles 3 and 4"
# Who wrote it, when that explains the failure.
cp "$result" "$work/other.h5"
"$mutate" "$work/other.h5" text creator someone-else
"$mutate" "$work/other.h5" delete /particles/radius
hostile "another creator" "$work/other.h5" "was written by 'someone-else'"
# NaN force: only read with --forces.
cp "$result" "$work/force.h5"
"$mutate" "$work/force.h5" set /contacts/normal_force 0 nan
run "$work/force.h5"
expect "NaN force without --forces (not read)" 0
run --forces "$work/force.h5"
expect "NaN force with --forces" 1
stderr_has "NaN force with --forces" "/contacts/normal_force[0] = nan is not finite"

# A damaged attribute header that HDF5 1.10 does not check: the high byte
# of the datatype size in the message of attribute 'configuration' (three
# bytes before its name) set to 0xff makes HDF5 copy 65 kB from a short
# buffer and crash.  adem-analyze reads in a child process first, so this
# is exit 1 with a message (a later HDF5 may refuse the file itself).
cp "$result" "$work/crash.h5"
offset=$(grep -obUaP "configuration\x00" "$work/crash.h5" | head -n 1 | cut -d: -f1)
printf '\377' | dd of="$work/crash.h5" bs=1 seek=$((offset - 3)) conv=notrunc status=none
hostile "attribute header that crashes HDF5" "$work/crash.h5" "crash.h5"
if grep -q "crashed the HDF5 library" "$work/err"; then
  pass "attribute header that crashes HDF5: the crash was caught"
else
  pass "attribute header that crashes HDF5: HDF5 refused it ($(head -c 120 "$work/err"))"
fi

# Copies with a few bytes changed anywhere (not truncated): HDF5 itself
# can crash on such a file, which adem-analyze must turn into exit 1 with
# a message.  Deterministic: the same bytes on every run.
RANDOM=2385
crashes=0
bad_exits=""
for t in $(seq 1 40); do
  cp "$result" "$work/fuzz.h5"
  for k in 1 2 3 4; do
    pos=$(((RANDOM * 32768 + RANDOM) % size))
    printf "\\$(printf '%03o' $((RANDOM % 256)))" |
      dd of="$work/fuzz.h5" bs=1 seek="$pos" conv=notrunc status=none
  done
  run --forces "$work/fuzz.h5"
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
    bad_exits="$bad_exits $rc"
  elif [ "$rc" -eq 1 ] && ! [ -s "$work/err" ]; then
    bad_exits="$bad_exits silent-1"
  fi
  grep -q "crashed the HDF5 library" "$work/err" && crashes=$((crashes + 1))
done
if [ -z "$bad_exits" ]; then
  pass "40 copies with 4 random bytes each: exit 0 or 1 with a message ($crashes caught HDF5 crashes)"
else
  fail "copies with random bytes: exits$bad_exits"
fi

finish
