#!/bin/bash
# Golden run files: a change that should not change the answers (a refactor)
# must leave every dataset and attribute of these runs equal to the last bit.
# Four scenes, each run on 1 and 2 threads, every stage's output kept:
#  - dam-break-2d: lsph-case dam-break (2D, 200 particles), 300 steps;
#  - dam-break-3d: lsph-case dam-break --dim 3 (1000 particles), 150 steps;
#  - incline: lsph-case incline --dim 3 (240 particles), the elasto-plastic model (stress, the
#    friction bound on the plate), 150 steps;
#  - default-scene: the default scene's DEM (scripts/default-scene.sh) cut to
#    1 km around the east-flank release (data/east-flank.geojson, copied in
#    as release.geojson), lsph-dem2bnd at 20 m, lsph-seed, then lsph-run
#    with the main job's elasto-plastic model for 100 steps (terrain hold,
#    the maxima rasters, a snapshot), and lsph-post's report, rasters and
#    outline of it.
# Each HDF5 output is compared with tests/data/golden/ by h5diff with no
# tolerance (every group, dataset and attribute; the root's `history`, which
# names the files, is left out by comparing the top-level groups); lsph-post's
# files (GeoTIFF, GeoJSON, JSON) byte for byte.
#
# Floating-point answers depend on the compiler, its flags and, with
# -Dnative=true, the CPU's instruction set: tests/data/golden/FINGERPRINT
# records these for the machine the files were made on. On another, the
# comparison means nothing and the test is skipped (77) with the reason;
# record the goldens there first, at the commit whose answers are the
# reference:
#   LSPH_GOLDEN_RECORD=1 meson test -C build golden
# A change that is meant to change the answers records them again in the
# same commit, and says so.
set -u
SRC=${LSPH_SOURCE:?}
B=${LSPH_BUILD:?}/tools
G=$SRC/tests/data/golden
. "$(dirname "$0")/common.sh"

fingerprint() {
  local cc=${CC:-cc}
  echo "compiler: $($cc --version | head -1)"
  echo "buildtype: ${LSPH_BUILDTYPE:-unknown}"
  echo "sanitize: ${LSPH_SANITIZE_OPTION:-unknown}"
  echo "native: ${LSPH_NATIVE:-unknown}"
  if [ "${LSPH_NATIVE:-}" = true ]; then
    # the instruction set -march=native resolves to on this CPU
    echo "target: $($cc -march=native -Q --help=target 2>/dev/null |
      awk '$2 == "[enabled]" || $1 == "-march=" || $1 == "-mtune=" {print $1 $2}' |
      sha256sum | cut -c1-16)"
  fi
}

# the scenes, into DIR, with THREADS threads. Run inside DIR, with their
# inputs copied there, so that the paths the files record (a terrain's
# source, a release) are the same names wherever the tree is.
scenes() {
  local d=$1 j=$2
  export OMP_NUM_THREADS=$j
  cp "$T/dem.tif" "$SRC/data/materials/shuicheng.toml" "$d/" &&
    cp "$SRC/data/east-flank.geojson" "$d/release.geojson" &&
    cd "$d" || return 1
  "$B/lsph-case" dam-break --column 0.2 --dp 0.02 -o dam-break-2d.case.h5 &&
    "$B/lsph-run" dam-break-2d.case.h5 -j "$j" -q --max-steps 300 -o dam-break-2d.run.h5 &&
    "$B/lsph-case" dam-break --dim 3 --column 0.1 --dp 0.02 -o dam-break-3d.case.h5 &&
    "$B/lsph-run" dam-break-3d.case.h5 -j "$j" -q --max-steps 150 -o dam-break-3d.run.h5 &&
    "$B/lsph-case" incline --dim 3 --dp 0.05 -o incline.case.h5 &&
    "$B/lsph-run" incline.case.h5 -j "$j" -q --max-steps 150 --rheology elastoplastic \
      -o incline.run.h5 &&
    "$B/lsph-dem2bnd" dem.tif --t_srs EPSG:32616 --window 748100,4045000,749100,4045850 \
      -s 20 -q -o default-scene.terrain.h5 &&
    "$B/lsph-seed" default-scene.terrain.h5 -q --release release.geojson --thickness 20 \
      --material shuicheng.toml -o default-scene.seeded.h5 &&
    "$B/lsph-run" default-scene.seeded.h5 -j "$j" -q --max-steps 100 --snapshot-every 0.5 \
      --rheology elastoplastic -o default-scene.run.h5 &&
    mkdir -p default-scene.post &&
    "$B/lsph-post" default-scene.run.h5 -q --json --rasters default-scene.post \
      --outline default-scene.post/outline.geojson > default-scene.post/report.json
  local rc=$?
  rm -f dem.tif release.geojson shuicheng.toml ./*.xmf
  cd - >/dev/null
  return $rc
}

"$SRC/scripts/default-scene.sh" "$T/dem.tif" >/dev/null 2>&1 ||
  { echo "FAIL: scripts/default-scene.sh did not make the DEM"; exit 1; }

if [ "${LSPH_GOLDEN_RECORD:-0}" = 1 ]; then
  rm -rf "$G" && mkdir -p "$G/1" "$G/2" || exit 1
  for j in 1 2; do scenes "$G/$j" "$j" || { echo "FAIL: the scenes did not run"; exit 1; }; done
  # a file that is the same on both thread counts (all of them, as
  # test_solver_threads asks) is kept once, in 1/
  for f in "$G"/2/*.h5; do
    same=1
    for g in $(h5ls "$f" | awk '{print "/" $1}'); do
      h5diff "$f" "$G/1/${f##*/}" "$g" "$g" >/dev/null 2>&1 || same=0
    done
    [ "$same" = 1 ] && rm "$f"
  done
  for f in "$G"/2/*.post/*; do
    cmp -s "$f" "$G/1/${f#"$G"/2/}" && rm "$f"
  done
  rmdir "$G"/2/*.post 2>/dev/null
  # stored compressed where that is smaller: h5diff compares values, not
  # the storage
  for f in "$G"/*/*.h5; do
    h5repack -f SHUF -f GZIP=9 "$f" "$f.z" &&
      if [ "$(stat -c %s "$f.z")" -lt "$(stat -c %s "$f")" ]; then mv "$f.z" "$f"; else rm "$f.z"; fi
  done
  fingerprint > "$G/FINGERPRINT"
  echo "recorded $(ls "$G"/*/*.h5 | wc -l) files in $G ($(du -sh "$G" | cut -f1)):"
  cat "$G/FINGERPRINT"
  exit 0
fi

[ -s "$G/FINGERPRINT" ] || { echo "no golden files in $G"; exit 1; }
if [ "$(fingerprint)" != "$(cat "$G/FINGERPRINT")" ]; then
  echo "skipped: the golden files were made with another compiler, build or CPU:"
  diff <(cat "$G/FINGERPRINT") <(fingerprint) | sed 's/^/  /'
  exit 77
fi

for j in 1 2; do
  mkdir -p "$T/$j"
  scenes "$T/$j" "$j" || { check "the scenes run on $j thread(s)" false; continue; }
  for new in "$T/$j"/*.h5; do
    name=${new##*/}
    gold=$G/$j/$name
    [ -f "$gold" ] || gold=$G/1/$name
    if [ ! -f "$gold" ]; then
      check "$name ($j threads): a golden file to compare with" false
      continue
    fi
    groups=$(h5ls "$gold" | awk '{print "/" $1}')
    out=""
    for g in $groups; do
      # -r lists every difference; exit 1 when any
      h5diff -r "$gold" "$new" "$g" "$g" > "$T/diff" 2>&1 ||
        out="$out $g: $(grep -E '^(dataset|attribute):|differences found|not comparable' "$T/diff" |
          grep -v '^0 differences' | grep -B1 'differences found\|not comparable' | head -4 | tr '\n' ' ')"
    done
    # a group only in the new file is a difference too
    [ "$(h5ls "$new" | awk '{print $1}')" = "$(h5ls "$gold" | awk '{print $1}')" ] ||
      out="$out top-level groups differ"
    check "$name on $j thread(s) equals the golden file bit for bit${out:+:$out}" "[ -z '${out//\'/}' ]"
  done
  for new in "$T/$j"/*.post/*; do
    name=${new#"$T/$j"/}
    gold=$G/$j/$name
    [ -f "$gold" ] || gold=$G/1/$name
    check "$name on $j thread(s) equals the golden file byte for byte" "cmp '$gold' '$new'"
  done
done
exit $fail
