#!/usr/bin/env bash
# The main job: the whole study on the default scene (data/README.md),
# lsph-dem2bnd | lsph-seed | lsph-run | lsph-post, leaving in one folder the
# JSON summary, GeoTIFF rasters, the deposit outline, plots and the run file
# (with its XDMF sidecar for ParaView).
#
#   scripts/study.sh [OUTDIR]        (default: out/default)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# shellcheck source=../data/scene.env
. data/scene.env
out=${1:-out/default}
bin=${LSPH_BUILD:-build}/tools
# on a shared laptop, OpenMP threads that spin while waiting slow everything
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
say() { printf 'study: %s\n' "$*" >&2; }

[ -f "$DEM" ] || scripts/default-scene.sh "$DEM"
mkdir -p "$out"

say "terrain: $DEM at $SPACING m in $CRS, cut to the release's reach; source: $RELEASE, $THICKNESS m of $MATERIAL ($RHEOLOGY)"
rm -f "$out/run.h5"
run_status=0
"$bin/lsph-dem2bnd" "$DEM" --t_srs "$CRS" --reach "$RELEASE" --reach-thickness "$THICKNESS" -s "$SPACING" |
  "$bin/lsph-seed" --release "$RELEASE" --thickness "$THICKNESS" --material "$MATERIAL" |
  "$bin/lsph-run" --until-rest --max-time 150 --snapshot-every 5 --rheology "$RHEOLOGY" \
    -o "$out/run.h5" || run_status=$?
# a run stopped by a guard keeps its last good state: report that one, and
# say so, but do not pass it off as a finished study
[ -f "$out/run.h5" ] || exit 1
"$bin/lsph-post" "$out/run.h5" --json --rasters "$out/rasters" --outline "$out/deposit.geojson" \
  --plots "$out/plots" --series "$out/series.tsv" > "$out/summary.json"

# the answer, from the summary's keys (docs/post.md)
key() { sed -n "s/^ *\"$1\": *\"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}\$/\1/p" "$out/summary.json"; }
say "$(awk -v l="$(key runout_m)" -v h="$(key fall_height_m)" -v hl="$(key h_over_l)" \
  -v a="$(key deposit_area_m2)" -v v="$(key deposit_volume_m3)" -v v0="$(key source_volume_m3)" \
  -v th="$(key max_thickness_m)" -v t="$(key end_time_s)" -v st="$(key run_status)" 'BEGIN {
  printf "run-out %.0f m, fall height %.0f m (H/L %.2f); deposit %.3g km^2, %.3g m^3 of the %.3g m^3 released, up to %.1f m thick; ",
    l, h, hl, a / 1e6, v, v0, th
  if (st == "rest") printf "at rest at t = %.1f s", t; else printf "not at rest at t = %.1f s (%s)", t, st }')"
say "summary: $out/summary.json"
say "rasters (GeoTIFF, $CRS): $out/rasters/; deposit outline (GeoJSON): $out/deposit.geojson"
say "ParaView: $out/run.h5.xmf"
say "pictures: $out/plots/deposit.png $out/plots/motion.png $out/plots/energy.png"
if [ "$run_status" -ne 0 ]; then
  say "the run did not finish (lsph-run exit $run_status, message above); the products are of its last good state"
  exit "$run_status"
fi
