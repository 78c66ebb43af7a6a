#!/usr/bin/env bash
# The sanitizer job: the loaders' and the engine's tests built with clang's
# AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow
# included, every report fatal) into build-asan/, and run.
#
# What runs here, to fit CI's time: cycle_test, vehicle_io_test, dp_engine_test,
# structure_aware_test, the index and shape tests of memory_estimate_test and
# the OpenCL tests on PoCL (the stage's error paths and transfers). What does
# not: the CLI, study, tuning and p2 solve suites and the peak-RSS tests (the
# sanitizers' own memory would fail those), which the release build runs.
# The whole suite under the sanitizers: bash scripts/sanitize.sh --all
set -euo pipefail
cd "$(dirname "$0")/.."
tests=(cycle_test vehicle_io_test dp_engine_test structure_aware_test memory_estimate_test opencl_test)
filter='-MemoryEstimate.*'
if [ "${1:-}" = "--all" ]; then
  tests=()
  filter='-MemoryEstimate.*'
fi
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DHEVDP_MPI=OFF -DHEVDP_BUILD_BENCH=OFF \
  "-DCMAKE_CXX_FLAGS=$flags" > /dev/null
if [ ${#tests[@]} -eq 0 ]; then
  cmake --build build-asan -j "$(nproc)"
  mapfile -t tests < <(cd build-asan/tests && find . -maxdepth 1 -name '*_test' -type f -printf '%f\n' | sort)
else
  cmake --build build-asan -j "$(nproc)" --target "${tests[@]}"
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${tests[@]}"; do
  echo "sanitize: $t"
  "build-asan/tests/$t" --gtest_filter="$filter" --gtest_brief=1
done
echo "sanitize: ${#tests[@]} test programs clean under ASan + UBSan"
