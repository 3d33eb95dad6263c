#!/bin/bash
# The bad-input corpus of lsph-post (docs/bad-input.md): files of an earlier
# stage, truncated, corrupt or of a future version, broken run contents,
# observed deposits, options and product paths. Each: one line on stderr,
# exit 1 or 2, no product and no report left, no input touched.
. "$(dirname "$0")/bad_common.sh"
I=$T/in
P=post

"$LSPH_BUILD/tests/test_report_post" --write-run "$I/run.h5" > /dev/null || note_fail "synthetic run"
"$LSPH_BUILD/tests/test_report_post" --write-run "$I/bnd.h5" boundary > /dev/null || note_fail "synthetic boundary"
G=$I/run.h5
mk() { "$BADFILE" "$G" "$I/$1" "${@:2}" || note_fail "lsph-badfile $*"; }
mk v2.h5 version 2
mk nofinal_snap.h5 drop /run/final
"$BADFILE" "$I/nofinal_snap.h5" "$I/norun_state.h5" drop /run/snapshots || note_fail badfile
mk nanfinal.h5 set /run/final/position 3 nan
mk rho0.h5 set /run/final/density 3 0
mk massrows.h5 rows /run/final/mass 3
mk timerows.h5 rows /run/series/time 3
mk timenan.h5 set /run/series/time 2 nan
mk hugefinal.h5 huge /run/final/position 100000000000
mk hugemax.h5 huge /run/maxima/max_depth 100000000000
mk noelev.h5 drop /terrain/elevation
mk gtzero.h5 attr-f64 /terrain/elevation geotransform 0,0,0,0,0,0
mk gtnan.h5 attr-f64 /terrain/elevation geotransform nan,1,0,0,0,-1
mk elevhuge.h5 huge /terrain/elevation 100000000000
head -c 5000 "$G" > "$I/cut.h5"
cp "$G" "$I/smashed.h5"; smash "$I/smashed.h5" 8 200
echo "run-out: far" > "$I/text.h5"
crs=$(h5dump -a /crs_wkt "$G" | grep -o 'UTM zone [0-9]*N' | head -1 | tr -dc 0-9)
epsg=$((32600 + ${crs:-32}))
polygon "$I/bowtie.geojson" "$epsg" "" 0 0 100 100 100 0 0 100
echo '{"type":"FeatureCollection","features":[]}' > "$I/nofeatures.geojson"
echo '{"type":"FeatureCollection","features":[' > "$I/cut.geojson"
polygon "$T/sq.geojson" "$epsg" "" 0 0 100 0 100 100 0 100
ogr2ogr -q -f "ESRI Shapefile" "$I/nocrs.shp" "$T/sq.geojson" && rm -f "$I/nocrs.prj"
touch "$I/afile"
inputs_made

postf() { # name rc pattern input extra...
  local name=$1 rc=$2 pat=$3 in=$4
  shift 4
  refused $P "$name" "$rc" "$pat" "$in" -q "$@"
}
postf "missing input" 1 "nothere.h5: cannot open" "$I/nothere.h5"
postf "text file" 1 "text.h5: not an HDF5 file" "$I/text.h5"
postf "truncated" 1 "cut.h5: truncated or corrupt" "$I/cut.h5"
postf "superblock smashed" 1 "smashed.h5: " "$I/smashed.h5"
postf "future format version" 1 "v2.h5: lsph format version 2" "$I/v2.h5"
postf "a boundary file (earlier stage)" 1 "bnd.h5: not a run file" "$I/bnd.h5"
postf "no state at all" 1 "norun_state.h5: " "$I/norun_state.h5"
postf "NaN in the final state" 1 "nanfinal.h5: /run/final particle 1 has a non-finite position" "$I/nanfinal.h5"
postf "zero density" 1 "rho0.h5: /run/final particle 3 has a density" "$I/rho0.h5"
postf "rows differ" 1 "massrows.h5: /run/final/mass has 3 rows" "$I/massrows.h5"
postf "series lengths differ" 1 "timerows.h5: .*time has 3" "$I/timerows.h5"
postf "series time NaN" 1 "timenan.h5: /run/series/time record 2 is nan, not finite" "$I/timenan.h5"
postf "10^11 particles declared" 1 "hugefinal.h5: dataset /run/final/position declares" "$I/hugefinal.h5"
postf "10^11 maxima cells declared" 1 "hugemax.h5: dataset /run/maxima/max_depth declares" "$I/hugemax.h5" --rasters r
postf "no elevation grid" 1 "noelev.h5: .*/terrain/elevation" "$I/noelev.h5"
postf "zero geotransform" 1 "gtzero.h5: grid /terrain/elevation has a degenerate geotransform" "$I/gtzero.h5"
postf "NaN geotransform" 1 "gtnan.h5: grid /terrain/elevation has a degenerate geotransform" "$I/gtnan.h5"
postf "10^11 cells declared" 1 "elevhuge.h5: dataset /terrain/elevation declares" "$I/elevhuge.h5"
STDIN=$I/cut.h5 postf "truncated pipe" 1 "stdin: truncated or corrupt" -
STDIN=/dev/null postf "empty pipe" 1 "stdin: empty input" -

# observed deposits
postf "observed missing" 1 "nothere.geojson" "$G" --observed "$I/nothere.geojson"
postf "observed truncated" 1 "cut.geojson: " "$G" --observed "$I/cut.geojson"
postf "observed no features" 1 "nofeatures.geojson: " "$G" --observed "$I/nofeatures.geojson"
postf "observed self-intersecting" 1 "bowtie.geojson: .*self-intersect" "$G" --observed "$I/bowtie.geojson"
postf "observed without CRS" 1 "nocrs.shp: .*CRS" "$G" --observed "$I/nocrs.shp"
postf "observed is a run file" 1 "run.h5: " "$G" --observed "$G"

# options and products
postf "at not a number" 2 "--at: 'later' is not a number" "$G" --at later
postf "at negative" 2 "--at: time -1 must not be negative" "$G" --at -1
postf "min-thickness zero" 2 "--min-thickness: 0 must be positive" "$G" --min-thickness 0
postf "alpha not a number" 2 "--alpha: 'x' is not a number" "$G" --alpha x
postf "rest-fraction 2" 2 "--rest-fraction: 2 must lie between 0 and 1" "$G" --rest-fraction 2
postf "unknown option" 2 "unknown option '--bogus'" "$G" --bogus
postf "option without value" 2 "option '--rasters' needs a value" "$G" --rasters
postf "two inputs" 2 "one run file only" "$G" "$G"
postf "rasters folder under a file" 1 "afile" "$G" --rasters "$I/afile/r"
postf "rasters folder's parent missing" 1 "nodir" "$G" --rasters "$T/out/nodir/r"
postf "outline of an unknown kind" 2 "o.txt" "$G" --outline o.txt
postf "outline under a file" 1 "afile/o.geojson" "$G" --outline "$I/afile/o.geojson"
postf "outline and rasters, one failing" 1 "afile" "$G" --rasters r --outline "$I/afile/o.geojson"
piped "stdout full" 1 "stdout: write failed" $P \
  '"$TOOLS/lsph-post" "$T/in/run.h5" -q 2>"$T/err" >/dev/full; echo $?'

# the pipeline files kept in tests/data/bad (found by scripts/fuzz.sh)
for f in "$SRC"/tests/data/bad/*.h5; do
  [ -e "$f" ] || continue
  cp "$f" "$I/replay.h5"
  postf "replay $(basename "$f")" 1 "replay.h5: " "$I/replay.h5"
  rm -f "$I/replay.h5"
done

finish
