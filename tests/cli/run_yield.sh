#!/usr/bin/env bash
# The elasto-plastic model comes to rest where its material says
# (docs/validation.md, rung 8): a granular column (L0 = 0.1 m, a = 2, c = 0,
# phi = 30 degrees, L0/dp = 16) collapses with lsph-run --rheology
# elastoplastic --until-rest:
#  - --until-rest fires before the 5 s cap;
#  - the deposit's height and run-out are within 15% of Lube et al. 2005
#    (the issue's tolerance at L0/dp = 16; measure.py's references);
#  - run 50% longer than it took to come to rest, the run-out and the height
#    change by less than 2% (the issue's bound).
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
t_long=$(awk -v t="${t_rest:-1}" 'BEGIN { printf "%.6f", 1.5 * t }')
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
  check "$m after 50% longer ($t_long s): $vl, within 2% of $v" \
    "awk -v a='${v:-nan}' -v b='${vl:-0}' 'BEGIN { d = b / a - 1; exit !(d < 0.02 && d > -0.02) }'"
done
exit $fail
