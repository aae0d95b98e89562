#!/usr/bin/env bash
# test_adem_options.sh -- the options every adem tool shares (tools/cli.h:
# -h, -V, and -q, -o, --json, --csv where a tool takes them) behave the
# same way in every tool.
#
#     test_adem_options.sh ADEM_TABLE ADEM_COLLIDE ADEM_ANALYZE ADEM_SWEEP ADEM_DEPOSIT
#
# For each tool: -h and --help print the same help (exit 0, nothing on
# stderr) with the same -h and -V lines as every other tool; -V and
# --version print "<tool> (adem) X.Y.Z (commit C)"; a unique abbreviation (--vers)
# is accepted; options are taken in order (--help before an unknown option
# prints the help, after one is refused); and every refusal exits 2 with
# exactly one line on stderr, in the tool's wording (adem-deposit names the
# option first; cli.h, cli_messages):
#
#   command line   message (sentence wording; adem-deposit's in brackets)
#   -------------  -----------------------------------------------------------
#   --frobnicate   unknown or ambiguous option '--frobnicate' (see 'T --help')
#                  [--frobnicate: unknown or ambiguous option (see --help)]
#   -z             unknown option '-z' ...     [-z: unknown option ...]
#   --help=1       option '--help=1' does not take an argument ...
#                  [--help=1: the option takes no argument ...]
#   --version=1    (the same)
#   OPT (last)     option 'OPT' requires an argument ...
#                  [OPT: missing argument ...]
#
# Each shared option a tool takes is listed in its --help and refused
# like its own options (--quiet=1, a missing FILE); each it does not take
# is an unknown option there.  Ends with "N passed, M failed"; exits
# nonzero on any failure.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
table=$(abs "$1")
collide=$(abs "$2")
analyze=$(abs "$3")
sweep=$(abs "$4")
deposit=$(abs "$5")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tool=$table
source "$here/lib.sh"
cd "$work"   # a tool that got past its options would write here, nowhere else

# expected KIND WORD: the one line a refusal of WORD prints, in the wording
# of the current tool ($name, $wording).
expected() {
  case $wording:$1 in
    sentence:unknown-long)  echo "$name: unknown or ambiguous option '$2' (see '$name --help')" ;;
    sentence:unknown-short) echo "$name: unknown option '$2' (see '$name --help')" ;;
    sentence:no-argument)   echo "$name: option '$2' does not take an argument (see '$name --help')" ;;
    sentence:missing)       echo "$name: option '$2' requires an argument (see '$name --help')" ;;
    first:unknown-long)     echo "$name: $2: unknown or ambiguous option (see --help)" ;;
    first:unknown-short)    echo "$name: $2: unknown option (see --help)" ;;
    first:no-argument)      echo "$name: $2: the option takes no argument (see --help)" ;;
    first:missing)          echo "$name: $2: missing argument (see --help)" ;;
  esac
}

# refused KIND WORD ARGS...: running the tool with ARGS exits 2, prints
# nothing on stdout and exactly the expected line about WORD on stderr.
refused() {
  local kind=$1 word=$2 want
  shift 2
  want=$(expected "$kind" "$word")
  run "$@"
  if [ "$rc" -eq 2 ] && [ "$(cat "$work/err")" = "$want" ] && [ ! -s "$work/out" ]; then
    pass "$name $*: exit 2, \"$want\""
  else
    fail "$name $*: exit $rc, stderr '$(head -c 300 "$work/err")', want '$want'"
  fi
}

# The tools, their wording, an own option that needs an argument, and the
# shared options (besides -h and -V) each takes.
while read -r tool wording needs_arg shared; do
  case $tool in
    table) tool=$table ;; collide) tool=$collide ;; analyze) tool=$analyze ;;
    sweep) tool=$sweep ;; deposit) tool=$deposit ;;
  esac
  name=$(basename "$tool")

  # -h and --help
  run --help
  expect "$name --help" 0
  cp "$work/out" "$work/help"
  if [[ "$(head -n 1 "$work/help")" == "Usage: $name "* ]]; then
    pass "$name --help: starts with 'Usage: $name'"
  else
    fail "$name --help: starts '$(head -n 1 "$work/help")'"
  fi
  [ -s "$work/err" ] && fail "$name --help: stderr not empty" || pass "$name --help: stderr empty"
  # The lines of -h and -V are the shared ones (cli.c), whatever the column.
  # (Not through a pipe: grep -q leaves at the first match, and pipefail
  # would count tr's SIGPIPE as a failure.)
  tr -s ' ' < "$work/help" > "$work/squeezed"
  for line in "-h, --help print this help and exit" "-V, --version print the version and exit"; do
    if grep -qxF -- " $line" "$work/squeezed"; then
      pass "$name --help: has '$line'"
    else
      fail "$name --help: lacks '$line'"
    fi
  done
  run -h
  expect "$name -h" 0
  cmp -s "$work/out" "$work/help" && pass "$name -h: the same help as --help" \
                                  || fail "$name -h: differs from --help"
  run --help --frobnicate
  expect "$name --help --frobnicate (the help comes first)" 0
  cmp -s "$work/out" "$work/help" && pass "$name --help --frobnicate: the help" \
                                  || fail "$name --help --frobnicate: not the help"
  refused unknown-long --frobnicate --frobnicate --help

  # -V and --version
  for v in --version -V --vers; do
    run $v
    expect "$name $v" 0
    if grep -qxE "$name \(adem\) [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]+\+?|unknown)\)" "$work/out" &&
       [ "$(wc -l < "$work/out")" -eq 1 ] && [ ! -s "$work/err" ]; then
      pass "$name $v: '$(cat "$work/out")'"
    else
      fail "$name $v: stdout '$(head -c 200 "$work/out")', stderr '$(head -c 200 "$work/err")'"
    fi
  done

  # Refusals, in the tool's wording
  refused unknown-long --frobnicate --frobnicate
  refused unknown-short -z -z
  refused no-argument --help=1 --help=1
  refused no-argument --version=1 --version=1
  refused missing "$needs_arg" "$needs_arg"

  # The shared options it takes are in its help and refused in its wording;
  # the others are unknown options there.
  for opt in -q -o --json --csv; do
    case " $shared " in
      *" $opt "*)
        case $opt in
          -q)     grep -qF -- "  -q, --quiet" "$work/help" ;;
          -o)     grep -qF -- "  -o, --output" "$work/help" ;;
          --json) grep -qF -- "      --json" "$work/help" ;;
          --csv)  grep -qF -- "      --csv FILE" "$work/help" ;;
        esac && pass "$name --help: lists $opt" || fail "$name --help: does not list $opt"
        case $opt in
          -q)     refused no-argument --quiet=1 --quiet=1 ;;
          -o)     refused missing -o -o ;;
          --json) refused no-argument --json=1 --json=1 ;;
          --csv)  refused missing --csv --csv ;;
        esac
        ;;
      *)
        case $opt in
          -q|-o) refused unknown-short "$opt" "$opt" ;;
          *)     refused unknown-long "$opt" "$opt" ;;
        esac
        ;;
    esac
  done
done <<'EOF'
table    sentence  --knots  -q -o --csv
collide  sentence  --speed  -q --csv
analyze  sentence  --z-lo   --json
sweep    sentence  -j       -q -o
deposit  first     -c       -q -o --json
EOF

only_files "no tool wrote anything" "$work" err help out squeezed
finish
