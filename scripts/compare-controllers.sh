#!/usr/bin/env bash
# The comparison of docs/controllers.md: the paper's four DP strategies on the
# Artemis mission (the training data) and on UDDS, NEDC and Artemis Motorway
# 150 (unseen); rules and ECMS factors fitted from the Artemis solutions
# alone; every controller kind x strategy run on every mission; the table
# written into docs/controllers.md between its controller-comparison markers
# (and printed).
#   bash scripts/compare-controllers.sh [OUT_DIR]   (default out/controllers; needs a build)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/controllers}
hevdp=./build/hevdp
missions=(artemis udds nedc artemis_motorway_150)
strategies=(fuel_optimal gear_shift_penalty engine_start_penalty torque_reserve_penalty)
kinds=(rules ecms a-ecms)
rm -rf "$out"
mkdir -p "$out"
for m in "${missions[@]}"; do
  "$hevdp" study --backend cpu -q --mission "$m" --out "$out/dp_$m"
done
"$hevdp" controller fit --from "$out/dp_artemis" --out "$out/rules"
for m in "${missions[@]}"; do
  for s in "${strategies[@]}"; do
    for k in "${kinds[@]}"; do
      "$hevdp" controller run --rules "$out/rules/rules.json" --strategy "$s" --kind "$k" --mission "$m" -q \
        --out "$out/$m/$k/$s"
    done
  done
done
"$hevdp" plot --from "$out/rules" --from "$out/dp_artemis" --out "$out/figures" > /dev/null
cp "$out/figures/fig_rules.png" docs/figures/
/usr/bin/python3 scripts/controller_comparison.py --out "$out" --docs docs/controllers.md \
  --missions "${missions[@]}" --strategies "${strategies[@]}" --kinds "${kinds[@]}"
