#!/usr/bin/env bash
# The series hybrid's two-state experiment and the battery's temperature
# (docs/shev.md, "The temperature ceiling" and "Cold starts"), cpu backend:
#  1. the published set-up with the temperature grid extended to 45 C, so
#     that its 20 C ceiling is no edge (the optimum stays below 20 C), at a
#     temperature step of 0.5 C and three soc steps;
#  2. the initial and the ambient temperature varied (--temperature-init,
#     --ambient-temperature) on -20:0.5:45 C at soc step 0.001.
# Writes markdown to stdout.
# Usage: bash bench/shev_temperatures.sh [hevdp binary]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-./build/hevdp}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
row() {  # out-name leading-cells args...
  local name=$1 cells=$2
  shift 2
  "$bin" solve --model shev --experiment two-state --backend cpu -q --out "$work/$name" "$@" 2> "$work/$name.err" ||
    { echo "| $cells | failed: $(tail -1 "$work/$name.err") |"; return 0; }
  python3 - "$cells" "$work/$name/summary.json" <<'PY'
import json, sys
cells, path = sys.argv[1:]
s = json.load(open(path))
print(f"| {cells} | {s['fuel_g']:.2f} | {s['soc_final']:.5f} | {s['temperature_final_C']:.2f} | "
      f"{s['temperature_max_C']:.2f} | {s['solve_seconds']:.1f} |")
PY
}
echo "The ceiling out of reach: temperature grid -10:0.5:45"
echo
echo "| soc step | fuel g | final soc | final temperature C | max temperature C | solve s |"
echo "|---|---|---|---|---|---|"
for s in 0.002 0.001 0.0005; do
  row "ceiling_$s" "$s" --soc-grid "0.4:$s:0.8" --temperature-grid -10:0.5:45
done
echo
echo "Cold starts: soc grid 0.4:0.001:0.8, temperature grid -20:0.5:45"
echo
echo "| initial C | ambient C | fuel g | final soc | final temperature C | max temperature C | solve s |"
echo "|---|---|---|---|---|---|---|"
for pair in "20 20" "0 0" "-10 20" "-10 -10" "-20 -20"; do
  set -- $pair
  row "cold_$1_$2" "$1 | $2" --soc-grid 0.4:0.001:0.8 --temperature-grid -20:0.5:45 --temperature-init "$1" \
    --ambient-temperature "$2"
done
