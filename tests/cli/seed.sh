#!/bin/bash
# lsph-seed from the command line: help and version, every source kind on a
# tilted plane built by lsph-dem2bnd, pipe = files, and the bad inputs each
# refused with one line, a non-zero exit and no output left.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
SEED=$B/lsph-seed
DEM2BND=$B/lsph-dem2bnd
T=$(mktemp -d /tmp/lsph-seed-cli-XXXXXX)
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fail=0
pass=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL: $*" >&2; fail=$((fail + 1)); }

# ---- usage ------------------------------------------------------------------
$SEED --help > help.txt 2> help.err && grep -q '^Usage: lsph-seed' help.txt &&
  grep -q -- '--release-range' help.txt && grep -q 'Example' help.txt && [ ! -s help.err ] \
  && ok || bad "--help"
$SEED --version > version.txt && grep -q 'Embree' version.txt && ok || bad "--version"
$SEED --no-such-option < /dev/null > /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q "^seed: unknown option '--no-such-option'" err.txt && ok || bad "bad option"
$SEED -o x.h5 < /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q '^seed: no source' err.txt && [ ! -e x.h5 ] && ok || bad "no source"
$SEED --thickness 3 --release a.geojson < /dev/null > /dev/null 2> err.txt
[ $? -eq 2 ] && grep -q 'no material' err.txt && ok || bad "no material: $(cat err.txt)"

# ---- inputs ------------------------------------------------------------------
# a 100 m square DEM, 1 m cells, z = 100 + 0.3 x + 0.1 y (x, y from the corner)
plane_dem() { # name offset
  awk -v off="$2" 'BEGIN {
    print "ncols 100"; print "nrows 100"; print "xllcorner 500000";
    print "yllcorner 4000000"; print "cellsize 1"; print "NODATA_value -9999";
    for (r = 0; r < 100; r++) { line = "";
      for (c = 0; c < 100; c++) {
        x = c + 0.5; y = 100 - r - 0.5;
        line = line sprintf("%s%.4f", c ? " " : "", 100 + 0.3 * x + 0.1 * y + off) }
      print line } }' > "$1.asc"
  gdal_translate -q -a_srs EPSG:32633 "$1.asc" "$1.tif" || bad "gdal_translate $1"
}
plane_dem dem 0
plane_dem above 5      # a "failure surface" above the terrain everywhere
plane_dem below -3     # 3 m below: a 3 m layer everywhere the DEMs overlap
# a 40 x 40 m thickness raster: 2 m in a 20 x 20 m square, 0 elsewhere
awk 'BEGIN { print "ncols 40"; print "nrows 40"; print "xllcorner 500020";
  print "yllcorner 4000020"; print "cellsize 1"; print "NODATA_value -9999";
  for (r = 0; r < 40; r++) { line = "";
    for (c = 0; c < 40; c++) line = line sprintf("%s%g", c ? " " : "",
      (c >= 10 && c < 30 && r >= 10 && r < 30) ? 2 : 0); print line } }' > thick.asc
gdal_translate -q -a_srs EPSG:32633 thick.asc thick.tif

square() { # file x0 y0 x1 y1 [properties]
  cat > "$1" <<EOF
{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32633"}},
 "features":[{"type":"Feature","properties":{${6:-}},"geometry":{"type":"Polygon",
 "coordinates":[[[$2,$3],[$4,$3],[$4,$5],[$2,$5],[$2,$3]]]}}]}
EOF
}
square src.geojson 500030 4000030 500050 4000050
square far.geojson 501000 4001000 501020 4001020
square tiny.geojson 500050.2 4000050.2 500050.7 4000050.7
cat > two.geojson <<'EOF'
{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32633"}},
 "features":[
 {"type":"Feature","properties":{"depth":2.0,"mat":"shuicheng"},"geometry":{"type":"Polygon",
  "coordinates":[[[500010,4000010],[500030,4000010],[500030,4000030],[500010,4000030],[500010,4000010]]]}},
 {"type":"Feature","properties":{"depth":4.0,"mat":"moriguchi-sand"},"geometry":{"type":"Polygon",
  "coordinates":[[[500060,4000060],[500080,4000060],[500080,4000080],[500060,4000080],[500060,4000060]]]}}]}
EOF
# the square in lon/lat (WGS 84): reprojected onto the terrain's UTM grid
ll=$(printf '500030 4000030\n500050 4000030\n500050 4000050\n500030 4000050\n' |
  gdaltransform -s_srs EPSG:32633 -t_srs EPSG:4326 -output_xy | awk '{printf "[%.10f,%.10f],", $1, $2}')
first=${ll%%],*}]
cat > lonlat.geojson <<EOF
{"type":"FeatureCollection","features":[{"type":"Feature","properties":{},
 "geometry":{"type":"Polygon","coordinates":[[${ll}${first}]]}}]}
EOF
# the square without any CRS (a shapefile without .prj)
ogr2ogr -q -f "ESRI Shapefile" nocrs.shp src.geojson 2> /dev/null && rm -f nocrs.prj
# ... and with a CRS no one knows
ogr2ogr -q -f "ESRI Shapefile" junk.shp src.geojson 2> /dev/null &&
  echo 'PROJCS["nonsense",GEOGCS["x",DATUM["y",SPHEROID["z",1,0]]],PROJECTION["NoSuchProjection"],UNIT["metre",1]]' > junk.prj
# a 10 m box floating 5 m above the plane's top, in CRS coordinates
cat > box.obj <<'EOF'
v 500040 4000040 150
v 500050 4000040 150
v 500040 4000050 150
v 500050 4000050 150
v 500040 4000040 160
v 500050 4000040 160
v 500040 4000050 160
v 500050 4000050 160
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f 1 5 7 3
f 2 4 8 6
EOF
head -13 box.obj > open.obj
printf 'name = steep\ndensity = 2000\nviscosity = 1\ncohesion = 0\nfriction_angle = 90\n' > steep.toml
echo "not an HDF5 file" > text.h5
MAT="--material $S/data/materials/shuicheng.toml"

$DEM2BND dem.tif -s 1 -q -o bnd.h5 || { bad "dem2bnd"; exit 1; }
h5copy -i bnd.h5 -o other.h5 -s /terrain -d /terrain 2> /dev/null

# ---- sources -----------------------------------------------------------------
attr() { h5dump -a "/source/$2" "$1" | awk '/\(0\)/ {print $2; exit}'; }
count() { h5dump -H -d /fluid/mass "$1" | awk '/DATASPACE/ {print $5; exit}'; }
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t * b) }'; }

$SEED bnd.h5 -o poly.h5 --release src.geojson --thickness 4 $MAT 2> err.txt &&
  grep -q 'seeded 1600 m^3, described 1600 m^3' err.txt && [ "$(count poly.h5)" = 1600 ] \
  && ok || bad "polygon: $(cat err.txt)"
$SEED bnd.h5 -o ll.h5 --release lonlat.geojson --thickness 4 $MAT -q 2> err.txt &&
  within "$(count ll.h5)" 1600 0.01 && ok || bad "lon/lat polygon: $(cat err.txt)"
$SEED bnd.h5 -o two.h5 --material $S/data/materials/moriguchi-sand.toml \
  --release two.geojson --thickness-field depth --material-field mat $MAT -q 2> err.txt &&
  [ "$(count two.h5)" = 2400 ] && h5dump -d /materials/name two.h5 | grep -q shuicheng &&
  h5dump -d /materials/name two.h5 | grep -q moriguchi-sand \
  && ok || bad "thickness and material fields: $(cat err.txt)"
$SEED bnd.h5 -o ras.h5 --thickness-raster thick.tif $MAT -q 2> err.txt &&
  [ "$(count ras.h5)" = 800 ] && [ "$(attr ras.h5 method)" = '"raster"' ] \
  && ok || bad "raster: $(cat err.txt)"
# the same raster in lon/lat: resampled onto the terrain's grid
gdalwarp -q -t_srs EPSG:4326 thick.tif thick-ll.tif &&
  $SEED bnd.h5 -o ras-ll.h5 --thickness-raster thick-ll.tif $MAT -q 2> err.txt &&
  within "$(count ras-ll.h5)" 800 0.05 && ok || bad "raster in lon/lat: $(cat err.txt)"
$SEED bnd.h5 -o fs.h5 --failure-surface below.tif $MAT --tolerance 2 -q 2> err.txt &&
  within "$(attr fs.h5 seeded_volume)" "$(attr fs.h5 described_volume)" 0.02 \
  && ok || bad "failure surface: $(cat err.txt)"
$SEED bnd.h5 -o mesh.h5 --mesh box.obj $MAT 2> err.txt &&
  within "$(count mesh.h5)" 1000 0.01 && ok || bad "mesh: $(cat err.txt)"
$SEED bnd.h5 -o opts.h5 --release src.geojson --thickness 4 --density 1800 \
  --viscosity 10 --cohesion 0 --friction-angle 35 --material-name lobe -q 2> err.txt &&
  h5dump -d /materials/density opts.h5 | grep -q 1800 && ok || bad "options: $(cat err.txt)"
# two sources, each with its own material
$SEED bnd.h5 -o both.h5 --release src.geojson --thickness 4 $MAT \
  --mesh box.obj --material $S/data/materials/moriguchi-sand.toml -q 2> err.txt &&
  [ "$(attr both.h5 method)" = '"polygon,mesh"' ] &&
  h5dump -d /fluid/material both.h5 | grep -q ' 1' && ok || bad "two sources: $(cat err.txt)"

# ---- pipe = files ------------------------------------------------------------
strip_history() { h5dump "$1" | awk '
  skip && $0 == indent "}" { skip = 0; next }
  skip { next }
  /ATTRIBUTE "history"/ { match($0, /^ */); indent = substr($0, 1, RLENGTH); skip = 1; next }
  NR > 1 { print }'; }
$DEM2BND dem.tif -s 1 -q | $SEED --release src.geojson --thickness 4 $MAT -q > piped.h5 &&
  [ -s piped.h5 ] && diff <(strip_history piped.h5) <(strip_history poly.h5) > /dev/null \
  && ok || bad "pipe differs from files"
$SEED - --release src.geojson --thickness 4 $MAT -q < bnd.h5 > stdin.h5 &&
  diff <(strip_history stdin.h5) <(strip_history poly.h5) > /dev/null && ok || bad "stdin '-'"
h5dump -a /history poly.h5 | grep -q 'seed 0' && ok || bad "history has the seed line"

# ---- 2D ----------------------------------------------------------------------
$DEM2BND dem.tif -s 0.5 -q --profile 500010,4000050,500090,4000050 -o prof.h5 &&
  $SEED prof.h5 -o prof-s.h5 --release-range 10,30 --thickness 2 $MAT -q 2> err.txt &&
  [ "$(count prof-s.h5)" = 160 ] && ok || bad "2D range: $(cat err.txt)"
$SEED prof.h5 -o prof-pre.h5 --pre-failure above.tif $MAT -q 2> err.txt &&
  [ "$(count prof-pre.h5)" = 1600 ] && ok || bad "2D pre-failure: $(cat err.txt)"
$SEED prof.h5 -o prof-fs.h5 --failure-surface below.tif $MAT -q 2> err.txt &&
  [ "$(count prof-fs.h5)" = 960 ] && ok || bad "2D failure surface: $(cat err.txt)"
$SEED prof.h5 -o x.h5 --release src.geojson --thickness 2 $MAT 2> err.txt
[ $? -ne 0 ] && [ ! -e x.h5 ] && ok || bad "3D source on a 2D file"

# ---- refusals: one line "seed: ...", non-zero exit, no output ----------------
refuse() { # expected-text command...
  local want=$1; shift
  rm -f out.h5
  "$@" -q > /dev/null 2> err.txt < /dev/null
  local rc=$?
  # one line; a usage error (exit 2) adds the "Try 'lsph-seed --help'." hint
  local lines=$(grep -vc "^Try 'lsph-seed --help'.$" err.txt)
  if [ $rc -ne 0 ] && [ ! -e out.h5 ] && [ "$lines" -eq 1 ] &&
     head -1 err.txt | grep -q "^seed: .*$want"; then ok
  else bad "refuse '$want' (rc $rc): $(cat err.txt)"; fi
  ls .out.h5* 2> /dev/null | grep -q . && bad "temporary left for '$want'"
}
refuse "outside the terrain" $SEED bnd.h5 -o out.h5 --release far.geojson --thickness 4 $MAT
refuse "no CRS" $SEED bnd.h5 -o out.h5 --release nocrs.shp --thickness 4 $MAT
refuse "CRS" $SEED bnd.h5 -o out.h5 --release junk.shp --thickness 4 $MAT
refuse "must be positive" $SEED bnd.h5 -o out.h5 --release src.geojson --thickness -2 $MAT
refuse "must be positive" $SEED bnd.h5 -o out.h5 --release src.geojson --thickness 0 $MAT
refuse "nowhere below the terrain" $SEED bnd.h5 -o out.h5 --failure-surface above.tif $MAT
refuse "not closed" $SEED bnd.h5 -o out.h5 --mesh open.obj $MAT
refuse "friction angle" $SEED bnd.h5 -o out.h5 --release src.geojson --thickness 4 --material steep.toml
refuse "viscosity" $SEED bnd.h5 -o out.h5 --release src.geojson --thickness 4 \
  --density 2000 --viscosity -1 --cohesion 0 --friction-angle 30
refuse "not an HDF5 file" $SEED text.h5 -o out.h5 --release src.geojson --thickness 4 $MAT
refuse "not an lsph pipeline file" $SEED other.h5 -o out.h5 --release src.geojson --thickness 4 $MAT
refuse "already seeded" $SEED poly.h5 -o out.h5 --release src.geojson --thickness 4 $MAT
refuse "too small or too thin\|no particles" $SEED bnd.h5 -o out.h5 --release tiny.geojson --thickness 1.2 $MAT
refuse "overlap" $SEED bnd.h5 -o out.h5 $MAT --release src.geojson --thickness 4 --release src.geojson --thickness 1
refuse "No such file" $SEED missing.h5 -o out.h5 --release src.geojson --thickness 4 $MAT
# --replace seeds a seeded file again
$SEED poly.h5 -o again.h5 --release src.geojson --thickness 2 --replace $MAT -q &&
  [ "$(count again.h5)" = 800 ] && ok || bad "--replace"

echo "seed cli: $pass passed, $fail failed"
[ $fail -eq 0 ]
