#!/usr/bin/env bash
# Configures and builds hevdp (Release) into build/; extra arguments go to cmake
# (e.g. -DHEVDP_MPI=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake $(bash scripts/cmake-generator.sh build) -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$(nproc)"
