#!/usr/bin/env bash
# The comparison of docs/study.md: `hevdp study` on the paper's Artemis mission
# at the default grid for every built-in vehicle (each with its stored factors,
# scripts/tune-vehicles.sh), then Tables 2 and 3 beside the paper's and the
# findings b)-d) with numbers, written into docs/study.md between its
# vehicle-comparison markers (and printed). The default vehicle's report
# (tables and figures 2-4) goes to OUT_DIR/report and docs/figures.
#   bash scripts/compare-vehicles.sh [OUT_DIR]   (default out/compare; needs a build)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/compare}
mission=(--mission artemis)  # built in: Urban + Rural Road + Motorway 130
vehicles=$(./build/hevdp vehicle list | sed 's/[ :].*//')
default=$(./build/hevdp vehicle list | sed -n 's/ (default):.*//p')
folders=()
rm -rf "$out/report"
for v in $vehicles; do
  rm -rf "$out/$v"
  report=()
  if [ "$v" = "$default" ]; then report=(--report "$out/report"); fi
  ./build/hevdp study --vehicle "$v" --backend cpu -q "${mission[@]}" --out "$out/$v" "${report[@]}"
  folders+=("$out/$v")
done
/usr/bin/python3 scripts/vehicle_comparison.py --docs docs/study.md "${folders[@]}"
for fig in fig_cycle fig_engine_map fig_soc fig_gears; do cp "$out/report/$fig.png" docs/figures/; done
