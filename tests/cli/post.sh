#!/bin/bash
# lsph-post from the command line: --help, --version, usage errors, the
# report on a synthetic run (file and stdin routes), products, bad inputs.
set -u
POST="$LSPH_BUILD/tools/lsph-post"
MAKE="$LSPH_BUILD/tests/test_report_post"
SRC=$(cd "$(dirname "$0")/../.." && pwd)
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
grep -q "^post: unknown option '--bogus'" "$T/err" || bad "usage message: $(cat "$T/err")"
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
  # the pictures (docs/post.md "--plots"): whole PNGs of the sizes the
  # scripts ask for, and the labels libcore hands gnuplot (NAME_vars.gp),
  # checked against the synthetic run's figures: status completed at 10 s,
  # 80 m^2 of 2 m cells >= 0.5 m (dp/2), a 63 m^2 outline, 160 m^3
  expect_rc 0 "plots" "$POST" "$T/run.h5" -q --plots "$T/p"
  for f in deposit.png motion.png energy.png series.tsv deposit_map.tsv outline.tsv \
           release.tsv deposit_vars.gp motion_vars.gp energy_vars.gp; do
    [ -s "$T/p/$f" ] || bad "plot product $f"
  done
  ls -a "$T/p" | grep -q '\.tmp' && bad "temporaries left in $T/p"
  # the map's height follows its aspect: 850 px of map width, plus 330 px
  # of title, labels and footnote, within 600..1600
  ph=$(sed -n 's/^png_height = //p' "$T/p/deposit_vars.gp")
  [ -n "$ph" ] && [ "$ph" -ge 600 ] && [ "$ph" -le 1600 ] || bad "png_height '$ph'"
  /usr/bin/python3 "$SRC/tests/cli/png_check.py" "$T/p/deposit.png:1100x${ph:-0}" \
    "$T/p/motion.png:1000x850" "$T/p/energy.png:900x500" && ok "three whole PNGs" ||
    bad "PNGs (above)"
  has() { # file, fixed text
    grep -qF -- "$2" "$1" && ok "$(basename "$1"): $2" || bad "$(basename "$1") lacks: $2"
  }
  V=$T/p/deposit_vars.gp
  has "$V" "title_text = 'Deposit at t = 10 s, the run''s end: stopped at the end time asked for, 10 s, all but still"
  has "$V" "deposit area 80 m² (grid cells ≥ 0.5 m thick)"
  has "$V" "outline area 63 m² (alpha shape)"
  has "$V" "volume 160 m³ (of 160 m³ released)"
  has "$V" "outline_key = 'deposit outline (alpha shape): 63 m², the particles on cells ≥ 0.5 m'"
  has "$V" "(--min-thickness)"
  has "$V" "release_key = 'release: footprint of the initial mass (t = 0)"
  has "$V" "crs_text = 'CRS: WGS 84 / UTM zone 32N (EPSG:32632)'"
  has "$V" "scale_label = '10 m'"
  has "$V" "north_text = 'grid north'"
  # the plane lies at UTM 32N's central meridian (easting 500 000 m): true
  # north is grid north there (the convergence, (lon - lon0) sin(lat), is 0)
  has "$V" "north_note = '= true north'"
  has "$T/p/motion_vars.gp" "rear: the particle least far along it (below 0: behind, i.e. upslope of, where the rear began)"
  has "$T/p/motion_vars.gp" "not recorded in this file"
  # the variables file redraws the picture from its folder alone
  (cd "$T/p" && gnuplot -e "load 'deposit_vars.gp'; out='$T/redrawn.png'" \
    "$SRC/scripts/plots/deposit.gp") 2>"$T/err" &&
    /usr/bin/python3 "$SRC/tests/cli/png_check.py" "$T/redrawn.png:1100x${ph:-0}" &&
    ok "deposit_vars.gp redraws deposit.png" || bad "redraw from deposit_vars.gp: $(cat "$T/err")"
  # the stop reason of a run stopped at its cap while moving, and of one at
  # rest, and the travel direction, from the same run with /run's status,
  # max_time, end_time, travel_direction and the last max_speed changed
  # (h5py): azimuth atan2(0.6, -0.8) = 143.13 degrees, south-east
  /usr/bin/python3 - "$T/run.h5" "$T/cap.h5" "$T/rest.h5" <<'PY' || bad "h5py edits"
import shutil, sys, h5py, numpy as np
src, cap, rest = sys.argv[1:]
for path, status in ((cap, "max-time"), (rest, "rest")):
    shutil.copy(src, path)
    with h5py.File(path, "r+") as f:
        r = f["/run"]
        # NUL-terminated, as libcore writes it (its reader drops the last
        # byte of a fixed-length string)
        s = status.encode()
        r.attrs.create("status", np.array(s, dtype="S%d" % (len(s) + 1)))
        r.attrs["max_time"] = np.float64(10.0)
        r.attrs["end_time"] = np.float64(10.02 if status == "max-time" else 9.5)
        r.attrs["travel_direction"] = np.array([0.6, -0.8, 0.0])
        f["/run/series/max_speed"][-1] = 2.5
PY
  expect_rc 0 "plots of a run at its cap" "$POST" "$T/cap.h5" -q --plots "$T/pc"
  has "$T/pc/deposit_vars.gp" "the run''s end: stopped at the 10 s cap, still moving at up to 2.5 m/s'"
  has "$T/pc/energy_vars.gp" "the run: stopped at the 10 s cap, still moving at up to 2.5 m/s'"
  has "$T/pc/motion_vars.gp" "travel_text = 'Travel and speed are measured along azimuth 143° (SE, clockwise from grid north):'"
  has "$T/pc/motion_vars.gp" "travel_note = 'the downhill direction under the mass at the start, kept fixed"
  expect_rc 0 "plots of a run at rest" "$POST" "$T/rest.h5" -q --plots "$T/pr"
  has "$T/pr/deposit_vars.gp" "the run''s end: at rest at 9.5 s (fastest particle still 2.5 m/s)'"
  # a 2D run: the profile picture, its figures as lengths and areas
  "$MAKE" --write-run "$T/run2d.h5" 2d || bad "cannot write the 2D run"
  expect_rc 0 "plots of a 2D run" "$POST" "$T/run2d.h5" -q --plots "$T/p2d"
  /usr/bin/python3 "$SRC/tests/cli/png_check.py" "$T/p2d/deposit.png:1000x500" ||
    bad "2D deposit.png"
  has "$T/p2d/deposit_vars.gp" "at rest at 8 s'"
  has "$T/p2d/deposit_vars.gp" "deposit length "
  has "$T/p2d/deposit_vars.gp" "m² per metre of width"
  # a plot script that fails: one line naming the script and gnuplot's
  # complaint, and no product left
  mkdir -p "$T/gp" && cp "$SRC"/scripts/plots/*.gp "$T/gp/" && echo 'plot nosuchvar' >>"$T/gp/energy.gp"
  LSPH_PLOT_SCRIPTS=$T/gp expect_rc 1 "a failing plot script" "$POST" "$T/run.h5" \
    --plots "$T/pf" --rasters "$T/rf"
  grep -q "energy.gp: gnuplot failed: .*undefined variable: nosuchvar" "$T/err" ||
    bad "failing script message: $(cat "$T/err")"
  [ -e "$T/pf" ] || [ -e "$T/rf" ] && bad "products left after a failed plot"
  LSPH_PLOT_SCRIPTS=$T/none expect_rc 1 "no plot scripts" "$POST" "$T/run.h5" --plots "$T/pn"
  grep -q "^post: $T/none/deposit.gp: plot script missing" "$T/err" ||
    bad "missing scripts message: $(cat "$T/err")"
fi
# the library runs no program (issue 22): liblsph imports none of the calls
# that start one; lsph-post does (tools/plotter.c)
LIB="$LSPH_BUILD/libcore/liblsph.so"
if [ -f "$LIB" ] && command -v nm >/dev/null; then
  runs=$(nm -D --undefined-only "$LIB" | awk '{ print $NF }' |
    grep -E '^(fork|vfork|clone|exec[lv]p?e?|execvpe|fexecve|posix_spawnp?|popen|system)(@|$)')
  [ -z "$runs" ] && ok "liblsph starts no program" || bad "liblsph imports: $runs"
  nm -D --undefined-only "$LSPH_BUILD/tools/lsph-post" | grep -qE ' fork(@|$)' ||
    bad "lsph-post should fork gnuplot itself"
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
