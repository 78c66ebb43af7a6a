#!/usr/bin/env bash
# The series-hybrid benchmark (docs/shev.md) on the machine at hand: the three
# experiments at the published grids on each backend (wall time of the solve,
# peak RSS, pair evaluations per second), the paper's p2 `paper` workload
# beside them for the rate, one stage of each beside the model's next-state
# arithmetic alone (bench/shev_stage_bench, where built), and the two-state
# grid-convergence table. Writes markdown to stdout.
# Usage: bash bench/shev.sh [hevdp binary] [backends, default "cpu opencl"] [--no-convergence]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-./build/hevdp}
backends=${2:-cpu opencl}
convergence=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # label out-name args...
  local label=$1 name=$2
  shift 2
  local out="$work/$name"
  /usr/bin/time -f "%M %e" -o "$out.time" "$bin" solve "$@" -q --out "$out" 2> "$out.err" ||
    { echo "| $label | failed: $(tail -1 "$out.err") |"; return 0; }
  python3 - "$label" "$out/summary.json" "$out.time" <<'PY'
import json, sys
label, path, timing = sys.argv[1:]
s = json.load(open(path))
rss_kib, wall = open(timing).read().split()
if s.get("model") == "shev":
    pairs = s["n_states"] * s["n_controls"] * s["n_stages"]
    pe = s["published_evaluation"]
    print(f"| {label} | {s['fuel_g']:.2f} | {s['soc_final']:.5f} | {pe['fuel_g']:.2f} | {pe['soc_final']:.5f} | "
          f"{s['solve_seconds']:.2f} | {float(wall):.2f} | {int(rss_kib) / 1024:.0f} | {pairs / s['solve_seconds'] / 1e6:.0f} |")
else:
    g = s["grid"]
    print(f"| {label} | {s['fuel_g']:.2f} | {s['soc_final']:.5f} | | | {s['solve_seconds']:.2f} | {float(wall):.2f} | "
          f"{int(rss_kib) / 1024:.0f} | |")
PY
}
echo "| run | fuel g (DP) | final soc | fuel g (published evaluation) | final soc (RK4) | solve s | wall s | peak RSS MiB | M pairs/s |"
echo "|---|---|---|---|---|---|---|---|---|"
for b in $backends; do
  run "base, $b" "base_$b" --model shev --experiment base --backend "$b"
  run "base, published quirk, $b" "quirk_$b" --model shev --experiment base --published-ocv-quirk --backend "$b"
  run "small battery, $b" "small_$b" --model shev --experiment small-battery --backend "$b"
  run "small battery, published quirk, $b" "small_quirk_$b" --model shev --experiment small-battery --published-ocv-quirk --backend "$b"
  run "base, +-108 A enforced, $b" "limits_$b" --model shev --experiment base --battery-current-limits --backend "$b"
  run "two states, $b" "two_$b" --model shev --experiment two-state --backend "$b"
  run "two states, --memory-limit-mib 1500, $b" "two_bounded_$b" --model shev --experiment two-state \
    --memory-limit-mib 1500 --backend "$b"
  run "p2 paper workload, $b" "p2_$b" --vehicle p2-table1-parametric --soc-grid 0.4:0.001:0.8 --alpha-grid 0:0.05:2 --backend "$b"
done
stage_bench="$(dirname "$bin")/bench/shev_stage_bench"
if [ -x "$stage_bench" ]; then
  echo
  echo "One stage beside the model's next-state arithmetic alone (pairs/s; docs/shev.md, \"Speed and memory\")"
  echo
  "$stage_bench" --benchmark_min_time=1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 |
    grep median
fi
[ "$convergence" = "--no-convergence" ] && exit 0
echo
echo "Two-state grid convergence (cpu): fuel (DP), its difference from the finest grid, solve time, peak RSS"
echo
echo "| soc step | temperature step C | fuel g | vs finest | final soc | max temperature C | solve s | peak RSS MiB |"
echo "|---|---|---|---|---|---|---|---|"
for s in 0.002 0.001 0.0005; do
  for t in 1 0.5 0.2 0.1; do
    /usr/bin/time -f "%M" -o "$work/c_${s}_$t.rss" "$bin" solve --model shev --experiment two-state --soc-grid "0.4:$s:0.8" \
      --temperature-grid "-10:$t:20" --backend cpu -q --out "$work/c_${s}_$t" 2> "$work/c_${s}_$t.err" ||
      echo "two-state $s x $t failed: $(tail -1 "$work/c_${s}_$t.err")" >&2
  done
done
python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
def summary(s, t):
    p = os.path.join(work, f"c_{s}_{t}", "summary.json")
    return json.load(open(p)) if os.path.exists(p) else None
finest = summary("0.0005", "0.1")
for s in ("0.002", "0.001", "0.0005"):
    for t in ("1", "0.5", "0.2", "0.1"):
        r = summary(s, t)
        if r is None:
            print(f"| {s} | {t} | failed | | | | | |")
            continue
        rss = int(open(os.path.join(work, f"c_{s}_{t}.rss")).read()) / 1024
        diff = f"{100 * (r['fuel_g'] / finest['fuel_g'] - 1):+.2f} %" if finest else "-"
        print(f"| {s} | {t} | {r['fuel_g']:.2f} | {diff} | {r['soc_final']:.5f} | {r['temperature_max_C']:.2f} | "
              f"{r['solve_seconds']:.2f} | {rss:.0f} |")
PY
