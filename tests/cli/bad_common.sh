# Shared by tests/cli/bad_*.sh (sourced): the bad-input corpus checks.
#
# refused PROG NAME RC PATTERN ARGS...
#   runs lsph-PROG ARGS in $T/out with stdin from $STDIN (default /dev/null)
#   and passes when: the exit status is RC; stderr is one line (besides the
#   "Try 'lsph-PROG --help'." of usage errors) reading "PROG: ..." and
#   matching the extended regex PATTERN; no sanitizer report; nothing left in
#   $T/out (no output file, no temporary) and nothing on stdout; nothing
#   under $T/in modified or added (mtimes after each case; checksums of every
#   input at the start and in finish).
# piped NAME RC PATTERN PROG SCRIPT
#   the same for a shell pipeline SCRIPT (run in $T/out with bash -o
#   pipefail off): RC and the stderr checks apply to lsph-PROG, whose stderr
#   must go to $T/err and whose exit status the script must print last.
set -u
TOOLS=${LSPH_BUILD:?}/tools
BADFILE=$LSPH_BUILD/tests/lsph-badfile
SRC=${LSPH_SOURCE:?}
T=$(mktemp -d /tmp/lsph-bad-XXXXXX)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/in" "$T/out"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
cases=0
fails=0
STDIN=/dev/null

sums() { (cd "$T/in" && find . -type f -print0 | sort -z | xargs -0 -r md5sum); }
# inputs modified (or entries added) since the stamp of the case began
touched() { find "$T/in" -newer "$T/stamp" | head -3 | tr '\n' ' '; }
note_fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# the common checks after a case; $1 program, $2 name, $3 want rc, $4 rc,
# $5 pattern
judge() {
  local prog=$1 name=$2 want=$3 rc=$4 pat=$5 why="" t
  local lines
  lines=$(grep -v -c "^Try 'lsph-$prog --help'\.$" "$T/err")
  [ "$rc" -eq "$want" ] || why="exit $rc, want $want"
  if grep -q -E 'Sanitizer|runtime error:' "$T/err"; then why="$why; sanitizer report"; fi
  [ "$lines" = 1 ] || why="$why; $lines lines on stderr"
  grep -v "^Try 'lsph-$prog --help'\.$" "$T/err" | grep -q -E "^$prog: .*$pat" \
    || why="$why; message does not match '$pat'"
  [ -z "$(ls -A "$T/out")" ] || why="$why; left in the output folder: $(ls -A "$T/out" | tr '\n' ' ')"
  [ ! -s "$T/stdout" ] || why="$why; $(wc -c < "$T/stdout") bytes on stdout"
  t=$(touched)
  [ -z "$t" ] || why="$why; inputs touched: $t"
  if [ -n "$why" ]; then
    note_fail "$prog: $name: ${why#; }"
    sed 's/^/    /' "$T/err" | head -20
  else
    echo "ok: $prog: $name: $(grep -v "^Try 'lsph-" "$T/err" | head -1)"
  fi
  rm -rf "$T/out" && mkdir "$T/out"
}

refused() { # prog name rc pattern args...
  local prog=$1 name=$2 want=$3 pat=$4
  shift 4
  cases=$((cases + 1))
  local rc
  touch "$T/stamp"
  sleep 0.01
  (cd "$T/out" && exec "$TOOLS/lsph-$prog" "$@" < "$STDIN" > "$T/stdout" 2> "$T/err")
  rc=$?
  judge "$prog" "$name" "$want" "$rc" "$pat"
}

piped() { # name rc pattern prog script
  local name=$1 want=$2 pat=$3 prog=$4 script=$5
  cases=$((cases + 1))
  local rc
  touch "$T/stamp"
  sleep 0.01
  : > "$T/err"
  rc=$(cd "$T/out" && T="$T" TOOLS="$TOOLS" bash -c "$script" 2>/dev/null | tail -1)
  : > "$T/stdout"
  judge "$prog" "$name" "$want" "${rc:-255}" "$pat"
}

# call once the inputs are made: their checksums, compared again in finish
inputs_made() { sums > "$T/sums.start"; }

finish() {
  if [ -f "$T/sums.start" ] && ! sums | cmp -s - "$T/sums.start"; then
    note_fail "the checksums of the inputs changed"
  fi
  echo "$cases cases, $fails failed"
  [ "$fails" -eq 0 ]
}

# ---- inputs shared by the programs' corpora -----------------------------

# ESRI ASCII grid of z = 200 + 0.3 x + 0.2 y, 40 x 30 cells of 10 m; MODE
# plane, nodata (every cell -9999), nan (every cell nan), cell=SIZE
write_asc() { # file mode
  awk -v mode="$2" 'BEGIN {
    nx = 40; ny = 30; c = 10;
    if (mode ~ /^cell=/) c = substr(mode, 6) + 0;
    print "ncols " nx; print "nrows " ny; print "xllcorner 500000";
    print "yllcorner 4000000"; print "cellsize " c; print "NODATA_value -9999";
    for (r = 0; r < ny; r++) {
      line = "";
      for (k = 0; k < nx; k++) {
        x = (k + 0.5) * 10; y = (ny - r - 0.5) * 10; z = 200 + 0.3 * x + 0.2 * y;
        if (mode == "nodata") z = -9999;
        if (mode == "nan") z = "nan";
        line = line (k ? " " : "") z;
      }
      print line;
    }
  }' > "$1"
}

# A GeoJSON FeatureCollection of one polygon ring (x y pairs), EPSG:32633
# unless CRS is "none"; PROPS the feature's properties.
polygon() { # file crs props x1 y1 x2 y2 ...
  local f=$1 crs=$2 props=$3 ring="" first=""
  shift 3
  while [ $# -ge 2 ]; do
    ring="$ring${ring:+,}[$1,$2]"
    [ -z "$first" ] && first="[$1,$2]"
    shift 2
  done
  {
    printf '{"type":"FeatureCollection",'
    [ "$crs" = none ] || printf '"crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::%s"}},' "$crs"
    printf '"features":[{"type":"Feature","properties":{%s},"geometry":{"type":"Polygon","coordinates":[[%s,%s]]}}]}\n' \
      "$props" "$ring" "$first"
  } > "$f"
}

# overwrite LEN bytes at OFFSET of FILE with 0xff
smash() { # file offset len
  head -c "$3" /dev/zero | tr '\0' '\377' | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}
