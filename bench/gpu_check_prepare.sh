#!/usr/bin/env bash
# Prepares what bench/gpu_check.sh carries to the GPU machine, which has CUDA,
# CMake and a compiler but no package registry (the device tool's README):
#   .gpu-check/debs/      the Debian packages the build needs beyond those
#                         (apt-get download: headers, fmt, GoogleTest, the
#                         OpenCL headers and ICD loader, the CSV reader)
#   .gpu-check/expected/  the cpu backend's outputs of the runs the check
#                         repeats there, to compare with its bytes
#   .gpu-check/shared/data  the shared data's cycles and series-hybrid folder,
#                         which the bit-identity tests read (the shared data
#                         does not travel)
# .gpu-check is ignored by git (.git/info/exclude), carried with the device
# tool's `carry`. Usage: bash bench/gpu_check_prepare.sh [hevdp binary] [shared data]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-./build/hevdp}")
data=$(realpath "${2:-../shared/data}")
grep -qx '/.gpu-check/' .git/info/exclude 2>/dev/null || echo '/.gpu-check/' >> .git/info/exclude
mkdir -p .gpu-check/debs .gpu-check/expected
packages=(libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libfmt9 libfccp-dev
          opencl-headers opencl-c-headers opencl-clhpp-headers ocl-icd-opencl-dev ocl-icd-libopencl1
          libgtest-dev)
# A fresh machine's package lists may be empty: then they are fetched first.
(cd .gpu-check/debs && rm -f ./*.deb &&
  { apt-get download "${packages[@]}" > /dev/null 2>&1 ||
    { apt-get update -qq && apt-get download "${packages[@]}" > /dev/null; }; })
rm -rf .gpu-check/shared && mkdir -p .gpu-check/shared/data && cp -r "$data/shev" "$data/cycles" .gpu-check/shared/data/
echo "carried packages: $(ls .gpu-check/debs | tr '\n' ' ')"
# The runs of gpu_check.sh, name then arguments, one per line; outputs made
# before are kept (remove .gpu-check/expected after a change of the results).
bash bench/gpu_check_runs.sh | while read -r name args; do
  [ -s ".gpu-check/expected/$name/trajectory.csv" ] && continue
  echo "cpu: $name"
  # shellcheck disable=SC2086
  "$bin" solve $args --backend cpu -q --out ".gpu-check/expected/$name"
done
du -sh .gpu-check
