#!/usr/bin/env bash
# One short GPU check: build, list OpenCL devices, run the bit-identity tests
# on the first device with fp64 (GPUs are preferred), then time one default
# study on the Artemis mission on that device and on the CPU reference.
# Usage: bash bench/gpu_check.sh [shared-data-dir]   (default ../shared/data)
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
cmake -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DHEVDP_SHARED_DATA="$(realpath "$data")" > /dev/null
cmake --build build-gpu -j "$(nproc)" --target hevdp opencl_test > /dev/null
echo "== devices"
./build-gpu/hevdp devices
echo "== bit identity (OpenCL vs scalar reference, memcmp)"
./build-gpu/tests/opencl_test --gtest_brief=1
c="$data/cycles"
mission=(--cycle "$c/artemis_urban.csv" --cycle "$c/artemis_rural_road.csv" --cycle "$c/artemis_motorway_130.csv")
for backend in opencl cpu; do
  echo "== study, default grid, backend $backend"
  /usr/bin/time -f "wall %e s" ./build-gpu/hevdp study "${mission[@]}" --backend "$backend" -q --out "out/gpu_check_$backend"
  grep -h '"solve_seconds"\|"device"' "out/gpu_check_$backend/study.json" | sort | uniq -c
done
cmp out/gpu_check_opencl/table_performance.csv out/gpu_check_cpu/table_performance.csv && echo "tables identical"
