#!/usr/bin/env bash
# Does QGIS place a study's GIS products right? Not part of the default suite
# (QGIS is a large install); the suite's cli test `gis` checks the same
# products through GDAL/OGR.
#
#   scripts/clients/qgis.sh STUDY_DIR [OUTDIR]     (OUTDIR default: STUDY_DIR/qgis)
#
# STUDY_DIR is what scripts/study.sh leaves (out/default): rasters/*.tif and
# deposit.geojson, and deposit.gpkg when there is one. When it has run.h5,
# this build's lsph-post also writes the outline as a GeoPackage to
# OUTDIR/deposit.gpkg (the study writes only the GeoJSON), and that is
# checked too; the study's own files are only read.
#
# Installs QGIS 3.22 from Debian when PyQGIS is missing (qgis and
# python3-qgis, as root or through sudo), builds (scripts/setup.sh) and runs
# scripts/clients/qgis_check.py with /usr/bin/python3, headless
# (QT_QPA_PLATFORM=offscreen), on the rasters, the outlines, the scene's
# release (data/scene.env) and its DEM (made by scripts/default-scene.sh when
# missing; warped to the scene's CRS and shaded by gdaldem, OUTDIR/hillshade.tif),
# which says what it checks. The render is OUTDIR/qgis-deposit.png.
# Exit status 1 when any check fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
say() { printf 'qgis: %s\n' "$*" >&2; }

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  say "usage: scripts/clients/qgis.sh STUDY_DIR [OUTDIR]"; exit 2
fi
study=$1
out=${2:-$study/qgis}
if [ ! -d "$study/rasters" ] || [ ! -f "$study/deposit.geojson" ]; then
  say "$study: not a study's output (no rasters/ or deposit.geojson; scripts/study.sh makes one)"
  exit 1
fi

extra=""
/usr/bin/python3 -c 'import qgis.core' 2>/dev/null || extra="qgis python3-qgis" # about 600 MB
LSPH_SETUP_EXTRA="$extra" scripts/setup.sh
bin=${LSPH_BUILD:-build}/tools
# shellcheck source=data/scene.env
. data/scene.env
[ -f "$DEM" ] || scripts/default-scene.sh "$DEM" 2>/dev/null

mkdir -p "$out"
# the hillshade under the render: the DEM in the rasters' CRS at 20 m, shaded
# by gdaldem (QGIS's own hillshade renderer, zoomed in, shades its nearest
# cells' steps into a grid of lines)
gdalwarp -q -overwrite -t_srs "$CRS" -r bilinear -tr 20 20 "$DEM" "$out/dem-utm.tif"
gdaldem hillshade -q -compute_edges "$out/dem-utm.tif" "$out/hillshade.tif"
outlines=("$study/deposit.geojson")
[ -f "$study/deposit.gpkg" ] && outlines+=("$study/deposit.gpkg")
if [ -f "$study/run.h5" ]; then
  rm -f "$out/deposit.gpkg"
  "$bin/lsph-post" "$study/run.h5" --outline "$out/deposit.gpkg" >/dev/null
  outlines+=("$out/deposit.gpkg")
fi
say "checks $study's rasters and ${outlines[*]}; render in $out/qgis-deposit.png"
QT_QPA_PLATFORM=offscreen /usr/bin/python3 scripts/clients/qgis_check.py \
  --rasters "$study/rasters" --release "$RELEASE" --hillshade "$out/hillshade.tif" \
  --png "$out/qgis-deposit.png" "${outlines[@]}"
