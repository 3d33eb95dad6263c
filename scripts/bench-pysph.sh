#!/usr/bin/env bash
# Benchmark of lsph against PySPH (Debian's python3-pysph, 1.0b1) on the dam
# break of Martin & Moyce 1952 (n^2 = 2): the same particles, the same
# simulated time, the same threads, each code with its own defaults
# (docs/benchmark.md says what differs). Runs 2D at three spacings and 3D
# at two, alternating lsph and PySPH, then on the largest 2D and 3D case a
# viscous run (Newtonian, mu = 1 Pa s: lsph's Morris form, PySPH's
# LaminarViscosity, both Morris et al. 1997) and a thread-scaling window (1
# and N threads). PySPH's generated extensions are compiled with the flags
# lsph is built with (-O3 -march=native, through distutils' CFLAGS, in a
# cache of the run's own: OUTDIR/pysph-home), recorded in environment.txt.
# Leaves in OUTDIR bench.csv (one line a run), summary.tsv, viscous.tsv and
# threads.tsv, and the charts bench-error.png, bench-cost.png,
# bench-memory.png. Prints the summary on stdout; the last line is
# speedup_vs_pysph_3d=X: PySPH's CPU seconds over lsph's to the same
# simulated time, on the largest 3D case at N threads (the per-step figures
# above it).
#
#   scripts/bench-pysph.sh [--quick] [-j N] [--out DIR] [--repeat N] [--T T]
#
#   --quick     the coarsest spacing of each dimension only (about 2 minutes)
#   -j N        threads for both codes (default 2)
#   --out DIR   output folder (default out/bench)
#   --repeat N  time every configuration N times, alternating the codes
#               (default 1); the summary gives medians and the spread
#   --T T       simulated time as T = t sqrt(2 g / a) (default 1.0)
#   LSPH_BUILD=DIR  the lsph build to use (default build, made by scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/bench-pysph.sh [--quick] [-j N] [--out DIR] [--repeat N] [--T T]" >&2; exit 2; }
say() { printf 'bench: %s\n' "$*" >&2; }
die() { printf 'bench: %s\n' "$*" >&2; exit 1; }

quick=0 threads=2 out=out/bench repeat=1 T=1.0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    -j) [ $# -ge 2 ] || usage; threads=$2; shift ;;
    -j*) threads=${1#-j} ;;
    --out) [ $# -ge 2 ] || usage; out=$2; shift ;;
    --repeat) [ $# -ge 2 ] || usage; repeat=$2; shift ;;
    --T) [ $# -ge 2 ] || usage; T=$2; shift ;;
    -h|--help) sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage ;;
  esac
  shift
done
[[ $threads =~ ^[1-9][0-9]*$ ]] || usage
[[ $repeat =~ ^[1-9][0-9]*$ ]] || usage
[[ $T =~ ^[0-9]*\.?[0-9]+$ ]] || usage

# --- set-up: lsph (scripts/setup.sh), PySPH and the measuring tools
py=/usr/bin/python3
extra=""
[ -x "$py" ] && "$py" -c 'import pysph' 2>/dev/null || extra=python3-pysph
LSPH_SETUP_EXTRA="$extra" scripts/setup.sh
bin=${LSPH_BUILD:-build}/tools
"$py" -c 'import pysph' || die "PySPH does not import with $py"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
# PySPH compiles its equations with distutils, which appends CFLAGS; its
# cache (~/.pysph, keyed by the source alone) is the run's own, so that
# every module is compiled with these flags (-frecord-gcc-switches keeps
# them in the module, for environment.txt)
pysph_cflags="-O3 -march=native"
pysph_env=(HOME="$out/pysph-home" CFLAGS="$pysph_cflags -frecord-gcc-switches")

# --- the cases: a = 0.146 m (Koshizuka & Oka's column), dp = a / n
a=0.146
g=9.81
if [ "$quick" = 1 ]; then cases=("2 50" "3 16"); else cases=("2 50" "2 90" "2 140" "3 16" "3 32"); fi
big2="" big3=""   # the finest spacing of each dimension (the cases go coarse to fine)
for c in "${cases[@]}"; do
  read -r d n <<<"$c"
  if [ "$d" = 2 ]; then big2=$n; else big3=$n; fi
done
t_end=$(awk -v T="$T" -v a=$a -v g=$g 'BEGIN { printf "%.10g", T * sqrt(a / (2 * g)) }')
t_thr=$(awk -v t="$t_end" 'BEGIN { printf "%.10g", t / 10 }')
refs=(tests/data/martin_moyce_1952.txt tests/data/koshizuka_oka_1996.txt)
rm -rf "$out/pysph-home"
mkdir -p "$out/cases" "$out/runs" "$out/pysph-home"
csv=$out/bench.csv
echo "code,dim,n,dp_m,fluid,boundary,threads,kind,rep,sim_time_s,T,steps,loop_wall_s,wall_per_step_s,particle_steps_per_s,max_rss_kib,rss_bytes_per_particle,Z,Z_mm,err_mm,Z_ko,err_ko,load1,cpu_s,cpu_share" > "$csv"
say "T = $T (t = $t_end s), a = $a m, $threads threads, $repeat repeat(s); cases (dim a/dp): ${cases[*]}"
start=$SECONDS
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "cpu: $(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo), $(nproc) cores"
  echo "lsph: $("$bin/lsph-run" --version | awk 'NR == 1 { print $NF }'), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "lsph sources changed since that commit: $(git status --short -- libcore tools 2>/dev/null | wc -l) files"
  echo "pysph: $("$py" -c 'import pysph; print(pysph.__version__)'), $("$py" --version)"
  echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/environment.txt"

rss_of() { awk -F': ' '/Maximum resident set size/ { print $2 }' "$1"; }
# user + system CPU seconds of the whole process, and its elapsed seconds
cpu_of() {
  awk -F': ' '/User time|System time/ { c += $2 }
    /Elapsed/ { n = split($2, p, ":"); e = 0; for (i = 1; i <= n; i++) e = e * 60 + p[i] }
    END { printf "%.2f %.2f", c, e }' "$1"
}

# the viscous case: Newtonian, mu = 1 Pa s (nu = mu / rho0 for PySPH)
mu=1
nu=$(awk -v m=$mu 'BEGIN { printf "%.10g", m / 1000 }')

# one lsph run: lsph_run DIM N DP KIND REP THREADS SIMTIME
lsph_run() {
  local dim=$1 n=$2 dp=$3 kind=$4 rep=$5 j=$6 t=$7
  local case=$out/cases/${dim}d-n$n.h5 d=$out/runs/lsph-${dim}d-n$n-$kind-j$j-r$rep
  local extra=()
  if [ "$kind" = viscous ]; then
    case=$out/cases/${dim}d-n$n-viscous.h5
    extra=(--rheology newtonian --viscous-form morris)
  fi
  rm -rf "$d"; mkdir -p "$d"
  local load; load=$(cut -d" " -f1 /proc/loadavg)
  OMP_NUM_THREADS=$j /usr/bin/time -v -o "$d/time.txt" \
    "$bin/lsph-run" "$case" --time "$t" -j "$j" "${extra[@]}" -o "$d/run.h5" 2> "$d/log" ||
    die "lsph-run failed on $case: $(tail -1 "$d/log")"
  # 'run: completed after N steps at t = T s (W s wall...': W is the time loop
  local line steps wall
  line=$(grep 'completed after' "$d/log" | tail -1) || die "lsph-run did not complete: $(tail -1 "$d/log")"
  steps=$(sed -nE 's/.*after ([0-9]+) steps.*/\1/p' <<<"$line")
  wall=$(sed -nE 's/.*\(([0-9.]+) s wall.*/\1/p' <<<"$line")
  awk -v s="$steps" -v w="$wall" 'BEGIN { exit !(s > 0 && w > 0) }' ||
    die "no step count or loop wall time in $d/log: $line"
  local fr=""
  if [ "$kind" != threads ]; then
    fr=$("$py" scripts/bench/front.py lsph "$d/run.h5" --column $a --dp "$dp" "${refs[@]}") ||
      die "front.py failed on $d/run.h5"
  fi
  row lsph "$dim" "$n" "$dp" "$kind" "$rep" "$j" "$steps" "$wall" "$(rss_of "$d/time.txt")" "$fr" \
    "$(cpu_of "$d/time.txt")"
  rm -f "$d/run.h5.ckpt"
}

# one PySPH run: pysph_run DIM N DP KIND REP THREADS SIMTIME
pysph_run() {
  local dim=$1 n=$2 dp=$3 kind=$4 rep=$5 j=$6 t=$7
  local d=$out/runs/pysph-${dim}d-n$n-$kind-j$j-r$rep
  local extra=()
  [ "$kind" = viscous ] && extra=(--nu "$nu")
  rm -rf "$d"; mkdir -p "$d"
  local load; load=$(cut -d" " -f1 /proc/loadavg)
  env "${pysph_env[@]}" OMP_NUM_THREADS=$j /usr/bin/time -v -o "$d/time.txt" \
    "$py" scripts/bench/pysph_dambreak.py --openmp -q --dim "$dim" --column $a --dp "$dp" \
    --c0 "$c0" --tf "$t" "${extra[@]}" -d "$d/out" > "$d/log" 2>&1 ||
    die "PySPH failed: $(tail -3 "$d/log")"
  # 'bench fluid=N boundary=N steps=N loop_wall=S t=S' (pysph_dambreak.py)
  local line fluid boundary steps wall
  line=$(grep '^bench ' "$d/log" | tail -1) || die "no bench line in $d/log"
  fluid=$(sed -E 's/.* fluid=([0-9]+).*/\1/' <<<"$line")
  boundary=$(sed -E 's/.* boundary=([0-9]+).*/\1/' <<<"$line")
  steps=$(sed -E 's/.* steps=([0-9]+).*/\1/' <<<"$line")
  wall=$(sed -E 's/.* loop_wall=([0-9.]+).*/\1/' <<<"$line")
  awk -v s="$steps" -v w="$wall" 'BEGIN { exit !(s > 0 && w > 0) }' ||
    die "no step count or loop wall time in $d/log: $line"
  [ "$fluid" = "$nf" ] && [ "$boundary" = "$nb" ] ||
    die "PySPH has $fluid fluid and $boundary wall particles, lsph $nf and $nb ($dim D, a/dp = $n)"
  local fr=""
  if [ "$kind" != threads ]; then
    fr=$("$py" scripts/bench/front.py pysph "$d/out" --column $a --dp "$dp" "${refs[@]}") ||
      die "front.py failed on $d/out"
  fi
  row pysph "$dim" "$n" "$dp" "$kind" "$rep" "$j" "$steps" "$wall" "$(rss_of "$d/time.txt")" "$fr" \
    "$(cpu_of "$d/time.txt")"
}

# row CODE DIM N DP KIND REP THREADS STEPS WALL RSS_KIB "FRONT LINE" "CPU_S ELAPSED_S"
row() {
  local t_sim=$t_end
  [ "$5" = threads ] && t_sim=$t_thr
  awk -v code="$1" -v dim="$2" -v n="$3" -v dp="$4" -v kind="$5" -v rep="$6" -v j="$7" \
      -v steps="$8" -v wall="$9" -v rss="${10}" -v fr="${11}" -v nf="$nf" -v nb="$nb" \
      -v ts="$t_sim" -v a=$a -v g=$g -v load="$load" -v cpu="${12}" 'BEGIN {
    # the front line: t T Z Z_mm err_mm Z_ko err_ko (empty for the thread runs)
    if (fr == "") { f[2] = sprintf("%.4f", ts * sqrt(2 * g / a)); for (i = 3; i <= 7; i++) f[i] = "" }
    else split(fr, f, "\t")
    split(cpu, c, " ")   # the CPU share: CPU seconds / (threads x elapsed), 1 on an idle machine
    printf "%s,%d,%d,%.8g,%d,%d,%d,%s,%d,%.8g,%s,%d,%.3f,%.6g,%.6g,%d,%.1f,", code, dim, n, dp,
      nf, nb, j, kind, rep, ts, f[2], steps, wall, wall / steps, nf * steps / wall, rss,
      rss * 1024 / (nf + nb)
    printf "%s,%s,%s,%s,%s,%s,%.2f,%.3f\n", f[3], f[4], f[5], f[6], f[7], load, c[1], c[1] / (j * c[2])
  }' >> "$csv"
  say "$(tail -1 "$csv" | awk -F, '{ printf "%-5s %sD a/dp=%-3s %s j%s: %6d steps %7.1f s %8.3g particle-steps/s  %4d MiB  CPU share %.2f  Z %s (vs M&M %s, K&O %s)",
    $1, $2, $3, $8, $7, $12, $13, $15, $16 / 1024, $25, $18, $20, $22 }')"
}

flip=0
# alternate which code goes first from one configuration to the next
pair() {
  if [ $((flip % 2)) = 0 ]; then lsph_run "$@"; pysph_run "$@"; else pysph_run "$@"; lsph_run "$@"; fi
  flip=$((flip + 1))
}

for c in "${cases[@]}"; do
  read -r dim n <<<"$c"
  dp=$(awk -v a=$a -v n="$n" 'BEGIN { printf "%.10g", a / n }')
  case=$out/cases/${dim}d-n$n.h5
  "$bin/lsph-case" dam-break --dim "$dim" --column $a --dp "$dp" -o "$case"
  dry=$("$bin/lsph-run" "$case" --time "$t_end" --dry-run -j "$threads")
  nf=$(awk '/^fluid particles:/ { print $3 }' <<<"$dry")
  nb=$(awk '/^boundary particles:/ { print $3 }' <<<"$dry")
  c0=$(awk '/^speed of sound:/ { print $4 }' <<<"$dry")
  [ -n "$nf" ] && [ -n "$nb" ] && [ -n "$c0" ] || die "lsph-run --dry-run: no counts or c0"
  say "${dim}D a/dp = $n (dp = $dp m): $nf fluid, $nb wall particles, c0 = $c0 m/s; PySPH compile/warm-up"
  big=$big2
  [ "$dim" = 3 ] && big=$big3
  # PySPH compiles its equations once per configuration (cached in
  # OUTDIR/pysph-home/.pysph), the viscous ones on the largest case
  nus=(0)
  [ "$n" = "$big" ] && nus=(0 "$nu")
  for v in "${nus[@]}"; do
    wd=$out/runs/pysph-${dim}d-n$n-warmup
    rm -rf "$wd"
    env "${pysph_env[@]}" OMP_NUM_THREADS=$threads "$py" scripts/bench/pysph_dambreak.py --openmp -q \
      --dim "$dim" --column $a --dp "$dp" --c0 "$c0" --tf "$t_end" --nu "$v" --max-steps 2 -d "$wd" \
      > "$wd.log" 2>&1 || die "PySPH warm-up failed: $(tail -3 "$wd.log")"
    rm -rf "$wd"
  done
  for rep in $(seq 1 "$repeat"); do pair "$dim" "$n" "$dp" run "$rep" "$threads" "$t_end"; done
  if [ "$n" = "$big" ]; then
    "$bin/lsph-case" dam-break --dim "$dim" --column $a --dp "$dp" --viscosity $mu \
      -o "$out/cases/${dim}d-n$n-viscous.h5"
    for rep in $(seq 1 "$repeat"); do pair "$dim" "$n" "$dp" viscous "$rep" "$threads" "$t_end"; done
  fi
  # thread scaling: the first tenth of the run at 1 and at N threads
  if [ "$threads" -gt 1 ] && [ "$n" = "$big" ]; then
    for rep in $(seq 1 "$repeat"); do
      for j in 1 "$threads"; do pair "$dim" "$n" "$dp" threads "$rep" "$j" "$t_thr"; done
    done
  fi
done
took="$(((SECONDS - start) / 60)) min $(((SECONDS - start) % 60)) s"
# the flags PySPH's modules were compiled with, as recorded in one of them
mod=$(find "$out/pysph-home/.pysph" -name 'm_*.so' 2>/dev/null | head -1)
flags=$( [ -n "$mod" ] && readelf -p .GCC.command.line "$mod" 2>/dev/null |
  grep -oE -- ' -(O[0-3s]|march=[^ ]*)' | awk '!seen[$0]++' | tr -d '\n')
[ -n "$flags" ] || die "no compile flags recorded in PySPH's modules (${mod:-none found})"
echo "pysph extension flags: CFLAGS='$pysph_cflags', recorded in $(basename "$mod"):$flags" \
  >> "$out/environment.txt"
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); runs took $took" >> "$out/environment.txt"
say "runs done in $took; summary and charts"

"$py" scripts/bench/summarise.py "$csv" "$out" --threads "$threads"
for p in error cost memory; do
  gnuplot -e "dir='$out'" scripts/bench/bench-$p.gp
done
say "charts: $out/bench-error.png $out/bench-cost.png $out/bench-memory.png; table: $out/summary.tsv"
cat "$out/summary.tsv"
echo
cat "$out/threads.tsv"
echo
cat "$out/speedup.txt"
