#!/bin/bash
# lsph-ensemble calibrate (docs/ensembles.md, "Calibration") on the small
# slope of tests/cli/ensemble_scene.sh: a run with known inputs (friction
# angle 20 degrees, cohesion 5000 Pa) makes the "observed" deposit, and the
# search, started elsewhere (25 degrees, 3000 Pa), must find them again:
# phi within 2 degrees and c within 20 % (issue 21's bounds), with the best
# member's CSI reported. Then an observed run-out as the target, a rerun that
# reuses the members, and bad [calibration] tables.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
. "$S/tests/cli/common.sh"
[ "${LSPH_SANITIZED:-0}" = 1 ] && { echo "skipped under the sanitizers (33 member pipelines)"; exit 77; }
cd "$T" || exit 1
export OMP_NUM_THREADS=1
E=$B/lsph-ensemble
PY=/usr/bin/python3

. "$S/tests/cli/ensemble_scene.sh" || { echo "FAIL: the scene"; exit 1; }
RUN_OPTIONS="--until-rest --max-time 20"

# ---- the synthetic observation ----------------------------------------------
# the same four programs and options as a member of the study below
"$B/lsph-dem2bnd" slope.tif -s 2 -q -o terrain.h5 &&
  "$B/lsph-seed" terrain.h5 --release src_a.geojson --thickness 4 --material material.toml \
    --friction-angle 20 --cohesion 5000 -q -o seeded.h5 &&
  "$B/lsph-run" seeded.h5 $RUN_OPTIONS -q -o truth.h5 2> /dev/null &&
  "$B/lsph-post" truth.h5 -q --rasters truth > truth.tsv
check "the run with phi = 20, c = 5000 Pa (the truth)" '[ $? -eq 0 ] && [ -f truth/deposit_thickness.tif ]'
# The observed outline: the truth's deposit cells (thickness >= dp/2, post's
# deposit) as polygons, so that the truth itself scores CSI 1. (post's
# --outline, the alpha shape through the particles' centres, lies half a
# particle inside the deposit's cells: the truth would score 0.73 against it.)
$PY - <<'PYEOF'
from osgeo import gdal, ogr, osr
import numpy as np
ds = gdal.Open("truth/deposit_thickness.tif")
a = ds.GetRasterBand(1).ReadAsArray()
mask = ((a >= 1.0) & (a != -9999)).astype(np.uint8)
mem = gdal.GetDriverByName("MEM").Create("", ds.RasterXSize, ds.RasterYSize, 1, gdal.GDT_Byte)
mem.SetGeoTransform(ds.GetGeoTransform())
mem.SetProjection(ds.GetProjection())
mem.GetRasterBand(1).WriteArray(mask)
out = ogr.GetDriverByName("GPKG").CreateDataSource("observed.gpkg")
srs = osr.SpatialReference()
srs.ImportFromWkt(ds.GetProjection())
lyr = out.CreateLayer("observed", srs, ogr.wkbPolygon)
lyr.CreateField(ogr.FieldDefn("v", ogr.OFTInteger))
gdal.Polygonize(mem.GetRasterBand(1), mem.GetRasterBand(1), lyr, 0)
out = None
PYEOF
check "the observation scores CSI 1 against the run that made it" \
  '[ "$("$B/lsph-post" truth.h5 -q --observed observed.gpkg | awk -F"\t" "\$1 == \"csi\" { print \$2 }")" = 1 ]'

# ---- calibrate: maximise the CSI ------------------------------------------
cat > cal.toml <<EOF2
[scene]
dem = "slope.tif"
spacing = 2
thickness = 4
release = "src_a.geojson"
material = "material.toml"
run_options = "$RUN_OPTIONS"

[input.friction_angle]
distribution = "uniform"
min = 12
max = 28

[input.cohesion]
distribution = "uniform"
min = 1000
max = 9000

[calibration]
observed = "observed.gpkg"
inputs = ["friction_angle", "cohesion"]
start = [25, 3000]
max_evaluations = MAXEVAL
initial_step = STEP
algorithm = "ALGO"
margin = 0.05
EOF2
sed -i "s/MAXEVAL/${LSPH_CAL_EVALUATIONS:-30}/; s/STEP/0.2/; s/ALGO/neldermead/" cal.toml
"$E" calibrate cal.toml -o cal 2> cal.err
rc=$?
summary=$(grep "^calibrate: " cal.err)
echo "   $summary"
check "calibrate: exit 0, one summary line naming the best CSI" \
  '[ $rc -eq 0 ] && [ $(grep -c "^calibrate: best CSI [0-9.]* at friction_angle [0-9.]*, cohesion [0-9.]* (member [0-9]*;" cal.err) -eq 1 ]'
check "calibration.csv: a header and one row an evaluation, the first the start" \
  '[ "$(head -1 cal/calibration.csv)" = "evaluation,friction_angle,cohesion,status,score,csi,runout_m,runout_error_m" ] &&
   n=$(($(wc -l < cal/calibration.csv) - 1)) && [ $n -ge 3 ] && [ $n -le ${LSPH_CAL_EVALUATIONS:-30} ] &&
   [ "$(sed -n 2p cal/calibration.csv | cut -d, -f1-3)" = "000,25,3000" ] && [ -f cal/members/000/done ]'
# the best row, the near-best set and the summary, recomputed from the CSV
$PY - > best.check <<'PYEOF'
import csv, re
rows = list(csv.DictReader(open("cal/calibration.csv")))
ok = [r for r in rows if r["status"] == "ok"]
best = max(ok, key=lambda r: (float(r["csi"]), -int(r["evaluation"])))
near = list(csv.DictReader(open("cal/calibration_best.csv")))
want = sorted([r for r in ok if float(r["csi"]) >= float(best["csi"]) - 0.05],
              key=lambda r: (-float(r["csi"]), r["evaluation"]))
assert [r["evaluation"] for r in near] == [r["evaluation"] for r in want], "near-best set"
assert near[0] == best, "best row"
summ = open("cal.err").read()
m = re.search(r"^calibrate: best CSI ([0-9.]+) at friction_angle ([0-9.]+), cohesion ([0-9.]+) "
              r"\(member (\d+);", summ, re.M)
assert m and abs(float(m.group(1)) - float(best["csi"])) < 5e-5 and m.group(4) == best["evaluation"], "summary"
own = dict(l.split("\t")[:2] for l in open("cal/members/%s/summary.tsv" % best["evaluation"]))
assert float(own["csi"]) == float(best["csi"]), "the member's own csi"
phi, c = float(best["friction_angle"]), float(best["cohesion"])
print("best %s: phi %.3f, c %.1f, CSI %s, of %d evaluations (%d within 0.05)" %
      (best["evaluation"], phi, c, best["csi"], len(rows), len(near)))
print("phi_err %.3f c_relerr %.4f" % (phi - 20, c / 5000 - 1))
PYEOF
rc=$?
check "the best row, the near-best set and the summary agree with calibration.csv ($(head -1 best.check))" \
  '[ $rc -eq 0 ]'
read -r _ phi_err _ c_err < <(tail -1 best.check)
# issue 21: phi within 2 degrees, c within 20 % of the values that made the observation
check "phi recovered within 2 degrees of 20 (error ${phi_err:-?})" \
  'awk -v d="${phi_err:-99}" "BEGIN { exit !(d <= 2 && d >= -2) }"'
check "c recovered within 20 % of 5000 Pa (relative error ${c_err:-?})" \
  'awk -v d="${c_err:-99}" "BEGIN { exit !(d <= 0.2 && d >= -0.2) }"'
cp cal/calibration.csv first.csv
"$E" calibrate cal.toml -o cal > again.out 2> again.err
check "calibrating again reuses the members (none run) to the same records" \
  '[ $? -eq 0 ] && ! grep -q ": done$" again.err && cmp -s cal/calibration.csv first.csv'

# ---- calibrate: minimise the run-out error ----------------------------------
# phi alone, the cohesion the truth's (a material of c = 5000 Pa: an input
# not searched keeps the base material's value)
sed 's/^cohesion = .*/cohesion = 5000/' material.toml > material_c5000.toml
truth_runout=$(awk -F'\t' '$1 == "runout_m" { print $2 }' truth.tsv)
sed -e "s|^observed = .*|runout_m = $truth_runout|; s|^inputs = .*|inputs = [\"friction_angle\"]|" \
    -e 's|^material = .*|material = "material_c5000.toml"|' \
    -e 's|^start = .*|start = [25]|; s|^max_evaluations = .*|max_evaluations = 4|; s|^margin = .*|margin = 0.5|' \
    cal.toml > runout.toml
"$E" calibrate runout.toml -o rcal 2> runout.err
rc=$?
echo "   $(grep '^calibrate: ' runout.err)"
$PY - "$truth_runout" > runout.check <<'PYEOF'
import csv, sys
obs = float(sys.argv[1])
rows = [r for r in csv.DictReader(open("rcal/calibration.csv")) if r["status"] == "ok"]
for r in rows:
    assert abs(float(r["score"]) - abs(float(r["runout_m"]) - obs)) < 1e-9, "score"
    assert abs(float(r["runout_error_m"]) - (float(r["runout_m"]) - obs)) < 1e-9, "error"
best = min(rows, key=lambda r: (float(r["score"]), r["evaluation"]))
near = list(csv.DictReader(open("rcal/calibration_best.csv")))
assert near[0] == best and all(float(r["score"]) <= float(best["score"]) + 0.5 for r in near)
assert 1 <= len(rows) <= 4, "evaluations"
print("best %s: phi %s, |error| %s m" % (best["evaluation"], best["friction_angle"], best["score"]))
PYEOF
rc2=$?
check "run-out target: the score is |run-out - observed|, the best the smallest ($(cat runout.check))" \
  '[ $rc -eq 0 ] && [ $rc2 -eq 0 ] && [ -s runout.check ] && grep -q "^calibrate: best |run-out error| " runout.err'

# ---- bad [calibration] tables: one line naming the file and the key --------
bad() { # description, expected text, then the study file's text on stdin
  cat > bad.toml
  "$E" calibrate bad.toml -o badcal 2> bad.err
  local rc=$?
  pat="^ensemble: $3.*$2"
  check "$1: exit 1, one line: $(head -1 bad.err)" \
    "[ $rc -eq 1 ] && [ \$(wc -l < bad.err) -eq 1 ] && grep -q \"\$pat\" bad.err && [ ! -e badcal/calibration.csv ]"
}
base=$(sed '/^\[calibration\]/,$d' cal.toml)
$PY - <<'PYEOF'
from osgeo import ogr
src = ogr.Open("observed.gpkg")
lyr = src.GetLayer(0)
out = ogr.GetDriverByName("GPKG").CreateDataSource("far.gpkg")
o = out.CreateLayer("far", lyr.GetSpatialRef(), ogr.wkbPolygon)
for f in lyr:
    g = f.GetGeometryRef().Clone()
    for r in range(g.GetGeometryCount()):
        ring = g.GetGeometryRef(r)
        for i in range(ring.GetPointCount()):
            x, y, _ = ring.GetPoint(i)
            ring.SetPoint_2D(i, x + 5000, y)
    nf = ogr.Feature(o.GetLayerDefn())
    nf.SetGeometry(g)
    o.CreateFeature(nf)
out = None
PYEOF
printf '%s\n[calibration]\nobserved = "far.gpkg"\n' "$base" |
  bad "an observed outline outside the DEM" "\[calibration\] observed: the outline lies outside the DEM" "/.*/far.gpkg: "
printf '%s\n[input.viscosity]\ndistribution = "lognormal"\nmu = 5\nsigma = 0.5\n[calibration]\nobserved = "observed.gpkg"\ninputs = ["viscosity"]\n' "$base" |
  bad "a calibration input with no range" "\[calibration\] inputs: \[input.viscosity\] has no range to search" "bad.toml: "
printf '%s\n[calibration]\nobserved = "observed.gpkg"\nmaxevals = 3\n' "$base" |
  bad "an unknown calibration key" "\[calibration\]: unknown key 'maxevals'" "bad.toml: "
printf '%s\n[calibration]\nmax_evaluations = 3\n' "$base" |
  bad "no target" "\[calibration\]: no target" "bad.toml: "
printf '%s\n[calibration]\nobserved = "observed.gpkg"\nrunout_m = 50\n' "$base" |
  bad "two targets" "\[calibration\]: give 'observed' or 'runout_m', not both" "bad.toml: "
printf '%s\n[calibration]\nobserved = "observed.gpkg"\ninputs = ["density"]\n' "$base" |
  bad "an input the study does not vary" "\[calibration\] inputs: 'density' is no \[input.NAME\]" "bad.toml: "
printf '%s\n[calibration]\nobserved = "observed.gpkg"\nstart = [40, 3000]\n' "$base" |
  bad "a start outside the range" "\[calibration\] start: friction_angle 40 is outside \[12, 28\]" "bad.toml: "
printf '%s\n[calibration]\nobserved = "nothere.gpkg"\n' "$base" |
  bad "a missing observed file" "\[calibration\] observed: .*nothere.gpkg: No such file" "bad.toml: "
printf '%s\n[calibration]\nobserved = "observed.gpkg"\nmax_evaluations = 0\n' "$base" |
  bad "max_evaluations 0" "\[calibration\] max_evaluations: 0 is not a whole number in 1 to 10000" "bad.toml: "
"$E" calibrate runout.toml -o cal 2> other.err
rc=$?
check "a folder of another study's calibration is refused: $(cat other.err)" \
  '[ $rc -eq 2 ] && grep -q "^ensemble: cal: holds the members of another study file" other.err &&
   cmp -s cal/calibration.csv first.csv'
"$E" calibrate study.toml -o nocal 2> nocal.err
rc=$?
check "a study without [calibration]: $(cat nocal.err)" \
  '[ $rc -eq 1 ] && grep -q "^ensemble: study.toml: no \[calibration\] table" nocal.err'
"$E" sample study.toml -o sampled -q && "$E" calibrate cal.toml -o sampled 2> sampled.err
rc=$?
check "a sampled ensemble's folder is refused: $(cat sampled.err)" \
  '[ $rc -eq 2 ] && grep -q "^ensemble: sampled: holds a sampled ensemble" sampled.err'
"$E" sample cal.toml -o calsample 2> calsample.err
rc=$?
check "sample of a calibration study without members: $(cat calsample.err)" \
  '[ $rc -eq 1 ] && grep -q "\[study\] members: not given" calsample.err'

exit $fail
