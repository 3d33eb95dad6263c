#!/bin/bash
# The rest economy, lsph-run --freeze-speed V (docs/economies.md, "Rest"), on
# a granular column of lsph-case (a = 1, L0/dp = 8, 2D) that collapses and
# comes to rest in about 0.9 s, run to 3 s:
#  - while the column collapses nothing is held: to 0.5 s (the rest time) the
#    run is the full model's bit for bit;
#  - at 3 s most of the particle-evaluations are skipped, and no particle is
#    farther from where the full model puts it than V times the time held
#    (the bound of the economy: it leaves out the creep below V);
#  - bad values are refused.
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
PY=/usr/bin/python3

"$RUN" --help >"$T/help" 2>&1
check "--help names --freeze-speed" "grep -q -- '--freeze-speed V' '$T/help'"

"$CASE" column --dim 2 --dp 0.0125 --column 0.1 --aspect 1 --density 2000 --viscosity 1 \
  --cohesion 0 --friction-angle 30 -o "$T/col.h5" 2>/dev/null || fail=1
run() { # out time [options]
  local out=$1 t=$2; shift 2
  "$RUN" "$T/col.h5" --time "$t" --rest-time 0.5 -j 1 "$@" -o "$T/$out.h5" 2>"$T/$out.err"
}
final() { "$PY" -c "import h5py, numpy; numpy.savetxt('$T/$1.txt', h5py.File('$T/$1.h5')['/run/final/position'][:], '%.17g')"; }

run full05 0.5 && run held05 0.5 --freeze-speed 0.02
final full05; final held05
check "collapsing: nothing held, the full model bit for bit" \
  "cmp -s '$T/full05.txt' '$T/held05.txt' && grep -q 'rest economy: 0.0% .* 0 particles held' '$T/held05.err'"

run full 3 && run held 3 --freeze-speed 0.02
share=$(sed -n 's/.*rest economy: \([0-9.]*\)% of the particle-evaluations skipped.*/\1/p' "$T/held.err")
echo "skipped: ${share:-?}%"
check "at rest: more than 30% of the evaluations skipped" "awk -v s='${share:-0}' 'BEGIN { exit !(s > 30) }'"
check "the share is recorded in /run" \
  "h5dump -a /run/rest_skipped_share '$T/held.h5' >/dev/null 2>&1 && ! h5dump -a /run/rest_skipped_share '$T/full.h5' >/dev/null 2>&1"
"$PY" - "$T/full.h5" "$T/held.h5" > "$T/cmp" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r")["/run/final/position"][:] for p in sys.argv[1:])
d = np.sqrt(((a - b) ** 2).sum(1))
# the bound: V (0.02 m/s) x the longest a particle can be held (3 s - 0.5 s)
print("%.4g %d" % (d.max(), d.max() <= 0.02 * 2.5 and d.max() > 0))
PY
read -r dmax within < "$T/cmp"
echo "largest distance from the full model: ${dmax:-?} m (bound 0.05 m)"
check "every particle within V x time held of the full model" "[ '${within:-0}' = 1 ]"

for v in -1 x nan; do
  "$RUN" "$T/col.h5" --time 0.1 --freeze-speed "$v" -o "$T/bad.h5" 2>"$T/err"; rc=$?
  check "--freeze-speed $v refused" "[ $rc -eq 2 ] && [ ! -e '$T/bad.h5' ] && grep -q -- '--freeze-speed' '$T/err'"
done
exit $fail
