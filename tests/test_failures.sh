#!/usr/bin/env bash
# test_failures.sh -- adem-deposit loses nothing when things go wrong
# (issue: nothing lost).
#
#     test_failures.sh ADEM_DEPOSIT H5_SAME H5_MUTATE
#
# 1. Hostile checkpoints given to --resume, each refused with exit 1 and a
#    message, never a crash, and no output written:
#
#    checkpoint                          exit  message contains
#    ----------------------------------  ----  ------------------------------
#    truncated to half                   1     is not a readable HDF5 file
#    one stored byte of the positions    1     Fletcher32 checksum
#    one stored byte of the snapshots    1     Fletcher32 checksum
#    one byte of the configuration text  1     Fletcher32 checksum
#    one byte of /state_scalars_text     1     Fletcher32 checksum
#    a digit of the attribute w changed  1     attribute /state/world/def/
#      (/state/world/def/model)                model/w is ..., but its
#                                              checksummed copy ... says
#    the attribute world/steps changed   1     attribute /state/world/steps
#    the attribute deposit/def/seed      1     attribute /state/deposit/def/
#      changed                                 seed is '7'
#    /state_scalars_text deleted         1     /state_scalars_text is missing
#    no checkpoint_format (format 1)     1     checkpoint of an older
#                                              adem-deposit
#    checkpoint_format 3                 1     checkpoint file of format 3
#    a velocity dataset deleted          1     world/particles/velocity is missing
#    pair indices holding doubles        1     world/pairs/i is f64
#    an in_contact flag of 7             1     world/wall/in_contact[0] = 7
#    a radius outside [r_min, r_max]     1     world/particles/radius[3]
#    the state one dataset of bytes      1     checkpoint of an older adem
#      (the blob format of older adem)
#    no /state                           1     /state is missing
#    creator is another program's        1     not as an adem-deposit checkpoint
#    an HDF5 file of another program     1     creator
#    an attribute header that crashes    1     crashed the HDF5 library (or
#      HDF5 (read in a child process)          HDF5's refusal)
#    20 copies with 4 random bytes each  0/1   never a crash
#
#    and the seed attribute rewritten with its own value resumes (exit 0):
#    the comparison with the checksummed copy is exact, not a false alarm.
#
# 2. A full disk (a file size limit, ulimit -f, between the sizes of two
#    checkpoints): the run stops with exit 1 naming the checkpoint and the
#    cause, the last good checkpoint is intact, no temporary is left, and
#    resuming from it ends bit for bit where the run never stopped would.
# 3. The output's directory lost during the run: the result cannot be
#    written, the final state goes to the checkpoint, and --resume with
#    another output writes the identical result without stepping again.
# 4. Out of memory (ulimit -v; under AddressSanitizer its allocator's
#    limit) for a large N: refused at once with the size it needed, exit 1.
#
# Ends with "N passed, M failed"; exits nonzero on any failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Let HDF5's crash on a damaged file be a crash under AddressSanitizer (see
# test_adem_analyze.sh): it is what the child-process read must catch.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0"

abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
tool=$(abs "$1")
same=$(abs "$2")
mutate=$(abs "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$here/lib.sh"
cd "$work"

run_cfg="N=60 H=25e-6 L=10e-6 seed=2385 threads=1"

# wait_for FILE PID: until FILE exists (or the process PID has ended).
wait_for() {
  local i
  for i in $(seq 1 1000); do
    [ -s "$1" ] && return 0
    kill -0 "$2" 2>/dev/null || return 0
    sleep 0.01
  done
}

# killed_after CKPT ARGS...: runs the tool with ARGS until its checkpoint
# CKPT exists, then kills it (-9: no checkpoint of its own on the way out).
killed_after() {
  local ckpt=$1 pid
  shift
  set +e
  "$tool" "$@" >/dev/null 2>&1 &
  pid=$!
  wait_for "$ckpt" $pid
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  set -e
}

# --- a good checkpoint to damage -------------------------------------------
killed_after g.ckpt.h5 $run_cfg checkpoint_every=2000 snapshot_every=500 -q -o g.h5
if [ -s g.ckpt.h5 ]; then
  mv g.ckpt.h5 good.ckpt.h5
  pass "a checkpoint to damage ($(stat -c %s good.ckpt.h5) bytes)"
else
  fail "no checkpoint was written to damage"
fi

# hostile NAME FILE TEXT: --resume FILE exits 1 naming TEXT, writes nothing.
hostile() {
  rm -f h.h5 h.xdmf
  run --resume "$2" -q -o h.h5
  if [ "$rc" -ge 128 ]; then
    fail "$1: crashed (exit $rc)"
    return
  fi
  expect "$1" 1
  stderr_has "$1" "$3"
  [ ! -e h.h5 ] && pass "$1: no output" || fail "$1: wrote h.h5"
}

# damaged NAME MUTATION...: a copy of the good checkpoint, changed by h5_mutate.
damaged() {
  local name=$1
  shift
  cp good.ckpt.h5 bad.h5
  if ! "$mutate" bad.h5 "$@" 2> mutate.err; then
    fail "$name: h5_mutate $*: $(cat mutate.err)"
    return 1
  fi
}

head -c $(( $(stat -c %s good.ckpt.h5) / 2 )) good.ckpt.h5 > half.h5
hostile "truncated to half" half.h5 "is not a readable HDF5 file"
damaged "flipped byte in the positions" flipraw /state/world/particles/position 20 &&
  hostile "flipped byte in the positions" bad.h5 "Fletcher32 checksum"
damaged "flipped byte in the snapshots" flipraw /snapshot_position 7 &&
  hostile "flipped byte in the snapshots" bad.h5 "Fletcher32 checksum"
damaged "flipped byte in the configuration" flipraw /configuration_text 20 &&
  hostile "flipped byte in the configuration" bad.h5 "Fletcher32 checksum"
damaged "flipped byte in the attributes' copy" flipraw /state_scalars_text 30 &&
  hostile "flipped byte in the attributes' copy" bad.h5 "Fletcher32 checksum"
# Attributes carry no checksum; their copy in /state_scalars_text does.
damaged "a digit of w changed" attr /state/world/def/model w 0.031 &&
  hostile "a digit of w changed" bad.h5 \
    "attribute /state/world/def/model/w is '0x1.fbe76c8b43958p-6', but its checksummed copy in /state_scalars_text says '0x1.eb851eb851eb8p-6'"
damaged "the step counter changed" attr /state/world steps 5 &&
  hostile "the step counter changed" bad.h5 "attribute /state/world/steps is '5', but its checksummed copy"
damaged "the seed changed" attr /state/deposit/def seed 7 &&
  hostile "the seed changed" bad.h5 "attribute /state/deposit/def/seed is '7', but its checksummed copy in /state_scalars_text says '2385'"
damaged "no checksummed copy of the attributes" delete /state_scalars_text &&
  hostile "no checksummed copy of the attributes" bad.h5 "dataset /state_scalars_text is missing"
damaged "a checkpoint of format 1" delete @checkpoint_format &&
  hostile "a checkpoint of format 1" bad.h5 "is a checkpoint of an older adem-deposit: it has no attribute checkpoint_format"
damaged "a checkpoint of format 3" attr / checkpoint_format 3 &&
  hostile "a checkpoint of format 3" bad.h5 "is a checkpoint file of format 3; this adem"
if damaged "the seed rewritten with its own value" attr /state/deposit/def seed 2385; then
  run --resume bad.h5 -q -o same.h5 checkpoint=same.ckpt.h5
  expect "the seed rewritten with its own value: resumed" 0
  rm -f same.h5 same.xdmf
fi
damaged "velocities deleted" delete /state/world/particles/velocity &&
  hostile "velocities deleted" bad.h5 "world/particles/velocity is missing"
damaged "pair indices of doubles" replace /state/world/pairs/i f64 3 1 &&
  hostile "pair indices of doubles" bad.h5 "world/pairs/i is f64"
damaged "an in_contact flag of 7" set /state/world/wall/in_contact 0 7 &&
  hostile "an in_contact flag of 7" bad.h5 "world/wall/in_contact[0] = 7"
damaged "a radius out of range" set /state/world/particles/radius 3 2.385e-6 &&
  hostile "a radius out of range" bad.h5 "world/particles/radius[3]"
damaged "the blob format of older adem" replace /state i32 100 1 &&
  hostile "the blob format of older adem" bad.h5 "checkpoint of an older adem"
damaged "no /state" delete /state &&
  hostile "no /state" bad.h5 "/state is missing"
damaged "creator of another program" text creator "someone else" &&
  hostile "creator of another program" bad.h5 "not as an adem-deposit checkpoint"
"$mutate" other.h5 new
hostile "HDF5 file of another program" other.h5 "creator"

# An attribute header that crashes HDF5 1.10 (as in test_adem_analyze.sh;
# here that of "creator", which --resume reads first): the
# child process takes the crash, the run is refused with a message.
cp good.ckpt.h5 crash.h5
offset=$(grep -obUaP "creator\x00" crash.h5 | head -n 1 | cut -d: -f1)
printf '\377' | dd of=crash.h5 bs=1 seek=$((offset - 3)) conv=notrunc status=none
rm -f h.h5
run --resume crash.h5 -q -o h.h5
if [ "$rc" -eq 1 ] && grep -qE "crashed the HDF5 library|crash.h5" "$work/err"; then
  pass "attribute header that crashes HDF5: exit 1 ($(head -c 120 "$work/err"))"
else
  fail "attribute header that crashes HDF5: exit $rc, $(head -c 300 "$work/err")"
fi

# Random damage: whatever it hits, never a crash.  (Exit 0 is possible when
# the bytes land where HDF5 stores nothing that is read.)
size=$(stat -c %s good.ckpt.h5)
crashes=0 bad=0
for copy in $(seq 1 20); do
  cp good.ckpt.h5 rnd.h5
  for k in 1 2 3 4; do
    printf "\\$(printf %03o $((RANDOM % 256)))" |
      dd of=rnd.h5 bs=1 seek=$(( (RANDOM * 32768 + RANDOM) % size )) conv=notrunc status=none
  done
  run --resume rnd.h5 -q -o r.h5 checkpoint=rnd.ckpt.h5
  rm -f r.h5 r.xdmf rnd.ckpt.h5
  [ "$rc" -ge 128 ] && bad=$((bad + 1))
  [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ] && bad=$((bad + 1))
  grep -q "crashed the HDF5 library" "$work/err" && crashes=$((crashes + 1))
done
[ "$bad" -eq 0 ] && pass "20 randomly damaged copies: exit 0 or 1, never a crash ($crashes HDF5 crashes caught)" \
                 || fail "randomly damaged copies: $bad ended otherwise"

# --- a full disk --------------------------------------------------------------
# The reference: the same run never stopped.
"$tool" $run_cfg snapshot_every=10 -q -o ref.h5 > /dev/null 2>&1 &&
  pass "reference run" || fail "reference run"

# The size of some checkpoint k of this run (killed just after it)...
killed_after p.ckpt.h5 $run_cfg snapshot_every=10 checkpoint_every=2000 -q -o p.h5
if [ -s p.ckpt.h5 ]; then
  probe=$(stat -c %s p.ckpt.h5)
  # ... and a limit above it but below checkpoint k + 1, which holds 200 more
  # snapshots (at least 48 bytes each).
  limit_kb=$(( probe / 1024 + 4 ))
  mkdir disk
  set +e
  (ulimit -f "$limit_kb"; exec "$tool" $run_cfg snapshot_every=10 \
     checkpoint_every=2000 -q -o disk/f.h5 checkpoint=disk/f.ckpt.h5) \
    > full.out 2> full.err
  rc=$?
  set -e
  cp full.err "$work/err"
  expect "full disk" 1
  stderr_has "full disk" "disk/f.ckpt.h5" "File too large" "last good checkpoint"
  only_files "full disk" disk f.ckpt.h5
  if [ -s disk/f.ckpt.h5 ] && [ "$(stat -c %s disk/f.ckpt.h5)" -le $((limit_kb * 1024)) ]; then
    pass "full disk: the last good checkpoint is there, within the limit"
    run --resume disk/f.ckpt.h5 -q
    expect "full disk: resume with room" 0
    if out=$("$same" ref.h5 disk/f.h5); then
      pass "full disk: resumed result identical to the run never stopped ($out)"
    else
      fail "full disk: resumed result differs: $out"
    fi
  else
    fail "full disk: no good checkpoint left ($(ls -l disk))"
  fi
else
  fail "full disk: no checkpoint to measure"
fi

# --- the output's directory lost -----------------------------------------------
mkdir lost
set +e
"$tool" $run_cfg snapshot_every=10 checkpoint_every=2000 -q -o lost/l.h5 \
  checkpoint=l.ckpt.h5 > lost.out 2> lost.err &
pid=$!
wait_for l.ckpt.h5 $pid
rm -rf lost
wait $pid
rc=$?
set -e
cp lost.err "$work/err"
expect "output directory lost" 1
stderr_has "output directory lost" "lost/l.h5" "final state is in 'l.ckpt.h5'" "--resume"
run --resume l.ckpt.h5 -q output=found.h5
expect "output directory lost: resume" 0
if out=$("$same" ref.h5 found.h5); then
  pass "output directory lost: result identical ($out)"
else
  fail "output directory lost: result differs: $out"
fi
[ ! -e l.ckpt.h5 ] && pass "output directory lost: checkpoint removed after the result" \
                   || fail "output directory lost: checkpoint left"

# --- out of memory ------------------------------------------------------------
set +e
# (ldd's whole output first: 'ldd | grep -q' under pipefail fails whenever
# grep stops reading before ldd has finished writing, a race a loaded
# machine loses)
libraries=$(ldd "$tool" 2>/dev/null)
if [[ $libraries == *libasan* ]]; then
  # AddressSanitizer maps terabytes of shadow memory and cannot start under
  # ulimit -v; its allocator's own limit plays the part instead.
  ASAN_OPTIONS="$ASAN_OPTIONS:allocator_may_return_null=1:max_allocation_size_mb=400" \
    "$tool" N=3000000 L=2e-3 threads=1 -q -o big.h5 > oom.out 2> oom.err
else
  (ulimit -v 400000; exec "$tool" N=3000000 L=2e-3 threads=1 -q -o big.h5) \
    > oom.out 2> oom.err
fi
rc=$?
set -e
cp oom.err "$work/err"
expect "out of memory" 1
stderr_has "out of memory" "out of memory" "3000000 particles"
[ ! -e big.h5 ] && [ ! -e big.ckpt.h5 ] && pass "out of memory: nothing written" \
                                     || fail "out of memory: files left"

finish
