#!/usr/bin/env bash
# The terrain holds (docs/solver.md, "Terrain that holds"): flows over three
# synthetic DEMs that the test writes through GDAL, 2 m cells, dp = 2 m (cells
# of dp: the roughest the spacing can see), each with the two lsph-run
# rheologies a study uses (the default Cross model and --rheology
# elastoplastic), c = 0, phi = 20 degrees, 8 s:
#   gully  a V-gully with 45 degree flanks down a 30 degree valley
#   cliff  a 30 degree slope with a 20 m vertical step across it
#   spiky  a 30 degree slope with single-cell spikes and pits of +-3 dp
#          (one cell in ten, a fixed random draw) below the release: the
#          mass runs over them (seeded on them, its columns would start
#          within 0.13 dp of the spikes' flanks)
# Each run must complete (no guard stops it), and no fluid particle of any
# snapshot or of the final state may lie below the DEM's surface, checked
# here against the test's own bilinear interpolation of the grid it wrote
# (between cell centres, as GDAL's bilinear resampling), to 1e-6 m.
set -u
[ "${LSPH_SANITIZED:-0}" = 1 ] && { echo "skipped under the sanitizers"; exit 77; }
B="$LSPH_BUILD/tools"
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
cd "$T" || exit 1
"$PY" - <<'PY' || fail=1
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["LSPH_SOURCE"], "tests", "cli"))
from synthetic_dem import write_geotiff
d, nx, ny = 2.0, 120, 90
x0, y0 = 500000.0, 5200000.0 + ny * d
xc = x0 + (np.arange(nx) + 0.5) * d
yc = y0 - (np.arange(ny) + 0.5) * d
X, Y = np.meshgrid(xc - x0, yc - (y0 - ny * d))
t30 = np.tan(np.radians(30))
dems = {
    "gully": 300 - t30 * X + np.abs(Y - 90.0),
    "cliff": 300 - t30 * X - 20.0 * (X > 90.0),
}
z = 300 - t30 * X
rng = np.random.default_rng(20261218)
pick = (rng.random(z.shape) < 0.1) & (X > 70.0)
z = z + pick * rng.choice([-6.0, 6.0], size=z.shape)
dems["spiky"] = z
for name, z in dems.items():
    write_geotiff(name + ".tif", z, x0, y0, d)
PY
cat > release.geojson <<'GJ'
{"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32632"}},
 "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
 "coordinates": [[[500020, 5200074], [500060, 5200074], [500060, 5200106], [500020, 5200106], [500020, 5200074]]]}}]}
GJ
for dem in gully cliff spiky; do
  "$B/lsph-dem2bnd" "$dem.tif" -s 2 -q -o "$dem.h5" &&
    "$B/lsph-seed" "$dem.h5" -q --release release.geojson --thickness 6 --tolerance 0.5 \
      --density 2000 --viscosity 10 --cohesion 0 --friction-angle 20 -o "$dem.seeded.h5" ||
    { echo "FAIL: $dem: terrain or seed"; fail=1; continue; }
  for rheo in cross elastoplastic; do
    tag="$dem, $rheo"
    if ! "$B/lsph-run" "$dem.seeded.h5" -q --rheology "$rheo" --time 8 --snapshot-every 1 \
        -o "$dem.$rheo.h5" 2> "$dem.$rheo.err"; then
      echo "FAIL: $tag: the run stopped: $(tail -n 1 "$dem.$rheo.err")"
      fail=1
      continue
    fi
    out=$("$PY" - "$dem.tif" "$dem.$rheo.h5" <<'PY'
import sys, h5py, numpy as np
from osgeo import gdal
ds = gdal.Open(sys.argv[1]); gt = ds.GetGeoTransform(); z = ds.ReadAsArray()
def surface(X, Y):
    fc = (X - gt[0]) / gt[1] - 0.5; fr = (Y - gt[3]) / gt[5] - 0.5
    c0 = np.clip(np.floor(fc).astype(int), 0, z.shape[1] - 2)
    r0 = np.clip(np.floor(fr).astype(int), 0, z.shape[0] - 2)
    tc, tr = fc - c0, fr - r0
    return ((1 - tr) * ((1 - tc) * z[r0, c0] + tc * z[r0, c0 + 1])
            + tr * ((1 - tc) * z[r0 + 1, c0] + tc * z[r0 + 1, c0 + 1]))
worst, n, states = np.inf, 0, 0
with h5py.File(sys.argv[2], "r") as f:
    o = f.attrs["origin"]
    groups = list(f["/run/snapshots"].values()) + [f["/run/final"]]
    held = f["/run"].attrs.get("terrain_held", [np.nan, np.nan])
    for g in groups:
        p = g["position"][()] + o
        inside = ((p[:, 0] - gt[0]) / gt[1] >= 0.5) & ((p[:, 0] - gt[0]) / gt[1] <= z.shape[1] - 0.5) \
               & ((p[:, 1] - gt[3]) / gt[5] >= 0.5) & ((p[:, 1] - gt[3]) / gt[5] <= z.shape[0] - 0.5)
        gap = p[inside, 2] - surface(p[inside, 0], p[inside, 1])
        worst = min(worst, gap.min()); n += int((gap < -1e-6).sum()); states += 1
print("%d %.6g %d %.0f %.0f" % (n, worst, states, held[0], held[1]))
PY
)
    read -r below worst states held steps <<< "$out"
    check "$tag: no particle below the DEM in $states states (lowest $worst m above it; held $held particle-steps in $steps steps)" \
      "[ '${below:-1}' = 0 ]"
  done
done
exit $fail
