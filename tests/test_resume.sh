#!/usr/bin/env bash
# test_resume.sh -- kill -9 a small deposition at a random moment after a
# checkpoint exists, resume it, and compare the result with the run never
# interrupted, dataset by dataset, bit for bit (issue: nothing lost).
# Also: SIGTERM writes a checkpoint and says how to resume; a changed
# configuration is refused on --resume; the instability guard fires.
# Usage: test_resume.sh ADEM_DEPOSIT H5_SAME
set -u
deposit=$(readlink -f "$1")
same=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok: $1"; }
no() { fail=$((fail + 1)); echo "FAILED: $1"; }

run="N=60 H=25e-6 L=10e-6 seed=2385 threads=1"

# the run never interrupted
$deposit $run -q -o a.h5 > a.txt 2>&1 && ok "uninterrupted run" || no "uninterrupted run: $(cat a.txt)"

for attempt in 1 2; do
  rm -f b.h5 b.ckpt.h5
  $deposit $run checkpoint_every=3000 -q -o b.h5 > b.txt 2>&1 &
  pid=$!
  # wait for a checkpoint, then a random extra moment, then SIGKILL
  for i in $(seq 1 200); do [ -s b.ckpt.h5 ] && break; sleep 0.05; done
  sleep "0.0$((RANDOM % 9 + 1))"   # 10-90 ms: well inside a run of ~1 s
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ ! -s b.ckpt.h5 ]; then no "attempt $attempt: no checkpoint before the kill"; continue; fi
  [ ! -e b.h5 ] && ok "attempt $attempt: killed run left no output" || no "attempt $attempt: killed run left b.h5"
  $deposit --resume b.ckpt.h5 -q > r.txt 2>&1
  if [ -s b.h5 ]; then
    out=$($same a.h5 b.h5)
    [ $? -eq 0 ] && ok "attempt $attempt: resumed result identical ($out)" \
                 || no "attempt $attempt: resumed result differs: $out"
  else
    # the run may have ended before the kill: then b.h5 exists from the first run
    no "attempt $attempt: resume wrote no result: $(cat r.txt)"
  fi
  [ ! -e b.ckpt.h5 ] && ok "attempt $attempt: checkpoint removed after the complete run" \
                     || no "attempt $attempt: checkpoint left after the complete run"
done

# SIGTERM: a checkpoint and a message saying how to resume
rm -f c.h5 c.ckpt.h5
# (signalled right after its first checkpoint, so surely mid-run however
# fast the machine)
$deposit $run checkpoint_every=2000 -q -o c.h5 > c.txt 2>&1 &
pid=$!
for i in $(seq 1 400); do [ -s c.ckpt.h5 ] && break; sleep 0.01; done
kill -TERM $pid
wait $pid
status=$?
[ $status -eq 1 ] && ok "SIGTERM exits 1" || no "SIGTERM exit status $status"
grep -q -- "--resume 'c.ckpt.h5'" c.txt && ok "SIGTERM says how to resume" || no "SIGTERM message: $(cat c.txt)"
[ -s c.ckpt.h5 ] && ok "SIGTERM wrote a checkpoint" || no "SIGTERM wrote no checkpoint"
[ ! -e c.h5 ] && ok "SIGTERM left no output" || no "SIGTERM left c.h5"

# resuming a copy: the copy is where the run goes on; the original stays
cp c.ckpt.h5 copy.ckpt.h5
$deposit --resume copy.ckpt.h5 -o c3.h5 -q > h.txt 2>&1
status=$?
[ $status -eq 0 ] && [ -s c3.h5 ] && ok "resume from a copy" || no "resume from a copy: status $status, $(cat h.txt)"
[ -s c.ckpt.h5 ] && ok "the original checkpoint is left alone when a copy is resumed" \
                 || no "resuming a copy removed the original checkpoint"
[ ! -e copy.ckpt.h5 ] && ok "the resumed copy is removed after the complete run" \
                      || no "the resumed copy was left after the complete run"

# a changed configuration is refused; a safe change is accepted
$deposit --resume c.ckpt.h5 U0=0.6 -q > d.txt 2>&1
status=$?
[ $status -eq 2 ] && grep -q "U0" d.txt && ok "changed U0 refused" || no "changed U0: status $status, $(cat d.txt)"
$deposit --resume c.ckpt.h5 threads=2 -o c2.h5 -q > e.txt 2>&1
[ $? -eq 0 ] && [ -s c2.h5 ] && ok "resume with threads=2 and another output" || no "safe resume: $(cat e.txt)"
out=$($same c2.h5 c3.h5)
[ $? -eq 0 ] && ok "a copy resumes to the same result ($out)" || no "a copy resumed differently: $out"

# not a checkpoint: refused with a message
printf 'not hdf5' > junk.h5
$deposit --resume junk.h5 > f.txt 2>&1
status=$?
[ $status -eq 1 ] && grep -q "junk.h5" f.txt && ok "junk checkpoint refused" || no "junk checkpoint: status $status, $(cat f.txt)"
$deposit --resume a.h5 > g.txt 2>&1
status=$?
[ $status -eq 1 ] && ok "a result file is not a checkpoint" || no "result as checkpoint: status $status, $(cat g.txt)"

# the instability guard: a dt far too large, forced past the check
$deposit N=20 H=25e-6 L=10e-6 dt=5e-7 unchecked_dt=1 -q -o u.h5 > u.txt 2>&1
status=$?
[ $status -eq 1 ] && grep -q "unstable" u.txt && grep -q "dt" u.txt && ok "instability stops the run: $(head -c 160 u.txt)" \
  || no "instability: status $status, $(cat u.txt)"
[ -s u.ckpt.h5.failed ] && ok "post-mortem state written" || no "no post-mortem state"
[ ! -e u.h5 ] && ok "unstable run left no output" || no "unstable run left u.h5"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
