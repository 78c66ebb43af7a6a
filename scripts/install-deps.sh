#!/usr/bin/env bash
# Installs every Debian package hevdp needs to build, test and run (as root on a fresh Debian 12).
set -euo pipefail
packages=(
  g++ cmake make git bsdutils
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libfccp-dev
  libgtest-dev libbenchmark-dev time
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  libopenmpi-dev openmpi-bin
  libhdf5-dev python3-h5py octave
  python3 python3-matplotlib python3-markdown
  python3-dev python3-venv python3-pybind11 pybind11-dev python3-numpy python3-pandas python3-pytest
  clang libclang-rt-14-dev libomp-dev
)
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
