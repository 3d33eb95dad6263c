#!/bin/bash
# lsph-post from the command line: --help, --version, usage errors, the
# report on a synthetic run (file and stdin routes), products, bad inputs.
set -u
POST="$LSPH_BUILD/tools/lsph-post"
MAKE="$LSPH_BUILD/tests/test_report_post"
T=$(mktemp -d /tmp/lsph-post-cli-XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
ok() { echo "ok: $1"; }
bad() { echo "FAIL: $1"; fail=1; }
expect_rc() { # expected, description, command...
  local want=$1 what=$2
  shift 2
  "$@" >"$T/out" 2>"$T/err" </dev/null
  local rc=$?
  if [ "$rc" -eq "$want" ]; then ok "$what (exit $rc)"; else
    bad "$what: exit $rc, expected $want"; cat "$T/err"; fi
}

expect_rc 0 "--help" "$POST" --help
grep -q '^Usage: lsph-post' "$T/out" && grep -q -- '--observed POLYGON' "$T/out" &&
  grep -q 'Example:' "$T/out" || bad "--help text"
[ -s "$T/err" ] && bad "--help wrote to stderr"
expect_rc 0 "--version" "$POST" --version
grep -q 'CGAL' "$T/out" || bad "--version names CGAL"
expect_rc 2 "unknown option" "$POST" --bogus run.h5
grep -q "^post: unknown option --bogus" "$T/err" || bad "usage message: $(cat "$T/err")"
expect_rc 2 "bad number" "$POST" --at soon x.h5
expect_rc 2 "missing value" "$POST" x.h5 --rasters
expect_rc 2 "two inputs" "$POST" a.h5 b.h5

"$MAKE" --write-run "$T/run.h5" || { echo "cannot write the synthetic run"; exit 1; }
"$MAKE" --write-run "$T/bnd.h5" boundary || exit 1
"$MAKE" --write-run "$T/bare.h5" bare || exit 1

expect_rc 0 "report (TSV)" "$POST" "$T/run.h5"
grep -qP '^runout_m\t49.12484097\tm$' "$T/out" || bad "TSV runout_m line"
grep -qP '^deposit_area_m2\t80\tm\^2$' "$T/out" || bad "TSV deposit_area_m2 line"
awk -F'\t' 'NF != 3 { exit 1 }' "$T/out" || bad "every TSV line has 3 fields"

expect_rc 0 "report (JSON)" "$POST" "$T/run.h5" --json
cp "$T/out" "$T/file.json"
for k in runout_m fall_height_m h_over_l deposit_area_m2 deposit_volume_m3 \
         source_volume_m3 max_speed_m_s duration_s; do
  grep -q "\"$k\": " "$T/file.json" || bad "JSON key $k"
done
if command -v python3 >/dev/null; then
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert abs(d["fall_height_m"]-27.75)<1e-9' \
    "$T/file.json" || bad "JSON parses with the right fall height"
fi

"$POST" - --json <"$T/run.h5" >"$T/pipe.json" 2>"$T/err" || bad "stdin route: $(cat "$T/err")"
cmp -s "$T/file.json" "$T/pipe.json" && ok "stdin route equals file route" ||
  bad "stdin route differs"

expect_rc 0 "--at" "$POST" "$T/run.h5" --at 4.8
grep -qP '^state\tsnapshot 000001\t' "$T/out" || bad "--at picks the nearest snapshot"

expect_rc 0 "products" "$POST" "$T/run.h5" -q --rasters "$T/r" --outline "$T/o.geojson"
[ -s "$T/r/deposit_thickness.tif" ] && [ -s "$T/o.geojson" ] || bad "products written"
if command -v gdalinfo >/dev/null; then
  gdalinfo "$T/r/deposit_thickness.tif" | grep -q 'NoData Value=-9999' || bad "nodata set"
  # RFC 7946: WGS 84 lon/lat, no "crs" member (tests/cli/gis.sh checks the
  # coordinates against the GeoPackage's)
  ogrinfo -so -al "$T/o.geojson" | grep -q 'ID\["EPSG",4326\]' || bad "outline CRS (WGS 84)"
  grep -q '"crs"' "$T/o.geojson" && bad "outline has the obsolete crs member"
fi
ls -a "$T/r" | grep -q '\.tmp' && bad "temporaries left in $T/r"

expect_rc 0 "--series" "$POST" "$T/run.h5" -q --series "$T/series.tsv"
head -1 "$T/series.tsv" | grep -q 'mean_speed_m_s' || bad "series header"
awk -F'\t' '!/^#/ { n++; if (NF != 8 || $8 < 0) bad = 1 } END { exit (bad || n < 2) }' \
  "$T/series.tsv" || bad "series rows have 8 columns and a mean speed"

if command -v gnuplot >/dev/null; then
  expect_rc 0 "plots" "$POST" "$T/run.h5" -q --plots "$T/p"
  for f in deposit.png motion.png energy.png series.tsv deposit_map.tsv; do
    [ -s "$T/p/$f" ] || bad "plot product $f"
  done
  head -c 8 "$T/p/deposit.png" | od -An -c | grep -q 'P   N   G' || bad "deposit.png is a PNG"
fi
PATH=/nonexistent expect_rc 1 "no gnuplot on PATH" "$POST" "$T/run.h5" --plots "$T/p2"
grep -q 'gnuplot: not found on PATH' "$T/err" || bad "gnuplot message: $(cat "$T/err")"
[ -e "$T/p2" ] && bad "no plots folder left without gnuplot"

expect_rc 1 "boundary-only file" "$POST" "$T/bnd.h5"
grep -q "^post: $T/bnd.h5: not a run file" "$T/err" || bad "message: $(cat "$T/err")"
expect_rc 1 "run without a state" "$POST" "$T/bare.h5"
grep -q "no /run/final and no /run/snapshots" "$T/err" || bad "message: $(cat "$T/err")"
expect_rc 1 "missing file" "$POST" "$T/none.h5"
printf 'not hdf5' >"$T/junk.h5"
expect_rc 1 "not HDF5" "$POST" "$T/junk.h5"
expect_rc 1 "unwritable folder" "$POST" "$T/run.h5" --rasters "$T/run.h5/sub"
grep -q "cannot create folder" "$T/err" || bad "message: $(cat "$T/err")"
expect_rc 1 "outline into a missing folder" "$POST" "$T/run.h5" --rasters "$T/r3" \
  --outline "$T/none/o.geojson"
[ -e "$T/r3" ] && bad "half-written rasters folder left"
grep -q "$T/none/o.geojson" "$T/err" || bad "message names the output: $(cat "$T/err")"
expect_rc 2 "outline format" "$POST" "$T/run.h5" --outline "$T/o.shp"

# a scene without terrain (lsph-case): series figures and the series table;
# the products that need a grid refused with one line, nothing written
"$LSPH_BUILD/tools/lsph-case" dam-break --column 0.2 --dp 0.02 -o "$T/db.h5"
OMP_NUM_THREADS=1 "$LSPH_BUILD/tools/lsph-run" "$T/db.h5" --time 0.2 -q -o "$T/dbrun.h5"
expect_rc 0 "a terrain-less scene is reported" "$POST" "$T/dbrun.h5" --series "$T/db.tsv"
grep -q "^runout_m	nan" "$T/out" || bad "run-out is nan without terrain"
awk -F'\t' '$1 == "front_travel_m" && $2 > 0.1 { ok = 1 } END { exit !ok }' "$T/out" ||
  bad "front travel of the dam break reported: $(grep front_travel "$T/out")"
# the masses and volumes post reports, against values from outside post: the
# mass from the scene's geometry (a 0.2 m x 0.4 m column at dp = 0.02 m:
# 10 x 20 particles of rho0 dp^2, rho0 the file's material density), the
# state's volume from the run file's particles (sum of m/rho over
# /run/final, h5py), and it within 1% of the column's 0.08 m^2 (the solver's
# c0 = 10 x the top speed keeps |rho/rho0 - 1| near Ma^2 = 1%); post prints
# 10 digits, so to 1e-9
val() { awk -F'\t' -v k="$1" '$1 == k { print $2 }' "$T/out"; }
mi=$(val mass_initial_kg_m) mf=$(val mass_final_kg_m) vs=$(val state_volume_m2)
vh=$(/usr/bin/python3 -c '
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as f:
    g = f["/run/final"]
    print("%.17g %.17g" % (np.sum(g["mass"][:] / g["density"][:]), f["/materials/density"][0]))' \
  "$T/dbrun.h5") || bad "the run file's particles read with h5py"
read -r vh rho0 <<<"$vh"
for k in "initial:$mi" "final:$mf"; do
  awk -v m="${k#*:}" -v r="$rho0" 'BEGIN { w = 10 * 20 * r * 0.02 ^ 2;
    exit !(r > 0 && (m - w) ^ 2 < (1e-9 * w) ^ 2) }' &&
    ok "${k%%:*} mass ${k#*:} kg/m = 200 x $rho0 kg/m^3 x (0.02 m)^2" ||
    bad "${k%%:*} mass ${k#*:} kg/m, the scene holds 200 x $rho0 kg/m^3 x (0.02 m)^2"
done
awk -v v="$vs" -v w="$vh" 'BEGIN { exit !(w > 0 && (v - w) ^ 2 < (1e-9 * w) ^ 2 &&
  (v - 0.08) ^ 2 < (0.01 * 0.08) ^ 2) }' &&
  ok "state volume $vs m^2 = sum m/rho of /run/final ($vh), within 1% of 0.08" ||
  bad "state volume $vs m^2, sum m/rho of /run/final $vh (and 0.08 within 1%)"
[ "$(head -1 "$T/db.tsv" | cut -f1)" = "# time_s" ] && [ "$(wc -l <"$T/db.tsv")" -gt 10 ] ||
  bad "series table written"
expect_rc 1 "rasters refused without terrain" "$POST" "$T/dbrun.h5" --rasters "$T/dbr"
[ -e "$T/dbr" ] && bad "a rasters folder was made"
[ "$(wc -l <"$T/err")" -eq 1 ] && grep -q "dbrun.h5: has no /terrain" "$T/err" ||
  bad "one line naming the file: $(cat "$T/err")"
ok "terrain-less scene"

exit $fail
