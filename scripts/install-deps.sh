#!/usr/bin/env bash
# Installs the Debian packages hevdp needs (as root on a fresh Debian 12).
#   bash scripts/install-deps.sh main   what the main job (scripts/run-study.sh)
#                                       needs to build the program and run the
#                                       study and its report
#   bash scripts/install-deps.sh        that and what the tests, benchmarks,
#                                       Python module and checks need on top
#                                       (scripts/run-tests.sh, the library install)
set -euo pipefail
# The program: compiler and build, the header-only and library dependencies
# that CMakeLists.txt finds as REQUIRED (Eigen, CLI11, nlohmann-json, fmt,
# libfccp, OpenCL headers and ICD loader, HDF5 for --export-dp), git for the
# source revision, and the Python with matplotlib and markdown that draws the
# figures and writes the report. No OpenCL driver: `--backend auto` runs on
# the CPU backend (same bits) where no device is installed.
main_packages=(
  g++ cmake make ninja-build git
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libfccp-dev
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers
  libhdf5-dev
  python3 python3-numpy python3-matplotlib python3-markdown
)
# The tests' extras: GoogleTest and Google Benchmark (HEVDP_BUILD_TESTS,
# HEVDP_BUILD_BENCH), PoCL to run the OpenCL backend on the CPU, MPI
# (HEVDP_MPI=ON), h5py and Octave to read the HDF5 export back, Octave's
# mkoctfile for the MATLAB/Octave front end's MEX (matlab/), the Python
# module's build and pytest suite (HEVDP_PYTHON_MODULE=ON), clang with its
# sanitizer and libFuzzer runtimes (sanitize.sh, fuzz.sh), `script` for the
# terminal progress test and GNU time for the benchmarks.
test_packages=(
  bsdutils time
  libgtest-dev libbenchmark-dev
  pocl-opencl-icd clinfo
  libopenmpi-dev openmpi-bin
  python3-h5py octave liboctave-dev
  python3-dev python3-venv python3-pybind11 pybind11-dev python3-pandas python3-pytest
  clang libclang-rt-14-dev libomp-dev
)
case "${1:-all}" in
  main) packages=("${main_packages[@]}") ;;
  all) packages=("${main_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: install-deps.sh [main|all]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
