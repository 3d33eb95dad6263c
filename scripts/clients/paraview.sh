#!/usr/bin/env bash
# Does ParaView show the XDMF sidecars of real runs? Not part of the default
# suite (ParaView is a large install); the suite's cli test `xdmf` checks the
# sidecar's structure without it.
#
#   scripts/clients/paraview.sh [OUTDIR]     (default: a temporary folder)
#   scripts/clients/paraview.sh --study STUDY_DIR OUTDIR
#                               (the run of a study instead: run.h5.xmf)
#
# Installs ParaView from Debian when pvpython is missing (paraview and
# python3-paraview, as root or through sudo), builds (scripts/setup.sh),
# makes four small runs and opens each sidecar with XDMFReader, Xdmf3ReaderS
# and Xdmf3ReaderT (scripts/clients/paraview_check.py, which says what it
# checks):
#  - dam-break-3d: lsph-case dam-break --dim 3, 150 steps, a snapshot every
#    0.01 s (the last snapshot before /run/final's later time);
#  - dam-break-cap: the same stopped by --time 0.05 with a snapshot every
#    0.01 s, so that the last snapshot and /run/final have the same time;
#  - dam-break-2d: lsph-case dam-break (2D), 150 steps;
#  - terrain-ep: the default scene's DEM cut to 1 km around the east-flank
#    source (data/east-flank.geojson, tests/cli/golden.sh's scene),
#    lsph-dem2bnd at 20 m, lsph-seed, and
#    lsph-run --rheology elastoplastic for 100 steps with a snapshot every
#    0.5 s: UTM coordinates, a real terrain, the stress.
# terrain-ep and dam-break-3d are also rendered, OUTDIR/paraview-NAME.png.
# Debian's ParaView draws through X even offscreen: with no DISPLAY, pvpython
# runs under xvfb-run (xvfb, installed when missing).
# Exit status 1 when any reader or render fails any check.
set -euo pipefail
cd "$(dirname "$0")/../.."
say() { printf 'paraview: %s\n' "$*" >&2; }

need=()
command -v pvpython >/dev/null || need+=(paraview python3-paraview)
[ -n "${DISPLAY:-}" ] || command -v xvfb-run >/dev/null || need+=(xvfb xauth)
# ParaView: about 1 GB
LSPH_SETUP_EXTRA="${need[*]}" scripts/setup.sh
pv=(pvpython --force-offscreen-rendering)
[ -n "${DISPLAY:-}" ] || pv=(xvfb-run -a -s "-screen 0 1600x1200x24" "${pv[@]}")
bin=$(cd "${LSPH_BUILD:-build}" && pwd)/tools
src=$(pwd)
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}

# --study STUDY_DIR OUTDIR: check the run of a study (scripts/study.sh's
# folder: run.h5 and its run.h5.xmf) instead of making small runs; the two
# are copied into OUTDIR first, so the study's folder is only read and the
# render lands in OUTDIR (paraview-run.png)
if [ "${1:-}" = --study ]; then
  [ $# -eq 3 ] || { say "usage: scripts/clients/paraview.sh --study STUDY_DIR OUTDIR"; exit 2; }
  [ -f "$2/run.h5" ] && [ -f "$2/run.h5.xmf" ] ||
    { say "$2: no run.h5 and run.h5.xmf (the folder scripts/study.sh leaves)"; exit 1; }
  mkdir -p "$3"
  cp "$2/run.h5" "$2/run.h5.xmf" "$3/"
  cd "$3"
  exec "${pv[@]}" "$src/scripts/clients/paraview_check.py" run.h5.xmf
fi

if [ $# -gt 0 ]; then
  out=$1
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
cd "$out"
say "runs in $out"
"$bin/lsph-case" dam-break --dim 3 --column 0.1 --dp 0.02 -o dam-break-3d.case.h5
"$bin/lsph-run" dam-break-3d.case.h5 -q --max-steps 150 --snapshot-every 0.01 \
  -o dam-break-3d.run.h5
"$bin/lsph-run" dam-break-3d.case.h5 -q --time 0.05 --snapshot-every 0.01 \
  -o dam-break-cap.run.h5
"$bin/lsph-case" dam-break --column 0.2 --dp 0.02 -o dam-break-2d.case.h5
"$bin/lsph-run" dam-break-2d.case.h5 -q --max-steps 150 --snapshot-every 0.01 \
  -o dam-break-2d.run.h5
[ -f dem.tif ] || "$src/scripts/default-scene.sh" dem.tif 2>/dev/null
"$bin/lsph-dem2bnd" dem.tif --t_srs EPSG:32616 --window 748100,4045000,749100,4045850 \
  -s 20 -q -o terrain.h5
"$bin/lsph-seed" terrain.h5 -q --release "$src/data/east-flank.geojson" --thickness 20 \
  --material "$src/data/materials/shuicheng.toml" -o terrain-seeded.h5
"$bin/lsph-run" terrain-seeded.h5 -q --max-steps 100 --snapshot-every 0.5 \
  --rheology elastoplastic -o terrain-ep.run.h5

"${pv[@]}" "$src/scripts/clients/paraview_check.py" dam-break-3d.run.h5.xmf \
  dam-break-cap.run.h5.xmf dam-break-2d.run.h5.xmf terrain-ep.run.h5.xmf
