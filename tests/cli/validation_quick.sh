#!/bin/bash
# The fast subset of the validation ladder (docs/validation.md) in the default
# suite: scripts/validate.sh --quick for the hydrostatic tank, Poiseuille
# flow, the dam break and the incline (cases 1, 5, 2 and 3 of this repo's
# numbering: the issue's 1, 2, 3 and 5), and the tolerances of measure.py
# asserted, for the default options (cubic kernel, friction walls, mu0 =
# 1e3 mu_B) unless said, on these metrics:
#  - 2D tank (H/dp = 4): pressure L2 error <= 5%, spurious speed <= 1% of
#    sqrt(gH), surface spread <= 0.5 dp;
#  - 2D dam break (a/dp = 12) and 3D dam break (a/dp = 8): front within 10%
#    of the band of Martin & Moyce 1952 and Koshizuka & Oka 1996, RMS
#    deviation from each within 10%;
#  - incline, free slip (dp = 0.025 m): acceleration g sin(theta) within 5%;
#  - Poiseuille flow (L/dp = 10) with --viscous-form morris: profile within
#    5% of Morris et al. 1997's series, end effect below 1% (the default
#    stress form meets the 5% only at L/dp = 40, see below);
#  - the 2D dam break's resolution trend (a/dp = 12 -> 24, the two cheapest
#    spacings that show it) with the artificial viscosity held at one
#    viscosity (cubic/fixed-av): no metric's error grows by more than the
#    experiments' scatter (see trend below).
# With --drift, only the same trend check at the default options, which
# today's solver fails (tests/meson.build marks it an expected failure:
# docs/validation.md, "Why the 2D error grows with resolution").
# Left out, with the reason (docs/validation.md has the numbers): the 3D tank
# meets its 5% only at the finest spacing (2.5 minutes); the incline on the
# friction plate misses the Coulomb acceleration at every spacing (the Cross
# regularisation and the artificial viscosity, a property of the model);
# Poiseuille flow with the default stress form meets its 5% only at L/dp = 40
# (3 minutes; the viscous term's two-row mode makes it first order), the
# Bingham cases and the film at no affordable spacing; the Lobovsky impact's
# front arrives late on friction walls (the artificial viscosity's wall drag).
# Skipped under the sanitizers (the solver's own tests run there).
set -u
[ "${LSPH_SANITIZED:-0}" = 1 ] && { echo "skipped under the sanitizers"; exit 77; }
SRC=${LSPH_SOURCE:?}
. "$(dirname "$0")/common.sh"
drift=0
[ "${1:-}" = --drift ] && drift=1

if ((drift)); then
  "$SRC/scripts/validate.sh" --quick --case dam-break --dim 2 --out "$T/v" --threads 2 >"$T/log" 2>&1
else
  "$SRC/scripts/validate.sh" --quick --case tank --case dam-break --case incline \
    --case poiseuille --out "$T/v" --threads 2 >"$T/log" 2>&1
fi
csv=$T/v/results.csv
check "validate.sh --quick wrote its results and summary" "[ -s '$csv' ] && [ -s '$T/v/summary.md' ]"
[ -s "$csv" ] || tail -20 "$T/log"

# verdict CASE DIM OPTIONS METRIC: the pass column of that row ('' if none),
# the first in the file (the coarsest spacing) or, with DP set, that spacing's
verdict() {
  /usr/bin/python3 - "$csv" "${DP:-}" "$@" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    if [r["case"], r["dim"], r["options"], r["metric"]] == sys.argv[3:7] and (
            not sys.argv[2] or float(r["dp"]) == float(sys.argv[2])):
        print(f'{r["pass"]} ({r["error"]} against {r["tolerance"]})')
        break
PY
}

# The 2D dam break's trend: trend OPTIONS DP1 DP2 METRIC... checks that
# each METRIC's error at the finer spacing DP2 exceeds the error at DP1 by
# no more than the experiments' scatter, half the width of the band between
# Martin & Moyce 1952 and Koshizuka & Oka 1996 averaged over the reference
# times (measure.py dam_break_scatter(), 2.6%: how far either experiment
# lies from the middle of the two). The reason: a refinement that moves the
# error by less than that cannot be told from the references' own
# disagreement; one that moves it by more is a drift that the comparison at
# one spacing hides (the error at a/dp = 12 would then say nothing of the
# error at 24). The bound comes from the two experiments alone. An error
# that falls with refinement passes whatever its size.
# Prints "pass|fail (e1 -> e2, +growth against bound)"; nothing if a row is
# missing.
trend() {
  LSPH_SOURCE=$SRC /usr/bin/python3 - "$csv" "$SRC/scripts/validation" "$@" <<'PY'
import csv, sys
sys.path.insert(0, sys.argv[2])
import measure
opts, dp1, dp2, metric = sys.argv[3:7]
e = {}
for r in csv.DictReader(open(sys.argv[1])):
    if (r["case"], r["dim"], r["options"], r["metric"]) == ("dam-break", "2", opts, metric):
        e.setdefault(float(r["dp"]), float(r["error"]))
if float(dp1) in e and float(dp2) in e:
    e1, e2, bound = e[float(dp1)], e[float(dp2)], measure.dam_break_scatter()
    print(f"{'pass' if e2 - e1 <= bound else 'fail'} ({e1:.4f} -> {e2:.4f}, "
          f"{100 * (e2 - e1):+.2f} points against {100 * bound:.2f})")
PY
}
expect_trend() { # OPTIONS METRIC...: the trend from a/dp = 12 to 24 (dp 0.02 -> 0.01)
  local o=$1 m v
  shift
  for m in "$@"; do
    v=$(trend "$o" 0.02 0.01 "$m")
    check "dam-break 2D $o $m, a/dp 12 -> 24: ${v:-no rows}" "[[ '$v' == pass* ]]"
    # a missing row is an error, not the expected failure of --drift
    [ -n "$v" ] || { tail -20 "$T/log"; exit 99; }
  done
}

if ((drift)); then
  # The default options: the error grows by +2.9 points (band), +2.9 (RMS
  # against Martin & Moyce), +2.0 (Koshizuka & Oka) from a/dp = 12 to 24
  # and keeps growing at 48 and 96: the artificial viscosity alpha h c0 / 8
  # shrinks with h and the front tends to the ideal fluid's instant
  # release, which both experiments lag (docs/validation.md). An expected
  # failure until the solver models what the experiments lag by.
  expect_trend cubic front_outside_band front_rms_mm front_rms_ko
  exit $fail
fi
expect_pass() { # CASE DIM OPTIONS METRIC...
  local c=$1 d=$2 o=$3 m v
  shift 3
  for m in "$@"; do
    v=$(verdict "$c" "$d" "$o" "$m")
    check "$c ${d}D $o $m: ${v:-no row}" "[[ '$v' == pass* ]]"
  done
}
expect_pass tank 2 cubic pressure_l2 spurious_speed surface_spread_dp
DP=0.02 expect_pass dam-break 2 cubic front_outside_band front_rms_mm front_rms_ko
# The solver's own trend: with the artificial viscosity's alpha scaled as
# 1/dp (its viscosity the same at both spacings) what is left is the
# discretisation, which must converge, not drift.
expect_trend cubic/fixed-av front_outside_band front_rms_mm front_rms_ko
expect_pass dam-break 3 cubic front_outside_band front_rms_mm front_rms_ko
expect_pass incline 2 cubic/free-slip com_acceleration
expect_pass poiseuille 2 cubic/morris profile_l2 end_effect
exit $fail
