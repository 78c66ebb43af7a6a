#!/usr/bin/env bash
# Grid convergence of the fuel-optimal solve (docs/dp_engine.md): the paper's
# Artemis mission, UDDS and the built-in NEDC (parametric vehicle, as the
# table in docs/dp_engine.md) at soc steps from 0.01 to
# 0.0005 (alpha step 0.05, cpu backend), each against its 0.0005 result.
# Writes a markdown table to stdout.
# Usage: bash bench/grid_convergence.sh [shared-data-dir] [hevdp binary]
set -euo pipefail
cd "$(dirname "$0")/.."
data=$(realpath "${1:-../shared/data}")
bin=${2:-./build/hevdp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c="$data/cycles"
declare -A missions=(
  [artemis]="--cycle $c/artemis_urban.csv --cycle $c/artemis_rural_road.csv --cycle $c/artemis_motorway_130.csv"
  [udds]="--cycle $c/udds.csv"
  [nedc]="--cycle nedc")
steps=(0.01 0.005 0.0025 0.001 0.0005)
for m in artemis udds nedc; do
  for s in "${steps[@]}"; do
    out="$work/${m}_$s"
    # shellcheck disable=SC2086
    if ! "$bin" solve ${missions[$m]} --vehicle p2-table1-parametric --soc-grid "0.4:$s:0.8" --alpha-grid 0:0.05:2 --backend cpu -q \
        --out "$out" 2> "$out.err"; then
      echo "$m at $s failed: $(cat "$out.err")" >&2
    fi
  done
done
python3 - "$work" "${steps[@]}" <<'PY'
import json, os, sys
work, steps = sys.argv[1], sys.argv[2:]
print("| mission | soc step | feasible | final soc | in window | fuel g | vs 0.0005 | l/100 km | solve s |")
print("|---|---|---|---|---|---|---|---|---|")
for m in ("artemis", "udds", "nedc"):
    def summary(s):
        path = os.path.join(work, f"{m}_{s}", "summary.json")
        return json.load(open(path)) if os.path.exists(path) else None
    ref = summary(steps[-1])
    for s in steps:
        r = summary(s)
        if r is None:
            print(f"| {m} | {s} | no | | | | | | |")
            continue
        diff = f"{100 * (r['fuel_g'] / ref['fuel_g'] - 1):+.2f} %" if ref else "-"
        print(f"| {m} | {s} | {'yes' if r['feasible'] else 'no'} | {r['soc_final']:.5f} | "
              f"{'yes' if r['soc_final_in_window'] else 'no'} | {r['fuel_g']:.2f} | {diff} | "
              f"{r['fuel_l_per_100km']:.3f} | {r['solve_seconds']:.2f} |")
PY
