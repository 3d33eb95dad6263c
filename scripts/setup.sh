#!/usr/bin/env bash
# Set-up on a fresh Debian/Ubuntu machine: install the Debian packages lsph
# needs (when missing; as root or through sudo), configure meson in ./build
# and build. Every other script calls this first; it is quick when all is done.
#
#   scripts/setup.sh            (LSPH_BUILD=DIR to build elsewhere;
#                                LSPH_SETUP_SLURM=1 adds Slurm and munge;
#                                LSPH_SETUP_EXTRA="PKG ..." the packages a
#                                script needs beyond these: the fuzzer, the
#                                benchmark's PySPH, the clients' QGIS and
#                                ParaView)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${LSPH_BUILD:-build}
say() { printf 'setup: %s\n' "$*" >&2; }

packages=(
  gcc g++ make pkg-config cmake meson ninja-build    # the build
  libgdal-dev gdal-bin                               # rasters and vectors
  libhdf5-dev hdf5-tools                             # the pipeline file
  libembree-dev libcgal-dev libgmp-dev libmpfr-dev   # ray queries, CGAL
  libnlopt-dev                                       # calibration's search
  python-matplotlib-data unzip                       # the default scene's DEM
  gnuplot-nox                                        # post's plots
  python3-numpy python3-h5py python3-gdal time       # validation, benchmark scripts, tests
)
# a single-node Slurm for tests/cli/ensemble_slurm.sh (scripts/slurm-test.sh):
# only when asked, not for everyone
if [ "${LSPH_SETUP_SLURM:-0}" = 1 ]; then
  packages+=(slurmctld slurmd slurm-client munge)
fi
# shellcheck disable=SC2206 # a list of package names, word by word
[ -z "${LSPH_SETUP_EXTRA:-}" ] || packages+=(${LSPH_SETUP_EXTRA})

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=""
  elif command -v sudo >/dev/null; then sudo="sudo"
  else say "missing packages: ${missing[*]} (run as root or install sudo)"; exit 1
  fi
  say "installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

if [ ! -f "$build/build.ninja" ]; then
  meson setup "$build" . >&2
fi
ninja -C "$build" >&2
