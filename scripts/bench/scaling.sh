#!/usr/bin/env bash
# Cost growth of lsph-run with the problem size (docs/performance.md,
# "Cost growth"): the 3D dam break of docs/benchmark.md (lsph-case
# dam-break, a = 0.146 m, the column a wide) at about 10^4, 3x10^4, 10^5,
# 3x10^5 and 10^6 fluid particles (a/dp = 17, 25, 37, 53, 79), a fixed
# number of steps each, alternating the sizes over the repetitions. Per run
# it records the step loop's wall time (lsph-run's 'N steps ... (W s wall'
# line: the first list build is in the set-up, before the loop; the loop's
# rebuilds are in it), fluid particle-steps per second, the peak resident
# memory (/usr/bin/time) and the dry run's estimate of it. Leaves in OUTDIR
# scaling.tsv (one line a run), summary.tsv (medians per size) and the chart
# performance-scaling.png (particle-steps per second and memory per fluid
# particle against the fluid count; also copied to
# docs/img/performance-scaling.png); prints the summary and the verdicts:
# particle-steps/s flat within 15% (largest over smallest median) and
# memory linear (a least-squares fit RSS = a + b fluid + c boundary within
# 5% at every size).
#
#   scripts/bench/scaling.sh [-j N] [--steps N] [--repeat N] [--out DIR] [--max N]
#
#   -j N        threads (default 2)
#   --steps N   steps a run (default 20)
#   --repeat N  runs a size (default 2)
#   --out DIR   output folder (default out/scaling)
#   --max N     skip the sizes with more than N fluid particles (default:
#               the largest whose estimated memory fits in half the
#               available memory)
#   LSPH_BUILD=DIR  the lsph build to use (default build, made by scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
usage() { echo "usage: scripts/bench/scaling.sh [-j N] [--steps N] [--repeat N] [--out DIR] [--max N]" >&2; exit 2; }
say() { printf 'scaling: %s\n' "$*" >&2; }
die() { printf 'scaling: %s\n' "$*" >&2; exit 1; }

threads=2 steps=20 repeat=2 out=out/scaling max=""
while [ $# -gt 0 ]; do
  case "$1" in
    -j) [ $# -ge 2 ] || usage; threads=$2; shift ;;
    --steps) [ $# -ge 2 ] || usage; steps=$2; shift ;;
    --repeat) [ $# -ge 2 ] || usage; repeat=$2; shift ;;
    --out) [ $# -ge 2 ] || usage; out=$2; shift ;;
    --max) [ $# -ge 2 ] || usage; max=$2; shift ;;
    -h|--help) sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage ;;
  esac
  shift
done
for v in "$threads" "$steps" "$repeat"; do [[ $v =~ ^[1-9][0-9]*$ ]] || usage; done
[ -z "$max" ] || [[ $max =~ ^[1-9][0-9]*$ ]] || usage

scripts/setup.sh
bin=${LSPH_BUILD:-build}/tools
command -v gnuplot >/dev/null || die "gnuplot not found (scripts/setup.sh installs gnuplot-nox)"
[ -x /usr/bin/time ] || die "/usr/bin/time not found (Debian package time)"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
a=0.146
sizes=(17 25 37 53 79)
mkdir -p "$out/cases" "$out/runs"
avail_kib=$(awk '/^MemAvailable:/ { print $2 }' /proc/meminfo)

# the cases, and their dry runs: counts and the estimated memory
declare -A nf nb est
run_sizes=()
for n in "${sizes[@]}"; do
  dp=$(awk -v a=$a -v n="$n" 'BEGIN { printf "%.10g", a / n }')
  case=$out/cases/3d-n$n.h5
  [ -f "$case" ] || "$bin/lsph-case" dam-break --dim 3 --column $a --dp "$dp" -o "$case"
  dry=$("$bin/lsph-run" "$case" --max-steps "$steps" --dry-run -j "$threads")
  nf[$n]=$(awk '/^fluid particles:/ { print $3 }' <<<"$dry")
  nb[$n]=$(awk '/^boundary particles:/ { print $3 }' <<<"$dry")
  est[$n]=$(awk '/^memory:/ { print $2 }' <<<"$dry")
  [ -n "${nf[$n]}" ] && [ -n "${est[$n]}" ] || die "lsph-run --dry-run on $case: no counts or memory"
  if [ -n "$max" ] && [ "${nf[$n]}" -gt "$max" ]; then
    say "a/dp = $n: ${nf[$n]} fluid particles, over --max $max: left out"; continue
  fi
  if awk -v e="${est[$n]}" -v av="$avail_kib" 'BEGIN { exit !(e * 1024 > av / 2) }'; then
    say "a/dp = $n: ${nf[$n]} fluid particles, ${est[$n]} MiB estimated, more than half the" \
      "$((avail_kib / 1024)) MiB available: stopped at the size before"
    break
  fi
  run_sizes+=("$n")
  say "a/dp = $n (dp = $dp m): ${nf[$n]} fluid, ${nb[$n]} wall particles, ${est[$n]} MiB estimated"
done
[ ${#run_sizes[@]} -gt 0 ] || die "no size fits"

tsv=$out/scaling.tsv
printf 'a_over_dp\tfluid\tboundary\trep\tthreads\tsteps\tloop_wall_s\tparticle_steps_per_s\tmax_rss_kib\tbytes_per_fluid\test_mib\tload1\n' > "$tsv"
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; $(free -g | awk '/^Mem:/ { print $2 " GiB memory, " $7 " GiB available" }')" > "$out/environment.txt"
for rep in $(seq 1 "$repeat"); do
  # alternate the order: small to large, then large to small
  order=("${run_sizes[@]}")
  if [ $((rep % 2)) = 0 ]; then
    order=(); for ((k = ${#run_sizes[@]} - 1; k >= 0; k--)); do order+=("${run_sizes[$k]}"); done
  fi
  for n in "${order[@]}"; do
    d=$out/runs/n$n-r$rep
    rm -rf "$d"; mkdir -p "$d"
    load=$(cut -d' ' -f1 /proc/loadavg)
    OMP_NUM_THREADS=$threads /usr/bin/time -f '%M' -o "$d/rss" \
      "$bin/lsph-run" "$out/cases/3d-n$n.h5" --max-steps "$steps" -j "$threads" -o - \
      > /dev/null 2> "$d/log" || die "lsph-run failed on a/dp = $n: $(tail -1 "$d/log")"
    line=$(grep 'after [0-9]* steps' "$d/log" | tail -1) || die "no step line in $d/log"
    st=$(sed -nE 's/.*after ([0-9]+) steps.*/\1/p' <<<"$line")
    wall=$(sed -nE 's/.*\(([0-9.]+) s wall.*/\1/p' <<<"$line")
    rss=$(tail -1 "$d/rss")
    awk -v s="$st" -v w="$wall" -v r="$rss" 'BEGIN { exit !(s > 0 && w > 0 && r > 0) }' ||
      die "no steps, wall time or RSS for a/dp = $n: $line"
    awk -v n="$n" -v f="${nf[$n]}" -v b="${nb[$n]}" -v rep="$rep" -v j="$threads" -v s="$st" \
      -v w="$wall" -v r="$rss" -v e="${est[$n]}" -v l="$load" 'BEGIN {
      printf "%d\t%d\t%d\t%d\t%d\t%d\t%.3f\t%.0f\t%d\t%.0f\t%s\t%s\n",
        n, f, b, rep, j, s, w, f * s / w, r, r * 1024 / f, e, l }' >> "$tsv"
    say "a/dp = $n, run $rep: $st steps in $wall s, RSS $((rss / 1024)) MiB (estimated ${est[$n]}), load $load"
  done
done

# medians per size (two runs: their mean), spread (max - min) / median
awk -F'\t' 'NR > 1 { k = $2; n[k]++; p[k, n[k]] = $8; m[k, n[k]] = $9; a[k] = $1; b[k] = $3; e[k] = $11; nf[k] = $2 }
  function med(arr, k, c,   i, j, t, v) {
    for (i = 1; i <= c; i++) v[i] = arr[k, i]
    for (i = 1; i <= c; i++) for (j = i + 1; j <= c; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    lo = v[1]; hi = v[c]
    return c % 2 ? v[(c + 1) / 2] : (v[c / 2] + v[c / 2 + 1]) / 2 }
  END {
    print "a_over_dp\tfluid\tboundary\truns\tparticle_steps_per_s\tspread\tmax_rss_mib\trss_spread\tbytes_per_fluid\test_mib\test_error"
    for (k in n) {
      ps = med(p, k, n[k]); pl = lo; ph = hi
      ms = med(m, k, n[k]); ml = lo; mh = hi
      printf "%d\t%d\t%d\t%d\t%.0f\t%.3f\t%.1f\t%.3f\t%.0f\t%s\t%+.3f\n", a[k], nf[k], b[k], n[k], ps,
        (ph - pl) / ps, ms / 1024, (mh - ml) / ms, ms * 1024 / nf[k], e[k], e[k] * 1024 / ms - 1
    } }' "$tsv" | sort -t$'\t' -k2,2n > "$out/summary.tsv"
column -t -s$'\t' "$out/summary.tsv"
# memory linear: a least-squares fit RSS = a + b fluid + c boundary (the
# boundary grows as the fluid's 2/3 power), its largest residual within 5%
/usr/bin/python3 - "$out" <<'PY' | tee "$out/verdict.txt"
import sys, numpy as np
d = sys.argv[1]
rows = [l.rstrip("\n").split("\t") for l in open(d + "/summary.tsv")][1:]
nf = np.array([float(r[1]) for r in rows]); nb = np.array([float(r[2]) for r in rows])
ps = np.array([float(r[4]) for r in rows]); rss = np.array([float(r[6]) for r in rows]) * 1048576
A = np.column_stack([np.ones_like(nf), nf, nb])
coef = np.linalg.lstsq(A, rss, rcond=None)[0]
fit = A @ coef
res = np.max(np.abs(rss / fit - 1))
with open(d + "/fit.tsv", "w") as f:
    f.write("fluid\tfit_mib\n")
    for x, y in zip(nf, fit):
        f.write("%d\t%.2f\n" % (x, y / 1048576))
flat = ps.max() / ps.min() - 1
print("particle-steps/s: %.0f to %.0f, the largest %.1f%% over the smallest: %s"
      % (ps.min(), ps.max(), 100 * flat, "flat within 15%" if flat <= 0.15 else "NOT flat within 15%"))
print("memory: RSS = %.1f MiB + %.0f bytes a fluid particle + %.0f bytes a boundary particle, "
      "largest residual %.1f%%: %s" % (coef[0] / 1048576, coef[1], coef[2], 100 * res,
      "linear within 5%" if res <= 0.05 else "NOT linear within 5%"))
PY
gnuplot -e "dir='$out'" scripts/bench/scaling.gp
cp "$out/performance-scaling.png" docs/img/performance-scaling.png
say "chart: $out/performance-scaling.png (copied to docs/img/); table: $out/summary.tsv"
