#!/usr/bin/env bash
# The ensemble on Slurm for real (tests/cli/ensemble_slurm.sh): installs
# Slurm and munge (scripts/setup.sh with LSPH_SETUP_SLURM=1: slurmctld,
# slurmd, slurm-client, munge), starts a single-node cluster in a scratch
# folder as the current user, runs the 4-member test study as a job array
# and compares its products with make -j2's; the daemons are stopped at the
# end. Not part of the default suite: it starts daemons. About a minute.
#
#   scripts/slurm-test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
LSPH_SETUP_SLURM=1 scripts/setup.sh
build=${LSPH_BUILD:-build}
LSPH_BUILD=$(cd "$build" && pwd) LSPH_SOURCE=$(pwd) OMP_WAIT_POLICY=passive \
  PATH=$PATH:/usr/sbin:/sbin bash tests/cli/ensemble_slurm.sh
