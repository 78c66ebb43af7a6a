#!/usr/bin/env bash
# One short GPU check for the device tool (its README): build hevdp against
# the Debian packages carried in .gpu-check/debs (the machine has CUDA, CMake
# and a compiler but no package registry; bench/gpu_check_prepare.sh makes the
# folder here), list the OpenCL devices, run the bit-identity tests on the
# first device with fp64 (a GPU there), then time the solves of
# bench/gpu_check_runs.sh (p2 `paper` and `fine`, the series hybrid's base and
# two states; goals: <= 50 ms, <= 1 s, and two states <= 2 s) and compare each
# trajectory.csv byte for byte with the cpu backend's in .gpu-check/expected.
# OpenCL: the carried ICD loader, pointed at the vendor files the machine has
# or, without any, at the NVIDIA OpenCL library it finds. Built without HDF5
# (--export-dp), MPI, Python and Octave, which the check does not use.
# Usage: bash bench/gpu_check.sh [carried folder, default .gpu-check]
# HEVDP_GPU_CHECK_IGNORE_SYSTEM=1 (the dry run here): CMake ignores /usr and
# /usr/local, so that it finds only the carried packages;
# HEVDP_GPU_CHECK_SKIP=REGEX leaves out the runs it names (two states on PoCL
# take minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
carried=$(realpath "${1:-.gpu-check}")
# What comes back from the device tool ($OUT: at most 8 files): each run's
# summary.json as NAME.json; the logs and the runs' folders stay in the build.
out=${OUT:-out/gpu_check}
build=${HEVDP_GPU_CHECK_BUILD:-build-gpu}
mkdir -p "$out" "$build"
# The carried packages unpacked in the build folder: the same paths every
# run, so that a second run builds only what changed.
prefix="$build/carried"
rm -rf "$prefix" && mkdir -p "$prefix" && prefix=$(realpath "$prefix")
for deb in "$carried"/debs/*.deb; do
  if command -v dpkg-deb > /dev/null; then
    dpkg-deb -x "$deb" "$prefix"
  else  # a .deb is an ar archive whose data.tar.* member holds the files
    member=$(ar t "$deb" | grep '^data\.tar')
    case "$member" in
      *.xz) unpack=(-J) ;; *.zst) unpack=(--zstd) ;; *.gz) unpack=(-z) ;; *) unpack=() ;;
    esac
    ar p "$deb" "$member" | tar -x "${unpack[@]}" -C "$prefix" -f -
  fi
done
usr="$prefix/usr"
arch_lib=$(dirname "$(find "$usr/lib" -name 'libOpenCL.so.1*' | head -1)")
# Where the machine's OpenCL drivers are: its vendor files, else NVIDIA's library.
vendors="$prefix/icd-vendors"
mkdir -p "$vendors"
cp /etc/OpenCL/vendors/*.icd "$vendors"/ 2> /dev/null || true
if ! ls "$vendors"/*.icd > /dev/null 2>&1; then
  nvidia=$( (ldconfig -p 2> /dev/null | awk '/libnvidia-opencl\.so\.1/ {print $NF; exit}') ||
            true)
  [ -z "$nvidia" ] && nvidia=$(find / -xdev -name 'libnvidia-opencl.so.1*' 2> /dev/null | head -1)
  [ -n "$nvidia" ] && echo "$nvidia" > "$vendors/nvidia.icd"
fi
export OCL_ICD_VENDORS="$vendors"
echo "== carried packages: $(ls "$carried/debs" | wc -l); OpenCL vendor files: $(cat "$vendors"/*.icd 2> /dev/null | tr '\n' ' ')"
ignore=()
[ "${HEVDP_GPU_CHECK_IGNORE_SYSTEM:-0}" = 1 ] && ignore=(-DCMAKE_IGNORE_PREFIX_PATH="/usr;/usr/local")
# The carried headers first (libfccp has no CMake package; the others do).
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$usr" "${ignore[@]}" \
  -DCMAKE_CXX_FLAGS="-isystem $usr/include" -DOpenCL_INCLUDE_DIR="$usr/include" \
  -DOpenCL_LIBRARY="$arch_lib/libOpenCL.so.1" -DCMAKE_BUILD_RPATH="$arch_lib" \
  -DHEVDP_SHARED_DATA="$carried/shared/data" -DHEVDP_HDF5=OFF -DHEVDP_MPI=OFF -DHEVDP_PYTHON_MODULE=OFF -DHEVDP_OCTAVE_MEX=OFF -DHEVDP_BUILD_BENCH=OFF \
  > "$build/configure.log" 2>&1 || { tail -30 "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" --target hevdp opencl_test shev_test > "$build/build.log" 2>&1 ||
  { grep -m 20 -E 'error|Error' "$build/build.log"; exit 1; }
echo "== devices"
"$build/hevdp" devices
echo "== bit identity (OpenCL vs the scalar reference, memcmp)"
"$build/tests/opencl_test" --gtest_brief=1
"$build/tests/shev_test" --gtest_brief=1 --gtest_filter='ShevBits.*'
status=0
while read -r name args; do
  [[ -n "${HEVDP_GPU_CHECK_SKIP:-}" && "$name" =~ ${HEVDP_GPU_CHECK_SKIP} ]] && continue
  rm -rf "$build/runs/$name"
  # shellcheck disable=SC2086  # the arguments split into words
  "$build/hevdp" solve $args --backend opencl -q --out "$build/runs/$name"
  cp "$build/runs/$name/summary.json" "$out/$name.json"
  seconds=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['solve_seconds'])" "$out/$name.json")
  if cmp -s "$build/runs/$name/trajectory.csv" "$carried/expected/$name/trajectory.csv"; then same="identical to the cpu backend's"
  else same="DIFFERS from the cpu backend's"; status=1; fi
  echo "== $name: opencl solve $seconds s, trajectory.csv $same"
done < <(bash bench/gpu_check_runs.sh)
exit $status
