#!/usr/bin/env bash
# The elasto-plastic model's dilatancy (docs/solver.md, "Elasto-plastic"):
# the granular column of run_yield.sh (L0 = 0.1 m, a = 2, c = 0, phi = 30
# degrees, L0/dp = 16) with the dilatancy angle psi = 30 degrees and the
# critical-state limit 0.05, run to rest:
#  - every particle's plastic volumetric strain lies in [0, limit] (the
#    law's bound: the mobilised angle falls to 0 at the limit);
#  - it follows the law's integral over the particle's own plastic shear
#    strain, evp = L (1 - exp(-tan(psi) gp / L)) (dev = tan(psi) (1 - evp/L)
#    dgamma, integrated step by step: within 1e-3, 2% of L; the steps'
#    Euler error is below 1e-4 here);
#  - the dilation is volume: the mass's SPH volume sum(m / rho) grows from
#    t = 0 to rest by the particles' exp(evp), mass-weighted, to within 1%
#    (the elastic strain p/K at rest is below 0.6%: p <= rho g H = 3.9 kPa,
#    K = rho0 c0^2 = 3.9e5 Pa);
#  - with psi = 0 (the default) no particle dilates (evp = 0 exactly) and the
#    plastic shear strain is still recorded;
#  - a run file written before the plastic strains were kept (its
#    checkpoint's plastic_shear_strain and plastic_volume_strain removed)
#    resumes, from zero strains;
#  - a dilatancy angle above the friction angle, and a limit outside
#    [0, 1], are refused with one line naming the value.
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
PY=/usr/bin/python3
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
for psi in 0 30; do
  "$CASE" column --column 0.1 --aspect 2 --density 2000 --viscosity 1 --cohesion 0 \
    --friction-angle 30 --dilatancy-angle $psi --dilatancy-limit 0.05 --dp 0.00625 \
    -o "$T/col$psi.h5" || fail=1
  "$RUN" "$T/col$psi.h5" -q -j 1 --rheology elastoplastic --until-rest --rest-time 0.5 \
    --max-time 5 -o "$T/rest$psi.h5" || fail=1
done
cat > "$T/check.py" <<'PY'
import math, sys
import h5py
import numpy as np
f, psi, L = sys.argv[1], float(sys.argv[2]), 0.05
with h5py.File(f, "r") as h:
    g = h["run/final"]
    gp, ev = g["plastic_shear_strain"][:], g["plastic_volume_strain"][:]
    m, r0, r1 = h["fluid/mass"][:], h["fluid/density"][:], g["density"][:]
if psi == 0:
    assert (ev == 0).all(), "psi = 0: a particle dilated (max %g)" % ev.max()
    assert gp.max() > 1, "psi = 0: no plastic shear strain recorded (max %g)" % gp.max()
    print("psi 0: no dilation; plastic shear strain up to %.3g" % gp.max())
    sys.exit(0)
assert ev.min() >= 0 and ev.max() <= L, "evp outside [0, %g]: %g..%g" % (L, ev.min(), ev.max())
law = L * (1 - np.exp(-math.tan(math.radians(psi)) * gp / L))
err = np.abs(ev - law).max()
assert err <= 1e-3, "evp off its law by %g" % err
ratio = (m / r1).sum() / (m / r0).sum()
want = (m * np.exp(ev)).sum() / m.sum()
assert abs(ratio / want - 1) <= 0.01, "volume ratio %.5f, the dilation's %.5f" % (ratio, want)
print("psi %g: evp %.4g..%.4g, off its law by %.2g; volume x %.4f (dilation x %.4f)"
      % (psi, ev.min(), ev.max(), err, ratio, want))
PY
for psi in 0 30; do
  out=$("$PY" "$T/check.py" "$T/rest$psi.h5" $psi 2>&1)
  rc=$?
  check "psi = $psi: $(echo "$out" | tail -1)" '[ $rc -eq 0 ]'
done
"$RUN" "$T/col30.h5" -q -j 1 --rheology elastoplastic --max-steps 20 -o "$T/old.h5" &&
  "$PY" -c '
import sys, h5py
with h5py.File(sys.argv[1], "r+") as h:
    for k in ("plastic_shear_strain", "plastic_volume_strain"):
        del h["run/checkpoint/" + k]' "$T/old.h5" || fail=1
"$RUN" --resume "$T/old.h5" -q -j 1 --max-steps 40 -o "$T/resumed.h5" 2> "$T/resume.err"
rc=$?
check "a checkpoint without the plastic strains resumes (exit $rc$( [ -s "$T/resume.err" ] && echo ": $(head -1 "$T/resume.err")"))" \
  '[ $rc -eq 0 ] && "$PY" -c "import sys, h5py, numpy as np; g = h5py.File(sys.argv[1])[\"run/final/plastic_shear_strain\"][:]; sys.exit(not (np.isfinite(g).all() and (g >= 0).all()))" "$T/resumed.h5"'
"$CASE" column --column 0.1 --aspect 2 --friction-angle 30 --dilatancy-angle 35 -o "$T/bad.h5" \
  2> "$T/bad1.err"
rc=$?
check "psi > phi refused: $(cat "$T/bad1.err")" \
  '[ $rc -eq 1 ] && [ "$(wc -l < "$T/bad1.err")" = 1 ] && grep -q "dilatancy angle 35 degrees is larger than the friction angle 30" "$T/bad1.err" && [ ! -e "$T/bad.h5" ]'
"$CASE" column --column 0.1 --aspect 2 --friction-angle 30 --dilatancy-limit 2 -o "$T/bad.h5" \
  2> "$T/bad2.err"
rc=$?
check "a limit outside [0, 1] refused: $(cat "$T/bad2.err")" \
  '[ $rc -eq 1 ] && [ "$(wc -l < "$T/bad2.err")" = 1 ] && grep -q "dilatancy limit 2 is not in \[0, 1\]" "$T/bad2.err"'
exit $fail
