#!/usr/bin/env bash
# Installs what is missing, builds (MPI required, so that the MPI tests run),
# runs the whole test suite (with the bad-input corpus), checks the build
# without MPI, runs the loaders' and engine's tests under ASan + UBSan and
# fuzzes both loaders for 20 s each. Needs ../shared/data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh -DHEVDP_MPI=ON
ctest --test-dir build --output-on-failure -j 2
bash scripts/check-without-mpi.sh
bash scripts/sanitize.sh
bash scripts/fuzz.sh 20
