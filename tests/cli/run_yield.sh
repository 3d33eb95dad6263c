#!/usr/bin/env bash
# The elasto-plastic model comes to rest where its material says
# (docs/validation.md, rung 8): a granular column (L0 = 0.1 m, a = 2, c = 0,
# phi = 30 degrees, L0/dp = 16) collapses with lsph-run --rheology
# elastoplastic --until-rest:
#  - --until-rest fires before the 5 s cap;
#  - the deposit's height and run-out are within 15% of Lube et al. 2005
#    (the issue's tolerance at L0/dp = 16; measure.py's references);
#  - run 5 s longer than it took to come to rest (more than 50% longer, as
#    rest comes before the 5 s cap), the run-out changes by less than 2%
#    (the issue's bound for a run 50% longer) and the height by less than
#    1% (the issue's bound for a deposit 5 s after rest);
#  - the stress in the snapshots and the final state (docs/file-format.md):
#    a Coulomb block (c = 5 kPa, phi = 40, on a 20-degree base) in 2D, whose
#    plane is x-z, so the components xy and yz of the Tensor6 order (xx, xy,
#    xz, yy, yz, zz) are exactly 0 and xz is not; sqrt(J2) never above the
#    strength c + p tan(phi) (yield_ratio <= 1 + 1e-9); the XDMF sidecar
#    names both at every time step; a Cross run has neither;
#  - the cohesive cut (2D, phi = 0, a column 0.1 m wide and H = 0.2 m high
#    against a wall, one face free, dp = 0.0125, a base that holds:
#    --basal-friction-angle 45): it stands for 1 s (no particle moves 2 dp)
#    at c = 1.05 rho g H / 2.67, 5% above Terzaghi's (1943) critical height
#    with tension cracks, which a material without mean tension must reach,
#    and fails (half its particles move more than 2 dp) at c = 0.9 rho g H /
#    3.85, 10% below the slip-circle height of a material with tensile
#    strength, which none can exceed (docs/validation.md, rung 8).
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
PY=/usr/bin/python3
MEASURE="$LSPH_SOURCE/scripts/validation/measure.py"
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1
"$CASE" column --column 0.1 --aspect 2 --density 2000 --viscosity 1 --cohesion 0 \
  --friction-angle 30 --dp 0.00625 -o "$T/col.h5" || fail=1
"$RUN" "$T/col.h5" -q -j 1 --rheology elastoplastic --until-rest --rest-time 0.5 --max-time 5 \
  -o "$T/rest.h5" || fail=1
status=$(h5dump -a /run/status "$T/rest.h5" 2>/dev/null | sed -n 's/.*(0): "\(.*\)".*/\1/p')
t_rest=$(h5dump -a /run/end_time "$T/rest.h5" 2>/dev/null | sed -n 's/.*(0): \([0-9.eE+-]*\).*/\1/p')
check "comes to rest before the cap (status '$status' at t = $t_rest s)" \
  "[ '$status' = rest ] && awk -v t='${t_rest:-9}' 'BEGIN { exit !(t < 5) }'"
t_long=$(awk -v t="${t_rest:-1}" 'BEGIN { printf "%.6f", t + 5 }')
"$RUN" "$T/col.h5" -q -j 1 --rheology elastoplastic --time "$t_long" -o "$T/long.h5" || fail=1
# metric value reference (measure.py's CSV: case,dim,dp,n,options,metric,value,reference,...)
measure() {
  "$PY" "$MEASURE" column "$1" --dim 2 --dp 0.00625 --options ep --wall 0 --column 0.1 \
    --aspect 2 | awk -F, -v m="$2" '$6 == m { print $7, $8 }'
}
for m in runout height; do
  read -r v ref < <(measure "$T/rest.h5" $m)
  read -r vl refl < <(measure "$T/long.h5" $m)
  check "$m $v within 15% of Lube et al. 2005's $ref" \
    "awk -v v='${v:-nan}' -v r='${ref:-1}' 'BEGIN { d = v / r - 1; exit !(d < 0.15 && d > -0.15) }'"
  bound=0.02
  [ $m = height ] && bound=0.01
  check "$m 5 s after rest ($t_long s): $vl, within $bound of $v" \
    "awk -v a='${v:-nan}' -v b='${vl:-0}' -v e=$bound 'BEGIN { d = b / a - 1; exit !(d < e && d > -e) }'"
done

"$CASE" incline --angle 30 --length 0.5 --height 0.2 --density 2000 --viscosity 0.1 \
  --cohesion 5000 --friction-angle 40 -o "$T/cb.h5" || fail=1
"$RUN" "$T/cb.h5" -q -j 1 --time 0.3 --snapshot-every 0.1 --rheology elastoplastic \
  --basal-friction-angle 20 -o "$T/cb-ep.h5" || fail=1
"$RUN" "$T/cb.h5" -q -j 1 --time 0.1 --snapshot-every 0.1 -o "$T/cb-cross.h5" || fail=1
out=$("$PY" - "$T/cb-ep.h5" "$T/cb-cross.h5" <<'PY'
import sys, h5py, numpy as np
ep, cross = (h5py.File(p, "r") for p in sys.argv[1:3])
bad = []
groups = ["/run/snapshots/" + k for k in ep["/run/snapshots"]] + ["/run/final"]
n = ep["/fluid/mass"].shape[0]
for g in groups:
    if "deviatoric_stress" not in ep[g] or "yield_ratio" not in ep[g]:
        bad.append(g + ": no stress"); continue
    s, y = ep[g]["deviatoric_stress"][()], ep[g]["yield_ratio"][()]
    if s.shape != (n, 6) or y.shape != (n,):
        bad.append("%s: shapes %s %s" % (g, s.shape, y.shape)); continue
    if np.any(s[:, 1] != 0) or np.any(s[:, 4] != 0):
        bad.append(g + ": xy or yz not 0 in the x-z plane")
    if g != groups[0] and not np.any(s[:, 2] != 0):
        bad.append(g + ": no xz shear on the incline")
    if not (np.all(y >= 0) and y.max() <= 1 + 1e-9):
        bad.append("%s: yield_ratio %g..%g" % (g, y.min(), y.max()))
for g in ["/run/final"] + ["/run/snapshots/" + k for k in cross["/run/snapshots"]]:
    if "deviatoric_stress" in cross[g] or "yield_ratio" in cross[g]:
        bad.append("cross " + g + ": has a stress")
print("; ".join(bad) if bad else "ok %d states, yield_ratio max %.12g" % (len(groups), ep["/run/final"]["yield_ratio"][()].max()))
PY
)
check "stress in every elasto-plastic state, Tensor6 order, within the strength: $out" "[[ '$out' == ok* ]]"
nsnap=$("$PY" -c "import h5py,sys; print(len(h5py.File(sys.argv[1])['/run/snapshots']))" "$T/cb-ep.h5")
nsteps=$(grep -c '<Time ' "$T/cb-ep.h5.xmf")
check "the XDMF sidecar names the stress of all $nsteps time steps (the $nsnap snapshots, and /run/final when later)" \
  "[ '$nsteps' -ge '$nsnap' ] && [ \$(grep -c 'AttributeType=\"Tensor6\"' '$T/cb-ep.h5.xmf') = '$nsteps' ] && [ \$(grep -c 'yield_ratio</DataItem>' '$T/cb-ep.h5.xmf') = '$nsteps' ]"
check "a Cross run's sidecar has none" "! grep -q 'Tensor6\|yield_ratio' '$T/cb-cross.h5.xmf'"

# cut C: the share of particles that moved more than 2 dp in 1 s
cut() {
  "$CASE" column --column 0.1 --aspect 2 --density 2000 --viscosity 1 --cohesion "$1" \
    --friction-angle 0 --dp 0.0125 -o "$T/cut.h5" 2>/dev/null &&
    "$RUN" "$T/cut.h5" -q -j 1 --rheology elastoplastic --basal-friction-angle 45 --time 1 \
      -o "$T/cut-run.h5" && "$PY" - "$T/cut-run.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
d = np.linalg.norm(f["/run/final/position"][()] - f["/fluid/position"][()], axis=1)
print("%.4f" % np.mean(d > 2 * 0.0125))
PY
}
gh=$(awk 'BEGIN { printf "%.6f", 2000 * 9.81 * 0.2 }')
c_hi=$(awk -v g="$gh" 'BEGIN { printf "%.1f", 1.05 * g / 2.67 }')
c_lo=$(awk -v g="$gh" 'BEGIN { printf "%.1f", 0.9 * g / 3.85 }')
moved=$(cut "$c_hi")
check "a cut 5% stronger than Terzaghi's cracked critical height stands (c = $c_hi Pa: share moved ${moved:-?})" \
  "[ '${moved:-1}' = 0.0000 ]"
moved=$(cut "$c_lo")
check "a cut 10% weaker than the slip-circle height fails (c = $c_lo Pa: share moved ${moved:-?})" \
  "awk -v m='${moved:-0}' 'BEGIN { exit !(m > 0.5) }'"
exit $fail
