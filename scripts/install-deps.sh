#!/usr/bin/env bash
# Installs the Debian 12 packages seastrip needs to build, test, benchmark and plot.
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
packages=(
  g++ cmake make pkg-config          # toolchain (CMake >= 3.25)
  libeigen3-dev                      # dense linear algebra
  libfmt-dev libcli11-dev            # formatting, command line
  libtomlplusplus-dev                # TOML case files
  libnetcdf-dev netcdf-bin           # netCDF output (ncdump: tests/examples/compare.sh)
  libhdf5-dev                        # netCDF-4's storage (io quiets its per-thread diagnostics)
  libboost-dev                       # Boost.Math (root finding, reference values in tests), odeint later
  libgtest-dev libgmock-dev          # tests
  libbenchmark-dev                   # benchmarks
  python3 python3-numpy python3-matplotlib  # validation plots (scripts/plot_validation.py)
  python3-dev pybind11-dev python3-pybind11  # the Python package (python/)
  python3-xarray python3-netcdf4 python3-tomli-w python3-pytest  # its results, case dicts and tests
  clang-14 libclang-rt-14-dev         # the readers' fuzz targets (libFuzzer, `fuzz` preset, scripts/fuzz.sh)
  libopenmpi-dev openmpi-bin         # `seastrip sweep` over MPI ranks (optional: without it, threads)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
