#!/bin/bash
# lsph-ensemble (docs/ensembles.md) on a small synthetic slope: a 4-member
# study (friction angle, cohesion, a choice of two release polygons)
# sampled, run with make -j2, and its products checked against the members'
# own rasters and figures recomputed here in Python (GDAL, numpy); reruns
# redo only missing or failed members; a failed member is counted and named;
# the Slurm script's task runs the same member to the same bits; bad study
# files get one line naming the file and the key.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
. "$S/tests/cli/common.sh"
cd "$T" || exit 1
export OMP_NUM_THREADS=1
E=$B/lsph-ensemble
PY=/usr/bin/python3

# the scene and its 4-member study.toml (tests/cli/ensemble_scene.sh)
. "$S/tests/cli/ensemble_scene.sh" || { echo "FAIL: the scene"; exit 1; }

# ---- sample ---------------------------------------------------------------
check "sample writes the table, the Makefile and the Slurm script" \
  '"$E" sample study.toml -o st -q && [ -f st/samples.csv ] && [ -f st/Makefile ] && [ -x st/slurm.sh ]'
check "samples.csv: a header and 4 members 000..003" \
  '[ "$(cut -d, -f1 st/samples.csv | tr "\n" " ")" = "member 000 001 002 003 " ] &&
   [ "$(head -1 st/samples.csv)" = "member,friction_angle,cohesion,release" ]'
cp st/samples.csv samples.first
check "sampling the same study again gives the same table" \
  '"$E" sample study.toml -o st -q && cmp -s st/samples.csv samples.first'
# the strata of a 4-member hypercube: each quarter of [10, 30] once; two
# of each release
check "friction angles: one per quarter of [10, 30]" \
  '[ "$(awk -F, "NR > 1 { print int((\$2 - 10) / 5) }" st/samples.csv | sort | tr -d "\n")" = 0123 ]'
check "releases: src_a twice, src_b twice" \
  '[ "$(grep -c src_a.geojson st/samples.csv)" = 2 ] && [ "$(grep -c src_b.geojson st/samples.csv)" = 2 ]'
check "slurm.sh: a 4-task array with its resources" \
  'grep -q "^#SBATCH --array=0-3$" st/slurm.sh && grep -q "^#SBATCH --cpus-per-task=1$" st/slurm.sh &&
   grep -q "^#SBATCH --time=" st/slurm.sh && grep -q "^#SBATCH --mem=" st/slurm.sh'

# ---- make -j2 -------------------------------------------------------------
make -C st -j2 > make1.out 2>&1
rc=$?
check "make -j2 runs the 4 members (exit 0)" \
  '[ $rc -eq 0 ] && [ "$(grep -c ": done$" make1.out)" = 4 ] && ls st/members/00[0-3]/done > /dev/null'
make -C st -j2 > make2.out 2>&1
check "a rerun with every member done runs nothing" '! grep -q ": done$" make2.out'
rm -f st/members/002/done st/members/002/run.h5
make -C st -j2 > make3.out 2>&1
check "a rerun redoes only the missing member (002)" \
  '[ "$(grep ": done$" make3.out)" = "member 002: done" ]'

# ---- products, against the members' own rasters ---------------------------
"$E" products st -q 2> products.err
rc=$?
check "products (exit 0)" '[ $rc -eq 0 ] && [ ! -s products.err ]'
cat > verify.py <<'PYEOF'
"""Recompute the products of a study folder from its members' rasters and
summaries: probabilities (members above the threshold / members that
finished, NaN counting as not reached) bit for bit in Float32, percentiles
(numpy's linear), Spearman's rho (ranks with ties averaged)."""
import csv, os, sys
import numpy as np
from osgeo import gdal, osr
gdal.UseExceptions()
d, nfailed = sys.argv[1], int(sys.argv[2])
rows = list(csv.DictReader(open(os.path.join(d, "samples.csv"))))
ok = [r["member"] for r in rows if os.path.exists(os.path.join(d, "members", r["member"], "done"))]
assert len(rows) - len(ok) == nfailed, (len(rows), ok)
def raster(m, q):
    ds = gdal.Open(os.path.join(d, "members", m, "rasters", q + ".tif"))
    a = ds.GetRasterBand(1).ReadAsArray().astype(np.float64)
    a[a == ds.GetRasterBand(1).GetNoDataValue()] = np.nan
    return a, ds.GetGeoTransform()
cases = [("reach", "max_depth", 0.0), ("depth_gt_0.5", "max_depth", 0.5),
         ("depth_gt_2", "max_depth", 2.0), ("speed_gt_1", "max_speed", 1.0),
         ("pressure_gt_10000", "max_pressure", 1e4)]
for name, q, thr in cases:
    count = None
    for m in ok:
        a, gt = raster(m, q)
        c = np.where(np.isnan(a), 0, (a > thr).astype(np.float64))
        count = c if count is None else count + c
    want = (count / len(ok)).astype(np.float32)
    ds = gdal.Open(os.path.join(d, "products", "probability_%s.tif" % name))
    got = ds.GetRasterBand(1).ReadAsArray()
    assert ds.GetGeoTransform() == gt, (name, ds.GetGeoTransform(), gt)
    srs = osr.SpatialReference(wkt=ds.GetProjection())
    assert srs.GetAuthorityCode(None) == "32633", srs.GetAuthorityCode(None)
    assert np.array_equal(got, want), (name, np.abs(got - want).max())
    md = ds.GetMetadata()
    assert md["LSPH_MEMBERS_OK"] == str(len(ok)) and md["LSPH_MEMBERS_FAILED"] == str(nfailed), md
    assert 0 < want.max() <= 1 or name != "reach", (name, want.max())
    print("probability_%s: %d cells, max %.3f, equal" % (name, got.size, got.max()))
figs = ["runout_m", "h_over_l", "deposit_area_m2", "deposit_volume_m3"]
val = {}
for m in ok:
    kv = dict(l.split("\t")[:2] for l in open(os.path.join(d, "members", m, "summary.tsv")) if "\t" in l)
    val[m] = [float(kv[f]) for f in figs]
dist = {r["figure"]: r for r in csv.DictReader(open(os.path.join(d, "products", "distributions.csv")))}
for j, f in enumerate(figs):
    x = np.array([val[m][j] for m in ok])
    r = dist[f]
    assert int(r["members_ok"]) == len(ok) and int(r["members_failed"]) == nfailed, r
    for p in (5, 10, 25, 50, 75, 90, 95):
        assert abs(float(r["p%02d" % p]) - np.percentile(x, p)) <= 1e-12 * abs(np.percentile(x, p)), (f, p)
    assert abs(float(r["mean"]) - x.mean()) <= 1e-12 * abs(x.mean()), f
def rank(v):
    v = np.asarray(v, float); r = np.empty(len(v))
    for i, a in enumerate(v): r[i] = (v < a).sum() + ((v == a).sum() + 1) / 2
    return r
code = {"src_a.geojson": 0, "src_b.geojson": 1}
sens = {(r["input"], r["figure"]): float(r["spearman_rho"])
        for r in csv.DictReader(open(os.path.join(d, "products", "sensitivity.csv")))}
for inp in ("friction_angle", "cohesion", "release"):
    xs = [code[os.path.basename(r[inp])] if inp == "release" else float(r[inp]) for r in rows if r["member"] in ok]
    for j, f in enumerate(figs):
        y = [val[m][j] for m in ok]
        rx, ry = rank(xs), rank(y)
        want = np.corrcoef(rx, ry)[0, 1] if rx.std() > 0 and ry.std() > 0 else float("nan")
        got = sens[(inp, f)]
        assert (np.isnan(want) and np.isnan(got)) or abs(got - want) < 1e-12, (inp, f, got, want)
members = list(csv.DictReader(open(os.path.join(d, "products", "members.csv"))))
assert [m["member"] for m in members if m["status"] == "failed"] == [r["member"] for r in rows if r["member"] not in ok]
print("distributions, sensitivity, members: equal")
PYEOF
$PY verify.py st 0 > verify1.out 2>&1
rc=$?
check "products equal the members' rasters and figures recomputed in Python ($(tr '\n' ';' < verify1.out | head -c 300))" '[ $rc -eq 0 ]'
mkdir keep && cp st/products/probability_*.tif keep/

# ---- the probability maps (--plots) ----------------------------------------
"$E" products st --plots -o plotted -q 2> plots.err
rc=$?
check "products --plots (exit 0)" '[ $rc -eq 0 ] && [ ! -s plots.err ]'
cat > verify_maps.py <<'PYEOF'
"""The maps' tables against the rasters and GDAL: every cell of a
probability raster above 0 inside the map's window is a row of NAME_map.tsv
with its value (written to 6 digits: the test's probabilities are k/4,
exact); every other row is NaN; the hillshade column is gdaldem's
hillshade of the DEM (Horn, -compute_edges) at that cell; release.tsv holds
both releases' footprints (each the alpha shape of a member's initial mass);
the vars file names what is mapped."""
import math, os, re, sys
import numpy as np
from osgeo import gdal
gdal.UseExceptions()
d = sys.argv[1]
hs = gdal.DEMProcessing("/vsimem/hs.tif", "slope.tif", "hillshade", computeEdges=True)
shade, sgt = hs.GetRasterBand(1).ReadAsArray().astype(float), hs.GetGeoTransform()
names = sorted(f[:-4] for f in os.listdir(d) if f.endswith(".tif"))
assert len(names) == 5, names
for name in names:
    ds = gdal.Open(os.path.join(d, name + ".tif"))
    p, gt = ds.GetRasterBand(1).ReadAsArray().astype(float), ds.GetGeoTransform()
    p[p == ds.GetRasterBand(1).GetNoDataValue()] = np.nan
    rows = [l.split("\t") for l in open(os.path.join(d, name + "_map.tsv")) if l.strip() and l[0] != "#"]
    xy = {}
    for x, y, s, v in rows:
        x, y, s, v = float(x), float(y), float(s), float(v)
        c, r = int(math.floor((x - gt[0]) / gt[1])), int(math.floor((y - gt[3]) / gt[5]))
        want = p[r, c] if 0 <= r < p.shape[0] and 0 <= c < p.shape[1] else math.nan
        if not want > 0:
            want = math.nan
        assert (math.isnan(v) and math.isnan(want)) or v == want, (name, x, y, v, want)
        sc, sr = int(math.floor((x - sgt[0]) / sgt[1])), int(math.floor((y - sgt[3]) / sgt[5]))
        assert abs(s - shade[sr, sc]) <= 5e-4 * max(1, shade[sr, sc]), (name, x, y, s, shade[sr, sc])
        xy[(round(x, 6), round(y, 6))] = v
    for r in range(p.shape[0]):
        for c in range(p.shape[1]):
            if p[r, c] > 0:
                k = (round(gt[0] + (c + 0.5) * gt[1], 6), round(gt[3] + (r + 0.5) * gt[5], 6))
                assert xy.get(k) == p[r, c], (name, "cell", r, c, "missing from the map")
    v = open(os.path.join(d, name + "_vars.gp")).read()
    assert "figures_text = '4 members: 4 finished, 0 did not" in v, v
    what = "reaches a cell" if name == "probability_reach" else "exceeds"
    assert re.search("title_text = 'Probability that the .*%s" % what, v), (name, v)
    print("%s: %d rows, %d coloured, equal" % (name, len(rows), sum(not math.isnan(x) for x in xy.values())))
rings, cur = [], []
for l in open(os.path.join(d, "release.tsv")):
    if l[0] == "#":
        continue
    if not l.strip():
        if cur:
            rings.append(cur)
        cur = []
        continue
    cur.append(tuple(map(float, l.split())))
boxes = sorted((min(x for x, _ in r), min(y for _, y in r), max(x for x, _ in r), max(y for _, y in r)) for r in rings)
# the releases' 16 m squares filled at dp = 2 m: particle centres 1 m inside
want = [(x0 + 1, 5000023, x0 + 15, 5000037) for x0 in (600014, 600024)]
assert len(boxes) == 2 and all(abs(a - b) < 1e-6 for bx, w in zip(boxes, want) for a, b in zip(bx, w)), boxes
print("release.tsv: both releases")
PYEOF
$PY verify_maps.py plotted > maps.out 2>&1
rc=$?
check "the maps' tables: the rasters' probabilities, GDAL's hillshade, both release footprints ($(tr '\n' ';' < maps.out | head -c 300))" '[ $rc -eq 0 ]'
ph=$(sed -n 's/^png_height = //p' plotted/probability_reach_vars.gp)
pngs=""
for f in plotted/probability_*.png; do pngs="$pngs $f:1100x${ph:-0}"; done
check "five whole probability map PNGs" \
  '[ "$(ls plotted/probability_*.png | wc -l)" = 5 ] && $PY "$S/tests/cli/png_check.py" $pngs'
check "a map redraws from its variables file" \
  '(cd plotted && gnuplot -e "load '"'"'probability_reach_vars.gp'"'"'; out='"'"'../redrawn.png'"'"'" \
     "$S/scripts/plots/probability.gp") && cmp -s redrawn.png plotted/probability_reach.png'
PATH=/nonexistent "$E" products st --plots -o noplot -q 2> noplot.err
rc=$?
check "--plots without gnuplot: one line, exit 1, nothing written" \
  '[ $rc -eq 1 ] && [ "$(wc -l < noplot.err)" = 1 ] && grep -q "gnuplot: not found on PATH" noplot.err && [ ! -e noplot ] && [ ! -e noplot.tmp ]'
check "--plots belongs to products" '"$E" sample study.toml -o st --plots -q 2> /dev/null; [ $? -eq 2 ]'

# ---- a failed member ------------------------------------------------------
rm -f st/members/003/done st/members/003/run.h5
make -C st member-003 LSPH=/nonexistent/ > fail.out 2>&1
rc=$?
check "a member whose run fails says so in members/003/failed" \
  '[ $rc -ne 0 ] && [ "$(cat st/members/003/failed)" = "run: exit 127" ] && [ ! -e st/members/003/run.h5 ]'
"$E" products st 2> products.err > /dev/null
rc=$?
check "products with a failed member: exit 0, it is named on stderr" \
  '[ $rc -eq 0 ] && grep -q "^ensemble: 1 of 4 members did not finish: 003 (run: exit 127)$" products.err'
$PY verify.py st 1 > verify2.out 2>&1
rc=$?
check "probabilities over the 3 members that finished, failed count in the metadata and CSVs ($(tail -1 verify2.out))" '[ $rc -eq 0 ]'
check "the failed member is named in the rasters' metadata" \
  'gdalinfo st/products/probability_reach.tif | grep -q "LSPH_FAILED=003 (run: exit 127)"'
make -C st -j2 > make4.out 2>&1
check "a rerun redoes the failed member only" '[ "$(grep ": done$" make4.out)" = "member 003: done" ] && [ ! -e st/members/003/failed ]'

same_rasters() { # every probability raster of $1 equals $2's, byte for byte
  local f n=0
  for f in "$1"/probability_*.tif; do cmp -s "$f" "$2/${f##*/}" || return 1; n=$((n + 1)); done
  [ "$n" -eq 5 ]
}
# ---- the Slurm script's tasks, one after the other, give the same bits ----
cp study.toml study2.toml
"$E" sample study2.toml -o st2 -q
for i in 0 1 2 3; do SLURM_ARRAY_TASK_ID=$i bash st2/slurm.sh > /dev/null 2>&1; done
"$E" products st2 -q
check "slurm.sh's tasks run the members; the rasters equal make -j2's bit for bit" \
  'same_rasters keep st2/products'

# ---- Saltelli's design and Sobol indices ------------------------------------
# 3 base rows x (2 inputs + 2) = 12 members; the indices recomputed from
# members.csv with the estimators of docs/ensembles.md
sed -e 's/^seed = 7$/seed = 7\nsampling = "saltelli"\nmembers = 3/' -e '/^members = 4$/d' \
  -e 's/^thickness = 4$/thickness = 4\nrelease = "src_a.geojson"/' -e '/^\[input.release\]/,$d' \
  study.toml > sobol.toml
"$E" sample sobol.toml -o sob -q
check "a Saltelli design of 3 base rows and 2 inputs: 12 members" \
  '[ "$(($(wc -l < sob/samples.csv) - 1))" -eq 12 ] && grep -q "^#SBATCH --array=0-11$" sob/slurm.sh'
make -C sob -j2 > sob.out 2>&1 && "$E" products sob -q
rc=$?
$PY - sob > sob.check 2>&1 <<'PYEOF'
import csv, sys, math
d = sys.argv[1]
s = list(csv.DictReader(open(d + "/samples.csv")))
n, k, names = 3, 2, ["friction_angle", "cohesion"]
x = [[float(r[c]) for c in names] for r in s]
for i in range(k):  # AB_i: A with column i from B
    for r in range(n):
        ab, a, b = x[(2 + i) * n + r], x[r], x[n + r]
        assert all(ab[j] == (b[j] if j == i else a[j]) for j in range(k)), (i, r)
m = list(csv.DictReader(open(d + "/products/members.csv")))
sob = {(r["input"], r["figure"]): r for r in csv.DictReader(open(d + "/products/sobol.csv"))}
for fig in ["runout_m", "h_over_l", "deposit_area_m2", "deposit_volume_m3"]:
    f = [float(r[fig]) for r in m]
    A, B = f[:n], f[n:2 * n]
    mean = sum(A + B) / (2 * n)
    var = sum((v - mean) ** 2 for v in A + B) / (2 * n - 1)
    for i, name in enumerate(names):
        AB = f[(2 + i) * n:(3 + i) * n]
        S = sum(B[r] * (AB[r] - A[r]) for r in range(n)) / n / var if var > 0 else float("nan")
        ST = sum((A[r] - AB[r]) ** 2 for r in range(n)) / n / (2 * var) if var > 0 else float("nan")
        got = sob[(name, fig)]
        for w, g in ((S, float(got["first_order"])), (ST, float(got["total"]))):
            assert (math.isnan(w) and math.isnan(g)) or abs(w - g) <= 1e-9 * max(1, abs(w)), (fig, name, w, g)
        assert got["base_rows_used"] == "3", got
print("sobol.csv equal to the estimators recomputed")
PYEOF
check "Sobol indices of the 12 members equal the estimators recomputed in Python ($(tail -1 sob.check))" \
  '[ $rc -eq 0 ] && grep -q "^sobol.csv equal" sob.check'

# ---- bad study files: one line naming the file and the key ----------------
bad() { # description, expected text, then the study file's text on stdin
  cat > bad.toml
  "$E" sample bad.toml -o badst 2> bad.err
  local rc=$?
  pat="^ensemble: bad.toml: .*$2"
  check "$1: exit 1, one line: $(head -1 bad.err)" \
    "[ $rc -eq 1 ] && [ \$(wc -l < bad.err) -eq 1 ] && grep -q \"\$pat\" bad.err && [ ! -e badst/samples.csv ]"
}
base='[study]
members = 4
[scene]
dem = "slope.tif"
spacing = 2
thickness = 4
release = "src_a.geojson"
material = "material.toml"'
printf '%s\n[input.frction_angle]\ndistribution = "uniform"\nmin = 1\nmax = 2\n' "$base" |
  bad "an unknown parameter" "line 9: \[input.frction_angle\]: unknown parameter 'frction_angle'"
printf '%s\n[input.cohesion]\ndistribution = "uniform"\nmin = 5\nmax = 5\n' "$base" |
  bad "an empty range" "\[input.cohesion\]: empty range: min 5 >= max 5"
printf '%s\n' "$base" | sed 's/members = 4/members = 0/' |
  bad "members = 0" "line 2: \[study\] members: 0 must be a whole number"
printf '%s\n' "$base" | sed 's/members = 4/members = -3/' |
  bad "members < 0" "\[study\] members: -3 must be"
printf '%s\n[input.cohesion]\ndistribution = "normal"\nmean = 1000\n' "$base" |
  bad "a normal distribution without its sd" "\[input.cohesion\]: a normal distribution needs 'sd'"
printf '%s\n[input.viscosity]\ndistribution = "lognormal"\nsigma = 1\n' "$base" |
  bad "a lognormal without mu" "\[input.viscosity\]: a lognormal distribution needs 'mu'"
printf '%s\n[input.release]\ndistribution = "choice"\n' "$base" |
  bad "a choice without values" "\[input.release\]: a choice distribution needs 'values'"
printf '%s\nspacng = 2\n' "$base" |
  bad "an unknown key" "line 9: \[scene\]: unknown key 'spacng'"
printf '%s\n' "$base" | sed 's/slope.tif/nothere.tif/' |
  bad "a missing DEM" "\[scene\] dem: .*nothere.tif: No such file"

mkdir notastudy
"$E" products notastudy 2> nots.err
rc=$?
check "products of a folder that is no study: exit 1, one line: $(cat nots.err)" \
  '[ $rc -eq 1 ] && [ $(wc -l < nots.err) -eq 1 ] && grep -q "^ensemble: notastudy: not a study folder" nots.err'

# ---- a folder of another study ----------------------------------------------
sed 's/seed = 7/seed = 8/' study.toml > other.toml
"$E" sample other.toml -o st 2> other.err
rc=$?
check "a folder holding another study's members is refused: $(cat other.err)" \
  '[ $rc -eq 2 ] && [ $(wc -l < other.err) -eq 1 ] && grep -q "^ensemble: st: holds the members of another study file" other.err &&
   cmp -s st/samples.csv samples.first && [ -f st/members/000/done ]'
"$E" sample other.toml -o st --overwrite -q 2> /dev/null
rc=$?
check "--overwrite replaces them" \
  '[ $rc -eq 0 ] && ! cmp -s st/samples.csv samples.first && [ ! -e st/members ] && cmp -s st/study.toml other.toml'

exit $fail
