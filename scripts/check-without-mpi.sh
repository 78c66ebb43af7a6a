#!/usr/bin/env bash
# hevdp must build and run as a single process where MPI is not installed.
# MPI reaches only app/process_group_mpi.cpp and cli/main.cpp (target
# hevdp_mpi, CMakeLists.txt): every other file compiles the same either way.
# So this checks the two parts that differ: that the build configures with
# MPI switched off (no MPI package required), and that the program built
# without MPI (build/hevdp-single-process: main.cpp without HEVDP_WITH_MPI,
# no hevdp_mpi; made beside hevdp when MPI is on) links no MPI and solves.
# Needs build/ configured with -DHEVDP_MPI=ON (run-tests.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/.."
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake -S . -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release -DHEVDP_MPI=OFF -DHEVDP_BUILD_TESTS=OFF \
  -DHEVDP_BUILD_BENCH=OFF -DHEVDP_PYTHON_MODULE=OFF > "$scratch/configure.log" ||
  { cat "$scratch/configure.log" >&2; echo "check-without-mpi: the build does not configure without MPI" >&2; exit 1; }
grep -q "MPI OFF" "$scratch/configure.log" || { echo "check-without-mpi: MPI not off" >&2; exit 1; }
program=build/hevdp-single-process
cmake --build build -j "$(nproc)" --target hevdp-single-process > /dev/null
"$program" sweep -q --cycle nedc --backend cpu --soc-grid 0.4:0.002:0.8 --alpha-grid 0:0.25:2 --gear-penalty 0,1 \
  --out "$scratch/sweep" > /dev/null
test -s "$scratch/sweep/sweep.json"
if nm -C "$program" | grep -q MPI_Init; then
  echo "check-without-mpi: the MPI-free program links MPI" >&2
  exit 1
fi
echo "check-without-mpi: configured and ran without MPI"
