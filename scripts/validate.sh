#!/usr/bin/env bash
# The first rungs of the validation ladder (docs/validation.md): hydrostatic
# tank (2D, 3D), dam break against Martin & Moyce 1952 and Koshizuka & Oka
# 1996 (2D, 3D), a frictional block on an incline (2D), each at three
# spacings halving each other, with the cubic and Wendland kernels (and
# friction vs free slip on the incline), and the granular column collapse
# against Lube et al. 2005 (2D, aspect ratios 0.5-8, default options only),
# Poiseuille flow, Newtonian (Morris et al. 1997) and Bingham, and a Bingham
# film on an incline (2D, tilted plates, against the analytic profiles), and
# the sand flume after Moriguchi et al. 2009 (2D, the impact force on a wall).
# Writes per-run CSV rows, a summary table, convergence orders and one chart
# of error against wall time per case (run-out against aspect ratio for the
# column).
# Exit status 1 when a check of the finest spacing with the default options
# (cubic kernel, friction walls) misses its tolerance.
set -euo pipefail

usage() {
  echo "usage: scripts/validate.sh [--quick] [--case NAME]... [--dim 2|3] [--out DIR] [--build DIR] [--threads N] [--run-options OPTS] [--update-doc] [--report-only]" >&2
  echo "  --quick       one spacing of every case: the coarsest (the middle one for" >&2
  echo "                the 3D dam break, whose coarsest has 4 particles across),"  >&2
  echo "                two for the 2D dam break (its resolution trend)" >&2
  echo "  --case NAME   run only this case (repeatable; default all): $all_cases" >&2
  echo "  --dim 2|3     run only the 2D (3D) runs of those cases" >&2
  echo "  --out DIR     results (default out/validation)" >&2
  echo "  --build DIR   build directory with tools/ (default \$LSPH_BUILD or build)" >&2
  echo "  --threads N   OpenMP threads per run (default 2)" >&2
  echo "  --run-options OPTS  more lsph-run options for every run (e.g. '--integrator pec')" >&2
  echo "  --update-doc  write the generated table into docs/validation.md, the" >&2
  echo "                charts to docs/img/validation-*.png and the dry run's" >&2
  echo "                accuracy table to libcore/run/accuracy_table.h" >&2
  echo "  --report-only no runs: tables and charts again from DIR/results.csv" >&2
}

all_cases="tank dam-break impact incline column poiseuille bingham film flume yield"
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=out/validation
cases=()
build=${LSPH_BUILD:-$src/build}
quick=0
threads=2
update_doc=0
report_only=0
run_options=
only_dim=
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) quick=1 ;;
    --case) [[ " $all_cases " == *" ${2:-} "* ]] ||
              { echo "validate: --case: unknown case '${2:-}' (one of: $all_cases)" >&2; exit 2; }
            cases+=("$2"); shift ;;
    --dim) [[ ${2:-} == [23] ]] || { echo "validate: --dim: 2 or 3, not '${2:-}'" >&2; exit 2; }
           only_dim=$2; shift ;;
    --out) out=${2:?}; shift ;;
    --build) build=${2:?}; shift ;;
    --threads) threads=${2:?}; shift ;;
    --run-options) run_options=${2?}; shift ;;
    --update-doc) update_doc=1 ;;
    --report-only) report_only=1 ;;
    -h|--help) usage; exit 0 ;;
    *) usage; exit 2 ;;
  esac
  shift
done
# a fresh machine: the packages and the build (meson test sets LSPH_BUILD and has built)
[[ -n ${LSPH_BUILD:-} ]] || "$src/scripts/setup.sh"
export OMP_WAIT_POLICY=passive LSPH_SOURCE=$src
py=/usr/bin/python3
tools=$build/tools
for t in lsph-case lsph-run; do
  [[ -x $tools/$t ]] || { echo "validate: $tools/$t not built (ninja -C $build)" >&2; exit 1; }
done
command -v gnuplot >/dev/null || { echo "validate: gnuplot not found" >&2; exit 1; }
mkdir -p "$out/runs"
csv=$out/results.csv
start=$(date +%s)
if ((report_only)); then
  [[ -s $csv ]] || { echo "validate: no $csv to report" >&2; exit 1; }
else
echo "case,dim,dp,particles,options,metric,value,reference,source,error,tolerance,pass,wall_s,steps,particle_steps_per_s" >"$csv"
fi

# run CASE DIM DP OPTIONS "CASE ARGS" "RUN ARGS" "MEASURE ARGS"
run() {
  local case=$1 dim=$2 dp=$3 opts=$4 cargs=$5 rargs=$6 margs=$7
  local name=$out/runs/$case-${dim}d-$dp-${opts////-} scene=$case
  [[ -n $only_dim && $dim != "$only_dim" ]] && return 0
  if [[ $case == poiseuille || $case == bingham ]]; then scene=channel; fi
  if [[ $case == impact ]]; then scene=dam-break; margs+=" --series $name.pressure.tsv"; fi
  echo "validate: $case ${dim}D dp=$dp $opts" >&2
  # shellcheck disable=SC2086
  "$tools/lsph-case" "$scene" --dim "$dim" --dp "$dp" $cargs -o "$name.in.h5"
  local t0 t1
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$tools/lsph-run" "$name.in.h5" -q -j "$threads" --checkpoint-every 0 $rargs $run_options -o "$name.h5"
  t1=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$py" "$src/scripts/validation/measure.py" "$case" "$name.h5" --dim "$dim" --dp "$dp" \
    --options "$opts" --wall "$(echo "$t1 - $t0" | bc -l)" $margs | tee -a "$csv" >&2
  rm -f "$name.in.h5" "$name.h5.xmf" "$name.h5.ckpt"
}

# want CASE: whether CASE was asked for (all when no --case was given)
want() { ((${#cases[@]} == 0)) || [[ " ${cases[*]} " == *" $1 "* ]]; }

# spacings DP... : all of them, or with --quick those marked @ (the first,
# the coarsest, when none is: a case whose coarsest spacing is too coarse to
# mean anything marks the next; a case whose trend the quick suite checks
# marks two)
spacings() {
  if ((!quick)); then echo "${@/#@/}"; return; fi
  local d marked=()
  for d in "$@"; do [[ $d == @* ]] && marked+=("${d#@}"); done
  if ((${#marked[@]})); then echo "${marked[*]}"; else echo "$1"; fi
}

# 1. Hydrostatic tank, H = 0.2 m, for 100 sqrt(H/g) = 14.3 s. 2D: W = H/2,
#    H/dp = 4, 8, 16. 3D: W = H/3 square, H/dp = 3, 6, 12.
T_tank=$(echo "100 * sqrt(0.2 / 9.81)" | bc -l)
tank_run="--time $T_tank --snapshot-every $(echo "$T_tank / 20" | bc -l) --series-every 0.01"
if ((!report_only)); then
if want tank; then
for dp in $(spacings 0.05 0.025 0.0125); do
  for k in cubic wendland; do
    run tank 2 "$dp" "$k" "--height 0.2 --width 0.1" "$tank_run --kernel $k" "--height 0.2"
  done
done
for dp in $(spacings 0.0666666666667 0.0333333333333 0.0166666666667); do
  for k in cubic wendland; do
    run tank 3 "$dp" "$k" "--height 0.2 --width 0.0666666666667" \
      "$tank_run --kernel $k" "--height 0.2"
  done
done
fi

# 2. Dam break, water (Newtonian, mu = 1e-3 Pa s, as the unit test), T <= 3.
#    2D: a = 0.24 m, a/dp = 12, 24, 48 (--quick: 12 and 24, the two cheapest
#    that show the resolution trend, checked by tests/cli/validation_quick.sh).
#    3D: a = 0.16 m, a/dp = 4, 8, 16, tank a/2 wide (friction side walls).
#    In 2D also cubic/fixed-av: the artificial viscosity's alpha scaled as
#    1/dp (0.1 at a/dp = 12, 0.2 at 24, 0.4 at 48), so that its viscosity
#    alpha h c0 / 8 is the same at every spacing; what is left of the trend
#    is the discretisation's (docs/validation.md, "Why the 2D error grows").
db() { # DIM A DP K WIDTH [OPTIONS RUN-ARGS]
  local t
  t=$(echo "3.05 / sqrt(2 * 9.81 / $2)" | bc -l)
  run dam-break "$1" "$3" "${6:-$4}" "--column $2 $5 --viscosity 1e-3" \
    "--time $t --rheology newtonian --kernel $4 ${7:-}" "--column $2"
}
if want dam-break; then
for dp in $(spacings @0.02 @0.01 0.005); do
  for k in cubic wendland; do
    # --quick: the trend's second spacing only for the runs it checks
    ((quick)) && [[ $k == wendland && $dp != 0.02 ]] && continue
    db 2 0.24 "$dp" "$k" ""
  done
  db 2 0.24 "$dp" cubic "" cubic/fixed-av "--alpha $(echo "0.1 * 0.02 / $dp" | bc -l)"
done
for dp in $(spacings 0.04 @0.02 0.01); do
  for k in cubic wendland; do db 3 0.16 "$dp" "$k" "--width 0.08"; done
done
fi

# walls CASE DP K "CASE ARGS" "RUN ARGS" "MEASURE ARGS": a run with kernel K
# on friction walls (options K/friction) and the same on free slip
# (K/free-slip, --free-slip for lsph-run and measure.py)
walls() {
  run "$1" 2 "$2" "$3/friction" "$4" "$5 --kernel $3" "$6"
  run "$1" 2 "$2" "$3/free-slip" "$4" "$5 --kernel $3 --free-slip" "$6 --free-slip"
}

# 2b. The dam break's impact on the downstream wall, Lobovsky et al. 2014
#    (2D): H = 0.3 m high, 0.6 m wide column in a tank 1.61 m long, water
#    (Newtonian, mu = 1e-3 Pa s), run 1 s (T = t sqrt(g/H) = 5.7), a
#    snapshot every 0.01 s. H/dp = 10, 20, 40; both kernels; friction walls
#    and free slip.
imp_case="--column 0.6 --height 0.3 --length 1.61 --viscosity 1e-3"
imp_meas="--height 0.3 --length 1.61"
if want impact; then
for dp in $(spacings 0.03 0.015 0.0075); do
  for k in cubic wendland; do
    walls impact "$dp" $k "$imp_case" "--time 1 --rheology newtonian --snapshot-every 0.01" \
      "$imp_meas"
  done
done
fi

# 3. Block on a 30 degree incline (2D, 0.5 m x 0.2 m), Mohr-Coulomb with
#    c = 0, phi = 20 degrees, rho = 2000, mu_B = 0.1 Pa s (Cross), 0.3 s;
#    the acceleration is fitted over 0.02-0.3 s. dp = 0.025, 0.0125, 0.00625.
inc_case="--angle 30 --length 0.5 --height 0.2 --density 2000 --viscosity 0.1 --cohesion 0 --friction-angle 20"
inc_meas="--angle 30 --friction-angle 20 --fit-from 0.02 --fit-to 0.3"
if want incline; then
for dp in $(spacings 0.025 0.0125 0.00625); do
  for k in cubic wendland; do
    walls incline "$dp" $k "$inc_case" "--time 0.3 --snapshot-every 0.01" "$inc_meas"
  done
  # the Cross regularisation: mu0/mu_B of 1e2 and 1e4 beside the default 1e3
  for r in 1e2 1e4; do
    run incline 2 "$dp" "cubic/friction/mu0-$r" "$inc_case" \
      "--time 0.3 --snapshot-every 0.01 --mu0-ratio $r" "$inc_meas"
  done
  run incline 2 "$dp" "cubic/friction/morris" "$inc_case" \
    "--time 0.3 --snapshot-every 0.01 --viscous-form morris" "$inc_meas"
done
fi

# 4. Granular column collapse (2D), L0 = 0.1 m wide, a = H0/L0 = 0.5, 1, 1.5
#    (short regime), 3, 5, 8 (tall), Mohr-Coulomb c = 0, phi = 30 degrees,
#    rho = 2000, mu_B = 1 Pa s (Cross), cubic kernel and friction walls only,
#    run to rest (kinetic energy below 1% of its peak for 5 sqrt(L0/g) =
#    0.5 s; at most 5 s). L0/dp = 8, 16, 32 (a <= 3 only at 32), the
#    cheaper aspects first.
col_case="--column 0.1 --density 2000 --viscosity 1 --cohesion 0 --friction-angle 30"
col_run="--until-rest --rest-time 0.5 --max-time 5 --kernel cubic"
if want column; then
for dp in $(spacings 0.0125 0.00625 0.003125); do
  for a in 0.5 1 1.5 3 5 8; do
    # the tall columns at the finest spacing would take over an hour more
    [[ $dp == 0.003125 ]] && [[ $a == 5 || $a == 8 ]] && continue
    run column 2 "$dp" "cubic/a=$a" "$col_case --aspect $a" "$col_run" "--column 0.1 --aspect $a"
  done
done
fi

# 5. Poiseuille flow (2D) between two friction plates tilted by 80 degrees
#    (lsph-case channel), open at both ends: gap L = 0.1 m, 6 L long, g =
#    9.81 m/s^2, so F = g sin 80 = 9.66 m/s^2 drives the flow and g cos 80 =
#    1.70 m/s^2 across the gap adds 0.17 kPa of hydrostatic pressure;
#    Newtonian mu = 220 Pa s (nu = 0.22 m^2/s, Re = F L^3/(8 nu^2) = 0.025,
#    as Morris et al. 1997's L = 1 mm, nu = 1e-6 m^2/s, F = 2e-4 m/s^2),
#    from rest for 0.5 L^2/nu = 0.0227 s. L/dp = 10, 20, 40, both kernels.
ch_case="--height 0.1 --angle 80 --viscosity 220"
ch_meas="--height 0.1 --angle 80"
if want poiseuille; then
for dp in $(spacings 0.01 0.005 0.0025); do
  for k in cubic wendland; do
    run poiseuille 2 "$dp" "$k" "$ch_case" \
      "--time 0.0227273 --rheology newtonian --kernel $k" "$ch_meas"
  done
  # the viscous force as Morris et al. 1997's Laplacian
  run poiseuille 2 "$dp" "cubic/morris" "$ch_case" \
    "--time 0.0227273 --rheology newtonian --viscous-form morris" "$ch_meas"
done
fi

# 6. Bingham Poiseuille flow in the same channel, 4 L long: cohesion tau0 =
#    161.02 Pa with friction angle 0 (tau_y = tau0), mu_B = 220 Pa s, so the
#    plug half-width is y0 = tau0/(rho F) = L/6; Cross model from rest for
#    0.6 L^2/nu_B = 0.0273 s. The viscous step 0.125 h^2 rho/mu0 sets the
#    cost, which grows with mu0/mu_B: 1e2 at L/dp = 10 and 20 (Wendland at
#    10 too), 1e3 at L/dp = 10 (2 min; not with --quick); 1e3 at 20 (about
#    45 min) and 1e4 (about 30 min at L/dp = 10) are left out.
bi_case="--height 0.1 --length 0.4 --angle 80 --viscosity 220 --cohesion 161.02"
bi_run="--time 0.0272727 --snapshot-every 0.00272727"
# yield_runs CASE "CASE ARGS" "MEASURE ARGS": the runs of the Bingham cases
yield_runs() {
  local c=$1 ca=$2 ma=$3 dp
  for dp in $(spacings 0.01 0.005); do
    run "$c" 2 "$dp" "cubic/mu0-1e2" "$ca" "$bi_run --mu0-ratio 100" "$ma"
    run "$c" 2 "$dp" "cubic/mu0-1e2/morris" "$ca" \
      "$bi_run --mu0-ratio 100 --viscous-form morris" "$ma"
    if [[ $dp == 0.01 ]]; then
      run "$c" 2 "$dp" "wendland/mu0-1e2" "$ca" "$bi_run --mu0-ratio 100 --kernel wendland" "$ma"
      ((quick)) || run "$c" 2 "$dp" "cubic/mu0-1e3" "$ca" "$bi_run --mu0-ratio 1000" "$ma"
    fi
  done
}
if want bingham; then yield_runs bingham "$bi_case" "$ch_meas"; fi

# 7. Bingham film (2D, lsph-case film) of depth H = 0.05 m, 8 H long, on a
#    friction plate tilted by 80 degrees (overhanging it by (2 + tan 80) H
#    at each end), free surface, open at both ends:
#    the material of 6 (plug thickness tau0/(rho g sin 80) = H/3, sheared
#    layer 2H/3 as thick as the channel's), 0.0273 s. H/dp = 5, 10 with
#    mu0/mu_B = 1e2 (Wendland at 5), 1e3 at H/dp = 5 (not with --quick).
fi_case="--height 0.05 --length 0.4 --angle 80 --viscosity 220 --cohesion 161.02"
fi_meas="--height 0.05 --angle 80"
if want film; then yield_runs film "$fi_case" "$fi_meas"; fi

# 8. Sand flume after Moriguchi et al. 2009 as the seed paper's section 3
#    (2D, lsph-case flume): a 0.6 m x 0.25 m block of sand, Table 1's
#    rho = 1379 kg/m^3, mu_B = 1 Pa s, c = 0, phi = 40 degrees (Cross model),
#    released at the top of a 1.5 m friction plate at 45 and 55 degrees; a
#    0.15 m high measuring wall 0.24 m along the floor from the foot; 2 s,
#    the force every 1 ms. Friction bottom against --free-slip (every wall
#    free slip, the paper's free-slip case). dp = 0.05, 0.025, 0.0125 (60,
#    240, 960 particles; the paper has 1525), cubic, Wendland at the two
#    coarser. The trends are judged in summarise.py.
fl_case="--density 1379 --viscosity 1 --cohesion 0 --friction-angle 40"
fl_run="--time 2 --series-every 0.001"
if want flume; then
for dp in $(spacings 0.05 0.025 0.0125); do
  for ang in 45 55; do
    for k in cubic wendland; do
      if [[ $k == wendland && $dp == 0.0125 ]]; then continue; fi
      for bc in friction free-slip; do
        fs=""
        if [[ $bc == free-slip ]]; then fs="--free-slip"; fi
        run flume 2 "$dp" "$k/$bc/${ang}deg" "$fl_case --angle $ang" \
          "$fl_run --kernel $k $fs" "--flume-width 0.5"
      done
    done
  done
done
fi

# 9. Yield that holds (rung 8): the elasto-plastic model (--rheology
#    elastoplastic) on the cases of 3 and 4, and the Coulomb block.
#    - The incline of 3 (c = 0, phi = phi_b = 20 degrees), friction and
#      free slip, dp = 0.025, 0.0125, 0.00625.
#    - The Coulomb block: a block whose bulk is stronger than its base (c = 5
#      kPa, phi = 40) on the same plate with the basal friction angle 20:
#      the rigid Coulomb block's g (sin 30 - cos 30 tan 20) = 1.813 m/s^2,
#      the same spacings. The ladder judges it, like every friction incline
#      of measure.py, at 10%; the issue's 5% is checked by
#      tests/unit/test_solver_plastic.c (and the rung-8 text reports the
#      errors against it).
#    - The column collapse of 4 (phi = 30, c = 0), every aspect ratio at
#      L0/dp = 8, 16 and 32 (a <= 3 at 32), with the Cross model's rows of 4
#      beside it.
ep_run="--rheology elastoplastic"
if want yield; then
for dp in $(spacings 0.025 0.0125 0.00625); do
  run incline 2 "$dp" "elastoplastic/friction" "$inc_case" "--time 0.3 --snapshot-every 0.01 $ep_run" \
    "$inc_meas"
  run incline 2 "$dp" "elastoplastic/free-slip" "$inc_case" \
    "--time 0.3 --snapshot-every 0.01 $ep_run --free-slip" "$inc_meas --free-slip"
  run incline 2 "$dp" "elastoplastic/coulomb-block" \
    "--angle 30 --length 0.5 --height 0.2 --density 2000 --viscosity 0.1 --cohesion 5000 --friction-angle 40" \
    "--time 0.3 --snapshot-every 0.01 $ep_run --basal-friction-angle 20" "$inc_meas"
done
for dp in $(spacings 0.0125 0.00625 0.003125); do
  for a in 0.5 1 1.5 3 5 8; do
    [[ $dp == 0.003125 ]] && [[ $a == 5 || $a == 8 ]] && continue
    run column 2 "$dp" "elastoplastic/a=$a" "$col_case --aspect $a" "$col_run $ep_run" \
      "--column 0.1 --aspect $a"
  done
done
fi

fi
if ((!report_only)); then
  echo $(($(date +%s) - start)) >"$out/elapsed"
  echo "validate: runs done in $(cat "$out/elapsed") s" >&2
fi
elapsed_arg=()
[[ -s $out/elapsed ]] && elapsed_arg=(--elapsed "$(cat "$out/elapsed")")
"$py" "$src/scripts/validation/summarise.py" "$csv" "$out" "${elapsed_arg[@]}"
for c in $all_cases; do
  [[ -s $out/chart-$c.tsv ]] || continue
  gnuplot -e "datafile='$out/chart-$c.tsv'; front='$out/pareto-$c.tsv'; outfile='$out/validation-$c.png'; casename='$(head -1 "$out/chart-$c.title")'; threads='$threads'" \
    "$src/scripts/validation/chart.gp"
done
# run-out and height against a, per spacing: the default options, and the
# elasto-plastic model of rung 8
for m in "" -elastoplastic; do
  [[ -s $out/column-runout$m.tsv ]] || continue
  model=$([[ -z $m ]] && echo "default options" || echo "--rheology ${m#-}")
  gnuplot -e "datafile='$out/column-runout$m.tsv'; outfile='$out/validation-column$m.png'; model='$model'; dps='$(sed -n 's/^# dp \([^:]*\):.*/\1/p' "$out/column-runout$m.tsv" | tr '\n' ' ')'" \
    "$src/scripts/validation/column.gp"
done
imp_fine=$out/runs/impact-2d-0.0075-cubic
if [[ -s $imp_fine-friction.pressure.tsv && -s $imp_fine-free-slip.pressure.tsv ]]; then
  gnuplot -e "fric='$imp_fine-friction.pressure.tsv'; slip='$imp_fine-free-slip.pressure.tsv'; outfile='$out/validation-impact.png'" \
    "$src/scripts/validation/impact.gp"
fi
if [[ -s $out/flume-force.tsv ]]; then # force on the wall against time, finest cubic runs
  gnuplot -e "datafile='$out/flume-force.tsv'; outfile='$out/validation-flume.png'; titles='$(sed -n 's/^# \([0-9]*deg\/[a-z-]*\) dp .*/\1/p' "$out/flume-force.tsv" | tr '\n' ' ')'; dp='$(sed -n 's/^# [0-9]*deg\/[a-z-]* dp \(.*\)/\1/p' "$out/flume-force.tsv" | head -1)'; width=0.5" \
    "$src/scripts/validation/flume.gp"
fi
if ((update_doc)); then
  mkdir -p "$src/docs/img"
  cp "$out"/validation-*.png "$src/docs/img/"
  "$py" "$src/scripts/validation/summarise.py" "$csv" "$out" "${elapsed_arg[@]}" \
    --doc "$src/docs/validation.md"
  # the dry run's accuracy table, from the same rows (tests/unit/test_accuracy.c
  # checks the two agree; rebuild for lsph-run to use it)
  "$py" "$src/scripts/validation/accuracy_table.py" "$csv" "$src/libcore/run/accuracy_table.h"
fi
echo "validate: $out/results.csv, $out/summary.md, $out/validation-*.png ($(($(date +%s) - start)) s)" >&2
# Exit status from the finest default runs (summarise.py writes the verdict).
[[ $(cat "$out/verdict") == pass ]]
