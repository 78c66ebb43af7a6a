#!/usr/bin/env bash
# The sanitizer job: the loaders' and the engine's tests built with clang's
# AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow
# included, every report fatal) into build-asan/, and run.
#
# What runs here, to fit CI's time: cycle_test, vehicle_io_test,
# dp_engine_test and ownership_test (P2Solver built from temporaries) whole; structure_aware_test and opencl_test on the tiny model
# (the OpenCL tests on PoCL: batched transfers, work-group sizes, the engine's
# device fallback, refusals); the index and shape tests of memory_estimate_test; the
# checkpointed solves' cones (checkpoint_test) on the tiny and plane models, p2's costate on
# them and the spacing rule. What does not:
# the fallbacks through the program (OpenCl.NoPlatform*, UnknownDevice*),
# the p2 comparisons of the fast stages with the full-grid reference (minutes
# under the sanitizers), the CLI, study, tuning and p2 solve suites and the
# peak-RSS tests (the sanitizers' own memory would fail those); the release
# build runs all of them. The whole suite under the sanitizers (about 40
# minutes on 2 cores when built at -O1, longer at -O0): bash scripts/sanitize.sh --all
set -euo pipefail
cd "$(dirname "$0")/.."
# program:gtest filter
runs=(cycle_test:'*' vehicle_io_test:'*' dp_engine_test:'*' ownership_test:'*'
      structure_aware_test:'*Tiny*:*Ties*'
      opencl_test:'*Tiny*:*DeviceWith*:*InTheEngine*:*GridTooLarge*'
      memory_estimate_test:'IndexRange.*:ProblemShape.*'
      checkpoint_test:'*Tiny*:*Plane*:*Costate*:*HalfThe*')
# -O0: every access stays in the code for the sanitizers to see, and the
# build takes about 200 s here against 340 s at -O1; the tests run here are
# small enough that the slower code costs less than the compiler saves. Line
# tables are all the reports' stack traces need (about 100 s in all with the
# unity build, Ninja and the programs built side by side).
flags="-O0 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
# Without the program (HEVDP_TESTS_BUILD_PROGRAM=OFF): the tests run here run
# the engine and the loaders in process, so the build compiles the engine, the
# models and these tests, not the application layer and the CLI.
CC=clang CXX=clang++ cmake $(bash scripts/cmake-generator.sh build-asan) -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DHEVDP_MPI=OFF -DHEVDP_BUILD_BENCH=OFF \
  -DHEVDP_PYTHON_MODULE=OFF -DHEVDP_OCTAVE_MEX=OFF -DHEVDP_TESTS_BUILD_PROGRAM=$([ "${1:-}" = "--all" ] && echo ON || echo OFF) \
  "-DHEVDP_TEST_PROGRAM_SET=$(IFS=';'; echo "${runs[*]%%:*}")" "-DCMAKE_CXX_FLAGS=$flags" > /dev/null
if [ "${1:-}" = "--all" ]; then
  cmake --build build-asan -j "$(nproc)"
  mapfile -t runs < <(cd build-asan/tests && find . -maxdepth 1 -name '*_test' -type f -printf '%f:-MemoryEstimate.*\n' |
                      sort)
else
  cmake --build build-asan -j "$(nproc)" --target test_program_set
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for run in "${runs[@]}"; do
  echo "sanitize: ${run%%:*} --gtest_filter=${run#*:}"
  "build-asan/tests/${run%%:*}" --gtest_filter="${run#*:}" --gtest_brief=1
done
echo "sanitize: ${#runs[@]} test programs clean under ASan + UBSan"
