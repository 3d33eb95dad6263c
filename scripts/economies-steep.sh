#!/usr/bin/env bash
# lsph's economies measured on a steep real scene (docs/economies.md, "A steep
# scene"): the Kontertal path of the Tyrol DEMs (avaKot.asc, 5 m, EPSG:31287)
# with its mapped release area (relKot.shp) as the source of a flow-like
# landslide of the Shuicheng material. Each economy against the full model
# (the whole DEM, 3D, a fixed end time), with and without it:
#
#   reach        lsph-dem2bnd --reach RELEASE on the whole DEM, with the
#                default margin (2) and with none (--reach-margin 1: the
#                energy line of Scheidegger's fit itself)
#   active-cells the loop time of the full model and of the reach (the same
#                runs, less a one-step run on each that only loads and saves)
#   stop         lsph-run --until-rest --max-time CAP against --time CAP
#   dimension    a 2D profile down the flow path (lsph-dem2bnd --profile,
#                lsph-seed --release-range) at dp and dp/2
#
# Writes OUTDIR/economies-steep.csv (one row per run) and
# OUTDIR/economies-steep.png (cost against answer); rerunning regenerates
# both from the current tools.
#
#   scripts/economies-steep.sh [OUTDIR] [TIROL]
#
# With STEEP_REPORT_ONLY=1 it runs nothing and rebuilds the table and the
# chart from the run files already in OUTDIR.
#
# OUTDIR defaults to out/economies-steep, TIROL (the folder with avaKot.asc
# and relKot.shp) to $LSPH_TIROL or ../shared/data/tirol (beside the source
# tree). LSPH_BUILD is the build folder (build). The scene's settings can be
# overridden for a quick look: STEEP_SPACING (7.5 m), STEEP_THICKNESS
# (15 m), STEEP_CAP (150 s).
#
# The raw 5 m DEM goes into lsph-dem2bnd as it comes: the terrain hold
# (docs/solver.md, "Terrain that holds") keeps the particles on it, and the
# runs' CSV rows say how often it acted (terrain_held). STEEP_SMOOTH=1 first
# smooths it as this script did before the hold existed: averaged onto
# cells of 4 dp (gdalwarp -r average), then resampled onto cells of 2 dp
# (cubic spline); on the raw cells the particles of this release then went
# through the boundary within 8-14 s, and on cells of 2 dp averaged only,
# at 34 s in the V of the gully.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/economies-steep}
tirol=${2:-${LSPH_TIROL:-../shared/data/tirol}}
say() { printf 'economies-steep: %s\n' "$*" >&2; }

dem=$tirol/avaKot.asc
release=$tirol/relKot.shp
if [ ! -f "$dem" ] || [ ! -f "$release" ]; then
  say "the Tyrol scene is not there: need $dem and $release (give the folder as the second argument or in LSPH_TIROL)"
  exit 1
fi

[ "${STEEP_REPORT_ONLY:-0}" = 1 ] || scripts/setup.sh
bin=${LSPH_BUILD:-build}/tools
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}

scene=avaKot
material=data/materials/shuicheng.toml
spacing=${STEEP_SPACING:-7.5}
thickness=${STEEP_THICKNESS:-15}
cap=${STEEP_CAP:-150}
# the flow path in EPSG:31287: from 24 m above the release's upper edge,
# through it, down the gully to the valley floor (steepest descent on the
# DEM from the release's lowest cell); the release lies 27-232 m along it
profile=177835,376600,177841,376830,177881,377010,177930,377185,178060,377335,178200,377475,178310,377625,178315,377825,178290,378015,178130,378089,178125,378259
profile_release=27,232
half=$(awk -v s="$spacing" 'BEGIN { print s / 2 }')
cell=$(awk -v s="$spacing" 'BEGIN { print 2 * s }')
smooth=$(awk -v s="$spacing" 'BEGIN { print 4 * s }')

mkdir -p "$out"
csv=$out/economies-steep.csv
rows=$out/rows.tsv
if [ "${STEEP_REPORT_ONLY:-0}" = 1 ]; then
  [ -s "$rows" ] || { say "$out has no runs to report (run without STEEP_REPORT_ONLY first)"; exit 1; }
else
if [ "${STEEP_SMOOTH:-0}" = 1 ]; then
  say "scene $scene: $dem averaged over $smooth m, on $cell m cells; dp $spacing m, $thickness m of $material, cap $cap s"
  gdalwarp -q -overwrite -tr "$smooth" "$smooth" -r average "$dem" "$out/dem-smooth.tif"
  gdalwarp -q -overwrite -tr "$cell" "$cell" -r cubicspline "$out/dem-smooth.tif" "$out/dem.tif"
  dem=$out/dem.tif
else
  say "scene $scene: the raw $dem; dp $spacing m, $thickness m of $material, cap $cap s"
fi
: > "$rows"

# timed NAME CMD...: run CMD under /usr/bin/time into $out/NAME.time
# (wall s, user s, peak KB) with its messages in $out/NAME.log
timed() {
  local name=$1; shift
  /usr/bin/time -f '%e %U %M' -o "$out/$name.time" "$@" 2> "$out/$name.log" || {
    local rc=$?
    say "$name: exit $rc: $(grep -v '^Command' "$out/$name.log" | tail -n 1)"
    return $rc
  }
}

# terrain NAME ARGS...: lsph-dem2bnd DEM -s SPACING ARGS -o NAME.h5, timed
terrain() {
  local name=$1; shift
  say "terrain $name"
  timed "$name" "$bin/lsph-dem2bnd" "$dem" "$@" -o "$out/$name.h5"
}

# seeded TERRAIN ARGS...: lsph-seed TERRAIN.h5 ARGS -o TERRAIN.seeded.h5
seeded() {
  local name=$1; shift
  "$bin/lsph-seed" "$out/$name.h5" -q "$@" --thickness "$thickness" --material "$material" \
    -o "$out/$name.seeded.h5"
}

# run ECONOMY VARIANT TERRAIN ARGS...: lsph-run on TERRAIN.seeded.h5 with
# one thread, then lsph-post --json; one line into rows.tsv. A run stopped
# by a guard is recorded with its message (its last good state reported).
run() {
  local economy=$1 variant=$2 name=$3; shift 3
  local tag=$name.$variant
  say "run $economy/$variant on $name: lsph-run $*"
  rm -f "$out/$tag.run.h5"
  timed "$tag.run" "$bin/lsph-run" "$out/$name.seeded.h5" -q -j 1 --series-every 0.5 "$@" \
    -o "$out/$tag.run.h5" || true
  [ -f "$out/$tag.run.h5" ] || { say "$tag: no run file"; return 1; }
  "$bin/lsph-post" "$out/$tag.run.h5" -q --json > "$out/$tag.json" 2>> "$out/$tag.run.log" || true
  printf '%s\t%s\t%s\t%s\n' "$economy" "$variant" "$name" "$tag" >> "$rows"
}

# ---- terrain -------------------------------------------------------------
terrain whole -s "$spacing"
terrain reach -s "$spacing" --reach "$release" --reach-thickness "$thickness"
terrain reach-fit -s "$spacing" --reach "$release" --reach-thickness "$thickness" --reach-margin 1
terrain profile -s "$spacing" --profile "$profile"
terrain profile-half -s "$half" --profile "$profile"
seeded whole --release "$release"
seeded reach --release "$release"
seeded reach-fit --release "$release"
seeded profile --release-range "$profile_release"
seeded profile-half --release-range "$profile_release"

# ---- runs ----------------------------------------------------------------
# one-step runs: what loading and saving each terrain costs
run active-cells load-save whole --max-steps 1
run active-cells load-save reach --max-steps 1
# the full model, and each economy turning one thing off
run none full whole --time "$cap"
run reach reach reach --time "$cap"
run reach reach-margin-1 reach-fit --time "$cap"
run stop until-rest whole --until-rest --max-time "$cap"
run dimension 2d profile --time "$cap"
run dimension 2d-half-dp profile-half --time "$cap"
fi

# ---- the table -----------------------------------------------------------
/usr/bin/python3 - "$out" "$rows" "$csv" "$scene" <<'EOF'
import csv, json, math, sys
import h5py

out, rows, path, scene = sys.argv[1:5]

def timing(name):
    with open(f"{out}/{name}.time") as f:
        last = f.read().split()[-3:]      # "Command exited ..." may come first
    return float(last[0]), float(last[1]), round(float(last[2]) / 1024, 1)

fields = ["scene", "economy", "variant", "terrain", "dim", "spacing_m",
          "fluid_particles", "boundary_particles",
          "dem2bnd_wall_s", "dem2bnd_user_s", "dem2bnd_peak_mb",
          "run_wall_s", "run_user_s", "run_peak_mb", "steps", "simulated_time_s",
          "run_status", "runout_m", "runout_straight_m", "fall_height_m", "front_travel_m",
          "max_front_speed_m_s", "max_speed_m_s", "duration_s",
          "deposit_area_m2", "deposit_volume_m3", "deposit_length_m", "deposit_volume_m2",
          "terrain_held", "terrain_held_steps"]
with open(rows) as f, open(path, "w", newline="") as g:
    w = csv.DictWriter(g, fieldnames=fields)
    w.writeheader()
    for line in f:
        economy, variant, terrain, tag = line.split()
        with h5py.File(f"{out}/{tag}.run.h5", "r") as h:
            r = {"dim": int(h.attrs["dim"]), "spacing_m": float(h.attrs["spacing"]),
                 "fluid_particles": h["fluid/position"].shape[0],
                 "boundary_particles": h["boundary/position"].shape[0],
                 "steps": int(h["run"].attrs["steps"]),
                 "simulated_time_s": round(float(h["run"].attrs["end_time"]), 3)}
            status = h["run"].attrs["status"]
            r["run_status"] = (status.decode() if isinstance(status, bytes) else str(status)).split(":")[0]
        r["dem2bnd_wall_s"], r["dem2bnd_user_s"], r["dem2bnd_peak_mb"] = timing(terrain)
        r["run_wall_s"], r["run_user_s"], r["run_peak_mb"] = timing(f"{tag}.run")
        with open(f"{out}/{tag}.json") as j:
            p = json.load(j)
        for k in ["runout_m", "fall_height_m", "front_travel_m", "max_front_speed_m_s",
                  "max_speed_m_s", "duration_s", "deposit_area_m2", "deposit_volume_m3", "deposit_length_m", "deposit_volume_m2",
                  "terrain_held", "terrain_held_steps"]:
            v = p.get(k)
            r[k] = "" if v is None else round(v, 3)
        # lsph-post's run-out is crown to toe in the model's plane: the
        # straight line in 3D, the distance along the profile in 2D; the
        # straight line between the two in the CRS compares the two
        r["runout_straight_m"] = round(math.hypot(p["toe_x"] - p["crown_x"], p["toe_y"] - p["crown_y"]), 3)
        r.update(scene=scene, economy=economy, variant=variant, terrain=terrain)
        w.writerow(r)
EOF
say "table: $csv"

# ---- the chart: cost (CPU time) against the answer, one point per run ------
# (columns by name, so that the table may grow; one block per run)
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["economy"] != "active-cells" {
    if (n++) printf "\n\n"
    name = $c["economy"] == "none" ? "full model" : $c["economy"] ": " $c["variant"]
    printf "\"%s (%dD, dp %s m)\"\n%s %s %s\n", name, $c["dim"], $c["spacing_m"],
      $c["dem2bnd_user_s"] + $c["run_user_s"], $c["runout_straight_m"], $c["runout_m"] }' \
  "$csv" > "$out/chart.dat"
blocks=$(grep -c '^"' "$out/chart.dat")
gnuplot <<EOF
set terminal pngcairo size 1100,560 font ",10"
set output "$out/economies-steep.png"
set multiplot layout 1,2 title "$scene: cost against answer (full model: the whole DEM in 3D to --time $cap; dp $spacing m, $thickness m thick, 1 thread)"
set logscale x
set grid
unset key
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
set xlabel "CPU time, lsph-dem2bnd + lsph-run (s)"
set ylabel "run-out, crown to toe in a straight line (m)"
plot for [i=0:$blocks-1] "$out/chart.dat" index i using 1:2 with points pt 4+i ps 1.8 lw 2 title columnheader(1)
set ylabel "run-out as lsph-post reports it (2D: along the profile) (m)"
set key center right box opaque
plot for [i=0:$blocks-1] "$out/chart.dat" index i using 1:3 with points pt 4+i ps 1.8 lw 2 title columnheader(1)
unset multiplot
EOF
say "chart: $out/economies-steep.png"
