# bench/lib.sh -- shared by the bench scripts: build once, run depositions
# in parallel (one thread each), read numbers out of their --json summaries.
#
#   ADEM_BUILD_DIR  build directory (default build)
#   JOBS            depositions run at once (default: the number of cores)
#   OUT             where results go (default bench/results/<script>)

cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
DEPOSIT="$ADEM_BUILD_DIR/tools/adem-deposit"
JOBS=${JOBS:-$(nproc)}

# run_all NAME "key=value ..." ... : one deposition per argument, JOBS at a
# time; NAME.json/.h5/.log land in $OUT.  Already finished runs are kept.
run_all() {
  local spec name
  for spec in "$@"; do
    name=${spec%%:*}
    if [ -s "$OUT/$name.json" ]; then continue; fi
    printf '%s\0' "$spec"
  done | xargs -0 -r -P "$JOBS" -I{} bash -c '
    spec="{}"; name=${spec%%:*}; args=${spec#*:}
    start=$(date +%s)
    if /usr/bin/env time -f "%M" -o "'"$OUT"'/$name.rss" \
         "'"$DEPOSIT"'" $args threads=1 -q --json -o "'"$OUT"'/$name.h5" \
         > "'"$OUT"'/$name.json.part" 2> "'"$OUT"'/$name.log"; then
      mv "'"$OUT"'/$name.json.part" "'"$OUT"'/$name.json"
      echo "  done $name ($(( $(date +%s) - start )) s): $args" >&2
    else
      echo "  FAILED $name: $args (see $name.log)" >&2
    fi'
}

# json_value FILE KEY : a number from a --json summary
json_value() {
  sed -n "s/^ *\"$2\": *\([-0-9.eE+]*\),*$/\1/p" "$1" | head -n 1
}

# mean_std v1 v2 ... : "mean std" (sample standard deviation)
mean_std() {
  printf '%s\n' "$@" | awk '{ s += $1; q += $1 * $1; n++ }
    END { m = s / n; v = n > 1 ? (q - n * m * m) / (n - 1) : 0;
          if (v < 0) v = 0; printf "%.4f %.4f\n", m, sqrt(v) }'
}
