#!/bin/bash
# Slurm for real (docs/ensembles.md, "Slurm"): a single-node cluster on
# this machine (munged, slurmctld and slurmd on localhost, as the current
# user, with a generated slurm.conf and munge key in a scratch folder,
# stopped at the end), the 4-member study of tests/cli/ensemble_scene.sh
# submitted as its job array (sbatch --wait DIR/slurm.sh), and its
# products compared with those of the same study run with make -j2: the
# probability rasters byte for byte, the CSVs equal.
#
# Not in the default suite (it starts daemons): scripts/slurm-test.sh
# installs Slurm and munge (scripts/setup.sh with LSPH_SETUP_SLURM=1) and
# runs it. Exit 77 (skipped) when they are not installed.
set -u
B=${LSPH_BUILD:?}/tools
S=${LSPH_SOURCE:?}
. "$S/tests/cli/common.sh"
export OMP_NUM_THREADS=1
PY=/usr/bin/python3
for p in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$p" > /dev/null || PATH=$PATH:/usr/sbin:/sbin
  command -v "$p" > /dev/null || { echo "skip: $p not installed (scripts/slurm-test.sh installs it)"; exit 77; }
done
cd "$T" || exit 1
chmod 755 "$T"

# ---- the cluster -----------------------------------------------------------
C=$T/cluster
mkdir -p "$C/munge" "$C/state" "$C/spool" && chmod 700 "$C/munge"
dd if=/dev/urandom of="$C/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$C/munge/munge.key"
free_port() { $PY -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
user=$(id -un) host=$(hostname -s)
cat > "$C/slurm.conf" <<CONF
ClusterName=lsphtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$C/munge/munge.sock
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/slurmctld.log
SlurmdLogFile=$C/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$C/slurm.conf
stop() { # the daemons this test started, by their pid files; wait until they are gone
  local f pids=() pid
  for f in slurmd slurmctld munged; do
    [ -s "$C/$f.pid" ] && pids+=("$(cat "$C/$f.pid")")
  done
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null; done
  for _ in $(seq 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.2
  done
  rm -rf "$T"
}
trap stop EXIT
munged --force --key-file="$C/munge/munge.key" --socket="$C/munge/munge.sock" \
  --pid-file="$C/munged.pid" --log-file="$C/munged.log" --seed-file="$C/munge/seed" ||
  { echo "FAIL: munged: $(tail -3 "$C/munged.log")"; exit 1; }
slurmctld -f "$C/slurm.conf" || { echo "FAIL: slurmctld: $(tail -3 "$C/slurmctld.log")"; exit 1; }
slurmd -f "$C/slurm.conf" || { echo "FAIL: slurmd: $(tail -3 "$C/slurmd.log")"; exit 1; }
up=0
for _ in $(seq 60); do
  sinfo -h -N -o %T 2> /dev/null | grep -q idle && { up=1; break; }
  sleep 1
done
check "a single-node Slurm is up ($(sinfo -h -N -o '%N %T %c' 2>&1 | head -1))" '[ $up -eq 1 ]'
[ $up -eq 1 ] || { tail -5 "$C/slurmctld.log" "$C/slurmd.log"; exit 1; }

# ---- the study, on Slurm and with make -j2 ---------------------------------
. "$S/tests/cli/ensemble_scene.sh" || { echo "FAIL: the scene"; exit 1; }
printf '\n[slurm]\ntime = "00:10:00"\nmem = "200M"\ncpus_per_task = 1\n' >> study.toml
E=$B/lsph-ensemble
"$E" sample study.toml -o on-slurm -q && "$E" sample study.toml -o on-make -q
check "slurm.sh asks for the study's resources" \
  'grep -q "^#SBATCH --mem=200M$" on-slurm/slurm.sh && grep -q "^#SBATCH --time=00:10:00$" on-slurm/slurm.sh'
timeout 300 sbatch --wait on-slurm/slurm.sh > sbatch.out 2>&1
rc=$?
check "sbatch --wait on-slurm/slurm.sh: the array ran ($(head -1 sbatch.out))" \
  '[ $rc -eq 0 ] && [ "$(ls on-slurm/slurm/*.out | wc -l)" -eq 4 ] && ls on-slurm/members/00[0-3]/done > /dev/null'
make -C on-make -j2 > make.out 2>&1
rc=$?
check "make -j2 ran the same study" '[ $rc -eq 0 ] && ls on-make/members/00[0-3]/done > /dev/null'
"$E" products on-slurm -q && "$E" products on-make -q
same=1 n=0
for f in on-make/products/probability_*.tif; do
  n=$((n + 1))
  cmp "$f" "on-slurm/products/${f##*/}" || same=0
done
check "the $n probability rasters of Slurm and make -j2 are equal byte for byte" '[ $same -eq 1 ] && [ $n -eq 5 ]'
same_csv=1; for t in distributions sensitivity members; do cmp -s on-make/products/$t.csv on-slurm/products/$t.csv || same_csv=0; done
check "their distributions, sensitivity and members tables are equal" '[ $same_csv -eq 1 ]'
exit $fail
