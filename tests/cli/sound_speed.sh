#!/bin/bash
# lsph-seed and lsph-run size the speed of sound on the same fall height
# (lsph_fall_height: the lowest terrain the mass can reach, within the
# energy line of its own volume) and the same g and beta, so the run's EOS
# finds the seeded mass at rest (docs/solver.md, "EOS"):
#  - on a DEM whose lowest ground (a pit 300 m away, below the mass but
#    above its energy line) cannot be reached, /source's c0 and h_max equal
#    the run's sound_speed and h_max_used to the last bit, and h_max is
#    below the fall to the pit (so the scene tells the reach from the
#    lowest terrain); the run prints no warning;
#  - seed --gravity 5 --c0-beta 20 records them, its pressure is rho0 g
#    depth at g = 5, and a run with the same options takes the same c0
#    without a warning; a run with the defaults warns in one line naming
#    both speeds.
set -u
B=${LSPH_BUILD:?}/tools
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
cd "$T" || exit 1
"$PY" - <<'PY' || fail=1
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["LSPH_SOURCE"], "tests", "cli"))
from synthetic_dem import write_geotiff
d, n = 10.0, 40
x0, y0 = 500000.0, 5200000.0 + n * d
c = (np.arange(n) + 0.5) * d
X, Y = np.meshgrid(c, c[::-1])
z = 100.0 - 0.05 * X               # 3 degrees: the energy line leaves it at once
z[(X > 340) & (Y > 340)] = 0.0     # the pit, 300 m from the mass
write_geotiff("dem.tif", z, x0, y0, d)
PY
cat > release.geojson <<'GJ'
{"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32632"}},
 "features": [{"type": "Feature", "properties": {}, "geometry": {"type": "Polygon",
 "coordinates": [[[500020, 5200020], [500070, 5200020], [500070, 5200070], [500020, 5200070], [500020, 5200020]]]}}]}
GJ
mat="--density 2000 --viscosity 10 --cohesion 0 --friction-angle 30"
"$B/lsph-dem2bnd" dem.tif -s 5 -q -o dem.h5 || fail=1
"$B/lsph-seed" dem.h5 -q --release release.geojson --thickness 10 $mat -o seeded.h5 || fail=1
"$B/lsph-run" seeded.h5 -q --max-steps 1 -o run.h5 2> run.err || fail=1
# attr FILE PATH NAME: the attribute's value, all digits
attr() { "$PY" -c "import h5py,sys; print(repr(float(h5py.File(sys.argv[1])[sys.argv[2]].attrs[sys.argv[3]])))" "$@"; }
c_seed=$(attr seeded.h5 /source c0) c_run=$(attr run.h5 /run sound_speed)
h_seed=$(attr seeded.h5 /source h_max) h_run=$(attr run.h5 /run h_max_used)
pit=$("$PY" -c "import h5py,sys; f=h5py.File(sys.argv[1]); print(f['/fluid/position'][:,2].max() - f['/boundary/position'][:,2].min())" seeded.h5)
check "seed's c0 $c_seed m/s is the run's $c_run" "[ '$c_seed' = '$c_run' ]"
check "seed's h_max $h_seed m is the run's $h_run" "[ '$h_seed' = '$h_run' ]"
check "h_max $h_seed m is below the fall to the unreachable pit, $pit m" \
  "awk -v h='$h_seed' -v p='$pit' 'BEGIN { exit !(h < 0.5 * p) }'"
check "the run has no warning" "! grep -q 'seeded at rest' run.err"

"$B/lsph-seed" dem.h5 -q --release release.geojson --thickness 10 $mat --gravity 5 \
  --c0-beta 20 -o seeded-g5.h5 || fail=1
g=$(attr seeded-g5.h5 /source gravity) beta=$(attr seeded-g5.h5 /source sound_beta)
check "seed records gravity $g and beta $beta" "[ '$g' = 5.0 ] && [ '$beta' = 20.0 ]"
out=$("$PY" - seeded-g5.h5 <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
z, p = f["/fluid/position"][:, 2], f["/fluid/pressure"][()]
# the pressure is rho0 g depth, the depth dp/2 below the column's top
# particle and one dp per particle below it: p / (rho0 g) steps by dp = 5 m
steps = np.unique(np.round(p / (2000 * 5.0), 6))
print("ok" if np.allclose(steps, [2.5, 7.5]) else "depths %s" % steps)
PY
)
check "pressure is rho0 g depth at g = 5 ($out)" "[ '$out' = ok ]"
"$B/lsph-run" seeded-g5.h5 -q --max-steps 1 --gravity 5 --c0-beta 20 -o run-g5.h5 2> g5.err || fail=1
check "a run with the same --gravity and --c0-beta takes seed's c0" \
  "[ \"\$(attr seeded-g5.h5 /source c0)\" = \"\$(attr run-g5.h5 /run sound_speed)\" ] && ! grep -q 'seeded at rest' g5.err"
"$B/lsph-run" seeded-g5.h5 -q --max-steps 1 -o run-def.h5 2> def.err || fail=1
check "a run with the defaults warns in one line: $(grep 'seeded at rest' def.err)" \
  "[ \$(grep -c 'seeded at rest for c0 = ' def.err) = 1 ]"
exit $fail
