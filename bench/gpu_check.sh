#!/usr/bin/env bash
# One short GPU check: build, list OpenCL devices, run the bit-identity tests
# on the first device with fp64 (GPUs are preferred), time one paper and one
# fine solve there (the issue's GPU targets: <= 50 ms and <= 1 s) with both
# lane widths, then one default study on the Artemis mission on that device
# and on the cpu backend.
# Usage: bash bench/gpu_check.sh [shared-data-dir]   (default ../shared/data)
set -euo pipefail
cd "$(dirname "$0")/.."
data=${1:-../shared/data}
cmake -S . -B build-gpu -DCMAKE_BUILD_TYPE=Release -DHEVDP_SHARED_DATA="$(realpath "$data")" > /dev/null
cmake --build build-gpu -j "$(nproc)" --target hevdp opencl_test bellman_stage_bench > /dev/null
echo "== devices"
./build-gpu/hevdp devices
echo "== bit identity (OpenCL vs scalar reference, memcmp)"
./build-gpu/tests/opencl_test --gtest_brief=1
c="$data/cycles"
mission=(--cycle "$c/artemis_urban.csv" --cycle "$c/artemis_rural_road.csv" --cycle "$c/artemis_motorway_130.csv")
declare -A grids=([paper]="--soc-grid 0.4:0.001:0.8 --alpha-grid 0:0.05:2"
                  [fine]="--soc-grid 0.4:0.0001:0.8 --alpha-grid 0:0.01:2")
for w in paper fine; do
  for lanes in 1 8; do
    ./build-gpu/hevdp solve "${mission[@]}" ${grids[$w]} --backend opencl --work-item-lanes $lanes -q \
      --out "out/gpu_check_${w}_$lanes"
    echo "== $w, one solve, opencl, lanes $lanes: $(grep -h '"solve_seconds"' "out/gpu_check_${w}_$lanes/summary.json")"
  done
  cmp "out/gpu_check_${w}_1/trajectory.csv" "out/gpu_check_${w}_8/trajectory.csv" && echo "trajectories identical"
done
echo "== one stage (Google Benchmark)"
./build-gpu/bench/bellman_stage_bench --benchmark_filter='opencl|cpu/' --benchmark_min_time=0.2 2> /dev/null | grep -E '^stage'
for backend in opencl cpu; do
  echo "== study, default grid, backend $backend"
  /usr/bin/time -f "wall %e s" ./build-gpu/hevdp study "${mission[@]}" --backend "$backend" -q --out "out/gpu_check_$backend"
  grep -h '"solve_seconds"\|"device"' "out/gpu_check_$backend/study.json" | sort | uniq -c
done
cmp out/gpu_check_opencl/table_performance.csv out/gpu_check_cpu/table_performance.csv && echo "tables identical"
