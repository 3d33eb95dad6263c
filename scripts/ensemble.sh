#!/usr/bin/env bash
# The default scene as an ensemble (data/ensemble.toml, docs/ensembles.md):
# lsph-run --dry-run's cost estimate of one member at the study's spacing,
# then lsph-ensemble sample, make -j N over the members, and lsph-ensemble
# products --plots (probability GeoTIFFs and their maps over a hillshade,
# the distributions, the rank correlations), with the wall time of each.
#
#   scripts/ensemble.sh [OUTDIR [STUDY.toml]]   (default: out/ensemble, data/ensemble.toml)
#
# JOBS (default: the number of cores) members run at once. A rerun keeps
# the members already done and runs only the missing or failed ones.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${1:-out/ensemble}
study=${2:-data/ensemble.toml}
bin=${LSPH_BUILD:-build}/tools
jobs=${JOBS:-$(nproc)}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
say() { printf 'ensemble: %s\n' "$*" >&2; }
# shellcheck source=../data/scene.env
. data/scene.env
[ -f "$DEM" ] || scripts/default-scene.sh "$DEM"

# one member's cost before any member runs: the base material at the
# study's spacing (the members differ in strength, not in size)
val() { sed -n "s/^$1 *= *\"\{0,1\}\([^\"#]*\)\"\{0,1\}.*$/\1/p" "$study" | head -1 | sed 's/ *$//'; }
dir=$(dirname "$study")
spacing=$(val spacing)
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
"$bin/lsph-dem2bnd" "$dir/$(val dem)" --t_srs "$(val crs)" --reach "$dir/$(val release)" \
  --reach-thickness "$(val thickness)" -s "$spacing" -q -o "$probe/terrain.h5"
"$bin/lsph-seed" "$probe/terrain.h5" --release "$dir/$(val release)" --thickness "$(val thickness)" \
  --material "$dir/$(val material)" -q -o "$probe/seeded.h5"
# shellcheck disable=SC2046 # the study's run options, word by word
"$bin/lsph-run" "$probe/seeded.h5" $(val run_options) -j 1 --dry-run > "$probe/dry-run.txt"
members=$(val members)
say "one member at $spacing m, by lsph-run --dry-run:"
sed 's/^/    /' "$probe/dry-run.txt" >&2
est=$(sed -n 's/^estimated wall: *\([0-9.]*\) s.*/\1/p' "$probe/dry-run.txt")
[ -n "$est" ] && say "$(awk -v e="$est" -v n="$members" -v j="$jobs" 'BEGIN {
  printf "so %d members on %d cores: about %.0f min at the first step'"'"'s cost, each to the cap (a flowing mass meets more terrain a step; a member at rest stops before the cap)", n, j, e * n / j / 60 }')"

mkdir -p "$(dirname "$out")"
start=$(date +%s)
"$bin/lsph-ensemble" sample "$study" -o "$out"
make_status=0
make -C "$out" -j "$jobs" || make_status=$?
ran=$(($(date +%s) - start))
"$bin/lsph-ensemble" products "$out" --plots
say "wall time: $((ran / 60)) min $((ran % 60)) s for the members ($jobs at once)"
say "probability maps: $out/products/probability_*.png; rasters (GeoTIFF): $out/products/probability_*.tif"
say "figures: $out/products/distributions.csv, sensitivity.csv, members.csv"
# a member that failed is named above and counted in every product; make's
# non-zero status is not the study's failure
[ "$make_status" -eq 0 ] || say "make exit $make_status: some members did not finish (named above)"
