#!/usr/bin/env bash
# Installs what is missing, builds (MPI and the Python module required, so that
# their tests run), runs the whole test suite (GoogleTest with the bad-input
# corpus, plot, the Python module's pytest suite and the Octave suite), builds the engine from
# its own folders alone (check-engine-includes.sh), checks the installed
# package with the examples and the build without MPI, runs the loaders' and
# engine's tests under ASan + UBSan and fuzzes both loaders for 20 s each.
# Needs ../shared/data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh all  # the main job's packages and the tests'
# Every part on (the main job may have configured build/ without them).
bash scripts/build.sh -DHEVDP_MPI=ON -DHEVDP_PYTHON_MODULE=ON -DHEVDP_OCTAVE_MEX=ON -DHEVDP_BUILD_TESTS=ON -DHEVDP_BUILD_BENCH=ON
# Two test programs side by side run four OpenMP threads on two cores: threads
# that wait at a barrier sleep instead of spinning (the default), which took
# about an eighth off ctest here. The results do not depend on it.
OMP_WAIT_POLICY=PASSIVE ctest --test-dir build --output-on-failure -j 2
# Which vector builds of the cpu backend the bit-identity test compared on this
# CPU (the others cannot run here): said in the CI log, not skipped silently.
grep -h '^\[ instruction sets \]' build/Testing/Temporary/LastTest.log ||
  { echo "run-tests.sh: the instruction-set test did not report" >&2; exit 1; }
bash scripts/check-engine-includes.sh
bash scripts/check-install.sh
bash scripts/check-without-mpi.sh
bash scripts/sanitize.sh
bash scripts/fuzz.sh 20
