#!/usr/bin/env bash
# Builds the libFuzzer targets of the two loaders with clang (ASan + UBSan,
# float-cast-overflow included) into build-fuzz/ and runs each for SECONDS
# (default 30) from the seed corpus in tests/fuzz/. Any crash, sanitizer
# report or exception other than InputError fails; the input is saved as
# build-fuzz/crash-*. CI runs `scripts/fuzz.sh 20`; a longer hunt:
#   bash scripts/fuzz.sh 3600
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
CXX=clang++ cmake $(bash scripts/cmake-generator.sh build-fuzz) -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DHEVDP_BUILD_FUZZ=ON -DHEVDP_BUILD_TESTS=OFF \
  -DHEVDP_BUILD_BENCH=OFF -DHEVDP_MPI=OFF > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzzers
run() {  # target, seed folders...
  local target=$1
  shift
  local corpus
  corpus=$(mktemp -d)  # what the run finds stays out of the repository
  # -rss_limit_mb: the loaders cap their input at 64 MiB; a run that needs
  # more than this is itself a finding.
  local status=0
  (cd build-fuzz && "./tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=1024 -timeout=10 \
    -print_final_stats=1 "$corpus" "$@" > "$target.log" 2>&1) || status=$?
  tail -n 8 "build-fuzz/$target.log"
  rm -rf "$corpus"
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target failed (build-fuzz/$target.log, the input in build-fuzz/crash-*)" >&2
    return "$status"
  fi
}
# Side by side: each fuzzer runs on one core.
run cycle_csv_fuzz "$PWD/tests/fuzz/cycle_seeds" &
cycle=$!
run vehicle_json_fuzz "$PWD/tests/fuzz/vehicle_seeds" "$PWD/model/vehicles" &
vehicle=$!
status=0
wait "$cycle" || status=$?
wait "$vehicle" || status=$?
[ "$status" -eq 0 ] || exit "$status"
echo "fuzz: both loaders ran ${seconds} s each without a crash"
