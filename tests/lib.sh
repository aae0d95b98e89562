# tests/lib.sh -- the assertions the tools' test scripts share.
#
# A script sets `tool` (the program under test, an absolute path) and
# `work` (its scratch directory), then sources this file:
#
#     source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lib.sh"
#
# Every assertion prints one line, "ok   ..." or "FAIL ...", and counts it;
# `finish` prints "N passed, M failed" (the line CI's summary adds up) and
# returns nonzero if anything failed, so a script ends with `finish`.

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }

# finish: the summary line; status 1 if any assertion failed.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

# run ARGS...: runs $tool with no input; sets rc, and $work/out, $work/err.
# Under `meson test --setup valgrind` ADEM_TOOL_WRAPPER is valgrind (with
# --error-exitcode=99), so every run here is checked by memcheck too: an
# error or leak makes the exit status 99, which no expectation accepts.
run() {
  set +e
  ${ADEM_TOOL_WRAPPER:-} "$tool" "$@" </dev/null >"$work/out" 2>"$work/err"
  rc=$?
  set -e
}

# expect NAME RC: the last run exited with RC.
expect() {
  if [ "$rc" -eq "$2" ]; then
    pass "$1: exit $2"
  else
    fail "$1: exit $rc, want $2; stderr: $(head -c 300 "$work/err")"
  fi
}

# output_has STREAM NAME TEXT...: the last run's STREAM (err or out)
# contains each TEXT.
output_has() {
  local stream=$1 name=$2 text
  shift 2
  for text in "$@"; do
    if grep -qF -- "$text" "$work/$stream"; then
      pass "$name: std$stream has \"$text\""
    else
      fail "$name: std$stream lacks \"$text\": $(head -c 400 "$work/$stream")"
    fi
  done
}
stderr_has() { output_has err "$@"; }
stdout_has() { output_has out "$@"; }

# only_files NAME DIR FILE...: DIR holds exactly these files (no temporaries).
only_files() {
  local name=$1 dir=$2 got want
  shift 2
  got=$(cd "$dir" && ls -A | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  if [ "$got" = "$want" ]; then
    pass "$name: directory holds only '${want% }'"
  else
    fail "$name: directory holds '$got', want '$want'"
  fi
}

# near GOT WANT REL: |GOT - WANT| <= REL |WANT| (numbers as text).
near() {
  awk -v g="$1" -v w="$2" -v r="$3" 'BEGIN {
    d = g - w; if (d < 0) d = -d; a = (w < 0) ? -w : w
    exit !(g != "" && d <= r * a) }'
}
