#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the paper's
# four-strategy study on the built-in NEDC, written to out/study, with its
# report (tables beside the paper's, figures) in out/report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/hevdp study --out out/study --report out/report "$@"
