#!/bin/bash
# The bad-input corpus of lsph-run (docs/bad-input.md): files of the wrong
# stage, truncated, corrupt or of a future version, impossible particle and
# material values, bad options and outputs. Each is refused before any step
# with one line on stderr, exit 1 or 2, no output and no input touched.
. "$(dirname "$0")/bad_common.sh"
I=$T/in
P=run

"$TOOLS/lsph-case" dam-break --column 0.2 --dp 0.04 -o "$I/db.h5" 2>/dev/null || note_fail "lsph-case"
"$TOOLS/lsph-case" tank --no-fluid --dp 0.1 -o "$I/bnd.h5" 2>/dev/null || note_fail "lsph-case"
write_asc "$I/plane.asc" plane
gdal_translate -q -a_srs EPSG:32633 "$I/plane.asc" "$I/plane.tif"
G=$I/db.h5
mk() { "$BADFILE" "$G" "$I/$1" "${@:2}" || note_fail "lsph-badfile $*"; }
mk v2.h5 version 2
mk other.h5 format lsph2
mk dim1.h5 dim 1
mk nofluid_pos.h5 drop /fluid/position
mk nomat.h5 drop /materials
mk matneg.h5 set /fluid/material 0 -1
mk nanpos.h5 set /fluid/position 0 nan
mk infvel.h5 set /fluid/velocity 1 inf
mk rho0.h5 set /fluid/density 0 0
mk massneg.h5 set /fluid/mass 0 -1
mk rhorow.h5 rows /fluid/density 3
mk matrho.h5 set /materials/density 0 -2000
mk matphi.h5 set /materials/friction_angle 0 95
mk namerows.h5 rows /materials/density 2
mk huge.h5 huge /fluid/position 1000000000000
mk nanbnd.h5 set /boundary/normal 0 nan
mk spnan.h5 attr-f64 / spacing nan
head -c 4000 "$G" > "$I/cut.h5"
cp "$G" "$I/smashed.h5"; smash "$I/smashed.h5" 8 200
: > "$I/empty.h5"
inputs_made

runf() { # name rc pattern input extra...
  local name=$1 rc=$2 pat=$3 in=$4
  shift 4
  refused $P "$name" "$rc" "$pat" "$in" --time 0.01 -q -o o.h5 "$@"
}
runf "missing input" 1 "nothere.h5: cannot open" "$I/nothere.h5"
runf "empty file" 1 "empty.h5: empty input" "$I/empty.h5"
runf "a GeoTIFF" 1 "plane.tif: not an HDF5 file" "$I/plane.tif"
runf "truncated" 1 "cut.h5: truncated or corrupt" "$I/cut.h5"
runf "superblock smashed" 1 "smashed.h5: " "$I/smashed.h5"
runf "future format version" 1 "v2.h5: lsph format version 2" "$I/v2.h5"
runf "another format" 1 "other.h5: not an lsph pipeline file" "$I/other.h5"
runf "dim 1" 1 "dim1.h5: dim is 1" "$I/dim1.h5"
runf "a boundary file (not seeded)" 1 "bnd.h5: .*/fluid" "$I/bnd.h5"
runf "no fluid positions" 1 "nofluid_pos.h5: .*/fluid/position" "$I/nofluid_pos.h5"
runf "no materials" 1 "nomat.h5: .*/materials" "$I/nomat.h5"
runf "negative material row" 1 "matneg.h5: /fluid particle 0 has a negative material row" "$I/matneg.h5"
runf "NaN position" 1 "nanpos.h5: /fluid particle 0 has a non-finite position" "$I/nanpos.h5"
runf "infinite velocity" 1 "infvel.h5: /fluid particle 0 has a non-finite velocity" "$I/infvel.h5"
runf "zero density" 1 "rho0.h5: /fluid particle 0 has a density" "$I/rho0.h5"
runf "negative mass" 1 "massneg.h5: /fluid particle 0 has a density .* negative mass" "$I/massneg.h5"
runf "rows differ" 1 "rhorow.h5: /fluid/density has 3 rows" "$I/rhorow.h5"
runf "negative material density" 1 "matrho.h5: /materials row 0: density -2000 kg/m\^3 is not in \[1, 100000\]" "$I/matrho.h5"
runf "friction angle 95" 1 "matphi.h5: /materials row 0: friction angle 95 degrees is not in \[0, 90)" "$I/matphi.h5"
runf "material table rows differ" 1 "namerows.h5: /materials/name is not 2" "$I/namerows.h5"
runf "10^12 particles declared" 1 "huge.h5: dataset /fluid/position declares" "$I/huge.h5"
runf "NaN boundary normal" 1 "nanbnd.h5: /boundary particle 0 has a non-finite normal" "$I/nanbnd.h5"
runf "NaN spacing" 1 "spnan.h5: spacing nan" "$I/spnan.h5"
STDIN=$I/cut.h5 runf "truncated pipe" 1 "stdin: truncated or corrupt" -

# options
refused $P "no --time" 2 "give --time S, --until-rest or --max-steps N" "$G" -q -o o.h5
refused $P "time not a number" 2 "--time: 'soon' is not a number" "$G" --time soon -q -o o.h5
refused $P "time negative" 2 "--time: must be positive" "$G" --time -1 -q -o o.h5
refused $P "time and until-rest" 2 "not both" "$G" --time 1 --until-rest -q -o o.h5
refused $P "threads 0" 2 "--threads: must be at least 1" "$G" --time 1 -j 0 -q -o o.h5
refused $P "threads not a number" 2 "--threads: 'many' is not an integer" "$G" --time 1 -j many -q -o o.h5
refused $P "cfl nan" 2 "--cfl: 'nan' is not a number" "$G" --time 1 --cfl nan -q -o o.h5
refused $P "kernel unknown" 2 "--kernel: 'gauss'" "$G" --time 1 --kernel gauss -q -o o.h5
refused $P "h-factor out of range" 2 "--h-factor: 10 is not in \[0.8, 3\]" "$G" --time 1 --h-factor 10 -q -o o.h5
refused $P "rheology unknown" 2 "--rheology: 'mohr' is not cross, bingham, newtonian or elastoplastic" "$G" --time 1 --rheology mohr -q -o o.h5
refused $P "poisson ratio 0.5" 2 "--poisson-ratio: 0.5 is not in \[0, 0.49\]" "$G" --time 1 --rheology elastoplastic --poisson-ratio 0.5 -q -o o.h5
refused $P "shear modulus 0" 2 "--shear-modulus: 0 Pa is not in \(0, 1e12\]" "$G" --time 1 --rheology elastoplastic --shear-modulus 0 -q -o o.h5
refused $P "basal friction 90" 2 "--basal-friction-angle: 90 degrees is not in \[0, 90\)" "$G" --time 1 --rheology elastoplastic --basal-friction-angle 90 -q -o o.h5
refused $P "ep damping 5" 2 "--ep-damping: 5 is not in \[0, 4\]" "$G" --time 1 --rheology elastoplastic --ep-damping 5 -q -o o.h5
refused $P "unknown option" 2 "unknown option '--bogus'" "$G" --time 1 --bogus -q -o o.h5
refused $P "option without value" 2 "option '--cfl' needs a value" "$G" -q -o o.h5 --time 1 --cfl
refused $P "two inputs" 2 "unexpected argument" "$G" "$G" --time 1 -q -o o.h5
refused $P "output is the input" 2 "would overwrite the input" "$G" --time 0.01 -q -o "$G"
refused $P "resume missing" 1 "nothere.h5" --resume "$I/nothere.h5" --time 0.01 -q -o o.h5

# the pipeline files kept in tests/data/bad (found by scripts/fuzz.sh)
for f in "$SRC"/tests/data/bad/*.h5; do
  [ -e "$f" ] || continue
  cp "$f" "$I/replay.h5"
  runf "replay $(basename "$f")" 1 "replay.h5: " "$I/replay.h5"
  rm -f "$I/replay.h5"
done

finish
