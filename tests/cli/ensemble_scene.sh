# The small scene of the ensemble tests (sourced, in the scratch folder, by
# tests/cli/ensemble.sh and ensemble_slurm.sh): a synthetic slope, two
# release polygons, a material, and study.toml, a 4-member study varying the
# friction angle, the cohesion and the release. Needs $S (the source tree)
# and $PY (a Python with GDAL and numpy).
# a 30 degree slope ending in a flat (tests/cli/pipeline.sh's), 2 m cells
$PY - <<'PYEOF' || return 1
import sys, os, numpy as np
sys.path.insert(0, os.path.join(os.environ["LSPH_SOURCE"], "tests/cli"))
from synthetic_dem import write_geotiff
x = (np.arange(60) + 0.5) * 2.0
z = np.where(x < 70, (70 - x) * 0.57735, 0) + 100
write_geotiff("slope.tif", np.tile(z, (30, 1)), 600000, 5000060, 2.0, 32633)
PYEOF
for n in a b; do
  x0=$([ $n = a ] && echo 600014 || echo 600024); x1=$((x0 + 16))
  cat > src_$n.geojson <<GJ
{ "type": "FeatureCollection",
  "crs": { "type": "name", "properties": { "name": "urn:ogc:def:crs:EPSG::32633" } },
  "features": [ { "type": "Feature", "properties": {},
    "geometry": { "type": "Polygon", "coordinates": [[ [$x0, 5000022], [$x1, 5000022],
      [$x1, 5000038], [$x0, 5000038], [$x0, 5000022] ]] } } ] }
GJ
done
cp "$S/data/materials/shuicheng.toml" material.toml
# 128 particles a member (16 m x 16 m x 4 m at 2 m), 1 s of flow
cat > study.toml <<'EOF2'
[study]
members = 4
seed = 7

[scene]
dem = "slope.tif"
spacing = 2
thickness = 4
material = "material.toml"
run_options = "--time 1"

[products]
depth = [0.5, 2]
speed = 1
pressure = [1e4]

[input.friction_angle]
distribution = "uniform"
min = 10
max = 30

[input.cohesion]
distribution = "lognormal"
mu = 7
sigma = 0.5

[input.release]
distribution = "choice"
values = ["src_a.geojson", "src_b.geojson"]
EOF2

