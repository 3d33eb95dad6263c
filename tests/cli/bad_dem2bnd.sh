#!/bin/bash
# The bad-input corpus of lsph-dem2bnd (docs/bad-input.md): every broken DEM,
# option and output gets one line on stderr, exit 1 (data) or 2 (usage), no
# output left and no input touched.
. "$(dirname "$0")/bad_common.sh"
I=$T/in
P=dem2bnd

write_asc "$I/plane.asc" plane
write_asc "$I/nodata.asc" nodata
write_asc "$I/tiny.asc" cell=1e-7
gdal_translate -q -a_srs EPSG:32633 "$I/plane.asc" "$I/plane.tif"
gdal_translate -q -a_srs EPSG:32633 "$I/nodata.asc" "$I/nodata.tif"
# every cell NaN, and no nodata value declared
gdalwarp -q -srcnodata -9999 -dstnodata nan -ot Float32 -s_srs EPSG:32633 "$I/nodata.asc" "$T/nanw.tif"
gdal_translate -q -a_nodata none "$T/nanw.tif" "$I/nan.tif"
gdal_translate -q -a_srs EPSG:32633 "$I/tiny.asc" "$I/tiny.tif"
gdal_translate -q -a_srs EPSG:32633 -outsize 400 300 "$I/plane.asc" "$I/big.tif"
head -c 200000 "$I/big.tif" > "$I/cut.tif"
cp "$I/big.tif" "$I/smashed.tif"; smash "$I/smashed.tif" 8 64
: > "$I/empty.tif"
echo "elevation: high" > "$I/notes.txt"
polygon "$I/clip_off.geojson" 32633 "" 0 0 10 0 10 10 0 10
polygon "$I/bowtie.geojson" 32633 "" 500100 4000100 500200 4000200 500200 4000100 500100 4000200
polygon "$I/clip_lonlat.geojson" none "" 500100 4000100 500200 4000100 500200 4000200
polygon "$T/tri.geojson" 32633 "" 500100 4000100 500200 4000100 500200 4000200
ogr2ogr -q -f "ESRI Shapefile" "$I/clip_nocrs.shp" "$T/tri.geojson" && rm -f "$I/clip_nocrs.prj"
echo '{"type":"FeatureCollection","features":[]}' > "$I/nofeatures.geojson"
cp "$SRC/data/materials/shuicheng.toml" "$I/material.toml"
"$TOOLS/lsph-dem2bnd" "$I/plane.tif" -s 10 -q -o "$I/bnd.h5" || note_fail "dem2bnd cannot make its own file"

inputs_made

# the DEM itself
refused $P "missing DEM" 1 "nothere.tif: .*(No such file|not exist)" "$I/nothere.tif" -s 5 -o o.h5
refused $P "empty file" 1 "empty.tif: " "$I/empty.tif" -s 5 -o o.h5
refused $P "text file" 1 "notes.txt: not a raster" "$I/notes.txt" -s 5 -o o.h5
refused $P "a polygon, not a raster" 1 "nofeatures.geojson: not a raster" "$I/nofeatures.geojson" -s 5 -o o.h5
refused $P "a material file" 1 "material.toml: not a raster" "$I/material.toml" -s 5 -o o.h5
refused $P "truncated GeoTIFF" 1 "cut.tif: " "$I/cut.tif" -s 5 -o o.h5
refused $P "corrupt GeoTIFF header" 1 "smashed.tif: " "$I/smashed.tif" -s 5 -o o.h5
refused $P "a pipeline file (another stage's)" 1 "bnd.h5: " "$I/bnd.h5" -s 5 -o o.h5
refused $P "all nodata" 1 "nodata.tif: every cell is nodata" "$I/nodata.tif" -s 5 -o o.h5
refused $P "all NaN elevations" 1 "nan.tif: every cell is nodata" "$I/nan.tif" -s 5 -o o.h5
refused $P "absurd cell size (1e-7 m)" 1 "tiny.tif: .*holds no particle" "$I/tiny.tif" -s 5 -o o.h5
refused $P "ASCII grid without CRS" 1 "plane.asc: .*no CRS" "$I/plane.asc" -s 5 -o o.h5
STDIN=$I/notes.txt refused $P "DEM from stdin that is not a raster" 1 "stdin: not a raster GDAL can read" - -s 5 -o o.h5
STDIN=$I/empty.tif refused $P "DEM from an empty stdin" 1 "stdin: empty input" - -s 5 -o o.h5

# options
refused $P "no DEM" 2 "no DEM given" -s 5 -o o.h5
refused $P "no spacing" 2 "--spacing is required" "$I/plane.tif" -o o.h5
refused $P "spacing without value" 2 "option '-s' needs a value" "$I/plane.tif" -o o.h5 -s
refused $P "spacing not a number" 2 "--spacing: 'five' is not a number" "$I/plane.tif" -s five -o o.h5
refused $P "spacing with a unit" 2 "--spacing: '5m' is not a number" "$I/plane.tif" -s 5m -o o.h5
refused $P "spacing nan" 2 "--spacing: 'nan' is not a number" "$I/plane.tif" -s nan -o o.h5
refused $P "spacing inf" 2 "--spacing: 'inf' is not a number" "$I/plane.tif" -s inf -o o.h5
refused $P "spacing 1e400" 2 "--spacing: '1e400' is not a number" "$I/plane.tif" -s 1e400 -o o.h5
refused $P "spacing 0" 2 "--spacing: must be a positive" "$I/plane.tif" -s 0 -o o.h5
refused $P "spacing absurdly small" 1 "needs about .* particles" "$I/plane.tif" -s 1e-6 -o o.h5
refused $P "spacing absurdly large" 1 "" "$I/plane.tif" -s 1e9 -o o.h5
refused $P "layers not a number" 2 "--layers: 'two' is not an integer" "$I/plane.tif" -s 5 --layers two -o o.h5
refused $P "layers 0" 2 "--layers: must be 1..255" "$I/plane.tif" -s 5 --layers 0 -o o.h5
refused $P "layers huge" 2 "--layers" "$I/plane.tif" -s 5 --layers 99999999999999999999 -o o.h5
refused $P "window of 3 numbers" 2 "--window" "$I/plane.tif" -s 5 --window 1,2,3 -o o.h5
refused $P "window not numbers" 2 "--window: 'a,b,c,d' is not" "$I/plane.tif" -s 5 --window a,b,c,d -o o.h5
refused $P "window empty" 2 "--window: .* is empty" "$I/plane.tif" -s 5 --window 500200,4000200,500100,4000100 -o o.h5
refused $P "window outside the DEM" 1 "outside the DEM" "$I/plane.tif" -s 5 --window 0,0,10,10 -o o.h5
refused $P "profile odd count" 2 "--profile: want" "$I/plane.tif" -s 5 --profile 1,2,3 -o o.h5
refused $P "profile trailing comma" 2 "--profile: .* is not a comma-separated" "$I/plane.tif" -s 5 --profile 1,2,3,4, -o o.h5
refused $P "profile off the DEM" 1 "" "$I/plane.tif" -s 5 --profile 0,0,10,10 -o o.h5
refused $P "max-memory negative" 2 "--max-memory: must be positive" "$I/plane.tif" -s 5 --max-memory -1 -o o.h5
refused $P "unknown option" 2 "unknown option '--bogus'" "$I/plane.tif" -s 5 --bogus -o o.h5
refused $P "bad t_srs" 2 "not a CRS" "$I/plane.tif" -s 5 --t_srs EPSG:99999999 -o o.h5
refused $P "bad s_srs" 2 "not a CRS" "$I/plane.asc" -s 5 --s_srs nonsense -o o.h5
refused $P "geographic t_srs" 2 "" "$I/plane.tif" -s 5 --t_srs EPSG:4326 -o o.h5

# clip polygons
refused $P "clip missing" 1 "nothere.geojson" "$I/plane.tif" -s 5 --clip "$I/nothere.geojson" -o o.h5
refused $P "clip is a raster" 1 "plane.tif" "$I/plane.tif" -s 5 --clip "$I/plane.tif" -o o.h5
refused $P "clip has no features" 1 "nofeatures.geojson: " "$I/plane.tif" -s 5 --clip "$I/nofeatures.geojson" -o o.h5
refused $P "clip off the DEM" 1 "clip_off.geojson: " "$I/plane.tif" -s 5 --clip "$I/clip_off.geojson" -o o.h5
refused $P "clip self-intersecting" 1 "bowtie.geojson: .*self-intersect" "$I/plane.tif" -s 5 --clip "$I/bowtie.geojson" -o o.h5
refused $P "clip without CRS" 1 "clip_nocrs.shp: .*CRS" "$I/plane.tif" -s 5 --clip "$I/clip_nocrs.shp" -o o.h5
refused $P "clip GeoJSON in UTM numbers but no crs (so lon/lat)" 1 "clip_lonlat.geojson: " "$I/plane.tif" -s 5 --clip "$I/clip_lonlat.geojson" -o o.h5

# reach (the release polygons)
refused $P "reach without thickness" 2 "--reach needs --reach-thickness" "$I/plane.tif" -s 5 --reach "$T/tri.geojson" -o o.h5
refused $P "reach thickness without reach" 2 "need --reach" "$I/plane.tif" -s 5 --reach-thickness 10 -o o.h5
refused $P "reach margin below 1" 2 "--reach-margin: must be at least 1" "$I/plane.tif" -s 5 --reach "$T/tri.geojson" --reach-thickness 10 --reach-margin 0.5 -o o.h5
refused $P "reach thickness not a number" 2 "--reach-thickness: 'x' is not a number" "$I/plane.tif" -s 5 --reach "$T/tri.geojson" --reach-thickness x -o o.h5
refused $P "reach with a profile" 2 "--reach applies to a 3D terrain" "$I/plane.tif" -s 5 --reach "$T/tri.geojson" --reach-thickness 10 --profile 500100,4000100,500300,4000100 -o o.h5
refused $P "reach missing" 1 "nothere.geojson" "$I/plane.tif" -s 5 --reach "$I/nothere.geojson" --reach-thickness 10 -o o.h5
refused $P "reach off the DEM" 1 "clip_off.geojson: reach: the release has no terrain" "$I/plane.tif" -s 5 --reach "$I/clip_off.geojson" --reach-thickness 10 -o o.h5
refused $P "reach self-intersecting" 1 "bowtie.geojson: .*self-intersect" "$I/plane.tif" -s 5 --reach "$I/bowtie.geojson" --reach-thickness 10 -o o.h5

# outputs
refused $P "output under a file" 1 "plane.tif/o.h5: cannot write" "$I/plane.tif" -s 5 -q -o "$I/plane.tif/o.h5"
refused $P "output folder missing" 1 "cannot write" "$I/plane.tif" -s 5 -q -o "$T/out/nodir/o.h5"
refused $P "output is the input" 2 "would overwrite the input" "$I/plane.tif" -s 5 -o "$I/plane.tif"
refused $P "output missing value" 2 "needs a value" "$I/plane.tif" -s 5 -o
piped "stdout full" 1 "stdout: write failed" $P \
  '"$TOOLS/lsph-dem2bnd" "$T/in/plane.tif" -s 5 -q -o - 2>"$T/err" >/dev/full; echo $?'
piped "pipe closed early (head -c 100)" 1 "stdout: write failed: Broken pipe" $P \
  '"$TOOLS/lsph-dem2bnd" "$T/in/plane.tif" -s 5 -q 2>"$T/err" | head -c 100 >/dev/null; echo ${PIPESTATUS[0]}'

finish
