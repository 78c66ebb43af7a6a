#!/usr/bin/env bash
# CI: what a user of the installed package gets. Installs build/ into a
# temporary venv prefix (scripts/install.sh), builds the example projects
# against it alone, runs them, and runs the Python example. Needs ../shared/data.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash scripts/install.sh "$tmp/prefix" > /dev/null
data=$root/../shared/data
build_example() {
  cmake -S "examples/$1" -B "$tmp/build-$1" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" > /dev/null
  cmake --build "$tmp/build-$1" > /dev/null
}
# Side by side: each is a small project whose configure step runs on one core.
pids=()
for example in p2_study own_model app_solve; do
  build_example "$example" &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid"; done
"$tmp/build-own_model/own_model"
"$tmp/build-app_solve/app_solve" 0.4:0.002:0.8
"$tmp/build-p2_study/p2_study" "$root/model/vehicles/p2-table1-parametric.json" "$data/cycles/artemis_urban.csv" \
  --soc-grid 0.4:0.00125:0.8
cd "$tmp"  # the installed module, not the source tree's python/
"$tmp/prefix/bin/python" "$root/examples/python/paper_study.py" --out "$tmp/python_study" \
  "$data/cycles/artemis_urban.csv" "$data/cycles/artemis_rural_road.csv" "$data/cycles/artemis_motorway_130.csv"
test -s "$tmp/python_study/fig_soc.png"
"$tmp/prefix/bin/hevdp" plot --from "$tmp/python_study" --out "$tmp/figures" > /dev/null  # the installed plot scripts
test -s "$tmp/figures/fig_soc.png"
echo "check-install: installed, built and ran the examples"
