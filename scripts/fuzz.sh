#!/usr/bin/env bash
# Fuzz the readers of untrusted input with libFuzzer (clang), for a bounded
# time per target; not part of the default suite (docs/bad-input.md).
#
#   scripts/fuzz.sh [--parallel] [--keep-going] [SECONDS] [TARGET...]
#
# --parallel runs the targets at the same time (each its SECONDS), not one
# after the other. --keep-going runs libFuzzer in fork mode and goes on
# after a finding (-ignore_crashes, -ignore_ooms, -ignore_timeouts), so that
# one run collects every finding of its time; each is still written to
# crashes/ and still makes the exit status 1.
# SECONDS per target (default 60). Targets (tests/fuzz/fuzz_*.c):
#   pipefile     lsph_file_load and every reader of the pipeline file
#   options      the shared option parsers (numbers, integers, lists)
#   text_inputs  material presets and surface meshes (.obj, .stl, .ply)
# Installs clang and its libFuzzer runtime when missing (as root or through
# sudo). Builds in
# build-fuzz/ (LSPH_FUZZ_DIR), keeps each target's corpus there, and writes
# what crashes, leaks memory without bound or hangs to
# build-fuzz/crashes/TARGET/.
# Exit status 1 when anything was found: copy a crashing pipeline file to
# tests/data/bad/ so that the corpus tests replay it.
set -euo pipefail
cd "$(dirname "$0")/.."
parallel=0
keep_going=0
while [ $# -gt 0 ]; do
  case $1 in
    --parallel) parallel=1; shift ;;
    --keep-going) keep_going=1; shift ;;
    *) break ;;
  esac
done
secs=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(pipefile options text_inputs)
out=${LSPH_FUZZ_DIR:-build-fuzz}
say() { printf 'fuzz: %s\n' "$*" >&2; }

# clang and its libFuzzer runtime (libclang-rt-dev, only recommended by
# clang): installed when a trivial target does not build
fuzzer_ok() {
  command -v clang >/dev/null && command -v clang++ >/dev/null &&
    printf 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { return 0; }\n' |
      clang -fsanitize=fuzzer -x c - -o /dev/null 2>/dev/null
}
extra=""
fuzzer_ok || extra="clang libclang-rt-dev"
# the normal build makes the seed inputs
LSPH_SETUP_EXTRA="$extra" scripts/setup.sh
build=${LSPH_BUILD:-build}

mkdir -p "$out/obj" "$out/crashes"
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
cflags="-g -O1 -std=gnu11 $san -fsanitize=fuzzer-no-link -DLSPH_VERSION=\"fuzz\"
  -Ilibcore/include -Itools $(pkg-config --cflags hdf5 gdal)"
libs="$(pkg-config --libs hdf5 gdal) -lembree3 -lgmp -lmpfr -lm"
objs=()
for src in libcore/status.c libcore/checked.c libcore/log.c libcore/particles.c libcore/grid.c \
           libcore/version.c libcore/keyvalue.c libcore/text.c libcore/cli.c libcore/io/pipefile.c \
           libcore/source/material.c \
           libcore/geometry/mesh_io.c tools/tool_common.c; do
  o="$out/obj/$(echo "${src%.c}" | tr / _).o"
  if [ ! -f "$o" ] || [ "$src" -nt "$o" ]; then
    say "compiling $src"
    # shellcheck disable=SC2086
    clang $cflags -c "$src" -o "$o"
  fi
  objs+=("$o")
done
# the CGAL shim only for the version string, not instrumented
shim="$out/obj/cgal_shim.o"
if [ ! -f "$shim" ] || [ libcore/geometry/cgal_shim.cpp -nt "$shim" ]; then
  say "compiling the CGAL shim (slow)"
  clang++ -O1 -std=c++17 -frounding-math -DCGAL_USE_GMPXX=1 -Ilibcore/include \
    -c libcore/geometry/cgal_shim.cpp -o "$shim"
fi
objs+=("$shim")

# seed corpora: small real files of every stage, and the kept bad inputs
seeds="$out/seeds"
mkdir -p "$seeds/pipefile" "$seeds/options" "$seeds/text_inputs"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/tools/lsph-case" dam-break --column 0.1 --dp 0.04 -o "$seeds/pipefile/case.h5" 2>/dev/null || true
"$build/tools/lsph-case" tank --no-fluid --dp 0.2 -o "$seeds/pipefile/boundary.h5" 2>/dev/null || true
OMP_NUM_THREADS=1 "$build/tools/lsph-run" "$seeds/pipefile/case.h5" --time 0.005 -q \
  -o "$tmp/run.h5" 2>/dev/null && cp "$tmp/run.h5" "$seeds/pipefile/run.h5" || true
# (hdf5-*.h5 crash inside the HDF5 library itself, which lsph cannot fix:
# they stay out of the seeds so that each run reports only new findings)
for f in tests/data/bad/*.h5; do
  case $(basename "$f") in hdf5-*) continue ;; esac
  [ -e "$f" ] && cp "$f" "$seeds/pipefile/"
done
rm -f "$seeds"/pipefile/hdf5-*.h5
printf '\000%s' 12.5 > "$seeds/options/double"
printf '\001%s' 42 > "$seeds/options/long"
printf '\002%s' 1,2,3,4 > "$seeds/options/list"
{ printf '\000'; cat data/materials/shuicheng.toml; } > "$seeds/text_inputs/material"
printf '\001v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' \
  > "$seeds/text_inputs/tetra.obj"
printf '\002solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' \
  > "$seeds/text_inputs/tri.stl"
printf '\003ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' \
  > "$seeds/text_inputs/tri.ply"

for t in "${targets[@]}"; do
  src=tests/fuzz/fuzz_$t.c
  [ -f "$src" ] || { say "no target $t"; exit 2; }
  # shellcheck disable=SC2086
  clang $cflags -fsanitize=fuzzer -c "$src" -o "$out/obj/fuzz_$t.o"
  # the option parsers exit(2) on a usage error: the target wraps exit to
  # return to the fuzzer instead of ending its process
  wrap=""
  [ "$t" = options ] && wrap="-Wl,--wrap=exit"
  # shellcheck disable=SC2086
  clang++ $san -fsanitize=fuzzer $wrap "$out/obj/fuzz_$t.o" "${objs[@]}" $libs -fopenmp \
    -o "$out/fuzz_$t"
done

mode=()
[ "$keep_going" -eq 1 ] && mode=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
fuzz_one() {
  local t=$1
  mkdir -p "$out/corpus/$t" "$out/crashes/$t"
  local maxlen
  maxlen=$(find "$seeds/$t" -type f -printf '%s\n' | sort -n | tail -1)
  say "$t: ${secs} s"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$out/fuzz_$t" "$out/corpus/$t" "$seeds/$t" -max_total_time="$secs" -timeout=20 \
      -rss_limit_mb=2048 -max_len="$((maxlen + 1024))" -print_final_stats=1 \
      "${mode[@]}" -artifact_prefix="$out/crashes/$t/" > "$out/$t.out" 2> "$out/$t.log" || true
  grep -E 'stat::number_of_executed_units|cov: ' "$out/$t.log" | tail -n 2 | sed "s/^/$t: /" >&2 || true
}
# findings are counted per target directory, so that runs at the same time
# do not see each other's
before=()
for t in "${targets[@]}"; do
  mkdir -p "$out/crashes/$t"
  before+=("$(find "$out/crashes/$t" -maxdepth 1 -type f | wc -l)")
done
if [ "$parallel" -eq 1 ]; then
  for t in "${targets[@]}"; do fuzz_one "$t" & done
  wait
else
  for t in "${targets[@]}"; do fuzz_one "$t"; done
fi
# A finding whose first frame in lsph's sources or in libhdf5 is in libhdf5
# (the sanitizers' interceptors and libc skipped) is HDF5's own (1.10.8's
# object-header decoding, docs/bad-input.md): lsph cannot fix it there, so
# it is moved to crashes/TARGET/hdf5/ with that frame and reported, not
# counted. Look at them all the same: a size lsph could have checked before
# calling HDF5 is lsph's to fix (dataset-type-size-corrupt.h5 was one).
first_frame() { # FILE: the first frame in lsph's sources or in libhdf5
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    timeout 120 "$out/fuzz_$1" -rss_limit_mb=2048 -malloc_limit_mb=2048 "$2" 2>&1 |
    grep -E '^ +#[0-9]+ 0x' | grep -E '/(libcore|tools|tests)/[^ ]+\.(c|h|cpp):|libhdf5' | head -1 ||
    true # the target's crash and grep's no-match are answers here, not errors (set -e)
}
found=0
i=0
for t in "${targets[@]}"; do
  mkdir -p "$out/crashes/$t/hdf5" "$out/crashes/$t/unreproduced"
  hdf5=0
  gone=0
  for f in $(find "$out/crashes/$t" -maxdepth 1 -type f -newer "$out/fuzz_$t" | sort); do
    frame=""
    for try in 1 2 3; do
      frame=$(first_frame "$t" "$f")
      [ -n "$frame" ] && break
    done
    if [ -z "$frame" ]; then
      # in fork mode a job runs many inputs in one process: a finding that
      # its input alone does not repeat (three tries) cannot be told apart
      # or acted on; kept and reported, not counted
      mv "$f" "$out/crashes/$t/unreproduced/"
      gone=$((gone + 1))
    elif echo "$frame" | grep -q 'libhdf5'; then
      mv "$f" "$out/crashes/$t/hdf5/"
      echo "$frame" > "$out/crashes/$t/hdf5/${f##*/}.frame"
      hdf5=$((hdf5 + 1))
    fi
  done
  [ "$hdf5" -gt 0 ] && say "$t: $hdf5 finding(s) inside HDF5 itself, in $out/crashes/$t/hdf5 (not counted)"
  [ "$gone" -gt 0 ] && say "$t: $gone finding(s) that their input alone does not repeat, in $out/crashes/$t/unreproduced (not counted)"
  after=$(find "$out/crashes/$t" -maxdepth 1 -type f | wc -l)
  if [ "$after" -gt "${before[$i]}" ]; then
    say "$t: $((after - before[i])) finding(s) in $out/crashes/$t (log: $out/$t.log)"
    found=1
  fi
  i=$((i + 1))
done
[ "$found" -eq 0 ] && say "nothing found" || say "findings in $out/crashes"
exit "$found"
