#!/bin/bash
# lsph-run: --help, --version, usage errors, a boundary-only file refused, a
# blow-up stopped with exit 1 and the last good state kept, a resumed run
# identical to an uninterrupted one (1 thread), dry run, pipes, XDMF, the
# pairing warning and guard, the step-count stop.
set -u
RUN="$LSPH_BUILD/tools/lsph-run"
CASE="$LSPH_BUILD/tools/lsph-case"
. "$(dirname "$0")/common.sh"

"$RUN" --help >"$T/help" 2>&1; rc=$?
check "--help exits 0" "[ $rc -eq 0 ]"
check "--help names every stopping option" "grep -q -- '--until-rest' '$T/help' && grep -q -- '--resume' '$T/help' && grep -q -- '--dry-run' '$T/help' && grep -q 'Example' '$T/help'"
"$RUN" --version >"$T/ver" 2>&1; rc=$?
check "--version exits 0" "[ $rc -eq 0 ] && grep -q lsph-run '$T/ver'"
"$RUN" --bogus </dev/null >/dev/null 2>"$T/err"; rc=$?
check "bad option exits 2" "[ $rc -eq 2 ] && grep -q '^run: ' '$T/err'"
"$CASE" tank --dp 0.1 -o "$T/tank.h5" || fail=1
"$RUN" "$T/tank.h5" -o "$T/x.h5" 2>"$T/err"; rc=$?
check "no --time nor --until-rest exits 2" "[ $rc -eq 2 ]"
"$RUN" "$T/tank.h5" --time 1 --cfl -1 -o "$T/x.h5" 2>"$T/err"; rc=$?
check "negative --cfl exits 2" "[ $rc -eq 2 ]"

"$CASE" tank --no-fluid --dp 0.1 -o "$T/bnd.h5" || fail=1
"$RUN" "$T/bnd.h5" --time 0.1 -o "$T/out.h5" 2>"$T/err"; rc=$?
check "boundary-only file refused with exit 1" "[ $rc -eq 1 ] && [ ! -e '$T/out.h5' ]"
check "one clear line naming the input and /fluid" "[ \$(wc -l <'$T/err') -eq 1 ] && grep -q 'bnd.h5' '$T/err' && grep -q '/fluid' '$T/err'"
cat "$T/err"

# dry run: counts, memory, estimate; nothing written
"$RUN" "$T/tank.h5" --time 1 --dry-run >"$T/dry" 2>&1; rc=$?
check "dry run exits 0 and reports" "[ $rc -eq 0 ] && grep -q 'fluid particles' '$T/dry' && grep -q 'memory' '$T/dry' && grep -q 'estimated wall' '$T/dry'"

# a run through pipes, with snapshots and the XDMF sidecar for files
"$CASE" dam-break --column 0.2 --dp 0.02 -o "$T/db.h5" || fail=1
"$CASE" dam-break --column 0.2 --dp 0.02 | OMP_NUM_THREADS=2 "$RUN" --time 0.05 -q >"$T/pipe.h5"; rc=$?
check "run through a pipe" "[ $rc -eq 0 ] && h5ls '$T/pipe.h5/run/final' >/dev/null 2>&1"
OMP_NUM_THREADS=2 "$RUN" "$T/db.h5" --time 0.1 --snapshot-every 0.05 -q -o "$T/db_run.h5"; rc=$?
check "file run with snapshots" "[ $rc -eq 0 ] && h5ls '$T/db_run.h5/run/snapshots' | grep -c Group | grep -q 3"
check "XDMF sidecar" "grep -q 'db_run.h5:/run/snapshots/000000/absolute_position' '$T/db_run.h5.xmf'"
check "series recorded" "h5ls '$T/db_run.h5/run/series' | grep -q front_position"

# restart equals uninterrupted (1 thread: identical bytes of the state)
OMP_NUM_THREADS=1 "$RUN" "$T/db.h5" --time 0.12 -j 1 -q -o "$T/full.h5" || fail=1
OMP_NUM_THREADS=1 "$RUN" "$T/db.h5" --time 0.05 -j 1 -q -o "$T/half.h5" || fail=1
OMP_NUM_THREADS=1 "$RUN" --resume "$T/half.h5" --time 0.12 -j 1 -q -o "$T/resumed.h5"; rc=$?
check "resume exits 0" "[ $rc -eq 0 ]"
for d in position velocity density; do
  h5dump -d /run/final/$d -y -w 0 "$T/full.h5" | grep -v HDF5 >"$T/a_$d"
  h5dump -d /run/final/$d -y -w 0 "$T/resumed.h5" | grep -v HDF5 >"$T/b_$d"
  check "resumed /run/final/$d identical" "cmp -s '$T/a_$d' '$T/b_$d'"
done
h5dump -d /run/series/kinetic_energy -y -w 0 "$T/full.h5" | grep -v HDF5 >"$T/a_ke"
h5dump -d /run/series/kinetic_energy -y -w 0 "$T/resumed.h5" | grep -v HDF5 >"$T/b_ke"
check "resumed series identical" "cmp -s '$T/a_ke' '$T/b_ke'"
# the same with the two-evaluation integrator (the default, pec, keeps the
# rates of the last step's mid-point in the checkpoint)
OMP_NUM_THREADS=1 "$RUN" "$T/db.h5" --time 0.12 -j 1 -q --integrator pc -o "$T/pfull.h5" || fail=1
OMP_NUM_THREADS=1 "$RUN" "$T/db.h5" --time 0.05 -j 1 -q --integrator pc -o "$T/phalf.h5" || fail=1
OMP_NUM_THREADS=1 "$RUN" --resume "$T/phalf.h5" --time 0.12 -j 1 -q -o "$T/presumed.h5"; rc=$?
for d in position velocity density; do
  h5dump -d /run/final/$d -y -w 0 "$T/pfull.h5" | grep -v HDF5 >"$T/pa_$d"
  h5dump -d /run/final/$d -y -w 0 "$T/presumed.h5" | grep -v HDF5 >"$T/pb_$d"
  check "pc: resumed /run/final/$d identical" "[ $rc -eq 0 ] && cmp -s '$T/pa_$d' '$T/pb_$d'"
done
for d in kinetic_energy dt; do
  h5dump -d /run/series/$d -y -w 0 "$T/pfull.h5" | grep -v HDF5 >"$T/pa_$d"
  h5dump -d /run/series/$d -y -w 0 "$T/presumed.h5" | grep -v HDF5 >"$T/pb_$d"
  check "pc: resumed series $d identical" "cmp -s '$T/pa_$d' '$T/pb_$d'"
done
check "the integrator is recorded (pec 1, pc 0), and the two differ" \
  "h5dump -a /run/integrator '$T/full.h5' | grep -q '(0): 1' && h5dump -a /run/integrator '$T/pfull.h5' | grep -q '(0): 0' && ! cmp -s '$T/a_position' '$T/pa_position'"
check "--integrator refuses other names" "! '$RUN' '$T/db.h5' --time 0.01 --integrator rk4 -o '$T/r3.h5' 2>/dev/null && [ ! -e '$T/r3.h5' ]"
check "--integrator refused with --resume" "! '$RUN' --resume '$T/phalf.h5' --time 1 --integrator pec -o '$T/r4.h5' 2>/dev/null"
# an inviscid scene (water, mu = 0) skips the velocity gradient and stress
# sums, which give 0: the same answer as a scene whose viscosity is taken
# through them but rounds away (mu = 1e-300 Pa s)
"$CASE" dam-break --column 0.2 --dp 0.02 --viscosity 1e-300 -o "$T/db_visc.h5" || fail=1
OMP_NUM_THREADS=1 "$RUN" "$T/db_visc.h5" --time 0.12 -j 1 -q -o "$T/visc.h5" || fail=1
check "inviscid economy: the answer of the full sums" "/usr/bin/python3 -c \"
import sys, h5py, numpy
a, b = (h5py.File(p)['/run/final/position'][:] for p in sys.argv[1:])
sys.exit(not numpy.abs(a - b).max() <= 1e-12)\" '$T/full.h5' '$T/visc.h5'"
# a run file from before the later controls (dt_floor, pairing_limit,
# viscous_form, max_steps) and the paired share: resumed with their defaults
cp "$T/half.h5" "$T/old.h5"
/usr/bin/python3 - "$T/old.h5" <<'EOF'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    for a in ("dt_floor", "pairing_limit", "viscous_form", "max_steps"):
        del f["run"].attrs[a]
    del f["run/series/paired_share"]
EOF
OMP_NUM_THREADS=1 "$RUN" --resume "$T/old.h5" --time 0.12 -j 1 -q -o "$T/old_resumed.h5"; rc=$?
h5dump -d /run/final/position -y -w 0 "$T/old_resumed.h5" | grep -v HDF5 >"$T/c_position"
check "an older run file resumes, with the same result" "[ $rc -eq 0 ] && cmp -s '$T/a_position' '$T/c_position'"
# a run file from before the integrator control ran pc, and resumes so
cp "$T/phalf.h5" "$T/old_pc.h5"
/usr/bin/python3 -c "import sys, h5py; del h5py.File(sys.argv[1], 'r+')['run'].attrs['integrator']" "$T/old_pc.h5"
OMP_NUM_THREADS=1 "$RUN" --resume "$T/old_pc.h5" --time 0.12 -j 1 -q -o "$T/old_pc_resumed.h5"; rc=$?
h5dump -d /run/final/position -y -w 0 "$T/old_pc_resumed.h5" | grep -v HDF5 >"$T/d_position"
check "a run file without the integrator resumes with pc" "[ $rc -eq 0 ] && cmp -s '$T/pa_position' '$T/d_position'"
check "physics options refused with --resume" "! '$RUN' --resume '$T/half.h5' --time 1 --cfl 0.1 -o '$T/r2.h5' 2>/dev/null"

# an unstable time step (eq 28 factors of 5; --cfl 5 alone is capped by the
# force limit and stays stable): stopped with the blow-up line and exit 1; the last
# good state is kept as the last snapshot
OMP_NUM_THREADS=2 "$RUN" "$T/db.h5" --time 0.5 --cfl 5 --force-factor 5 -q -o "$T/blow.h5" 2>"$T/err"; rc=$?
cat "$T/err"
check "--cfl 5 --force-factor 5 exits 1" "[ $rc -eq 1 ]"
check "blow-up line names step, time and particle" "grep -q 'blow-up at step [0-9]*, t = .* fluid particle [0-9]' '$T/err' && [ \$(wc -l <'$T/err') -eq 1 ]"
check "no final state written" "! h5ls '$T/blow.h5/run/final' >/dev/null 2>&1"
check "last good snapshot kept" "h5dump -a /run/snapshots/000000/last_good '$T/blow.h5' >/dev/null 2>&1"
check "status records the guard" "h5dump -a /run/status '$T/blow.h5' | grep -q blow-up"

# a viscosity that drives the viscous limit of eq 28 below 1e-6 of the sound-speed
# step (mu_B = 1e9 Pa s, the largest a material may have): stopped at once with
# the collapse named, exit 1, instead of a run of 1e11 steps
"$CASE" dam-break --column 0.1 --dp 0.01 --viscosity 1e9 -o "$T/stiff.h5"
"$RUN" "$T/stiff.h5" --time 0.1 -q -o "$T/stiff_run.h5" 2>"$T/err"; rc=$?
cat "$T/err"
check "collapsed time step exits 1" "[ $rc -eq 1 ]"
check "collapse line names particle, viscosity and step" "grep -q 'blow-up at step 0, t = 0 s: fluid particle [0-9]* has kinematic viscosity .* the time step collapsed' '$T/err' && [ \$(wc -l <'$T/err') -eq 1 ]"
"$RUN" "$T/stiff.h5" --time 0.1 --dt-floor 2 -q -o "$T/x.h5" 2>"$T/err"; rc=$?
check "--dt-floor 2 is a usage error" "[ $rc -eq 2 ] && grep -q 'dt-floor' '$T/err'"
# pairing (the cubic spline at h = 1.5 dp collapses a resting tank's particles
# in pairs from about t = 2 s): warned of and recorded; stopped when asked
"$CASE" tank --dp 0.05 -o "$T/tank05.h5" || fail=1
"$RUN" "$T/tank05.h5" --time 2.5 --h-factor 1.5 -j 1 --checkpoint-every 0 -o "$T/pair.h5" 2>"$T/err"; rc=$?
check "pairing is warned of, once, and the run completes" "[ $rc -eq 0 ] && [ \$(grep -c 'warning: pairing at step [0-9]*, t = .* closer than dp/4' '$T/err') -eq 1 ]"
check "the paired share is in the series" "h5dump -d /run/series/paired_share '$T/pair.h5' | grep -q 'paired_share'"
"$RUN" "$T/tank05.h5" --time 2.5 --h-factor 1.5 --pairing-limit 0.1 -j 1 --checkpoint-every 0 -q -o "$T/pair2.h5" 2>"$T/err"; rc=$?
check "--pairing-limit 0.1 stops the run with exit 1" "[ $rc -eq 1 ] && grep -q 'above the pairing limit of 10%' '$T/err' && [ \$(wc -l <'$T/err') -eq 1 ]"
"$RUN" "$T/tank.h5" --time 1 --viscous-form laplace -q -o "$T/x.h5" 2>"$T/err"; rc=$?
check "--viscous-form laplace is a usage error" "[ $rc -eq 2 ] && grep -q \"viscous-form: 'laplace' is not stress or morris\" '$T/err' && [ ! -e '$T/x.h5' ]"
"$RUN" "$T/tank.h5" --time 0.05 --viscous-form morris -j 1 -q -o "$T/morris.h5"; rc=$?
check "--viscous-form morris runs and is recorded" "[ $rc -eq 0 ] && h5dump -a /run/viscous_form '$T/morris.h5' | grep -q '(0): 1'"
"$RUN" "$T/tank.h5" --time 1 --pairing-limit 1 -q -o "$T/x.h5" 2>"$T/err"; rc=$?
check "--pairing-limit 1 is a usage error" "[ $rc -eq 2 ] && grep -q 'pairing-limit' '$T/err' && [ ! -e '$T/x.h5' ]"

# a step-count stop: alone, and before --time; resumed to a larger count
"$RUN" "$T/tank.h5" --max-steps 0 -q -o "$T/x.h5" 2>"$T/err"; rc=$?
check "--max-steps 0 is a usage error" "[ $rc -eq 2 ] && grep -q 'max-steps' '$T/err' && [ ! -e '$T/x.h5' ]"
"$RUN" "$T/tank.h5" --max-steps 30 -j 1 -o "$T/steps.h5" 2>"$T/err"; rc=$?
check "--max-steps 30 alone stops after 30 steps" "[ $rc -eq 0 ] && grep -q 'max-steps after 30 steps' '$T/err' && [ \$(h5dump -d /run/series/time '$T/steps.h5' | grep -o 'DATASPACE  SIMPLE { ( [0-9]*' | grep -o '[0-9]*$') -eq 31 ]"
"$RUN" "$T/tank.h5" --time 100 --max-steps 12 -j 1 -q -o "$T/steps2.h5"; rc=$?
check "--max-steps before --time" "[ $rc -eq 0 ] && h5dump -a /run/status '$T/steps2.h5' | grep -q '\"max-steps\"'"
"$RUN" --resume "$T/steps2.h5" --max-steps 20 -j 1 -o "$T/steps3.h5" 2>"$T/err"; rc=$?
check "a resumed run counts the steps before" "[ $rc -eq 0 ] && grep -q 'max-steps after 20 steps' '$T/err'"
exit $fail
