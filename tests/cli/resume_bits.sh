#!/bin/bash
# A resumed run repeats the uninterrupted one bit for bit (one thread): small
# dam breaks in 2D and 3D, with either integrator, with and without the rest
# economy (--freeze-speed, a short --rest-time so that particles are held and
# released within the run), stopped at steps that are not multiples of the
# reorder interval (20) and resumed, once and twice. Every dataset under
# /run/final, /run/series and /run/checkpoint, and the /run attributes that
# count (steps, end_time, rest_skipped_share), must be equal to the last bit
# (h5py numpy.array_equal; NaN equals NaN).
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
N=200 # steps in all
run() { "$RUN" -j 1 -q --time 100 "$@"; }

# same FILE_A FILE_B: silent when equal, else names what differs
same() {
  "$PY" - "$1" "$2" <<'EOF'
import sys, h5py, numpy as np
np.seterr(all="ignore")
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
bad = []
for g in ("/run/final", "/run/series", "/run/checkpoint"):
    names = []
    a[g].visit(lambda n: names.append(n) if isinstance(a[g][n], h5py.Dataset) else None)
    other = []
    b[g].visit(lambda n: other.append(n) if isinstance(b[g][n], h5py.Dataset) else None)
    if sorted(names) != sorted(other):
        bad.append("%s: datasets %s vs %s" % (g, sorted(set(names) ^ set(other)), ""))
    for n in names:
        if n not in other:
            continue
        x, y = a[g][n][()], b[g][n][()]
        nan = x.dtype.kind == "f"
        if x.shape != y.shape or not np.array_equal(x, y, equal_nan=nan):
            d = np.abs(x - y).max() if x.shape == y.shape and nan else "shape"
            bad.append("%s/%s (max difference %s, %d values differ)" %
                       (g, n, d, np.sum(x != y) if x.shape == y.shape else -1))
for k in ("steps", "end_time", "rest_skipped_share", "status"):
    x, y = a["/run"].attrs.get(k), b["/run"].attrs.get(k)
    if not np.array_equal(np.asarray(x), np.asarray(y)):
        bad.append("/run@%s %s vs %s" % (k, x, y))
if bad:
    print("; ".join(bad[:6]).replace("'", "") + (" ..." if len(bad) > 6 else ""))
    sys.exit(1)
EOF
}

for dim in 2 3; do
  if [ "$dim" = 2 ]; then
    "$CASE" dam-break --column 0.2 --dp 0.02 -o "$T/db$dim.h5" || fail=1
  else
    "$CASE" dam-break --dim 3 --column 0.1 --dp 0.02 -o "$T/db$dim.h5" || fail=1
  fi
  for integ in pc pec; do
    for rest in off on; do
      opts=()
      [ "$rest" = on ] && opts=(--freeze-speed 0.2 --rest-time 0.01)
      tag="${dim}D $integ, rest economy $rest"
      p="$T/$dim$integ$rest"
      run "$T/db$dim.h5" --integrator "$integ" --max-steps $N "${opts[@]}" -o "$p.full.h5" ||
        fail=1
      run "$T/db$dim.h5" --integrator "$integ" --max-steps 73 "${opts[@]}" -o "$p.73.h5" ||
        fail=1
      run --resume "$p.73.h5" --max-steps $N "${opts[@]}" -o "$p.r.h5" || fail=1
      run --resume "$p.73.h5" --max-steps 161 "${opts[@]}" -o "$p.161.h5" || fail=1
      run --resume "$p.161.h5" --max-steps $N "${opts[@]}" -o "$p.rr.h5" || fail=1
      if [ "$rest" = on ]; then
        check "$tag: some particles held (rest_skipped_share > 0)" \
          "h5dump -a /run/rest_skipped_share '$p.full.h5' | grep -q '(0): 0\.[0-9]*[1-9]'"
      fi
      for r in "r:after step 73" "rr:after steps 73 and 161"; do
        if out=$(same "$p.full.h5" "$p.${r%%:*}.h5"); then
          echo "ok: $tag: resumed ${r#*:} bit-identical"
        else
          echo "FAIL: $tag: resumed ${r#*:}: $out"
          fail=1
        fi
      done
    done
  done
done
# the elasto-plastic model: its stress is a state of the checkpoint, its
# rate a lagged rate of pec
for dim in 2 3; do
  dp=0.025
  [ "$dim" = 3 ] && dp=0.05
  "$CASE" incline --dim "$dim" --dp "$dp" --density 2000 --viscosity 0.1 --cohesion 1000 \
    --friction-angle 30 --angle 35 -o "$T/ep$dim.h5" || fail=1
  for integ in pc pec; do
    tag="${dim}D elastoplastic $integ"
    p="$T/ep$dim$integ"
    run "$T/ep$dim.h5" --rheology elastoplastic --integrator "$integ" --max-steps $N \
      -o "$p.full.h5" || fail=1
    run "$T/ep$dim.h5" --rheology elastoplastic --integrator "$integ" --max-steps 73 \
      -o "$p.73.h5" || fail=1
    run --resume "$p.73.h5" --max-steps $N -o "$p.r.h5" || fail=1
    if out=$(same "$p.full.h5" "$p.r.h5"); then
      echo "ok: $tag: resumed after step 73 bit-identical"
    else
      echo "FAIL: $tag: resumed after step 73: $out"
      fail=1
    fi
  done
done
exit $fail
