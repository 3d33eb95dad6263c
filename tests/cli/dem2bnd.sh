#!/bin/bash
# lsph-dem2bnd from the command line: help, version, options, a plane DEM to a
# file and down a pipe (byte-identical), a nodata hole reported, a profile,
# and every bad input with one message line, its exit status and no output.
set -u
B="$LSPH_BUILD/tools/lsph-dem2bnd"
T=$(mktemp -d /tmp/lsph-cli-dem2bnd-XXXXXX)
trap 'rm -rf "$T"' EXIT
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
fails=0
pass() { echo "ok: $1"; }
fail() { echo "FAIL: $1"; fails=$((fails + 1)); }

# ESRI ASCII grid of z = 200 + 0.3 x + 0.2 y (x, y from the lower left) with
# an optional hole (cells with col in [5,8) and row in [5,8)) or all nodata
write_asc() { # file mode
  awk -v mode="$2" 'BEGIN {
    nx = 40; ny = 30; c = 10;
    print "ncols " nx; print "nrows " ny; print "xllcorner 500000";
    print "yllcorner 4000000"; print "cellsize " c; print "NODATA_value -9999";
    for (r = 0; r < ny; r++) {
      line = "";
      for (k = 0; k < nx; k++) {
        x = (k + 0.5) * c; y = (ny - r - 0.5) * c; z = 200 + 0.3 * x + 0.2 * y;
        if (mode == "hole" && k >= 5 && k < 8 && r >= 5 && r < 8) z = -9999;
        if (mode == "nodata") z = -9999;
        line = line (k ? " " : "") z;
      }
      print line;
    }
  }' > "$1"
}
write_asc "$T/plane.asc" plane
write_asc "$T/hole.asc" hole
write_asc "$T/nodata.asc" nodata
gdal_translate -q -a_srs EPSG:32633 "$T/plane.asc" "$T/plane.tif"
gdal_translate -q -a_srs EPSG:32633 "$T/nodata.asc" "$T/nodata.tif"

# --help, --version, unknown option
out=$("$B" --help 2>"$T/err"); rc=$?
[ $rc -eq 0 ] && grep -q "^Usage: lsph-dem2bnd DEM" <<<"$out" && grep -q -- "--profile" <<<"$out" \
  && grep -q "Example" <<<"$out" && [ ! -s "$T/err" ] && pass "--help" || fail "--help (rc $rc)"
out=$("$B" --version); rc=$?
[ $rc -eq 0 ] && grep -q GDAL <<<"$out" && grep -q HDF5 <<<"$out" && grep -q Embree <<<"$out" \
  && grep -q CGAL <<<"$out" && pass "--version" || fail "--version: $out"
"$B" --bogus "$T/plane.tif" -s 5 -o "$T/x.h5" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -q "^dem2bnd: unknown option '--bogus'" "$T/err" && [ ! -e "$T/x.h5" ] \
  && pass "unknown option" || fail "unknown option (rc $rc): $(cat "$T/err")"

# a plane to a file and to a pipe: identical bytes
"$B" "$T/plane.tif" -s 5 -o "$T/plane.h5" 2>"$T/err"; rc=$?
[ $rc -eq 0 ] && [ -s "$T/plane.h5" ] && pass "plane to a file" || fail "plane (rc $rc): $(cat "$T/err")"
# (the history records the command line, so compare two runs that differ
# only in where the bytes go: a file on disk, and stdout into a pipe)
(cd "$T" && "$B" plane.tif -s 5 -q -o same.h5 && mv same.h5 disk.h5 \
  && "$B" plane.tif -s 5 -q -o - | cat > pipe.h5); rc=$?
(cd "$T" && "$B" plane.tif -s 5 -q -o same.h5) # the same command again
cmp -s "$T/same.h5" "$T/disk.h5" && pass "same input, same bytes" || fail "not reproducible"
# content of the piped file equals the file on disk but for the history line
strip() { h5dump "$1" | grep -v -e '^HDF5 "' -e 'dem2bnd [0-9]' -e 'STRSIZE'; }
[ $rc -eq 0 ] && [ -s "$T/pipe.h5" ] && diff <(strip "$T/disk.h5") <(strip "$T/pipe.h5") >/dev/null \
  && pass "pipe carries the same file" || fail "pipe differs (rc $rc)"
"$B" "$T/plane.tif" -s 5 -q - < /dev/null > /dev/null 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && pass "two inputs refused" || fail "two inputs (rc $rc)"
dims=$(h5dump -H -d /boundary/position "$T/plane.h5" | grep -o 'DATASPACE  SIMPLE { ( [0-9]*, 3 )')
dim=$(h5dump -a /dim "$T/plane.h5" | grep -o '(0): [0-9]*' | awk '{print $2}')
n=$(grep -o '( [0-9]*' <<<"$dims" | tr -dc 0-9)
# area 390 x 290 m in plan (hull of cell centres) x sqrt(1.13) / 25, 3 layers
want=$(awk 'BEGIN { printf "%d", 390 * 290 * sqrt(1.13) / 25 * 3 }')
[ "$dim" = 3 ] && [ -n "$n" ] && awk -v n="$n" -v w="$want" 'BEGIN { exit !(n > 0.97 * w && n < 1.03 * w) }' \
  && pass "dim 3, $n particles (area says $want)" || fail "dim '$dim', particles '$n' vs $want"
h5dump -a /terrain/cell_size "$T/plane.h5" | grep -q '(0): 10' && pass "cell_size" || fail "cell_size"
h5dump -a /history "$T/plane.h5" | grep -q 'dem2bnd' && pass "history" || fail "history"
"$B" "$T/plane.tif" -s 5 --free-slip --layers 2 -o "$T/slip.h5" -q; rc=$?
fr=$(h5dump -d /boundary/friction "$T/slip.h5" | grep -c ' 1[,]\? *$\| 1,')
[ $rc -eq 0 ] && [ "$fr" = 0 ] && pass "--free-slip" || fail "--free-slip (rc $rc, $fr friction lines)"

# an ESRI ASCII grid without CRS: refused, then accepted with --s_srs
"$B" "$T/hole.asc" -s 5 -o "$T/hole.h5" 2>"$T/err"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l < "$T/err")" = 1 ] && grep -q "^dem2bnd: .*hole.asc: .*no CRS" "$T/err" \
  && [ ! -e "$T/hole.h5" ] && pass "no CRS refused" || fail "no CRS (rc $rc): $(cat "$T/err")"
"$B" "$T/hole.asc" --s_srs EPSG:32633 -s 5 -o "$T/hole.h5" 2>"$T/err"; rc=$?
[ $rc -eq 0 ] && grep -q "9 cells without data" "$T/err" && pass "nodata hole reported" \
  || fail "hole (rc $rc): $(cat "$T/err")"
h5dump -a /terrain/nodata_cells "$T/hole.h5" | grep -q '(0): 9$' && pass "nodata_cells 9" || fail "nodata_cells"

# the DEM from stdin: the same particles as from the file
"$B" - -s 5 -q -o "$T/stdin.h5" < "$T/plane.tif"; rc=$?
[ $rc -eq 0 ] && cmp -s <(h5dump -d /boundary/position "$T/stdin.h5" | tail -n +3) \
  <(h5dump -d /boundary/position "$T/plane.h5" | tail -n +3) \
  && h5dump -a /terrain/source "$T/stdin.h5" | grep -q '"stdin"' \
  && pass "DEM from stdin" || fail "DEM from stdin (rc $rc)"
"$B" - -s 5 -o "$T/none.h5" < /dev/null 2>"$T/err"; rc=$?
[ $rc -eq 1 ] && grep -q '^dem2bnd: stdin: empty input' "$T/err" && [ ! -e "$T/none.h5" ] \
  && pass "empty stdin refused" || fail "empty stdin (rc $rc): $(cat "$T/err")"

# a window and a profile
"$B" "$T/plane.tif" -s 5 --window 500100,4000100,500200,4000200 -o "$T/win.h5" -q; rc=$?
nw=$(h5dump -H -d /boundary/layer "$T/win.h5" | grep -o '( [0-9]* )' | head -1 | tr -dc 0-9)
[ $rc -eq 0 ] && [ -n "$nw" ] && [ "$nw" -lt "$n" ] && pass "window ($nw particles)" || fail "window (rc $rc)"
# the reach of a 40 x 40 x 5 m release at the top of the plane: H/L 1 (the cap
# for 8000 m^3), energy line at 0.5 against the plane's 0.36: the far, low
# part of the plane is left out
cat > "$T/top.geojson" <<'JSON'
{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::32633"}},
"features":[{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[500340,4000240],[500380,4000240],[500380,4000280],[500340,4000280],[500340,4000240]]]}}]}
JSON
"$B" "$T/plane.tif" -s 5 --reach "$T/top.geojson" --reach-thickness 5 -o "$T/reach.h5" 2>"$T/err"; rc=$?
nr=$(h5dump -H -d /boundary/layer "$T/reach.h5" | grep -o '( [0-9]* )' | head -1 | tr -dc 0-9)
zlow=$(h5dump -d /boundary/position "$T/reach.h5" | awk -F, '/\(/ { z = $NF + 0; if (min == "" || z < min) min = z } END { print min }')
[ $rc -eq 0 ] && [ -n "$nr" ] && [ "$nr" -gt 0 ] && [ "$nr" -lt "$((n / 2))" ] \
  && pass "reach keeps $nr of $n particles" || fail "reach (rc $rc, $nr particles): $(cat "$T/err")"
grep -q "^dem2bnd: reach: 8000 m^3 released, H/L 1.000 .* energy line at 0.500 (margin 2)" "$T/err" \
  && pass "reach reported" || fail "reach line: $(cat "$T/err")"
h5dump -a /terrain/reach "$T/reach.h5" | grep -q '(0): 1, 0.5,' && pass "reach attribute" \
  || fail "reach attribute: $(h5dump -a /terrain/reach "$T/reach.h5")"
# the reach leaves the model as it was: every particle it keeps is where the
# whole DEM puts one (the rows are laid in the whole grid's frame, which is
# turned here, the plane dipping obliquely to the grid), with the same
# normal, and the run sizes c0 on the same fall height (the lowest terrain
# within the energy line, not the lowest built)
"$B" "$T/plane.tif" -s 5 -q -o "$T/whole.h5"
/usr/bin/python3 - "$T/reach.h5" "$T/whole.h5" > "$T/sub" 2>&1 <<'PY'
import sys, h5py, numpy as np
def surface(path):
    f = h5py.File(path, "r")
    keep = f["/boundary/layer"][:] == 0
    x = f["/boundary/position"][:][keep] + f.attrs["origin"]
    return np.round(np.hstack([x, f["/boundary/normal"][:][keep]]), 6)
r, w = surface(sys.argv[1]), surface(sys.argv[2])
whole = {tuple(row) for row in w}
missing = sum(tuple(row) not in whole for row in r)
print(len(r), len(w), missing)
PY
read -r nsub nwhole nmiss < "$T/sub"
[ "${nmiss:-x}" = 0 ] && [ "${nsub:-0}" -gt 0 ] && [ "$nsub" -lt "$nwhole" ] \
  && pass "reach particles are the whole DEM's ($nsub of $nwhole)" \
  || fail "reach particles not the whole DEM's: $(cat "$T/sub")"
S="$LSPH_BUILD/tools/lsph-seed"; R="$LSPH_BUILD/tools/lsph-run"
for t in reach whole; do
  "$S" "$T/$t.h5" -q --release "$T/top.geojson" --thickness 5 --density 2000 --viscosity 10 \
    --cohesion 0 --friction-angle 30 -o "$T/$t.seed.h5" \
    && "$R" "$T/$t.seed.h5" --time 1 --dry-run -j 1 2>&1 | grep -o 'h_max [0-9.]* m' > "$T/$t.hmax"
done
[ -s "$T/reach.hmax" ] && cmp -s "$T/reach.hmax" "$T/whole.hmax" \
  && pass "reach and whole DEM: the same $(cat "$T/reach.hmax")" \
  || fail "fall height differs: reach '$(cat "$T/reach.hmax")', whole '$(cat "$T/whole.hmax")'"
"$B" "$T/plane.tif" -s 4 --profile 500020,4000020,500380,4000280 -o "$T/prof.h5" -q; rc=$?
d2=$(h5dump -a /dim "$T/prof.h5" | grep -o '(0): [0-9]*' | awk '{print $2}')
[ $rc -eq 0 ] && [ "$d2" = 2 ] && h5dump -H "$T/prof.h5" | grep -q '"s"' && pass "profile dim 2" \
  || fail "profile (rc $rc, dim '$d2')"

# bad input: one line, exit 1, no output
bad() { # name expected-rc pattern args...
  local name=$1 want=$2 pat=$3; shift 3
  rm -f "$T/bad.h5"
  "$B" "$@" -o "$T/bad.h5" 2>"$T/err"; local rc=$?
  local lines; lines=$(grep -vc "^Try 'lsph-dem2bnd --help'" "$T/err")
  if [ $rc -eq "$want" ] && [ "$lines" = 1 ] && grep -q "^dem2bnd: .*$pat" "$T/err" \
     && [ ! -e "$T/bad.h5" ] && [ -z "$(ls "$T" | grep '^bad\.h5.')" ]; then
    pass "$name: $(head -1 "$T/err")"
  else
    fail "$name (rc $rc, want $want): $(cat "$T/err")"
  fi
}
echo "not a raster" > "$T/notes.txt"
gdal_translate -q -a_srs EPSG:32633 -outsize 400 300 "$T/plane.asc" "$T/big.tif"
head -c 200000 "$T/big.tif" > "$T/cut.tif"
bad "missing file" 1 "missing.tif: No such file" "$T/missing.tif" -s 5
bad "not a raster" 1 "notes.txt: not a raster" "$T/notes.txt" -s 5
bad "truncated GeoTIFF" 1 "cut.tif: " "$T/cut.tif" -s 5
bad "all nodata" 1 "nodata.tif: every cell is nodata" "$T/nodata.tif" -s 5
bad "window outside" 1 "plane.tif: the window .* outside the DEM" "$T/plane.tif" -s 5 --window 0,0,10,10
bad "spacing 0" 2 "--spacing: must be a positive" "$T/plane.tif" -s 0
bad "spacing negative" 2 "--spacing: must be a positive" "$T/plane.tif" -s -3
bad "spacing missing" 2 "--spacing is required" "$T/plane.tif"
bad "spacing too small" 1 "needs about .* particles" "$T/plane.tif" -s 0.0005
bad "memory cap" 1 "needs about .* particles" "$T/plane.tif" -s 5 --max-memory 0.000001
bad "bad CRS" 2 "not a CRS" "$T/plane.tif" -s 5 --t_srs NOT_A_CRS
bad "clip missing" 1 "nothere.geojson" "$T/plane.tif" -s 5 --clip "$T/nothere.geojson"

# the DEM's cells against the spacing (docs/dem2bnd.md): 10 m cells warn at
# a spacing of 1 m (10 spacings a cell, more than 8) and of 50 m (1/5, finer
# than 1/4), each with one line naming the DEM and the ratio; at 5 m, none
ratio() { # label spacing pattern
  "$B" "$T/plane.tif" -s "$2" -q -o "$T/ratio.h5" 2>"$T/err"; rc=$?
  if [ -z "$3" ]; then
    [ $rc -eq 0 ] && [ ! -s "$T/err" ] && pass "$1" || fail "$1 (rc $rc): $(cat "$T/err")"
  else
    [ $rc -eq 0 ] && [ "$(wc -l < "$T/err")" = 1 ] && grep -q "$3" "$T/err" && [ -s "$T/ratio.h5" ] \
      && pass "$1" || fail "$1 (rc $rc): $(cat "$T/err")"
  fi
  rm -f "$T/ratio.h5"
}
ratio "cells 10x the spacing: warned" 1 "^dem2bnd: warning: .*plane.tif: cells of 10 m are 10 times the spacing 1 m"
ratio "cells 1/5 of the spacing: warned" 50 "^dem2bnd: warning: .*plane.tif: cells of 10 m are 1/5 of the spacing 50 m"
ratio "cells 2x the spacing: no warning" 5 ""

echo "$fails failed"
[ $fails -eq 0 ]
