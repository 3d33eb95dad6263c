#!/bin/bash
# The whole pipeline, dem2bnd | seed | run | post, from the command line:
# on a synthetic slope the pipe route equals the file route; on the real
# default-scene DEM (Debian's Jacksboro DEM, as scripts/default-scene.sh
# converts it) a short coarse run conserves mass and volume and reports
# sensible figures.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
T=$(mktemp -d /tmp/lsph-pipeline-cli-XXXXXX)
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
passed=0 failed=0
ok() { passed=$((passed + 1)); echo "ok: $1"; }
bad() { failed=$((failed + 1)); echo "FAIL: $1"; }
json() { # key file: the number after "key":
  sed -n "s/.*\"$1\": *\([-0-9.eE+]*\).*/\1/p" "$2" | head -1
}

# ---- pipe equals files, on a 30 degree slope ending in a flat ---------------
awk 'BEGIN { print "ncols 60"; print "nrows 30"; print "xllcorner 600000";
  print "yllcorner 5000000"; print "cellsize 2"; print "NODATA_value -9999";
  for (r = 0; r < 30; r++) { line = "";
    for (c = 0; c < 60; c++) { x = 2 * c + 1; z = x < 70 ? (70 - x) * 0.57735 : 0;
      line = line sprintf("%s%.4f", c ? " " : "", 100 + z) }
    print line } }' > slope.asc
gdal_translate -q -a_srs EPSG:32633 slope.asc slope.tif || bad "gdal_translate"
cat > src.geojson <<'GJ'
{ "type": "FeatureCollection",
  "crs": { "type": "name", "properties": { "name": "urn:ogc:def:crs:EPSG::32633" } },
  "features": [ { "type": "Feature", "properties": {},
    "geometry": { "type": "Polygon", "coordinates": [[ [600014, 5000022], [600030, 5000022],
      [600030, 5000038], [600014, 5000038], [600014, 5000022] ]] } } ] }
GJ
seed_opts=(--release src.geojson --thickness 4 --material "$S/data/materials/shuicheng.toml")
run_opts=(--time 0.05 -j 1)
"$B/lsph-dem2bnd" slope.tif -s 2 -q -o t.h5 &&
  "$B/lsph-seed" t.h5 -q "${seed_opts[@]}" -o s.h5 &&
  "$B/lsph-run" s.h5 -q "${run_opts[@]}" -o r.h5 &&
  "$B/lsph-post" r.h5 --json > files.json || bad "file route"
"$B/lsph-dem2bnd" slope.tif -s 2 -q | "$B/lsph-seed" -q "${seed_opts[@]}" |
  "$B/lsph-run" -q "${run_opts[@]}" | "$B/lsph-post" --json > pipe.json
rcs=("${PIPESTATUS[@]}")
[ "${rcs[*]}" = "0 0 0 0" ] && ok "pipe route runs" || bad "pipe route exit codes ${rcs[*]}"
[ -s files.json ] && cmp -s files.json pipe.json && ok "pipe route equals file route" ||
  bad "pipe and file routes differ: $(diff files.json pipe.json | head -5)"

# a stage whose input pipe is cut short says so and writes nothing
"$B/lsph-dem2bnd" slope.tif -s 2 -q | head -c 2000 | "$B/lsph-seed" "${seed_opts[@]}" -o cut.h5 2> err
rc=$?
[ $rc -eq 1 ] && [ ! -e cut.h5 ] && [ "$(wc -l < err)" -eq 1 ] && grep -q '^seed: stdin: ' err &&
  ok "truncated pipe refused" || bad "truncated pipe: rc $rc, $(cat err)"

# ---- the real DEM of the default scene ----------------------------------------
# with the east-flank release (data/README.md, "The east-flank scene"): an
# axis-aligned rectangle, whose columns this test counts
if ! "$S/scripts/default-scene.sh" "$T/jacksboro.tif" 2> scene.err; then
  bad "default scene DEM: $(cat scene.err)"
else
  . "$S/data/scene.env"
  "$B/lsph-dem2bnd" jacksboro.tif --t_srs "$CRS" --window 748100,4044900,749700,4045900 \
    -s 20 -q -o jt.h5 &&
    "$B/lsph-seed" jt.h5 --release "$S/data/east-flank.geojson" --thickness 40 --material "$S/$MATERIAL" \
      -o js.h5 2> seed.err &&
    "$B/lsph-run" js.h5 -q --time 1 -o jr.h5 &&
    "$B/lsph-post" jr.h5 --json > real.json 2> real.err || bad "real DEM pipeline: $(cat real.err)"
  if [ -s real.json ]; then
    src=$(json source_volume_m3 real.json)
    mf=$(json mass_final_kg real.json) h=$(json fall_height_m real.json)
    t=$(json state_time_s real.json)
    # 400 m x 350 m x 40 m at 20 m spacing: 20 x 17.5 columns -> 350 x 2 x 8000 m^3
    awk -v v="$src" 'BEGIN { exit !(v > 0.95 * 5.6e6 && v < 1.05 * 5.6e6) }' &&
      ok "source volume $src m^3 (5.6e6 within 5%)" || bad "source volume $src"
    # the mass of the final state against the seeded volume x the material's
    # density, neither taken from the run: the particle count seed reports
    # times dp^3 (20 m) times the density in the material file, to round-off
    n=$(sed -n 's/^seed: \([0-9]*\) particles, seeded volume.*/\1/p' seed.err)
    rho=$(sed -n 's/^density *= *\([0-9.eE+-]*\).*/\1/p' "$S/$MATERIAL")
    awk -v m="$mf" -v n="$n" -v r="$rho" \
      'BEGIN { w = n * 20 ^ 3 * r; exit !(n > 0 && r > 0 && (m - w) ^ 2 < (1e-12 * w) ^ 2) }' &&
      ok "final mass $mf kg = $n x 20^3 m^3 x $rho kg/m^3" ||
      bad "final mass $mf kg, seeded $n particles x 20^3 m^3 x $rho kg/m^3"
    # the fall height (crown z - toe z, particle centres) from the DEM and the
    # release: GDAL warps the source DEM bilinearly onto 5 m cells centred on
    # the release's 20 m columns; the crown is the top particle of the highest
    # column, at terrain + (2 - 1/2) dp, the toe the bottom particle of the
    # column farthest from it, at terrain + dp/2. Tolerance -1 m to +1 m +
    # g t^2/2: 1 m for the two bilinear routes (source -> 5 m cells here,
    # source -> 74.5 m cells -> particle in dem2bnd; a 3" DEM, slopes below 45
    # degrees), and g t^2/2 for the toe's fall in t: released from rest, it
    # falls at most that much under gravity.
    if ! gdalwarp -q -overwrite -ot Float64 -t_srs "$CRS" -r bilinear -tr 5 5 \
        -te 748297.5 4045197.5 748802.5 4045652.5 -of XYZ jacksboro.tif dem5.xyz; then
      bad "gdalwarp of the DEM"
    elif ! hd=$(/usr/bin/python3 -c '
import sys, h5py, numpy as np
dem = {(round(x, 1), round(y, 1)): z for x, y, z in np.loadtxt(sys.argv[1])}
with h5py.File(sys.argv[2], "r") as f:
    o, dp = f.attrs["origin"], f.attrs["spacing"]
    cols = np.unique(f["/fluid/position"][:, :2], axis=0) + o[:2]
z = np.array([dem[(round(x, 1), round(y, 1))] for x, y in cols])
c = np.argmax(z)
d = np.hypot(*(cols - cols[c]).T)
far = np.flatnonzero(d > d.max() - 1e-3 * dp)
t = far[np.argmin(z[far])]
print("%.6f" % (z[c] + 1.5 * dp - (z[t] + 0.5 * dp)))' dem5.xyz jr.h5); then
      bad "fall height from the DEM"
    else
      awk -v h="$h" -v w="$hd" -v t="$t" \
        'BEGIN { exit !(h - w >= -1 && h - w <= 1 + 9.81 * t * t / 2) }' &&
        ok "fall height $h m after $t s (DEM and release: $hd m; -1 to 1 + g t^2/2 m)" ||
        bad "fall height $h m after $t s, DEM and release give $hd m (-1 to 1 + g t^2/2 m)"
    fi
  fi
fi

echo "pipeline: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
