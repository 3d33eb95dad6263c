#!/usr/bin/env bash
# Build and run the default test suites (unit and cli), then the same suites
# again in a second build with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan), and print one summary line counting both:
# "tests: N passed, N failed". The validation suite and the benchmarks are
# separate (see README). The sanitizer stage runs only when the normal one
# passed; LSPH_SANITIZE=0 leaves it out. Then a short fuzz of every target
# (scripts/fuzz.sh --parallel --keep-going, LSPH_FUZZ_SECONDS each, default
# 60; 0 leaves it out), counted as one test: a finding in lsph fails it, one
# inside HDF5 itself is reported and not counted. docs/bad-input.md says
# more.
#
#   scripts/test.sh [meson test options...]
#   LSPH_BUILD=DIR        the normal build (default build)
#   LSPH_ASAN_BUILD=DIR   the sanitizer build (default build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSPH_BUILD:-build}
asan_build=${LSPH_ASAN_BUILD:-build-asan}
scripts/setup.sh
export OMP_WAIT_POLICY=passive

passed=0
failed=0
# Add the results of one meson test run to the totals.
count() { # build dir
  local log="$1/meson-logs/testlog.json" p f
  [ -f "$log" ] || return 0
  p=$(grep -c '"result": "OK"' "$log" || true)
  f=$(grep -c -E '"result": "(FAIL|TIMEOUT|ERROR|UNEXPECTEDPASS)"' "$log" || true)
  passed=$((passed + p))
  failed=$((failed + f))
}

status=0
rm -f "$build/meson-logs/testlog.json"
meson test -C "$build" --no-rebuild --print-errorlogs --no-suite validation "$@" || status=$?
count "$build"

if [ "$status" -eq 0 ] && [ "${LSPH_SANITIZE:-1}" != 0 ]; then
  echo "test: the same suites under AddressSanitizer and UndefinedBehaviorSanitizer ($asan_build)" >&2
  if [ ! -f "$asan_build/build.ninja" ]; then
    meson setup "$asan_build" . -Db_sanitize=address,undefined -Db_lundef=false \
      -Dbuildtype=debugoptimized >&2
  fi
  ninja -C "$asan_build" >&2
  # leaks are not checked (GDAL, HDF5 and OpenMP keep allocations to exit);
  # a sanitizer report exits 86/87, which no lsph program uses
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:exitcode=86}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:exitcode=87}
  # tests may skip what is too slow under the sanitizers (docs/bad-input.md)
  export LSPH_SANITIZED=1
  rm -f "$asan_build/meson-logs/testlog.json"
  meson test -C "$asan_build" --no-rebuild --print-errorlogs --no-suite validation \
    --timeout-multiplier 3 "$@" || status=$?
  count "$asan_build"
fi

fuzz_secs=${LSPH_FUZZ_SECONDS:-60}
if [ "$status" -eq 0 ] && [ "$fuzz_secs" != 0 ]; then
  echo "test: a short fuzz, ${fuzz_secs} s per target (build-fuzz)" >&2
  if scripts/fuzz.sh --parallel --keep-going "$fuzz_secs"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    status=1
  fi
fi

echo "tests: ${passed} passed, ${failed} failed"
if [ "$status" -eq 0 ] && [ "$failed" -ne 0 ]; then status=1; fi
exit "$status"
