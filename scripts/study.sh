#!/usr/bin/env bash
# The main job: the whole study on the default scene (data/README.md),
# dem2bnd | seed | run | post, leaving its products in one folder.
#
#   scripts/study.sh [OUTDIR]        (default: out/default)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# shellcheck source=../data/scene.env
. data/scene.env
out=${1:-out/default}
bin=${LSPH_BUILD:-build}/tools
say() { printf 'study: %s\n' "$*" >&2; }

[ -f "$DEM" ] || scripts/default-scene.sh "$DEM"
mkdir -p "$out"

say "terrain: $DEM at ${SPACING} m in $CRS, window $WINDOW"
"$bin/lsph-dem2bnd" "$DEM" --t_srs "$CRS" --window "$WINDOW" -s "$SPACING" -o "$out/terrain.h5"
say "wrote $out/terrain.h5"
