#!/usr/bin/env bash
# test_blocked.sh -- the blocked contact loop (lib/contact_block.c) gives
# the same results, bit for bit, as the loop over one contact at a time
# that it stands in for.  blocked_state (tests/blocked_state.c) runs a
# table of small depositions and prints their event counts, a digest of
# each final state, a digest of the energy balance every 1000 steps, and
# the final balance; it is built twice, against the library and against
# the library compiled with -DADEM_NO_BLOCKS (tests/meson.build), and the
# two must print the same lines.
# Usage: test_blocked.sh BLOCKED_STATE BLOCKED_STATE_REF
set -u
tool=$(readlink -f "$1")
ref=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lib.sh"

"$tool" > "$work/blocked.txt" 2> "$work/blocked.err"
rc_a=$?
"$ref" > "$work/ref.txt" 2> "$work/ref.err"
rc_b=$?
if [ "$rc_a" -ne 0 ] || [ "$rc_b" -ne 0 ]; then
  fail "runs: exit $rc_a and $rc_b: $(cat "$work/blocked.err" "$work/ref.err")"
else
  pass "runs: $(grep -c digest "$work/ref.txt") depositions each"
  while IFS= read -r line; do
    case $line in *digest*) name=${line%%:*} ;; esac
    if grep -qxF -- "$line" "$work/blocked.txt"; then
      pass "$name: same ${line#  }"
    else
      fail "$name: the one-contact loop gives '$line'; blocked: $(cat "$work/blocked.txt")"
    fi
  done < "$work/ref.txt"
  [ "$(wc -l < "$work/blocked.txt")" -eq "$(wc -l < "$work/ref.txt")" ] &&
    pass "as many lines" || fail "line counts differ"
fi
finish
