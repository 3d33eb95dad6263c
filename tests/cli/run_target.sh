#!/bin/bash
# lsph-run --dry-run --target-error E (docs/solver.md, "Dry run"): on granular
# columns of lsph-case, a target the file meets (exit 0, a coarser spacing
# suggested), one it does not (exit 3, a finer spacing), one below what the
# validation ladder reached (exit 4, none), a file coarser than the ladder
# ran (no error given, exit 3), and bad values of E (exit 2, nothing on
# stdout). The numbers checked are those of the ladder's table
# (libcore/run/accuracy.c): the bound at 40 particles across is a = 1.5's
# column interpolated at 40 (3.07%), at 8 a = 0.5's 10.03% at 16;
# 5% is met from 17.2 particles across.
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1

"$RUN" --help >"$T/help" 2>&1
check "--help names --target-error and exits 3 and 4" "grep -q -- '--target-error E' '$T/help' && grep -q '3 the file.s spacing' '$T/help' && grep -q '4 E is below' '$T/help'"

# the field after 'dp = ' on the 'coarsest meeting' line
suggested_dp() { sed -n 's/^coarsest meeting: .*dp = \([0-9.e+-]*\) m.*/\1/p' "$1"; }

# column a = 1, 0.5 m high at dp = 0.0125: 40 particles across its height
"$CASE" column --column 0.5 --aspect 1 --dp 0.0125 -o "$T/col40.h5" || fail=1
"$RUN" "$T/col40.h5" --until-rest --dry-run --target-error 0.05 -j 1 >"$T/met" 2>"$T/err"; rc=$?
cat "$T/met"
check "met: exit 0" "[ $rc -eq 0 ] && [ ! -s '$T/err' ]"
check "met: 40 particles across, the cost lines kept" "grep -q '^release thickness:  40 particles across: 0.5 m' '$T/met' && grep -q '^estimated wall:' '$T/met'"
check "met: expected 3.07% (a=1.5 at 40), target met" "grep -q '^expected error:     3.07%' '$T/met' && grep -q 'column a=1.5 at 40 particles' '$T/met' && grep -q '^target error:       5%: met' '$T/met'"
dp=$(suggested_dp "$T/met")
check "met: 17.2 particles across suggested, a coarser dp (0.5/17.2 = $dp > 0.0125)" "grep -q '^coarsest meeting:   17.2 particles across' '$T/met' && awk -v d='$dp' 'BEGIN { exit !(d > 0.0125 && d < 0.0292 && d > 0.0289) }' && grep -q 'coarser than this file' '$T/met'"
check "met: the caveat is printed" "grep -q '^caveat: .*2D, on a flat floor' '$T/met'"

# the same column at dp = 0.0625: 8 across; 5% is not met, a finer dp is
"$CASE" column --column 0.5 --aspect 1 --dp 0.0625 -o "$T/col8.h5" || fail=1
"$RUN" "$T/col8.h5" --until-rest --dry-run --target-error 0.05 -j 1 >"$T/miss" 2>"$T/err"; rc=$?
cat "$T/miss"
check "not met: exit 3" "[ $rc -eq 3 ] && [ ! -s '$T/err' ]"
check "not met: 8 across, 10% expected (a=0.5 at 16)" "grep -q '^release thickness:  8 particles' '$T/miss' && grep -q '^expected error:     10.03%' '$T/miss' && grep -q 'column a=0.5 at 16 particles' '$T/miss' && grep -q '^target error:       5%: not met$' '$T/miss'"
dp=$(suggested_dp "$T/miss")
check "not met: a finer dp, the same 0.5/17.2 ($dp < 0.0625)" "awk -v d='$dp' 'BEGIN { exit !(d < 0.0625 && d < 0.0292 && d > 0.0289) }' && grep -q 'finer than this file' '$T/miss'"
# its cost: this file's estimate x (0.0625/dp)^3 (2D, the first step's CFL limit)
est=$(sed -n 's/^estimated wall: *\([0-9.e+]*\) s.*/\1/p' "$T/miss")
new=$(sed -n 's/^ *[0-9.e+]* fluid particles, \([0-9.e+]*\) s estimated wall.*/\1/p' "$T/miss")
check "not met: cost scaled by (dp/dp_new)^3 ($est s -> $new s)" "grep -q 'steps ^1 by$' '$T/miss' && grep -q 'first step.s CFL limit' '$T/miss' && awk -v a='$est' -v b='$new' -v d='$dp' 'BEGIN { r = a * (0.0625 / d)^3; exit !(b > 0.9 * r - 1 && b < 1.1 * r + 1 && b > a) }'"

# below what the ladder reached (its finest: 2.8%, a=1.5 at 48)
"$RUN" "$T/col40.h5" --until-rest --dry-run --target-error 0.02 -j 1 >"$T/never" 2>"$T/err"; rc=$?
cat "$T/never"
check "unreachable: exit 4, none promised" "[ $rc -eq 4 ] && grep -q 'below what the ladder reached' '$T/never' && grep -q '^coarsest meeting:   none: .*2.80%' '$T/never'"

# coarser than the ladder ran: 2 across at dp = 0.25
"$CASE" column --column 0.5 --aspect 1 --dp 0.25 -o "$T/col2.h5" || fail=1
"$RUN" "$T/col2.h5" --until-rest --dry-run --target-error 0.2 -j 1 >"$T/coarse" 2>&1; rc=$?
check "coarser than the ladder: no error given, exit 3, the ladder's coarsest suggested" "[ $rc -eq 3 ] && grep -q '^expected error:     unknown: 2 particles across is coarser' '$T/coarse' && grep -q '^coarsest meeting:   4 particles across' '$T/coarse' && grep -q 'ran nothing coarser' '$T/coarse'"

# other physics than the ladder's: said so
"$RUN" "$T/col40.h5" --until-rest --dry-run --target-error 0.05 --free-slip -j 1 >"$T/fs" 2>&1; rc=$?
check "free slip: a note that the ladder's options differ" "[ $rc -eq 0 ] && grep -q '^note: .*cubic kernel, friction walls' '$T/fs'"

# bad values of E: one line naming the option (and the usual hint), exit 2
for E in 0 -0.1 nan inf abc ''; do
  "$RUN" "$T/col40.h5" --until-rest --dry-run --target-error "$E" >"$T/out" 2>"$T/err"; rc=$?
  check "--target-error '$E' exits 2 with the option named" "[ $rc -eq 2 ] && [ ! -s '$T/out' ] && head -1 '$T/err' | grep -q '^run: --target-error: ' && [ \$(wc -l <'$T/err') -eq 2 ]"
done
"$RUN" "$T/col40.h5" --until-rest --target-error 0.05 -o "$T/x.h5" 2>"$T/err"; rc=$?
check "--target-error without --dry-run exits 2, nothing written" "[ $rc -eq 2 ] && grep -q 'only with --dry-run' '$T/err' && [ ! -e '$T/x.h5' ]"
exit $fail
