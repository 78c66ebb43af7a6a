#!/usr/bin/env bash
# Installs what is missing, builds (MPI required, so that the MPI tests run),
# runs the whole test suite, and checks the build without MPI. Needs ../shared/data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh -DHEVDP_MPI=ON
ctest --test-dir build --output-on-failure -j 2
bash scripts/check-without-mpi.sh
