#!/bin/bash
# The XDMF sidecar's structure, without ParaView (tests/cli/xdmf_structure.py
# says what it checks; scripts/clients/paraview.sh opens the same kind of
# runs in ParaView's three XDMF readers):
#  - an elasto-plastic run on a synthetic UTM slope (origin far from 0),
#    stopped by --time at a snapshot's time, so that /run/final and the last
#    snapshot share it: the sidecar has one step per distinct time, the
#    stress, the boundary grid and absolute coordinates;
#  - a 2D dam break stopped by --max-steps after its last snapshot: /run/final
#    is a step of its own;
#  - the checker refuses a sidecar without connectivity, with two steps of
#    one time, naming a dataset the file lacks, without the boundary grid;
#  - the slope's run through a pipe holds the same /run/xdmf datasets and
#    absolute positions as the run to a file.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
PY=/usr/bin/python3
CHECK="$S/tests/cli/xdmf_structure.py"
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
cd "$T" || exit 1

# a 30-degree slope ending in a flat, 40 x 20 cells of 2 m (the cli tests'
# GDAL writer)
/usr/bin/python3 - <<'PY' || fail=1
import sys, os
import numpy as np
sys.path.insert(0, os.path.join(os.environ["LSPH_SOURCE"], "tests", "cli"))
from synthetic_dem import write_geotiff
x = 2 * np.arange(40) + 1.0
z = 100 + np.where(x < 50, (50 - x) * 0.57735, 0.0)
write_geotiff("slope.tif", np.tile(z, (20, 1)), 600000, 5000040, 2, epsg=32633)
PY
cat > src.geojson <<'GJ'
{ "type": "FeatureCollection",
  "crs": { "type": "name", "properties": { "name": "urn:ogc:def:crs:EPSG::32633" } },
  "features": [ { "type": "Feature", "properties": {},
    "geometry": { "type": "Polygon", "coordinates": [[ [600010, 5000014], [600022, 5000014],
      [600022, 5000026], [600010, 5000026], [600010, 5000014] ]] } } ] }
GJ
run_opts=(-q -j 1 --time 0.1 --snapshot-every 0.05 --rheology elastoplastic)
"$B/lsph-dem2bnd" slope.tif -s 2 -q -o t.h5 &&
  "$B/lsph-seed" t.h5 -q --release src.geojson --thickness 4 \
    --material "$S/data/materials/shuicheng.toml" -o s.h5 &&
  "$B/lsph-run" s.h5 "${run_opts[@]}" -o slope.h5 || fail=1
"$B/lsph-case" dam-break --column 0.2 --dp 0.02 -o db.h5 &&
  "$B/lsph-run" db.h5 -q -j 1 --max-steps 120 --snapshot-every 0.01 -o db_run.h5 || fail=1

same_time=$("$PY" -c "
import sys, h5py
f = h5py.File(sys.argv[1], 'r')
last = sorted(f['/run/snapshots'])[-1]
print(int(f['/run/final'].attrs['time'] == f['/run/snapshots/' + last].attrs['time']))" slope.h5)
check "the slope run's last snapshot and /run/final share their time (the case of a time cap)" \
  "[ '$same_time' = 1 ]"
for x in slope.h5.xmf db_run.h5.xmf; do
  out=$("$PY" "$CHECK" "$x")
  check "${out#*: }" "[[ '$out' == ok:* ]]"
done
check "the time cap's duplicate is left out: steps = snapshots" \
  "[ \$(grep -c '<Time ' slope.h5.xmf) = \$(h5ls slope.h5/run/snapshots | grep -c Group) ]"
check "the 2D run's /run/final is a step of its own" "grep -q 'Grid Name=\"/run/final\"' db_run.h5.xmf"
check "the slope's sidecar has the stress, the dam break's not" \
  "grep -q 'Tensor6' slope.h5.xmf && ! grep -q 'Tensor6\|yield_ratio' db_run.h5.xmf"

# the checker fails on broken sidecars: MUTATION EXPECTED-MESSAGE
broken() {
  "$PY" - slope.h5.xmf broken.h5.xmf "$1" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
m = sys.argv[3]
if m == "connectivity":  # the XDMF 3 readers then make no cells
    s = re.sub(r'(NodesPerElement="1">)\s*<DataItem[^<]*</DataItem>', r"\1", s)
elif m == "time":  # two steps with the first step's time
    times = re.findall(r'<Time Value="[^"]*"/>', s)
    s = s.replace(times[1], times[0])
elif m == "dataset":
    s = s.replace("/velocity</DataItem>", "/speed</DataItem>", 1)
elif m == "boundary":
    s = re.sub(r'<Grid Name="boundary".*?</Grid>\n', "", s, flags=re.S)
open(sys.argv[2], "w").write(s)
PY
  out=$("$PY" "$CHECK" broken.h5.xmf slope.h5)
  check "the checker refuses a sidecar with a broken $1: ${out:0:160}" \
    "[[ '$out' == FAIL:* ]] && [[ '$out' == *'$2'* ]]"
}
broken connectivity "topology has no connectivity"
broken time "times not strictly increasing"
broken dataset "no dataset /run/snapshots/000000/speed"
broken boundary "no boundary grid"

# pipe and file: the same datasets for the sidecar
"$B/lsph-run" - "${run_opts[@]}" < s.h5 > pipe.h5 || fail=1
out=$("$PY" - slope.h5 pipe.h5 <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
names = ["/run/xdmf/" + k for k in a["/run/xdmf"]]
names += [g + "/absolute_position" for g in ["/run/final"] +
          ["/run/snapshots/" + k for k in a["/run/snapshots"]]]
bad = [p for p in names if p not in b or not np.array_equal(a[p][()], b[p][()])]
print("differ: " + " ".join(bad) if bad else "same %d datasets" % len(names))
PY
)
check "the run through a pipe holds the sidecar's datasets as the file does: $out" "[[ '$out' == same* ]]"
check "no sidecar for a run written to stdout" "[ ! -e -.xmf ]"
exit $fail
