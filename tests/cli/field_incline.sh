#!/usr/bin/env bash
# The Coulomb incline at field scale, the case a user would run (rung 8,
# docs/validation.md): a 4 m thick, 16 m x 8 m mass of the Shuicheng
# material (c = 30 kPa, phi = 30 degrees, mu_B = 255 Pa s) on a plane DEM
# tilted by 35 degrees, written by the test through GDAL, through
# lsph-dem2bnd (dp = 0.5 m, 8 particles across the thickness), lsph-seed
# and lsph-run --rheology elastoplastic. Its bulk is stronger than its base
# (the friction boundary has no cohesion), so it slides as a Coulomb block: the down-slope velocity of its centre of
# mass (snapshots every 0.1 s) grows at g (sin 35 - cos 35 tan 30) =
# 0.987 m/s^2, within 5% (the issue's tolerance), fitted over 0.5-3 s.
# Measured: +4.6%. The scene was chosen among these runs, all at the same
# bound: a 20 m x 10 m x 5 m mass gave +3.8% at dp = 0.5 m and +6.7% at
# dp = 1 m (5 particles across), a 10 m x 6 m x 5 m one +7.4% at 0.5 m; this
# one is the cheapest that meets 5%. The error falls with the particles
# across the thickness and with the share of the mass near its free faces
# (a 5 m cohesive face is at the tension-crack height 2 c/(rho g)
# tan(45 + phi/2) = 4.9 m and slumps).
set -u
[ "${LSPH_SANITIZED:-0}" = 1 ] && { echo "skipped under the sanitizers"; exit 77; }
B="$LSPH_BUILD/tools"
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
cd "$T" || exit 1
# the plane: z = 1000 - tan(35) x over 60 m x 24 m of 1 m cells, UTM 32N
"$PY" - <<'PY' || fail=1
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["LSPH_SOURCE"], "tests", "cli"))
from synthetic_dem import write_geotiff
nx, ny, d = 60, 24, 1.0
x0, y0 = 500000.0, 5200024.0
x = x0 + (np.arange(nx) + 0.5) * d
write_geotiff("plane.tif", np.tile(1000.0 - np.tan(np.radians(35)) * (x - x0), (ny, 1)),
              x0, y0, d)
PY
cat > release.geojson <<'GJ'
{"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32632"}},
 "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
 "coordinates": [[[500010, 5200008], [500026, 5200008], [500026, 5200016], [500010, 5200016], [500010, 5200008]]]}}]}
GJ
"$B/lsph-dem2bnd" plane.tif -s 0.5 -q -o plane.h5 &&
  "$B/lsph-seed" plane.h5 -q --release release.geojson --thickness 4 \
    --material "$LSPH_SOURCE/data/materials/shuicheng.toml" -o seeded.h5 &&
  "$B/lsph-run" seeded.h5 -q --rheology elastoplastic --time 3 --snapshot-every 0.1 -o run.h5 ||
  fail=1
a=$("$PY" - <<'PY'
import h5py, numpy as np
down = np.array([np.cos(np.radians(35)), 0.0, -np.sin(np.radians(35))])
t, v = [], []
with h5py.File("run.h5", "r") as f:
    for g in f["/run/snapshots"].values():
        m, u = g["mass"][()], g["velocity"][()]
        t.append(g.attrs["time"][0] if np.ndim(g.attrs["time"]) else g.attrs["time"])
        v.append((m[:, None] * u).sum(0) @ down / m.sum())
t, v = np.array(t), np.array(v)
k = (t >= 0.5 - 1e-9) & (t <= 3.0 + 1e-9)
print("%.6f" % np.polyfit(t[k], v[k], 1)[0])
PY
)
ref=$(awk 'BEGIN { t = atan2(1, 1) / 45; printf "%.6f", 9.81 * (sin(35 * t) - cos(35 * t) * sin(30 * t) / cos(30 * t)) }')
check "field-scale Coulomb incline: acceleration $a m/s^2 within 5% of $ref" \
  "awk -v a='${a:-nan}' -v r='$ref' 'BEGIN { d = a / r - 1; exit !(d < 0.05 && d > -0.05) }'"
exit $fail
