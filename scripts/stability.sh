#!/usr/bin/env bash
# The stability study (docs/stability.md): where the methods of lsph-run
# fail. Five parts, each a set of runs on one thread, two at a time:
#   1 rheology   plain Bingham against the Cross model (and its mu0 ratio)
#   2 time step  the factors of eq (28) raised until runs fail
#   3 long rest  a tank and a deposit for 1e5 steps: delta-SPH on and off, Wendland
#   4 terrain    slopes 30-80 degrees, rough DEMs, boundary layers
#   5 pairing    cubic spline against Wendland C2 over h/dp
# and a table of margins (part 6). Results: CSV files, PNG charts and
# report.md (every table) in the output folder.
#
#   scripts/stability.sh [--quick] [--out DIR] [-j N] [--run-options OPTS] [--no-run]
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  [ "$1" = 0 ] || exec >&2
  cat <<'EOF'
Usage: scripts/stability.sh [--quick] [--out DIR] [-j N] [--run-options OPTS] [--no-run]
  --quick     a smoke run of every part with a few coarse cases (a minute or two)
  --out DIR   where the runs, CSV tables, charts and report.md go (out/stability)
  -j N        runs at a time (2); every run uses one thread
  --run-options OPTS  more lsph-run options for every run (e.g. '--integrator pec')
  --no-run    analyse the runs already in DIR again (tables, charts, report)
Environment: LSPH_BUILD (build folder, default build).
EOF
  exit "$1"
}
quick=0 out=out/stability jobs=2 no_run=0
export LSPH_RUN_OPTIONS=
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --no-run) no_run=1 ;;
    --out) [ $# -ge 2 ] || usage 2; out=$2; shift ;;
    -j | --jobs) [ $# -ge 2 ] || usage 2; jobs=$2; shift ;;
    --run-options) [ $# -ge 2 ] || usage 2; LSPH_RUN_OPTIONS=$2; shift ;;
    -h | --help) usage 0 ;;
    *) echo "stability: unknown option '$1'" >&2; usage 2 ;;
  esac
  shift
done
case $jobs in '' | *[!0-9]* | 0) echo "stability: -j needs a positive integer" >&2; exit 2 ;; esac

say() { printf 'stability: %s\n' "$*" >&2; }
if [ "$no_run" = 1 ]; then
  [ -f "$out/jobs.txt" ] && [ -f "$out/mode" ] || { say "$out: no runs to analyse (run without --no-run first)"; exit 1; }
  quick=$(cat "$out/mode")
else
  scripts/setup.sh
fi
for t in gnuplot h5dump gdalwarp timeout; do
  command -v "$t" >/dev/null || { say "$t: not found (scripts/setup.sh installs it)"; exit 1; }
done
build=${LSPH_BUILD:-build}
export LSPH_BIN=$build/tools
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_NUM_THREADS=1
st=scripts/stability
bin=$LSPH_BIN
sc=$out/scenes runs=$out/runs
start=$(date +%s)

# awk arithmetic for the shell: calc 'EXPR' prints its value
calc() { awk "BEGIN { printf \"%.10g\", ($1) }"; }
# the material of the default scene (data/scene.env)
. data/scene.env
mat=$MATERIAL
tomlv() { sed -n "s/^$1 *= *\\([-0-9.eE+]*\\).*/\\1/p" "$mat"; }
rho=$(tomlv density) mub=$(tomlv viscosity) coh=$(tomlv cohesion) phi=$(tomlv friction_angle)
matopt="--density $rho --viscosity $mub --cohesion $coh --friction-angle $phi"

# ---- settings: the full study and the smoke run -------------------------
if [ "$quick" = 1 ]; then
  cap=8                                 # wall seconds for runs expected to need far more
  col_dp=2.5 col_t=2                    # part 1 column (10 m wide, 20 m high)
  ratios="1e3 1e4" floors="1e-9 1"
  inc_dp=2 inc_t=0.5 creep_floors="1"   # part 1 creep block (40 m x 8 m on 25 degrees)
  db2_dp=0.025 db3_dp=0.0625 inc3_dp=0.1 dt_t=0.15 col2_t=2 inc3_t=0.1
  cfls="0.25 1 2" forces="0.25 4" viscs="0.125 0.5" alls="1 2"
  rest_steps=3000 tank_dp=0.1
  angles="40 80" slope_layers="1 3" fillets="0 50" cells="2.5" amps="0 1" rough_layers="1 3"
  real_amps="" real_layers=""
  hfs="1.3 2" pair_tank_t=1 pair_db_t=0.3 pair_dp=0.1
else
  cap=60
  col_dp=0.8333333333 col_t=6
  ratios="1e2 1e3 1e4 1e5" floors="1e-9 1e-6 1e-4 1e-2 0.1 1 10"
  inc_dp=1 inc_t=2 creep_floors="1e-2 0.1 1 10"
  db2_dp=0.0125 db3_dp=0.025 inc3_dp=0.05 dt_t=0.3 col2_t=6 inc3_t=0.375
  cfls="0.25 0.5 1 1.4 2 2.8 4" forces="0.25 4 16"
  viscs="0.125 0.25 0.5 1 2" alls="1 2 2.8 4 5.6 8 11.3 16"
  rest_steps=100000 tank_dp=0.05
  angles="30 40 50 60 70 80" slope_layers="1 2 3 5" fillets="0 10 50" cells="1.25 2.5 5 10"
  amps="0 0.25 0.5 1 1.5 2" rough_layers="1 2 3 4"
  real_amps="0 1 2.5 3.5 5" real_layers="3 5"
  hfs="1.3 1.5 1.8 2 2.2 2.5" pair_tank_t=10 pair_db_t=0.6 pair_dp=0.05
fi

inc_h=8 inc_angle=25               # the creep block: height (m), slope (deg)
ter_dp=2.5 ter_t=15 crs=EPSG:32616  # part 4: spacing, simulated time, the DEMs' CRS
long=600                            # the cap of runs meant to finish

if [ "$no_run" = 0 ]; then
  rm -rf "$sc" "$runs" "$out/charts"
  mkdir -p "$sc" "$runs" "$out/charts"
  echo "$quick" > "$out/mode"
  # what ran where: the source, the machine and its load (timings depend on it)
  {
    echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "lsph: $($bin/lsph-run --version | head -1 | tr -d '(')"
    if git rev-parse --short HEAD >/dev/null 2>&1; then
      echo "source: commit $(git rev-parse --short HEAD), $(git status --porcelain libcore tools | wc -l) changed files in libcore/ and tools/"
    fi
    echo "machine: $(getconf _NPROCESSORS_ONLN) cores; load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
    [ -z "$LSPH_RUN_OPTIONS" ] || echo "lsph-run options added to every run: $LSPH_RUN_OPTIONS"
  } > "$out/meta.txt"

  # ---- the job list: "COST PROGRAM ARGS...", run longest first ------------
  jobsfile=$out/jobs.txt
  : > "$jobsfile"
  run() { # run COST NAME CAP INPUT [lsph-run options]
    local cost=$1; shift
    echo "$cost $st/run-one.sh $runs $*" >> "$jobsfile"
  }
  # Part 1: rheology. A column of the default scene's material (10 m wide,
  # 20 m high) collapsing in a tank, and a sub-yield block creeping on 25 deg.
  say "preparing the scenes"
  $bin/lsph-case dam-break --column 10 --dp "$col_dp" $matopt -o "$sc/column.h5"
  # runs expected to need far more than the study can give (mu0 >= 1e5 mu_B,
  # floors below 0.05 /s) stop at the cap and are projected
  capof() { if [ "$(calc "$1")" = 1 ]; then echo "$cap"; else echo "$long"; fi; }
  for r in $ratios; do
    run "$(calc "$r / 50")" rh-col-cross-$r "$(capof "$r >= 1e5")" "$sc/column.h5" --time "$col_t" --mu0-ratio "$r"
  done
  for f in $floors; do
    run "$(calc "40 / ($f + 0.01)")" rh-col-bingham-$f "$(capof "$f < 0.05")" "$sc/column.h5" --time "$col_t" \
      --rheology bingham --shear-floor "$f"
  done
  $bin/lsph-case incline --dim 2 --angle $inc_angle --length 40 --height $inc_h --dp "$inc_dp" $matopt -o "$sc/creep.h5"
  for r in $ratios; do
    run "$(calc "$r / 1000")" rh-creep-cross-$r "$long" "$sc/creep.h5" --time "$inc_t" --mu0-ratio "$r" --snapshot-every "$(calc "$inc_t / 4")"
  done
  for f in $creep_floors; do
    run "$(calc "1 / $f")" rh-creep-bingham-$f "$long" "$sc/creep.h5" --time "$inc_t" --rheology bingham \
      --shear-floor "$f" --snapshot-every "$(calc "$inc_t / 4")"
  done

  # Part 2: time step. Water dam breaks (a = 0.25 m) in 2D and 3D, the
  # column above (2D) and a cohesive block sliding on a 30 deg plate (3D).
  $bin/lsph-case dam-break --column 0.25 --dp "$db2_dp" -o "$sc/db2.h5"
  $bin/lsph-case dam-break --dim 3 --column 0.25 --dp "$db3_dp" -o "$sc/db3.h5"
  $bin/lsph-case incline --dim 3 --angle 30 --length 0.8 --width 0.3 --height 0.2 --dp "$inc3_dp" \
    --density 2000 --viscosity 40 --cohesion 1000 --friction-angle 0 -o "$sc/inc3.h5"
  # the scenes of part 2: column1e4 is the column with mu0 = 1e4 mu_B, where
  # the viscous limit binds ten times harder
  sfile() { case $1 in column1e4) echo "$sc/column.h5" ;; *) echo "$sc/$1.h5" ;; esac; }
  sopts() { case $1 in column1e4) echo "--mu0-ratio 1e4" ;; esac; }
  dtrun() { # dtrun SCENE T COST SWEEP VALUE: one factor of eq (28) set, or all scaled
    local scene=$1 t=$2 cost=$3 sweep=$4 v=$5 opt
    case $sweep in
      cfl) [ "$v" = 0.25 ] && return; opt="--cfl $v" ;;
      viscous) [ "$v" = 0.125 ] && return; opt="--viscous-factor $v" ;;
      force) [ "$v" = 0.25 ] && return; opt="--force-factor $v" ;;
      all) [ "$v" = 1 ] && return
           opt="--cfl $(calc "0.25 * $v") --viscous-factor $(calc "0.125 * $v") --force-factor $(calc "0.25 * $v")" ;;
    esac
    run "$cost" "dt-$scene-$sweep-$v" "$cap" "$(sfile $scene)" --time "$t" $opt $(sopts $scene)
  }
  # every sweep's default value is one run per scene: dt-SCENE-default
  run 25 dt-db2-default "$long" "$sc/db2.h5" --time "$dt_t"
  run 40 dt-db3-default "$long" "$sc/db3.h5" --time "$dt_t"
  run 8 dt-column-default "$long" "$sc/column.h5" --time "$col2_t"
  run 20 dt-inc3-default "$long" "$sc/inc3.h5" --time "$inc3_t"
  run 30 dt-column1e4-default "$long" "$sc/column.h5" --time "$col2_t" --mu0-ratio 1e4
  for v in $cfls; do dtrun db2 "$dt_t" 3 cfl "$v"; dtrun db3 "$dt_t" "$(calc "40 * 0.25 / $v")" cfl "$v"; done
  for v in $forces; do dtrun db2 "$dt_t" 3 force "$v"; dtrun db3 "$dt_t" 40 force "$v"; done
  for v in $alls; do
    dtrun db2 "$dt_t" 3 all "$v"; dtrun db3 "$dt_t" "$(calc "40 / $v")" all "$v"
    dtrun column "$col2_t" "$(calc "8 / $v")" all "$v"; dtrun inc3 "$inc3_t" "$(calc "20 / $v")" all "$v"
  done
  for v in $viscs; do
    dtrun column1e4 "$col2_t" "$(calc "30 * 0.125 / $v")" viscous "$v"; dtrun inc3 "$inc3_t" "$(calc "20 * 0.125 / $v")" viscous "$v"
  done

  # Part 3: long rest. The steps are set through the simulated time: rest_steps
  # times the first step of a one-step probe.
  $bin/lsph-case tank --dp "$tank_dp" -o "$sc/tank.h5"
  first_dt() {
    $bin/lsph-run "$1" --time 1e-9 -j 1 -q --checkpoint-every 0 -o "$sc/probe.h5"
    $st/h5data.sh "$sc/probe.h5" /run/series/dt | head -1
    rm -f "$sc/probe.h5" "$sc/probe.h5.xmf"
  }
  for s in tank column; do
    dt0=$(first_dt "$sc/$s.h5")
    t=$(calc "$rest_steps * $dt0")
    echo "$s $dt0 $t" >> "$sc/rest-times.txt"
    for v in cubic-marrone cubic-none wendland-marrone; do
      run "$(calc "$rest_steps / 1000")" "rest-$s-$v" "$long" "$sc/$s.h5" --time "$t" --kernel "${v%-*}" \
        --delta "${v#*-}" --snapshot-every "$(calc "$t / 20")" --series-every "$(calc "$t / 4000")" \
        --pairing-limit 0 # pairing is measured here, not stopped
    done
  done

  # Part 4: terrain. 2D profiles of synthetic slopes (plane, then flat ground)
  # and of the default scene's DEM, rough versions of both; a 10 m thick,
  # 60 m long mass of the default material released near the top.
  mkdir -p "$sc/dem"
  slope_job() { # slope_job NAME ANGLE CELL AMP LAYERS FILLET
    local name=$1 angle=$2 cell=$3 amp=$4 layers=$5 fillet=$6 dem nc prof s2
    dem=$sc/dem/slope-$angle-$cell-$amp-$fillet.asc
    if [ ! -f "$dem" ]; then
      awk -v angle="$angle" -v drop=150 -v flat=400 -v cell="$cell" -v fillet="$fillet" -f $st/slope-dem.awk |
        awk -v amp="$amp" -v seed=1 -f $st/add-noise.awk > "$dem"
    fi
    nc=$(awk 'tolower($1) == "ncols" { print $2; exit }' "$dem")
    prof=$(awk -v c="$cell" -v n="$nc" 'BEGIN { y = 4000000 + 2.5 * c
      printf "%.4f,%.4f,%.4f,%.4f", 500000 + c / 2, y, 500000 + (n - 0.5) * c, y }')
    s2=$(calc "5 + 60 * cos($angle * atan2(1, 1) / 45)")
    echo "2 $st/terrain-one.sh $runs $name $long $dem $crs $ter_dp $layers $prof 5,$s2 10 $mat --time $ter_t" >> "$jobsfile"
  }
  for a in $angles; do for R in $fillets; do for l in $slope_layers; do
    slope_job "ter-slope-$a-$R-$l" "$a" "$ter_dp" 0 "$l" "$R"
  done; done; done
  for c in $cells; do for A in $amps; do for l in $rough_layers; do
    slope_job "ter-rough-$c-$A-$l" 40 "$c" "$A" "$l" 0
  done; done; done
  if [ -n "$real_amps" ]; then
    [ -f "$DEM" ] || scripts/default-scene.sh "$DEM"
    # the profile of data/Makefile's sweep, on the DEM resampled to 5 m cells
    gdalwarp -q -overwrite -t_srs "$CRS" -tr 5 5 -te 748100 4045400 751900 4045450 -r bilinear \
      -ot Float32 -of AAIGrid "$DEM" "$sc/dem/real-0.asc"
    for A in $real_amps; do
      [ "$A" = 0 ] || awk -v amp="$A" -v seed=1 -f $st/add-noise.awk "$sc/dem/real-0.asc" > "$sc/dem/real-$A.asc"
      for l in $real_layers; do
        echo "25 $st/terrain-one.sh $runs ter-real-$A-$l $long $sc/dem/real-$A.asc $CRS 5 $l 748200,4045425,751800,4045425 150,550 20 $mat --time 60" >> "$jobsfile"
      done
    done
  fi

  # Part 5: pairing. A tank at rest and a dam break, both kernels over h/dp.
  $bin/lsph-case tank --dp "$pair_dp" -o "$sc/pair-tank.h5"
  for k in cubic wendland; do for hf in $hfs; do
    run "$(calc "8 * $hf")" "pair-tank-$k-$hf" "$long" "$sc/pair-tank.h5" --time "$pair_tank_t" --kernel $k --h-factor "$hf" --pairing-limit 0
    run "$(calc "6 * $hf")" "pair-db2-$k-$hf" "$long" "$sc/db2.h5" --time "$pair_db_t" --kernel $k --h-factor "$hf" --pairing-limit 0
  done; done

  njobs=$(wc -l < "$jobsfile")
  say "$njobs runs, $jobs at a time (every run on one thread; progress below)"
  sort -k1,1gr "$jobsfile" | cut -d' ' -f2- | xargs -P "$jobs" -L 1 bash -c '"$@"' run || true
  missing=0
  for f in $(sort -k1,1gr "$jobsfile" | awk '{ print $4 }'); do [ -f "$runs/$f.res" ] || missing=$((missing + 1)); done
  [ "$missing" = 0 ] || { say "$missing runs left no result (see $runs/*.err)"; exit 1; }
  say "runs done after $(( $(date +%s) - start )) s"
  echo "runs: $njobs, $jobs at a time, $(( $(date +%s) - start )) s; load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/meta.txt"
fi
say "analysing"
mkdir -p "$out/charts"

# ---- analysis helpers -----------------------------------------------------
resf() { awk -F'\t' -v f="$2" '{ print $f }' "$runs/$1.res"; }   # field of NAME.res
h5of() { if [ -f "$runs/$1.h5" ]; then echo "$runs/$1.h5"; elif [ -f "$runs/$1.h5.ckpt" ]; then echo "$runs/$1.h5.ckpt"; fi; }
stats() { # the sstats.awk line of NAME, or NaNs
  local f; f=$(h5of "$1")
  if [ -n "$f" ]; then $st/series.sh "$f" | awk -f $st/sstats.awk; else awk -f $st/sstats.awk < /dev/null; fi
}
spacing() { $st/h5data.sh -a "$1" /spacing; }
# the state (snapshot group or /run/final) of FILE whose time is nearest T
snap_near() {
  $st/h5data.sh -s "$1" | awk -v t="$2" '{ d = $2 - t; if (d < 0) d = -d; if (best == "" || d < best) { best = d; g = $1; tt = $2 } }
                                       END { print g, tt }'
}
snap_last() { $st/h5data.sh -s "$1" | tail -1; }   # the final state, else the last snapshot
com() { $st/h5data.sh "$1" "$2/position" | awk '{ x += $1; z += $3; n++ } END { printf "%.12g %.12g", x / n, z / n }'; }
csvline() { local IFS=,; echo "$*"; }

# ---- part 1 -----------------------------------------------------------------
r1=$out/rheology-column.csv
csvline model parameter low_shear_viscosity_Pa_s outcome cause time_reached_s steps wall_s \
  dt_median_s dt_min_s share_viscous steps_per_sim_s projected_steps projected_wall_s front_m front_diff_pct > "$r1"
# plain Bingham's low-shear viscosity: mu_B + tau_y / floor with tau_y at the
# base of the column, c + rho g H tan(phi)
tauy=$(calc "$coh + $rho * 9.81 * 20 * sin($phi * atan2(1, 1) / 45) / cos($phi * atan2(1, 1) / 45)")
mkdir -p "$out/rheology"
ref_front=
for m in cross bingham; do
  list=$ratios; [ $m = bingham ] && list=$floors
  for p in $list; do
    n=rh-col-$m-$p
    read -r rec tend dtmin dtmed dtmean scfl svis sfor f0 f1 kp ke <<<"$(stats $n)"
    oc=$(resf $n 2) cause=$(resf $n 3) t=$(resf $n 5) steps=$(resf $n 4) wall=$(resf $n 6)
    [ "$t" = - ] && t=NaN; [ "$steps" = - ] && steps=NaN
    if [ $m = cross ]; then mu=$(calc "$p * $mub"); else mu=$(calc "$mub + $tauy / $p"); fi
    front=NaN
    [ "$oc" = completed ] && front=$(calc "$f1 + $col_dp / 2")
    [ $m = cross ] && [ "$p" = 1e3 ] && ref_front=$front
    proj=$(awk -v s="$steps" -v t="$t" -v T="$col_t" -v w="$wall" 'BEGIN {
      if (t != "NaN" && t + 0 > 0) printf "%.4g %.4g %.4g", s / t, s * T / t, w * T / t; else print "NaN NaN NaN" }')
    f=$(h5of $n)
    # dt against time, about 400 points
    [ -n "$f" ] && $st/series.sh "$f" | awk -v n="$rec" 'BEGIN { k = int(n / 400) + 1 } !/^#/ && (NR % k == 2) { print $1 "\t" $2 }' > "$out/rheology/dt-$m-$p.tsv"
    csvline $m "$p" "$mu" "$oc" "$cause" "$t" "$steps" "$wall" "$dtmed" "$dtmin" "$svis" $proj "$front" X >> "$r1"
  done
done
# the front against the default (Cross, mu0 = 1000 mu_B)
awk -F, -v r="${ref_front:-NaN}" 'BEGIN { OFS = "," } NR == 1 { print; next }
  { $16 = ($15 == "NaN" || r == "NaN") ? "NaN" : sprintf("%.2f", 100 * ($15 - r) / r); print }' "$r1" > "$r1.tmp" && mv "$r1.tmp" "$r1"

r1c=$out/rheology-creep.csv
csvline model parameter low_shear_viscosity_Pa_s outcome steps wall_s t1_s t2_s creep_m_s \
  estimate_m_s ratio estimate_cross_m_s ratio_cross normal_m_s base_m_s top_m_s inertial_time_s > "$r1c"
sin=$(calc "sin($inc_angle * atan2(1, 1) / 45)") cos=$(calc "cos($inc_angle * atan2(1, 1) / 45)")
for m in cross bingham; do
  list=$ratios; [ $m = bingham ] && list=$creep_floors
  for p in $list; do
    n=rh-creep-$m-$p
    oc=$(resf $n 2) steps=$(resf $n 4) wall=$(resf $n 6)
    if [ $m = cross ]; then mu=$(calc "$p * $mub"); else mu=$(calc "$mub + ($coh + $rho * 9.81 * $inc_h * $cos * 0.57735) / $p"); fi
    creep=NaN est=NaN ratio=NaN estc=NaN ratioc=NaN nrm=NaN t1=NaN t2=NaN base=NaN top=NaN
    f=$(h5of $n)
    if [ "$oc" = completed ] && [ -n "$f" ]; then
      read -r g1 t1 <<<"$(snap_near "$f" "$(calc "$inc_t / 2")")"
      read -r g2 t2 <<<"$(snap_near "$f" "$inc_t")"
      read -r x1 z1 <<<"$(com "$f" "$g1")"
      read -r x2 z2 <<<"$(com "$f" "$g2")"
      # down the slope: (cos, -sin); the outward normal: (sin, cos)
      creep=$(calc "(($x2 - $x1) * $cos - ($z2 - $z1) * $sin) / ($t2 - $t1)")
      nrm=$(calc "(($x2 - $x1) * $sin + ($z2 - $z1) * $cos) / ($t2 - $t1)")
      # at the end, in the middle half of the block: the speed down the slope
      # of the bottom and of the top layer of particles
      read -r base top <<<"$($st/h5data.sh "$f" "$g2/position" "$g2/velocity" |
        awk -v s="$sin" -v c="$cos" -v dp="$inc_dp" '{ n++; a[n] = $1 * c - $3 * s; h[n] = $1 * s + $3 * c; u[n] = $4 * c - $6 * s
              if (n == 1 || a[n] < amin) amin = a[n]; if (n == 1 || a[n] > amax) amax = a[n]; if (h[n] > hmax) hmax = h[n] }
          END { lo = amin + (amax - amin) / 4; hi = amax - (amax - amin) / 4
                for (i = 1; i <= n; i++) if (a[i] > lo && a[i] < hi) {
                  if (h[i] < dp) { b += u[i]; nb++ } else if (h[i] > hmax - dp / 2) { t += u[i]; nt++ } }
                printf "%.6g %.6g", nb ? b / nb : "NaN", nt ? t / nt : "NaN" }')"
    fi
    inert=$(calc "$rho * $inc_h * $inc_h / $mu")
    if [ $m = cross ]; then
      # the layer estimate of docs/solver.md: surface speed rho g sin H^2 / (2 mu0)
      est=$(calc "$rho * 9.81 * $sin * $inc_h * $inc_h / (2 * $mu)")
      # with the Cross model's saturation: below yield the shear rate is
      # tau / (mu0 (1 - tau / tau_y)) (mu_B << mu0), tau = rho g sin d and
      # tau_y = c + rho g cos d tan(phi) at depth d; the surface speed is its
      # integral over the depth
      estc=$(awk -v r="$rho" -v s="$sin" -v c="$cos" -v H="$inc_h" -v mu="$mu" -v coh="$coh" -v phi="$phi" 'BEGIN {
        tp = sin(phi * atan2(1, 1) / 45) / cos(phi * atan2(1, 1) / 45); N = 1000
        for (i = 0; i < N; i++) { d = (i + 0.5) * H / N; tau = r * 9.81 * s * d; ty = coh + r * 9.81 * c * d * tp
          if (tau >= ty) { print "NaN"; exit } v += tau / (mu * (1 - tau / ty)) * H / N }
        printf "%.6g", v }')
      [ "$creep" = NaN ] || ratio=$(calc "$creep / $est")
      [ "$creep" = NaN ] || [ "$estc" = NaN ] || ratioc=$(calc "$creep / $estc")
    fi
    csvline $m "$p" "$mu" "$oc" "$steps" "$wall" "$t1" "$t2" "$creep" "$est" "$ratio" "$estc" "$ratioc" "$nrm" \
      "$base" "$top" "$inert" >> "$r1c"
  done
done

# ---- part 2 -----------------------------------------------------------------
r2=$out/timestep.csv
csvline scene sweep value factor_over_default outcome cause time_s steps wall_s share_cfl \
  share_viscous share_force answer answer_diff_pct verdict > "$r2"
answer_of() { # SCENE NAME: the checked figure (front position + dp/2; inc3: travel)
  local s=$1 n=$2
  read -r rec tend dtmin dtmed dtmean scfl svis sfor f0 f1 kp ke <<<"$(stats "$n")"
  case $s in
    db2) calc "($f1 + $db2_dp / 2)" ;; db3) calc "($f1 + $db3_dp / 2)" ;;
    column | column1e4) calc "($f1 + $col_dp / 2)" ;; inc3) calc "$f1 - $f0" ;;
  esac
  echo " $scfl $svis $sfor"
}
for s in db2 db3 column column1e4 inc3; do
  for sweep in cfl force viscous all; do
    case $sweep in cfl) list=$cfls d=0.25 ;; force) list=$forces d=0.25 ;; viscous) list=$viscs d=0.125 ;; all) list=$alls d=1 ;; esac
    [ -f "$runs/dt-$s-$sweep-$(set -- $list; echo "$2").res" ] || continue
    ref=
    for v in $list; do
      n=dt-$s-$sweep-$v
      [ "$v" = "$d" ] && n=dt-$s-default
      oc=$(resf $n 2) cause=$(resf $n 3) t=$(resf $n 5) steps=$(resf $n 4) wall=$(resf $n 6)
      read -r ans scfl svis sfor <<<"$(answer_of $s $n)"
      [ "$oc" = completed ] || ans=NaN
      [ "$v" = "$d" ] && ref=$ans
      diff=NaN verdict=$oc
      if [ "$oc" = completed ] && [ -n "$ref" ] && [ "$ref" != NaN ]; then
        diff=$(calc "100 * ($ans - $ref) / $ref")
        verdict=$(awk -v d="$diff" 'BEGIN { print (d > 10 || d < -10) ? "wrong" : "ok" }')
      fi
      csvline $s $sweep "$v" "$(calc "$v / $d")" "$oc" "$cause" "$t" "$steps" "$wall" "$scfl" "$svis" "$sfor" "$ans" "$diff" "$verdict" >> "$r2"
    done
  done
done
# margins: per scene and sweep the largest factor with every smaller one ok,
# and the first failure
r2m=$out/timestep-margins.csv
awk -F, 'BEGIN { OFS = "," ; print "scene,sweep,default,largest_ok,largest_ok_over_default,first_failure,first_failure_how" }
  NR == 1 { next }
  { k = $1 "," $2; if (!(k in seen)) { seen[k] = 1; order[++n] = k; def[k] = $3 / $4 }
    if (!(k in fail) && $15 == "ok") ok[k] = $3
    if (!(k in fail) && $15 != "ok") { fail[k] = $3; how[k] = ($15 == "blow-up" ? $6 : $15) } }
  END { for (i = 1; i <= n; i++) { k = order[i]
          print k, def[k], (k in ok ? ok[k] : "none"), (k in ok ? sprintf("%.3g", ok[k] / def[k]) : "0"),
                (k in fail ? fail[k] : "none"), (k in fail ? how[k] : "-") } }' "$r2" > "$r2m"

# ---- part 3 -----------------------------------------------------------------
r3=$out/rest.csv
csvline scene kernel delta outcome steps time_s wall_s com_drift_m com_drift_second_half_m drift_over_dp \
  mean_speed_end_m_s mean_speed_peak_m_s speed_scale_m_s p_rms p_mean p_maxabs nn_min_over_dp share_below_half > "$r3"
mkdir -p "$out/rest"
for s in tank column; do
  for v in cubic-marrone cubic-none wendland-marrone; do
    n=rest-$s-$v f=$(h5of $n) k=${v%-*} d=${v#*-}
    oc=$(resf $n 2) steps=$(resf $n 4) t=$(resf $n 5) wall=$(resf $n 6)
    [ -n "$f" ] || { csvline $s $k $d "$oc" "$steps" "$t" "$wall" NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN >> "$r3"; continue; }
    dp=$(spacing "$f")
    mass=$($st/h5data.sh "$f" /fluid/mass | awk '{ m += $1 } END { printf "%.12g", m }')
    read -r gE tE <<<"$(snap_last "$f")"
    read -r gH tH <<<"$(snap_near "$f" "$(calc "$tE / 2")")"
    read -r x0 z0 <<<"$(com "$f" /fluid)"
    read -r xh zh <<<"$(com "$f" "$gH")"
    read -r xe ze <<<"$(com "$f" "$gE")"
    drift=$(calc "sqrt(($xe - $x0) ^ 2 + ($ze - $z0) ^ 2)")
    drift2=$(calc "sqrt(($xe - $xh) ^ 2 + ($ze - $zh) ^ 2)")
    # the mean speed sqrt(2 KE / M) over time
    $st/series.sh "$f" | awk -v m="$mass" '!/^#/ { printf "%s\t%.6g\n", $1, sqrt(2 * $4 / m) }' > "$out/rest/speed-$s-$v.tsv"
    read -r uend upeak <<<"$(awk '{ u = $2; if (u > p) p = u } END { print u, p }' "$out/rest/speed-$s-$v.tsv")"
    # the speed scale sqrt(g D), D the depth of the mass at the end
    read -r np D prms pmean pmax <<<"$($st/h5data.sh "$f" "$gE/position" "$gE/pressure" | cut -f1,3,4 |
      awk -v dp="$dp" -v rho0="$( [ $s = tank ] && echo 1000 || echo "$rho")" -v g=9.81 -v dump="$out/rest/pressure-$s-$v.tsv" -f $st/pnoise.awk)"
    read -r nn _ _ _ below <<<"$($st/h5data.sh "$f" "$gE/position" | awk -v dp="$dp" -f $st/pairs.awk)"
    csvline $s $k $d "$oc" "$steps" "$t" "$wall" "$drift" "$drift2" "$(calc "$drift2 / $dp")" "$uend" "$upeak" \
      "$(calc "sqrt(9.81 * $D)")" "$prms" "$pmean" "$pmax" "$nn" "$below" >> "$r3"
  done
done

# ---- part 4 -----------------------------------------------------------------
r4=$out/terrain.csv
csvline set angle_deg toe_radius_m cell_m dp_m dp_over_cell amplitude_m amplitude_over_dp layers outcome cause time_s wall_s > "$r4"
for r in "$runs"/ter-*.res; do
  n=$(basename "$r" .res)
  IFS=- read -r _ set a b c <<<"$n"
  case $set in
    slope) angle=$a fillet=$b cell=$ter_dp amp=0 layers=$c dp=$ter_dp ;;
    rough) angle=40 fillet=0 cell=$a amp=$b layers=$c dp=$ter_dp ;;
    real) angle=NaN fillet=NaN cell=5 amp=$a layers=$b dp=5 ;;
  esac
  t=$(resf "$n" 5); [ "$t" = - ] && t=NaN
  csvline $set "$angle" "$fillet" "$cell" "$dp" "$(calc "$dp / $cell")" "$amp" "$(calc "$amp / $dp")" "$layers" \
    "$(resf "$n" 2)" "$(resf "$n" 3)" "$t" "$(resf "$n" 6)" >> "$r4"
done
sort -t, -k1,1 -k2,2g -k3,3g -k4,4g -k7,7g -k9,9g -o "$r4.tmp" <(tail -n +2 "$r4") && { head -1 "$r4"; cat "$r4.tmp"; } > "$r4.new" && mv "$r4.new" "$r4" && rm -f "$r4.tmp"

# ---- part 5 -----------------------------------------------------------------
r5=$out/pairing.csv
csvline scene kernel h_factor outcome steps wall_s nn_min nn_p01 nn_p05 nn_median share_below_half p_rms p_mean > "$r5"
for s in tank db2; do for k in cubic wendland; do for hf in $hfs; do
  n=pair-$s-$k-$hf f=$(h5of $n)
  oc=$(resf $n 2) steps=$(resf $n 4) wall=$(resf $n 6)
  pairs="NaN NaN NaN NaN NaN" pn="NaN NaN"
  if [ -n "$f" ] && h5ls "$f/run/final" >/dev/null 2>&1; then
    dp=$(spacing "$f")
    pairs=$($st/h5data.sh "$f" /run/final/position | awk -v dp="$dp" -f $st/pairs.awk)
    if [ $s = tank ]; then
      pn=$($st/h5data.sh "$f" /run/final/position /run/final/pressure | cut -f1,3,4 |
        awk -v dp="$dp" -v rho0=1000 -v g=9.81 -f $st/pnoise.awk | cut -f3,4)
    fi
  fi
  csvline $s $k "$hf" "$oc" "$steps" "$wall" $pairs $pn >> "$r5"
done; done; done

# ---- charts and the report ----------------------------------------------------
say "charts"
# gnuplot's warnings (series with no point in a panel) go to charts/gnuplot.log
: > "$out/charts/gnuplot.log"
gp() {
  gnuplot -e "dir='$out'; out='$out/charts/$1.png'" "$st/$1.gp" 2>> "$out/charts/gnuplot.log" ||
    { say "chart $1 failed: $out/charts/gnuplot.log"; exit 1; }
}
for c in rheology-dt rheology-cost timestep rest terrain pairing; do gp "stability-$c"; done
$st/report.sh "$out" > "$out/report.md"
say "done after $(( $(date +%s) - start )) s: $out/report.md, CSV tables in $out/, charts in $out/charts/"
