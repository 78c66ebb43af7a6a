#!/usr/bin/env bash
# hevdp must build and run as a single process where MPI is not installed:
# builds the program alone with MPI switched off and solves a short mission.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-nompi -DCMAKE_BUILD_TYPE=Release -DHEVDP_MPI=OFF -DHEVDP_BUILD_TESTS=OFF -DHEVDP_BUILD_BENCH=OFF \
  -DHEVDP_PYTHON_MODULE=OFF \
  > /dev/null
cmake --build build-nompi -j "$(nproc)" --target hevdp
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build-nompi/hevdp sweep -q --cycle nedc --backend cpu --soc-grid 0.4:0.002:0.8 --alpha-grid 0:0.25:2 --gear-penalty 0,1 \
  --out "$out/sweep" > /dev/null
test -s "$out/sweep/sweep.json"
if nm -C build-nompi/hevdp | grep -q MPI_Init; then
  echo "check-without-mpi: the MPI-free build links MPI" >&2
  exit 1
fi
echo "check-without-mpi: built and ran without MPI"
