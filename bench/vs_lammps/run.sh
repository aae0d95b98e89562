#!/usr/bin/env bash
# bench/vs_lammps/run.sh -- the Table S2 deposition (N = 1000, dt = 1e-9 s,
# one release every (H/U0)/50 = 3.2e-6 s, simulated time N x 3.2e-6 s =
# 3.2e-3 s) in LAMMPS and in adem, one thread each; prints both wall times,
# particle-steps per second, the ratio and the peak RSS, and the exact
# commands.  README.md beside this file says what is compared and why.
#
#   bench/vs_lammps/run.sh                    # full case (~11 min LAMMPS, then adem)
#   NRELEASE=100 bench/vs_lammps/run.sh       # quick check
#
# Environment:
#   NRELEASE        particles released (default 1000; the run lasts
#                   NRELEASE release intervals)
#   SEED            random seed for both codes (default 12345)
#   SUBSTRATE       hertzwall (default: a non-adhesive Hertz wall, in both
#                   codes: adem's wall_w=0) or lattice (a monolayer of 100
#                   fixed adhesive spheres; adem has no fixed spheres, so
#                   it then runs on its adhesive wall and the report says
#                   so); see README.md
#   ADEM_BUILD_DIR  adem's build directory, relative to the repository root
#                   or absolute (default build)
#   OUT             where the runs write (default: a new /tmp/adem-vs-lammps.*)
#   LAMMPS_DIR      reuse the LAMMPS run in this directory instead of running
#                   it again (it must hold screen.txt and time.txt)
#   LAMMPS          wheel (default: the newest release, PyPI's lammps
#                   2025.7.22.4.0 with the mpich wheel it needs, installed
#                   once into the virtual environment $LAMMPS_VENV, default
#                   ~/.cache/adem-bench-lammps; not a dependency of adem) or
#                   debian (Debian's lammps package, 29 Sep 2021, installed if
#                   missing).  in.table_s2 is run with -var release 2025 or
#                   2021: the 2025 release refuses tsuji damping with jkr and
#                   gets viscoelastic damping and sds twisting instead
#                   (in.table_s2 says how they are made equal to adem's)
#   SKIP_LAMMPS=1, SKIP_ADEM=1   run only one side
#   THREADS2=0      skip adem's second run on 2 OpenMP threads (default: run
#                   it, and print the speed-up; it needs both cores free)
#   SIDE_BY_SIDE=1  run LAMMPS and adem's one-thread run at the same time,
#                   one per core (adem's 2-thread run follows), so that both
#                   codes see the same machine: on this shared machine the
#                   same binary has run 36 % slower in one hour than in the
#                   next, which makes runs made one after the other a poor
#                   comparison
#
# Particle-steps count the released (moving) particles only: particle k
# (k = 0 .. N-1) is present for N K - k K of the N K steps, so the run has
# K N (N + 1) / 2 of them (1.6016e9 for the full case).  The 100 fixed
# substrate spheres of SUBSTRATE=lattice are extra work in both codes and
# are not counted.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

NRELEASE=${NRELEASE:-1000}
SEED=${SEED:-12345}
SUBSTRATE=${SUBSTRATE:-hertzwall}
ADEM_BUILD_DIR=${ADEM_BUILD_DIR:-build}
case "$ADEM_BUILD_DIR" in /*) adem_build=$ADEM_BUILD_DIR ;; *) adem_build=$root/$ADEM_BUILD_DIR ;; esac
OUT=${OUT:-$(mktemp -d /tmp/adem-vs-lammps.XXXXXX)}
mkdir -p "$OUT"

case "$SUBSTRATE" in
  lattice|hertzwall) ;;
  *) echo "run.sh: SUBSTRATE='$SUBSTRATE': use lattice or hertzwall" >&2; exit 2 ;;
esac

# The case (doc/model.md §8, 11).  in.table_s2 derives the same numbers itself
# from its own defaults; these are what adem is given.
r_p=1.0e-6; rho=2500; E=1.0e8; nu=0.33; w=0.030; U0=0.5; g=9.81
mu_f=0.3; theta_crit=0.01; alpha_n=0.4; dt=1.0e-9
L=$(awk -v r="$r_p" 'BEGIN { printf "%.10g", 20 * r }')
H=$(awk -v l="$L" 'BEGIN { printf "%.10g", 4 * l }')
interval=$(awk -v h="$H" -v u="$U0" 'BEGIN { printf "%.10g", (h / u) / 50 }')
K=$(awk -v i="$interval" -v d="$dt" 'BEGIN { printf "%d", i / d + 0.5 }')
nsteps=$(awk -v n="$NRELEASE" -v k="$K" 'BEGIN { printf "%d", n * k }')
t_end=$(awk -v n="$nsteps" -v d="$dt" 'BEGIN { printf "%.10g", n * d }')
psteps=$(awk -v n="$NRELEASE" -v k="$K" 'BEGIN { printf "%.0f", k * n * (n + 1) / 2 }')

# ------------------------------------------------------------------ helpers
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
need_pkg() {  # need_pkg COMMAND PACKAGE
  if ! command -v "$1" >/dev/null 2>&1 && [ ! -x "$1" ]; then
    echo "run.sh: installing Debian package $2" >&2
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$2" >/dev/null
  fi
}
time_field() {  # time_field FILE "Field name" -- a value from /usr/bin/time -v
  sed -n "s/^[[:space:]]*$2: //p" "$1" | tail -n 1
}
elapsed_s() {  # h:mm:ss or m:ss.ss -> seconds
  awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; printf "%.2f", s }' <<<"$1"
}

need_pkg /usr/bin/time time

# ------------------------------------------------------------------ LAMMPS
lmp_wall=""; lmp_loop=""; lmp_rss=""; lmp_cpu=""; lmp_cmd=""; lmp_pid=""
LAMMPS=${LAMMPS:-wheel}
LAMMPS_VENV=${LAMMPS_VENV:-$HOME/.cache/adem-bench-lammps}
case $LAMMPS in
  wheel) LMP=$LAMMPS_VENV/bin/lmp; RELEASE=2025 ;;
  debian) LMP=lmp; RELEASE=2021 ;;
  *) echo "run.sh: LAMMPS=$LAMMPS: use wheel or debian" >&2; exit 2 ;;
esac
need_lammps() {
  if [ "$LAMMPS" = debian ]; then
    need_pkg lmp lammps
  elif [ ! -x "$LMP" ]; then
    echo "run.sh: installing PyPI's lammps 2025.7.22.4.0 and mpich into $LAMMPS_VENV" >&2
    python3 -m venv "$LAMMPS_VENV" &&
      "$LAMMPS_VENV/bin/pip" install -q lammps==2025.7.22.4.0 mpich ||
      { echo "run.sh: could not install the lammps wheel into $LAMMPS_VENV" >&2; exit 1; }
  fi
}
run_lammps() {
  (cd "$lmp_dir" && OMP_NUM_THREADS=1 /usr/bin/time -v -o time.txt \
     "$LMP" -in "$here/in.table_s2" -var nrelease "$NRELEASE" -var seed "$SEED" \
         -var substrate "$SUBSTRATE" -var release "$RELEASE" -log log.lammps > screen.txt 2>&1)
}
start_lammps() {
  if [ "${SKIP_LAMMPS:-0}" != 1 ]; then
    need_lammps
    echo "run.sh: LAMMPS: $("$LMP" -h | sed -n 's/^Large-scale Atomic.Molecular Massively Parallel Simulator - //p' | head -n 1) ($LMP)" >&2
    if [ -n "${LAMMPS_DIR:-}" ]; then
      lmp_dir=$LAMMPS_DIR
      lmp_cmd="(reused $LAMMPS_DIR)"
    else
      lmp_dir=$OUT/lammps
      mkdir -p "$lmp_dir"
      lmp_cmd="cd $lmp_dir && OMP_NUM_THREADS=1 /usr/bin/time -v -o time.txt $LMP -in $here/in.table_s2 -var nrelease $NRELEASE -var seed $SEED -var substrate $SUBSTRATE -var release $RELEASE -log log.lammps > screen.txt"
      echo "run.sh: LAMMPS: $lmp_cmd" >&2
      if [ "${SIDE_BY_SIDE:-0}" = 1 ]; then
        echo "run.sh: SIDE_BY_SIDE=1: LAMMPS runs on one core while adem runs on the other" >&2
        run_lammps & lmp_pid=$!
      else
        run_lammps || { echo "run.sh: LAMMPS failed; see $lmp_dir/screen.txt" >&2; exit 1; }
      fi
    fi
  fi
}

# read_lammps: LAMMPS's times and memory from $lmp_dir
read_lammps() {
  lmp_loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on .*/\1/p' "$lmp_dir/screen.txt" | tail -n 1)
  lmp_wall=$(elapsed_s "$(time_field "$lmp_dir/time.txt" 'Elapsed (wall clock) time (h:mm:ss or m:ss)')")
  lmp_rss=$(time_field "$lmp_dir/time.txt" 'Maximum resident set size (kbytes)')
  lmp_cpu=$(time_field "$lmp_dir/time.txt" 'Percent of CPU this job got')
  end_line=$(grep '^TABLE_S2_END' "$lmp_dir/screen.txt" | tail -n 1 || true)
  mobile=$(sed -n 's/.*mobile=\([0-9]*\).*/\1/p' <<<"$end_line")
  if grep -qi 'nan' <<<"$end_line"; then
    echo "run.sh: WARNING: LAMMPS ended with NaN: $end_line" >&2
  fi
  if [ -n "$mobile" ] && [ "$mobile" != "$NRELEASE" ]; then
    echo "run.sh: WARNING: LAMMPS ended with $mobile of $NRELEASE released particles (lost through the top); particle-steps are then an overestimate" >&2
  fi
}
start_lammps

# ------------------------------------------------------------------ adem
# adem-deposit takes key=value arguments (adem-deposit --help-config).
# Edit this block if its interface changes.
adem_bin=$adem_build/tools/adem-deposit
adem_args=(
  N="$NRELEASE" r_p="$r_p" rho="$rho" E="$E" nu="$nu" w="$w" U0="$U0"
  L="$L" H="$H" g="$g" mu_f="$mu_f" theta_crit="$theta_crit" alpha_n="$alpha_n"
  dt="$dt" release_interval="$interval" seed="$SEED" threads=1
  # LAMMPS's jkr breaks a contact at the load-controlled pull-off point
  break_rule=load
  # a fixed simulated time, as in LAMMPS: the at-rest rules cannot fire
  # (a quiet window as long as the run, an energy fraction of zero)
  time_limit="$t_end" rest_window="$t_end" rest_energy_fraction=0
)
# The substrate options adem needs for a like-for-like run (README.md,
# "Substrate").
case "$SUBSTRATE" in
  # 10 x 10 square monolayer of fixed spheres: adem has no fixed spheres,
  # so it runs on its adhesive JKR wall, and the report says so.
  lattice)   adem_substrate=() ;;
  # a plane wall at z = 0 with w = 0 (Hertz): no adhesion, no rolling
  # resistance, F_crit = mu_f |F_ne|; particles still adhere to each other.
  hertzwall) adem_substrate=(wall_w=0) ;;
esac

adem_wall=""; adem_loop=""; adem_rss=""; adem_cpu=""; adem_cmd=""; adem_note=""
adem2_wall=""; adem2_cpu=""; adem2_cmd=""

# run_adem DIR THREADS: one adem run on THREADS OpenMP threads in DIR
# (time.txt, summary.json, screen.txt there); sets run_cmd, and run_wall,
# run_rss, run_cpu, run_loop (empty if it failed).
run_adem() {
  local dir=$1 threads=$2 args
  args=("${adem_args[@]/#threads=1/threads=$threads}")
  mkdir -p "$dir"
  run_cmd="cd $dir && OMP_NUM_THREADS=$threads /usr/bin/time -v -o time.txt $adem_bin --json -q ${args[*]} > summary.json"
  echo "run.sh: adem, $threads thread(s): $run_cmd" >&2
  run_wall=""; run_rss=""; run_cpu=""; run_loop=""
  if (cd "$dir" && OMP_NUM_THREADS=$threads /usr/bin/time -v -o time.txt \
        "$adem_bin" --json -q "${args[@]}" > summary.json 2> screen.txt); then
    run_wall=$(elapsed_s "$(time_field "$dir/time.txt" 'Elapsed (wall clock) time (h:mm:ss or m:ss)')")
    run_rss=$(time_field "$dir/time.txt" 'Maximum resident set size (kbytes)')
    run_cpu=$(time_field "$dir/time.txt" 'Percent of CPU this job got')
    # adem's own timing of its run, as LAMMPS's "Loop time"
    run_loop=$(sed -n 's/^ *"wall_time": *\([0-9.eE+-]*\).*/\1/p' "$dir/summary.json" | head -n 1)
  else
    echo "run.sh: adem-deposit on $threads thread(s) failed; see $dir/screen.txt" >&2
  fi
}

if [ "${SKIP_ADEM:-0}" != 1 ]; then
  if [ ! -x "$adem_bin" ]; then
    echo "run.sh: $adem_bin does not exist (build adem-deposit first); skipping adem" >&2
  else
    if [ "$SUBSTRATE" = hertzwall ]; then
      adem_args+=("${adem_substrate[@]}")
    else
      adem_note="adem has no fixed-sphere substrate: it ran on its adhesive JKR wall, LAMMPS on SUBSTRATE=$SUBSTRATE"
      echo "run.sh: WARNING: $adem_note" >&2
    fi
    run_adem "$OUT/adem" 1
    adem_cmd=$run_cmd; adem_wall=$run_wall; adem_rss=$run_rss; adem_cpu=$run_cpu; adem_loop=$run_loop
    if [ -n "$lmp_pid" ]; then
      wait "$lmp_pid" || { echo "run.sh: LAMMPS failed; see $lmp_dir/screen.txt" >&2; exit 1; }
      lmp_pid=""
    fi
    if [ "${THREADS2:-1}" != 0 ] && [ -n "$adem_wall" ]; then
      run_adem "$OUT/adem-2threads" 2
      adem2_cmd=$run_cmd; adem2_wall=$run_wall; adem2_cpu=$run_cpu
    fi
  fi
fi

if [ -n "$lmp_pid" ]; then
  wait "$lmp_pid" || { echo "run.sh: LAMMPS failed; see $lmp_dir/screen.txt" >&2; exit 1; }
fi
[ "${SKIP_LAMMPS:-0}" != 1 ] && read_lammps

# ------------------------------------------------------------------ report
rate() { [ -n "$1" ] && awk -v p="$psteps" -v t="$1" 'BEGIN { printf "%.3g", p / t }' || echo "-"; }
mib()  { [ -n "$1" ] && awk -v k="$1" 'BEGIN { printf "%.1f", k / 1024 }' || echo "-"; }

echo
echo "Table S2 deposition: N=$NRELEASE released, K=$K steps between releases, $nsteps steps of dt=$dt s (t=$t_end s), substrate=$SUBSTRATE, one thread"
echo "particle-steps (released particles): $psteps"
fmt='%-8s %12s %12s %16s %14s %6s\n'
printf "$fmt" code "wall (s)" "loop (s)" "particle-steps/s" "peak RSS (MiB)" "CPU"
printf "$fmt" LAMMPS "${lmp_wall:--}" "${lmp_loop:--}" "$(rate "$lmp_wall")" "$(mib "$lmp_rss")" "${lmp_cpu:--}"
printf "$fmt" adem "${adem_wall:--}" "${adem_loop:--}" "$(rate "$adem_wall")" "$(mib "$adem_rss")" "${adem_cpu:--}"
echo "(wall: the whole process, /usr/bin/time; loop: the code's own timing of its time stepping;"
echo " particle-steps/s over the wall time; CPU below ~95% means the machine was busy and the time is inflated)"
echo "particle-steps/s over the loop time alone: LAMMPS $(rate "$lmp_loop"), adem $(rate "$adem_loop")"
[ -n "$adem_note" ] && echo "NOTE: $adem_note"
if [ -n "$adem2_wall" ]; then
  awk -v a="$adem_wall" -v b="$adem2_wall" -v c="$adem2_cpu" -v r="$(rate "$adem2_wall")" 'BEGIN {
    printf "adem on 2 OpenMP threads: %.2f s wall, %s particle-steps/s, CPU %s: speed-up %.2fx over 1 thread\n",
           b, r, c, a / b }'
fi
if [ -n "$lmp_wall" ] && [ -n "$adem_wall" ]; then
  awk -v a="$adem_wall" -v l="$lmp_wall" 'BEGIN {
    printf "ratio: adem wall / LAMMPS wall = %.3f  (adem is %.2fx %s)\n",
           a / l, (a < l ? l / a : a / l), (a < l ? "faster" : "slower") }'
fi
if [ -n "$lmp_loop" ] && [ -n "$adem_loop" ]; then
  awk -v a="$adem_loop" -v l="$lmp_loop" 'BEGIN {
    printf "ratio of loop times: adem / LAMMPS = %.3f\n", a / l }'
fi
echo "commands:"
[ -n "$lmp_cmd" ] && echo "  $lmp_cmd"
[ -n "$adem_cmd" ] && echo "  $adem_cmd"
[ -n "$adem2_cmd" ] && echo "  $adem2_cmd"
echo "outputs in $OUT"
