#!/usr/bin/env bash
# Installs what a bare Debian 12 lacks (only the missing packages), then configures and builds
# the project into build/ (Release, -O3). Safe to run again: it skips what is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

# python3-scipy: scripts/accuracy (the gravity current's lubrication PDE, neighbour sums).
# paraview, xvfb, xauth: the figures and their tests (scripts/figures, tests/paraview/).
# libopenmpi-dev, openmpi-bin: the communicator and its mpirun tests (docs/mpi.md).
packages=(g++ make cmake libeigen3-dev libvtk9-dev libgtest-dev libbenchmark-dev
          libtomlplusplus-dev libcli11-dev libfmt-dev python3-vtk9 python3-matplotlib python3-scipy
          paraview xvfb xauth libopenmpi-dev openmpi-bin)
# --fuzz: also clang and libFuzzer for bench/fuzz_case_parser.sh (not needed by the tests).
fuzz=0
[ "${1:-}" = "--fuzz" ] && { fuzz=1; packages+=(clang-14 libclang-rt-14-dev); }
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
  # No recommends: libvtk9-dev's dependencies' recommends add ~150 MB and nothing we use, and
  # paraview's would pull python3-paraview, which Conflicts: python3-vtk9 (and so libvtk9-dev).
  $sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi
# ParaView's Python side, unpacked beside VTK rather than installed (see the script).
bash scripts/setup_figures.sh > /dev/null

[ $fuzz -eq 1 ] && exit 0  # the fuzz bench configures its own build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
cmake --build build -j"$(nproc)"
