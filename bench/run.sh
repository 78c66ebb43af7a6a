#!/usr/bin/env bash
# The whole performance comparison on the machine at hand, in one run:
# whole solves of the named workloads (bench/workloads.hpp) on every backend,
# the four-strategy study, and the one-stage micro-benchmark (Google
# Benchmark). Writes a markdown report (default bench/results.md) with ratios
# against the scalar reference measured in the same run.
# Usage: bash bench/run.sh [report.md] [shared-data-dir] [baseline-hevdp]
# With a baseline binary (an older build), the paper solves and the study on
# cpu and opencl also run with it, alternating with this build, twice.
set -euo pipefail
cd "$(dirname "$0")/.."
report=${1:-bench/results.md}
data=$(realpath "${2:-../shared/data}")
baseline=${3:-}
bash scripts/build.sh > /dev/null
bin=./build/hevdp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c="$data/cycles"
paper=(--cycle "$c/artemis_urban.csv" --cycle "$c/artemis_rural_road.csv" --cycle "$c/artemis_motorway_130.csv")
head -n 302 "$c/artemis_urban.csv" > "$work/tiny.csv"  # header + 301 samples = 300 stages
declare -A cycles=([tiny]="--cycle $work/tiny.csv" [paper]="${paper[*]}" [fine]="${paper[*]}")
# The workloads' vehicle, as when the targets were set: the parametric one,
# named for this build (a baseline binary older than the EM4HEV vehicle has it
# as its default and does not know the name).
vehicle=(--vehicle p2-table1-parametric)
declare -A grids=([tiny]="--soc-grid 0.4:0.002:0.8 --alpha-grid 0:0.1:2"
                  [paper]="--soc-grid 0.4:0.001:0.8 --alpha-grid 0:0.05:2"
                  [fine]="--soc-grid 0.4:0.0001:0.8 --alpha-grid 0:0.01:2")
# seconds, peak RSS MiB and full-grid state x control pairs per second (G) of
# one fuel-optimal solve
solve() {  # workload backend [binary]
  local out="$work/$1_$2"
  rm -rf "$out"  # no file of an earlier run (of the other binary) may stay
  local this=("${vehicle[@]}")
  [ -n "${3:-}" ] && this=()
  /usr/bin/time -f "%M" -o "$out.rss" ${3:-$bin} solve ${cycles[$1]} ${grids[$1]} "${this[@]}" --backend "$2" -q --out "$out" 2> "$out.err" ||
    { echo "solve $1 $2 failed: $(cat "$out.err")" >&2; return 1; }
  python3 - "$out/summary.json" "$out/vehicle.json" "$out.rss" <<'PY'
import json, os, sys
s = json.load(open(sys.argv[1]))
rss_mib = int(open(sys.argv[3]).read().split()[-1]) // 1024
rate = "-"  # a baseline binary may write no vehicle.json
if os.path.exists(sys.argv[2]):
    gears = len(json.load(open(sys.argv[2]))["transmission"]["gear_ratios"])
    stages = round(s["duration_s"] / s["mission"]["dt_s"])
    # states: soc x previous gear x previous engine state; controls: alpha x gear
    pairs = s["grid"]["soc_points"] * gears * 2 * s["grid"]["alpha_points"] * gears * stages
    rate = f"{pairs / s['solve_seconds'] / 1e9:.2f}"
print(s["solve_seconds"], rss_mib, rate)
PY
}
{
  echo "# hevdp performance ($(date -u +%Y-%m-%d))"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(free -g | awk '/Mem:/{print $2}') GiB."
  # Other jobs on the same cores slow every row; the load says how busy it was.
  echo "Load average (1, 5, 15 min) at the start: $(cut -d' ' -f1-3 /proc/loadavg)."
  echo "OpenCL devices:"
  echo
  $bin devices
  echo
  echo "## Whole solves (fuel-optimal; backward and forward pass)"
  echo
  echo "| workload | backend | solve s | x reference | peak RSS MiB | full-grid pairs/s (G) |"
  echo "|---|---|---|---|---|---|"
  for w in tiny paper fine; do
    ref=""
    for b in reference cpu opencl; do
      if [ "$w" = fine ] && [ "$b" = reference ]; then
        echo "| $w | reference | not run (see the stage benchmark) | | | |"
        continue
      fi
      read -r s m rate < <(solve "$w" "$b")
      [ "$b" = reference ] && ref=$s
      ratio=$([ -n "$ref" ] && awk -v r="$ref" -v s="$s" 'BEGIN{printf "%.1f", r/s}' || echo "")
      echo "| $w | $b | $s | $ratio | $m | $rate |"
    done
  done
  echo
  echo "## The four-strategy study on the paper workload"
  echo
  echo "| backend | wall s |"
  echo "|---|---|"
  for b in reference cpu opencl; do
    start=$(date +%s.%N)
    $bin study "${paper[@]}" ${grids[paper]} "${vehicle[@]}" --backend "$b" -q --out "$work/study_$b" 2> /dev/null
    echo "| $b | $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN{printf "%.2f", b-a}') |"
  done
  cmp -s "$work/study_cpu/table_performance.csv" "$work/study_reference/table_performance.csv" &&
    cmp -s "$work/study_opencl/table_performance.csv" "$work/study_reference/table_performance.csv" &&
    echo && echo "The three studies' tables are byte-identical."
  if [ -n "$baseline" ]; then
    echo
    echo "## Against the baseline binary $baseline (paper workload, alternating runs)"
    echo
    echo "| run | what | baseline s | this build s | x |"
    echo "|---|---|---|---|---|"
    for run in 1 2; do
      for b in cpu opencl; do
        read -r old _ < <(solve paper "$b" "$baseline")
        read -r new _ < <(solve paper "$b")
        echo "| $run | solve, $b | $old | $new | $(awk -v a="$old" -v b="$new" 'BEGIN{printf "%.1f", a/b}') |"
      done
      times=()
      for exe in "$baseline" "$bin"; do
        this=("${vehicle[@]}")
        [ "$exe" = "$baseline" ] && this=()
        start=$(date +%s.%N)
        # Explicit factors: both binaries solve the same four strategies, whatever their defaults.
        $exe study "${paper[@]}" ${grids[paper]} "${this[@]}" --backend cpu -q --study-gear-penalty 0.2375 \
          --study-start-penalty 5.1 --study-reserve-penalty 6.6 --out "$work/study_base_${run}_${#times[@]}" 2> /dev/null
        times+=("$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN{printf "%.2f", b-a}')")
      done
      echo "| $run | study, cpu | ${times[0]} | ${times[1]} | $(awk -v a="${times[0]}" -v b="${times[1]}" 'BEGIN{printf "%.1f", a/b}') |"
    done
  fi
  echo
  echo "## One Bellman stage (Google Benchmark, wall time; pairs = full-grid state x control pairs)"
  echo
  echo '```'
  ./build/bench/bellman_stage_bench --benchmark_min_time=0.5 2>/dev/null | grep -E '^(stage|Benchmark|-)'
  echo '```'
  echo
  echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
} > "$report"
echo "wrote $report"
