#!/usr/bin/env bash
# The main job: installs what is missing of the program's packages (not the
# tests', scripts/install-deps.sh), builds the hevdp program alone (not the
# tests or benchmarks), and runs the paper's study on the paper's mission
# (Artemis Urban + Rural Road + Motorway 130, the default) with the default
# vehicle and its tuned factors: one sweep per penalty for the trade-off
# figure (out/sweep_*), the four strategies (tables on stdout, files in
# out/study) and the report with the figures, our tables beside the paper's
# (out/report/report.html). Extra arguments are mission options given to
# every solve (e.g. --cycle nedc; the report then keeps the paper apart).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh main
# Only what the program needs (none of the test-only packages is installed):
# no tests, benchmarks, Python module, Octave MEX or MPI.
cmake $(bash scripts/cmake-generator.sh build) -S . -B build -DCMAKE_BUILD_TYPE=Release -DHEVDP_BUILD_TESTS=OFF -DHEVDP_BUILD_BENCH=OFF \
  -DHEVDP_PYTHON_MODULE=OFF -DHEVDP_OCTAVE_MEX=OFF -DHEVDP_MPI=OFF > /dev/null
cmake --build build -j "$(nproc)" --target hevdp
hevdp=./build/hevdp
"$hevdp" sweep "$@" --gear-penalty 0,0.05,0.1,0.2375,0.4,1 --out out/sweep_gear > /dev/null
"$hevdp" sweep "$@" --start-penalty 0,1,2,5.1,8,16 --out out/sweep_start > /dev/null
"$hevdp" sweep "$@" --reserve-penalty 0,1,2,4,6.6,12 --out out/sweep_reserve > /dev/null
"$hevdp" study "$@" --out out/study --report out/report \
  --report-sweep out/sweep_gear --report-sweep out/sweep_start --report-sweep out/sweep_reserve
