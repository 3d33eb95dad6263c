#!/usr/bin/env bash
# One run of the stability study: lsph-run on one thread with a wall-clock
# cap, its outcome in one line.
#
#   run-one.sh RUNS_DIR NAME CAP_S INPUT [lsph-run options...]
#
# Writes RUNS_DIR/NAME.h5 (the run file; a run stopped by the cap leaves its
# state and series in RUNS_DIR/NAME.h5.ckpt instead), NAME.err (stderr) and
# NAME.res, one tab-separated line:
#   name  outcome  cause  step  time_s  wall_s  message
# outcome: completed, blow-up (a guard stopped the run), capped (CAP_S wall
# seconds passed; the checkpoint has the series so far) or error; cause: the
# guard's (dt-collapse, ground, density, non-finite, domain, other) or '-'.
# The binaries come from LSPH_BIN (default build/tools); LSPH_RUN_OPTIONS
# (stability.sh --run-options) adds lsph-run options to every run.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: run-one.sh RUNS_DIR NAME CAP_S INPUT [lsph-run options...]" >&2; exit 2; }
dir=$1 name=$2 cap=$3 input=$4
shift 4
bin=${LSPH_BIN:-build/tools}
here=$(dirname "$0")
out=$dir/$name.h5
rm -f "$out" "$out.xmf" "$out.ckpt" "$dir/$name.res"
t0=$(date +%s.%N)
rc=0
# shellcheck disable=SC2086
timeout "$cap" "$bin/lsph-run" "$input" -o "$out" -j 1 -q --checkpoint-every 0 "$@" ${LSPH_RUN_OPTIONS:-} \
  2> "$dir/$name.err" || rc=$?
t1=$(date +%s.%N)
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
msg=$(grep -m1 -E 'blow-up at step|error|interrupted' "$dir/$name.err" | tr '\t' ' ' || true)
cause=- step=- time=-
case "$rc" in
  0) outcome=completed ;;
  124) outcome=capped ;;
  *) if grep -q 'blow-up at step' <<<"$msg"; then outcome=blow-up; else outcome=error; fi ;;
esac
if [ "$outcome" = blow-up ]; then
  # "blow-up at step N, t = T s: fluid particle I <cause> ..."
  step=$(sed -n 's/.*blow-up at step \([0-9]*\),.*/\1/p' <<<"$msg")
  time=$(sed -n 's/.*blow-up at step [0-9]*, t = \([^ ]*\) s:.*/\1/p' <<<"$msg")
  case "$msg" in
    *"time step collapsed"*) cause=dt-collapse ;;
    *"went through the boundary"*) cause=ground ;;
    *"has density"*) cause=density ;;
    *non-finite*) cause=non-finite ;;
    *"left the domain"*) cause=domain ;;
    *) cause=other ;;
  esac
fi
h5=$out
[ -f "$h5" ] || h5=$out.ckpt
if [ -f "$h5" ] && [ "$outcome" != blow-up ]; then
  step=$("$here/h5data.sh" -a "$h5" /run/steps)
  time=$("$here/h5data.sh" -a "$h5" /run/end_time)
fi
rm -f "$out.xmf"
printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$outcome" "$cause" "$step" "$time" "$wall" "${msg:--}" \
  > "$dir/$name.res"
printf 'stability: %s: %s%s after %s s wall\n' "$name" "$outcome" \
  "$([ "$cause" = - ] || printf ' (%s at t = %s s)' "$cause" "$time")" "$wall" >&2
