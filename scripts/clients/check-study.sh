#!/usr/bin/env bash
# Both clients on one real run of the study: ParaView on its particles and
# QGIS on its GIS products, each installed from Debian when missing.
#
#   scripts/clients/check-study.sh STUDY_DIR [OUTDIR]
#
# STUDY_DIR is the folder scripts/study.sh leaves (out/default: run.h5 and
# its run.h5.xmf, rasters/, deposit.geojson); it is only read. OUTDIR
# (default STUDY_DIR/clients) gets paraview/ (scripts/clients/paraview.sh
# --study: every XDMF reader, the terrain in the GeoTIFFs' frame, a render)
# and qgis/ (scripts/clients/qgis.sh: every layer valid with an EPSG id, the
# outlines inside the rasters, a render). One ok:/FAIL: line per check;
# exit status 1 when either client fails.
set -uo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 1 ] || { echo "usage: scripts/clients/check-study.sh STUDY_DIR [OUTDIR]" >&2; exit 2; }
study=$1 out=${2:-$1/clients}
status=0
scripts/clients/paraview.sh --study "$study" "$out/paraview" || status=1
scripts/clients/qgis.sh "$study" "$out/qgis" || status=1
echo "clients: $([ $status = 0 ] && echo "both passed" || echo "a client failed") ($out)" >&2
exit $status
