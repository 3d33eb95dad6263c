#!/bin/bash
# The bad-input corpus of lsph-seed (docs/bad-input.md): broken boundary
# files (truncated, corrupt, another stage's, a future version, impossible
# values), broken release areas, materials and options, unwritable outputs
# and pipes; each one line on stderr, exit 1 or 2, no output, no input touched.
. "$(dirname "$0")/bad_common.sh"
I=$T/in
P=seed
MAT="--material $I/mat.toml"

write_asc "$I/plane.asc" plane
write_asc "$I/nodata.asc" nodata
gdal_translate -q -a_srs EPSG:32633 "$I/plane.asc" "$I/plane.tif"
gdal_translate -q -a_srs EPSG:32633 "$I/nodata.asc" "$I/nodata.tif"
cp "$SRC/data/materials/shuicheng.toml" "$I/mat.toml"
"$TOOLS/lsph-dem2bnd" "$I/plane.tif" -s 10 -q -o "$I/bnd.h5" || note_fail "dem2bnd"
"$TOOLS/lsph-dem2bnd" "$I/plane.tif" -s 10 -q --profile 500020,4000020,500380,4000280 \
  -o "$I/bnd2d.h5" || note_fail "dem2bnd profile"
polygon "$I/src.geojson" 32633 '"depth":"deep"' 500100 4000100 500160 4000100 500160 4000160 500100 4000160
"$TOOLS/lsph-seed" "$I/bnd.h5" --release "$I/src.geojson" --thickness 10 $MAT -q \
  -o "$I/seeded.h5" || note_fail "seed cannot seed its own file"

# broken boundary files, made from the good one
B=$I/bnd.h5
mk() { "$BADFILE" "$B" "$I/$1" "${@:2}" || note_fail "lsph-badfile $*"; }
mk v2.h5 version 2
mk v0.h5 version 0
mk other.h5 format "not-lsph"
mk dim4.h5 dim 4
mk spneg.h5 attr-f64 / spacing -1
mk spnan.h5 attr-f64 / spacing nan
mk orignan.h5 attr-f64 / origin nan,0,0
mk origin2.h5 attr-f64 / origin 1,2
mk nobnd.h5 drop /boundary
mk nonormal.h5 drop /boundary/normal
mk noelev.h5 drop /terrain/elevation
mk volrows.h5 rows /boundary/volume 10
mk huge.h5 huge /boundary/position 1099511627776
mk hugeelev.h5 huge /terrain/elevation 100000000000
mk strpos.h5 string /boundary/position
mk grppos.h5 group /boundary/position
mk scalarpos.h5 scalar /boundary/position
mk transposed.h5 transpose /boundary/position
mk nanpos.h5 set /boundary/position 4 nan
mk infnormal.h5 set /boundary/normal 2 inf
mk kind.h5 set /boundary/kind 0 200
mk gtnan.h5 attr-f64 /terrain/elevation geotransform nan,10,0,4000300,0,-10
mk gtzero.h5 attr-f64 /terrain/elevation geotransform 500000,0,0,4000300,0,-10
mk elev0.h5 rows /terrain/elevation 0
h5mkgrp -p "$I/plain.h5" /just/a/group 2>/dev/null || note_fail "h5mkgrp"
head -c 3000 "$B" > "$I/cut3k.h5"
head -c $(( $(wc -c < "$B") / 2 )) "$B" > "$I/cuthalf.h5"
head -c 7 "$B" > "$I/cut7.h5"
: > "$I/empty.h5"
cp "$B" "$I/smashed.h5"; smash "$I/smashed.h5" 8 200  # the superblock
cp "$B" "$I/smashed2.h5"; smash "$I/smashed2.h5" 680 120  # the root group's heap
echo "not an HDF5 file" > "$I/text.h5"

# release areas and materials
polygon "$I/off.geojson" 32633 "" 600000 4100000 600050 4100000 600050 4100050 600000 4100050
polygon "$I/bowtie.geojson" 32633 "" 500100 4000100 500160 4000160 500160 4000100 500100 4000160
polygon "$I/line.geojson" 32633 "" 500100 4000100 500160 4000100 500130 4000100
polygon "$I/other_crs.geojson" 4326 "" 10 50 10.001 50 10.001 50.001 10 50.001
echo '{"type":"FeatureCollection","features":[]}' > "$I/nofeatures.geojson"
echo '{"type":"FeatureCollection","features":[' > "$I/cut.geojson"
ogr2ogr -q -f "ESRI Shapefile" "$I/nocrs.shp" "$I/src.geojson" && rm -f "$I/nocrs.prj"
printf 'name = x\ndensity = heavy\nviscosity = 1\ncohesion = 0\nfriction_angle = 30\n' > "$I/m_nan.toml"
printf 'name = x\ndensity = -5\nviscosity = 1\ncohesion = 0\nfriction_angle = 30\n' > "$I/m_neg.toml"
printf 'name = x\ndensity = 2000\nviscosity = 1\ncohesion = 0\nfriction_angle = 90\n' > "$I/m_phi.toml"
printf 'name = x\ndensity = 2000\nviscosity = 1\ncohesion = 0\n' > "$I/m_missing.toml"
printf 'density 2000\n' > "$I/m_syntax.toml"
head -c 2000 "$I/plane.tif" > "$I/m_binary.toml"
# thickness rasters: all nodata, and negative
gdal_translate -q -a_srs EPSG:32633 "$I/nodata.asc" "$I/thick_nodata.tif"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$I/open.obj"
printf 'solid x\nfacet normal 0 0 1\n' > "$I/cut.stl"
echo "garbage" > "$I/garbage.obj"
: > "$I/empty.stl"

inputs_made

OUT="-o o.h5"
seedf() { # name rc pattern input extra...
  local name=$1 rc=$2 pat=$3 in=$4
  shift 4
  refused $P "$name" "$rc" "$pat" "$in" --release "$I/src.geojson" --thickness 10 $MAT -q $OUT "$@"
}

# the input file
seedf "missing input" 1 "nothere.h5: cannot open" "$I/nothere.h5"
seedf "empty file" 1 "empty.h5: empty input" "$I/empty.h5"
seedf "7 bytes" 1 "cut7.h5: not an HDF5 file" "$I/cut7.h5"
seedf "text file" 1 "text.h5: not an HDF5 file" "$I/text.h5"
seedf "a GeoTIFF (the DEM, not the boundary)" 1 "plane.tif: not an HDF5 file" "$I/plane.tif"
seedf "truncated at 3 kB" 1 "cut3k.h5: truncated or corrupt" "$I/cut3k.h5"
seedf "truncated at half" 1 "cuthalf.h5: truncated or corrupt" "$I/cuthalf.h5"
seedf "superblock smashed" 1 "smashed.h5: " "$I/smashed.h5"
seedf "root heap smashed" 1 "smashed2.h5: " "$I/smashed2.h5"
seedf "plain HDF5, not lsph" 1 "plain.h5: not an lsph pipeline file" "$I/plain.h5"
seedf "another format name" 1 "other.h5: not an lsph pipeline file" "$I/other.h5"
seedf "future format version" 1 "v2.h5: lsph format version 2; this lsph .* reads version 1" "$I/v2.h5"
seedf "format version 0" 1 "v0.h5: lsph format version 0" "$I/v0.h5"
seedf "dim 4" 1 "dim4.h5: dim is 4" "$I/dim4.h5"
seedf "negative spacing" 1 "spneg.h5: spacing -1 is not positive" "$I/spneg.h5"
seedf "NaN spacing" 1 "spnan.h5: spacing nan" "$I/spnan.h5"
seedf "NaN origin" 1 "orignan.h5: origin .* is not finite" "$I/orignan.h5"
seedf "origin of 2 numbers" 1 "origin2.h5: attribute origin" "$I/origin2.h5"
seedf "no /boundary" 1 "nobnd.h5: not a boundary file" "$I/nobnd.h5"
seedf "no normals" 1 "nonormal.h5: has no dataset /boundary/normal" "$I/nonormal.h5"
seedf "no elevation grid" 1 "noelev.h5: .*/terrain/elevation" "$I/noelev.h5"
seedf "rows differ" 1 "volrows.h5: /boundary/volume has 10 rows" "$I/volrows.h5"
seedf "2^40 particles declared" 1 "huge.h5: dataset /boundary/position declares" "$I/huge.h5"
seedf "10^11 cells declared" 1 "hugeelev.h5: dataset /terrain/elevation declares" "$I/hugeelev.h5"
seedf "positions are strings" 1 "strpos.h5: " "$I/strpos.h5"
seedf "positions are a group" 1 "grppos.h5: /boundary/position is not a dataset" "$I/grppos.h5"
seedf "positions are a scalar" 1 "scalarpos.h5: " "$I/scalarpos.h5"
seedf "positions transposed" 1 "transposed.h5: /boundary/position has shape" "$I/transposed.h5"
seedf "NaN position" 1 "nanpos.h5: /boundary particle 1 has a non-finite position" "$I/nanpos.h5"
seedf "infinite normal" 1 "infnormal.h5: /boundary particle 0 has a non-finite normal" "$I/infnormal.h5"
seedf "unknown boundary kind" 1 "kind.h5: /boundary particle 0 has an unknown kind" "$I/kind.h5"
seedf "NaN geotransform" 1 "gtnan.h5: grid /terrain/elevation has a degenerate geotransform" "$I/gtnan.h5"
seedf "zero cell size" 1 "gtzero.h5: grid /terrain/elevation has a degenerate geotransform" "$I/gtzero.h5"
seedf "empty elevation grid" 1 "elev0.h5: grid /terrain/elevation has 0 x" "$I/elev0.h5"
seedf "already seeded" 1 "seeded.h5: already seeded" "$I/seeded.h5"
seedf "a 2D file for a polygon" 1 "" "$I/bnd2d.h5"
STDIN=$I/cut3k.h5 seedf "truncated pipe" 1 "stdin: truncated or corrupt" -
STDIN=$I/empty.h5 seedf "empty pipe" 1 "stdin: empty input" -

# release areas
rel() { # name rc pattern polygon extra...
  local name=$1 rc=$2 pat=$3 poly=$4
  shift 4
  refused $P "$name" "$rc" "$pat" "$B" --release "$poly" $MAT -q $OUT "$@"
}
rel "polygon missing" 1 "nothere.geojson" "$I/nothere.geojson" --thickness 5
rel "polygon truncated" 1 "cut.geojson: " "$I/cut.geojson" --thickness 5
rel "polygon is a raster" 1 "plane.tif: " "$I/plane.tif" --thickness 5
rel "no features" 1 "nofeatures.geojson: " "$I/nofeatures.geojson" --thickness 5
rel "off the DEM" 1 "off.geojson: .*outside the terrain" "$I/off.geojson" --thickness 5
rel "another CRS, off the DEM" 1 "other_crs.geojson: " "$I/other_crs.geojson" --thickness 5
rel "no CRS" 1 "nocrs.shp: .*CRS" "$I/nocrs.shp" --thickness 5
rel "self-intersecting" 1 "bowtie.geojson: .*self-intersect" "$I/bowtie.geojson" --thickness 5
rel "degenerate ring" 1 "line.geojson: " "$I/line.geojson" --thickness 5
rel "thickness negative" 2 "--thickness: -5 must be positive" "$I/src.geojson" --thickness -5
rel "thickness zero" 2 "--thickness: 0 must be positive" "$I/src.geojson" --thickness 0
rel "gravity zero" 2 "--gravity: 0 must be positive" "$I/src.geojson" --thickness 5 --gravity 0
rel "c0-beta negative" 2 "--c0-beta: -3 must be positive" "$I/src.geojson" --thickness 5 --c0-beta -3
rel "thickness not a number" 2 "--thickness: 'deep' is not a number" "$I/src.geojson" --thickness deep
rel "thickness nan" 2 "--thickness: 'nan' is not a number" "$I/src.geojson" --thickness nan
rel "no thickness" 2 "no thickness" "$I/src.geojson"
rel "thickness field missing" 1 "src.geojson: .*nothere" "$I/src.geojson" --thickness-field nothere
rel "thickness field not numeric" 1 "src.geojson: .*depth" "$I/src.geojson" --thickness-field depth
rel "thickness and field" 2 "not both" "$I/src.geojson" --thickness 5 --thickness-field depth
refused $P "thickness raster all nodata" 1 "thick_nodata.tif: " "$B" --thickness-raster "$I/thick_nodata.tif" $MAT -q $OUT
refused $P "thickness raster missing" 1 "nothere.tif" "$B" --thickness-raster "$I/nothere.tif" $MAT -q $OUT
refused $P "failure surface is text" 1 "mat.toml: " "$B" --failure-surface "$I/mat.toml" $MAT -q $OUT
refused $P "mesh open" 1 "open.obj: " "$B" --mesh "$I/open.obj" $MAT -q $OUT
refused $P "mesh garbage" 1 "garbage.obj: " "$B" --mesh "$I/garbage.obj" $MAT -q $OUT
refused $P "mesh truncated STL" 1 "cut.stl: " "$B" --mesh "$I/cut.stl" $MAT -q $OUT
refused $P "mesh empty" 1 "empty.stl: " "$B" --mesh "$I/empty.stl" $MAT -q $OUT
refused $P "range on a 3D file" 2 "needs a 2D" "$B" --release-range 10,20 --thickness 5 $MAT -q $OUT
refused $P "range reversed" 2 "--release-range: S1 20 must be less" "$I/bnd2d.h5" --release-range 20,10 --thickness 5 $MAT -q $OUT
refused $P "range not numbers" 2 "--release-range: " "$I/bnd2d.h5" --release-range a,b --thickness 5 $MAT -q $OUT

# materials
matf() { # name rc pattern material-options...
  local name=$1 rc=$2 pat=$3
  shift 3
  refused $P "$name" "$rc" "$pat" "$B" --release "$I/src.geojson" --thickness 5 -q $OUT "$@"
}
matf "material missing" 1 "nothere.toml: " --material "$I/nothere.toml"
matf "material value not a number" 1 "m_nan.toml: line 2: density: 'heavy' is not a number" --material "$I/m_nan.toml"
matf "material negative density" 1 "m_neg.toml: density -5" --material "$I/m_neg.toml"
matf "material friction 90" 1 "m_phi.toml: " --material "$I/m_phi.toml"
matf "material key missing" 1 "m_missing.toml: no 'friction_angle' given" --material "$I/m_missing.toml"
matf "material syntax" 1 "m_syntax.toml: line 1: expected 'key = value'" --material "$I/m_syntax.toml"
matf "material binary" 1 "m_binary.toml: " --material "$I/m_binary.toml"
matf "no material" 2 "no material" 
matf "incomplete material" 2 "incomplete material .*--friction-angle" --density 2000 --viscosity 1 --cohesion 0
matf "density not a number" 2 "--density: 'x' is not a number" --density x --viscosity 1 --cohesion 0 --friction-angle 30
matf "friction angle 1e999" 2 "--friction-angle: '1e999' is not a number" --density 2000 --viscosity 1 --cohesion 0 --friction-angle 1e999
matf "negative viscosity" 1 "viscosity -1" --density 2000 --viscosity -1 --cohesion 0 --friction-angle 30
matf "material name too long" 2 "--material-name: " $MAT --material-name "$(printf 'x%.0s' $(seq 80))"

# options and outputs
refused $P "no source" 2 "no source" "$B" $MAT -q $OUT
refused $P "unknown option" 2 "unknown option '--bogus'" "$B" --bogus -q $OUT
refused $P "two inputs" 2 "unexpected argument" "$B" "$B" --release "$I/src.geojson" --thickness 5 $MAT -q $OUT
refused $P "option without value" 2 "needs a value" "$B" --release "$I/src.geojson" $MAT -q $OUT --thickness
refused $P "tolerance not a number" 2 "--tolerance: " "$B" --release "$I/src.geojson" --thickness 5 $MAT -q $OUT --tolerance lots
refused $P "--thickness-field before --release" 2 "--thickness-field must follow --release" "$B" --thickness-field d --release "$I/src.geojson" $MAT -q $OUT
refused $P "output is the input" 2 "would overwrite the input" "$B" --release "$I/src.geojson" --thickness 10 $MAT -q -o "$B"
refused $P "output under a file" 1 "mat.toml/o.h5: cannot write" "$B" --release "$I/src.geojson" --thickness 10 $MAT -q -o "$I/mat.toml/o.h5"
refused $P "output folder missing" 1 "nodir/o.h5: cannot write" "$B" --release "$I/src.geojson" --thickness 10 $MAT -q -o "$T/out/nodir/o.h5"
piped "stdout full" 1 "stdout: write failed" $P \
  '"$TOOLS/lsph-seed" "$T/in/bnd.h5" --release "$T/in/src.geojson" --thickness 10 --material "$T/in/mat.toml" -q 2>"$T/err" >/dev/full; echo $?'
piped "pipe closed early (head -c 100)" 1 "stdout: write failed: Broken pipe" $P \
  '"$TOOLS/lsph-seed" "$T/in/bnd.h5" --release "$T/in/src.geojson" --thickness 10 --material "$T/in/mat.toml" -q 2>"$T/err" | head -c 100 >/dev/null; echo ${PIPESTATUS[0]}'
piped "a truncated pipe from dem2bnd" 1 "stdin: truncated or corrupt" $P \
  '"$TOOLS/lsph-dem2bnd" "$T/in/plane.tif" -s 10 -q 2>/dev/null | head -c 20000 | "$TOOLS/lsph-seed" --release "$T/in/src.geojson" --thickness 10 --material "$T/in/mat.toml" -q -o o.h5 2>"$T/err"; echo ${PIPESTATUS[2]}'

# the regression inputs kept in tests/data/bad (found by scripts/fuzz.sh)
for f in "$SRC"/tests/data/bad/*.h5; do
  [ -e "$f" ] || continue
  cp "$f" "$I/replay.h5"
  seedf "replay $(basename "$f")" 1 "replay.h5: " "$I/replay.h5"
  rm -f "$I/replay.h5"
done

for f in "$SRC"/tests/data/bad/*.obj "$SRC"/tests/data/bad/*.stl "$SRC"/tests/data/bad/*.ply; do
  [ -e "$f" ] || continue
  cp "$f" "$I/replay.${f##*.}"
  refused $P "replay $(basename "$f")" 1 "replay.${f##*.}: " "$B" --mesh "$I/replay.${f##*.}" $MAT -q $OUT
  rm -f "$I/replay.${f##*.}"
done
# the message names the problem (an unchecked cast failed later, elsewhere)
cp "$SRC/tests/data/bad/ply-element-count-1e42.ply" "$I/count.ply"
refused $P "PLY element count 1.6e42" 1 "count.ply: PLY element count 1.55556e\+42 is not a whole number from 0 to 348" "$B" --mesh "$I/count.ply" $MAT -q $OUT
rm -f "$I/count.ply"
for f in "$SRC"/tests/data/bad/*.toml; do
  [ -e "$f" ] || continue
  cp "$f" "$I/replay.toml"
  matf "replay $(basename "$f")" 1 "replay.toml: " --material "$I/replay.toml"
  rm -f "$I/replay.toml"
done

finish
