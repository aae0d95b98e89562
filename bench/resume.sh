#!/usr/bin/env bash
# bench/resume.sh -- nothing lost, on the Table S2 case: runs the default
# deposition once uninterrupted, then KILLS times more, each killed with
# SIGKILL at a random moment (after its first checkpoint) and resumed with
# --resume, and checks that every resumed result equals the uninterrupted
# one bit for bit (tests/h5_same).  Checkpoints every CKPT_STEPS steps.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=${OUT:-bench/results/resume}
KILLS=${KILLS:-3}
CKPT_STEPS=${CKPT_STEPS:-100000}
SAME="$ADEM_BUILD_DIR/tests/h5_same"
mkdir -p "$OUT"
[ -s "$OUT/reference.h5" ] || "$DEPOSIT" threads=1 -q -o "$OUT/reference.h5" > /dev/null
echo "# bench/resume.sh: $KILLS kills at random times, checkpoint every $CKPT_STEPS steps"
for k in $(seq 1 "$KILLS"); do
  rm -f "$OUT/run$k.h5" "$OUT/run$k.ckpt.h5"
  "$DEPOSIT" threads=1 checkpoint_every="$CKPT_STEPS" -q -o "$OUT/run$k.h5" > /dev/null 2>&1 &
  pid=$!
  until [ -s "$OUT/run$k.ckpt.h5" ]; do sleep 1; done
  delay=$(( RANDOM % 120 + 1 ))
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  "$DEPOSIT" --resume "$OUT/run$k.ckpt.h5" -q > /dev/null
  printf '  kill %d after %3d s past the first checkpoint: %s\n' "$k" "$delay" \
    "$("$SAME" "$OUT/reference.h5" "$OUT/run$k.h5")"
done
