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
# time; NAME.json/.h5/.log land in $OUT, and NAME.commit names the commit of
# the checkout that ran it, NAME.time its resources (GNU time: "max_rss_kb
# wall_s user_s sys_s" of its last process).  Already finished runs are
# kept; a run that was stopped (killed, or the machine went down) continues
# from its last checkpoint, NAME.ckpt.h5, written every
# ADEM_CHECKPOINT_SECONDS (300) of wall time; each such resume adds a line
# to NAME.resumed, since NAME.time (and the JSON's wall_time and
# moved_per_step) then cover only the last process.
run_all() {
  local spec name commit
  commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
  for spec in "$@"; do
    name=${spec%%:*}
    if [ -s "$OUT/$name.json" ]; then continue; fi
    printf '%s\0' "$spec"
  done | COMMIT="$commit" CKPT_S="${ADEM_CHECKPOINT_SECONDS:-300}" \
         xargs -0 -r -P "$JOBS" -I{} bash -c '
    spec="{}"; name=${spec%%:*}; args=${spec#*:}
    out="'"$OUT"'/$name"
    start=$(date +%s)
    if [ -s "$out.ckpt.h5" ]; then
      run=(--resume "$out.ckpt.h5" threads=1 checkpoint_seconds=$CKPT_S)
      date -u +%FT%TZ >> "$out.resumed"
    else
      run=($args threads=1 checkpoint_seconds=$CKPT_S)
    fi
    echo "$COMMIT" > "$out.commit"
    if /usr/bin/env time -f "%M %e %U %S" -o "$out.time" \
         "'"$DEPOSIT"'" "${run[@]}" -q --json -o "$out.h5" \
         > "$out.json.part" 2>> "$out.log"; then
      mv "$out.json.part" "$out.json"
      echo "  done $name ($(( $(date +%s) - start )) s): ${run[*]}" >&2
    else
      echo "  FAILED $name: ${run[*]} (see $name.log)" >&2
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
