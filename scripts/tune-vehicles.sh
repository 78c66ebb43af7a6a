#!/usr/bin/env bash
# Derives the study's penalty factors for every built-in vehicle and stores
# them: `hevdp study --tune-penalties` on the paper's Artemis mission at the
# default grid, one vehicle after the other, then model/vehicles/study_factors.json
# from the tunings, then a rebuild (the file is embedded in the binary).
# Re-run whenever the solver's results change; tests/artemis_study_test.cpp
# checks the default vehicle's factors.
#   bash scripts/tune-vehicles.sh [OUT_DIR]   (default out/tune-vehicles; needs a build)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/tune-vehicles}
mission=(--mission artemis)  # built in: Urban + Rural Road + Motorway 130
vehicles=$(./build/hevdp vehicle list | sed 's/[ :].*//')
folders=()
for v in $vehicles; do
  rm -rf "$out/$v"
  ./build/hevdp study --tune-penalties --vehicle "$v" --backend cpu -q "${mission[@]}" --out "$out/$v"
  folders+=("$out/$v")
done
/usr/bin/python3 scripts/store_study_factors.py model/vehicles/study_factors.json "${folders[@]}"
cmake --build build -j2
