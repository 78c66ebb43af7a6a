#!/usr/bin/env bash
# Start-up time of `hevdp solve --backend opencl` (default mission) on the
# first run against the second, with fresh caches each round: the hevdp
# program binary cache (host/opencl_program_cache.hpp) on and off, with PoCL's
# own kernel cache (in a scratch POCL_CACHE_DIR) and without it
# (POCL_KERNEL_CACHE=0). Wall time of the whole command, in seconds; the
# user's caches are not touched. docs/opencl.md has the numbers.
#   bash bench/opencl_startup.sh [HEVDP_BINARY] [ROUNDS]
set -euo pipefail
hevdp=${1:-build/hevdp}
rounds=${2:-3}
scratch=$(mktemp -d /tmp/hevdp_startup.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
run() {  # env assignments...; prints the seconds
  local start end
  rm -rf "$scratch/out"
  start=$(date +%s.%N)
  env "$@" "$hevdp" solve --backend opencl -q --out "$scratch/out"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'
}
cache="HEVDP_OPENCL_CACHE_DIR=$scratch/hevdp" pocl="POCL_CACHE_DIR=$scratch/pocl"
echo "| round | hevdp cache, PoCL cache: first | second | no hevdp cache, PoCL cache: first | second |" \
     "hevdp cache, no PoCL cache: first | second | neither | load |"
echo "|---|---|---|---|---|---|---|---|---|"
for ((r = 1; r <= rounds; ++r)); do
  rm -rf "$scratch/hevdp" "$scratch/pocl"
  a=$(run "$cache" "$pocl"); b=$(run "$cache" "$pocl")
  rm -rf "$scratch/hevdp" "$scratch/pocl"
  c=$(run HEVDP_OPENCL_CACHE=off "$pocl"); d=$(run HEVDP_OPENCL_CACHE=off "$pocl")
  rm -rf "$scratch/hevdp"
  e=$(run "$cache" POCL_KERNEL_CACHE=0); f=$(run "$cache" POCL_KERNEL_CACHE=0)
  g=$(run HEVDP_OPENCL_CACHE=off POCL_KERNEL_CACHE=0)
  echo "| $r | $a | $b | $c | $d | $e | $f | $g | $(cut -d' ' -f1 /proc/loadavg) |"
done
