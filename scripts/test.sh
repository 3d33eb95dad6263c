#!/usr/bin/env bash
# Build and run the default test suites (unit and cli), then print one
# summary line "tests: N passed, N failed". The validation suite and the
# benchmarks are separate (see README).
#
#   scripts/test.sh [meson test options...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSPH_BUILD:-build}
scripts/setup.sh
export OMP_WAIT_POLICY=passive
status=0
meson test -C "$build" --no-rebuild --print-errorlogs --no-suite validation "$@" || status=$?
log="$build/meson-logs/testlog.json"
if [ -f "$log" ]; then
  passed=$(grep -c '"result": "OK"' "$log" || true)
  failed=$(grep -c -E '"result": "(FAIL|TIMEOUT|ERROR|UNEXPECTEDPASS)"' "$log" || true)
  echo "tests: ${passed} passed, ${failed} failed"
fi
exit "$status"
