#!/usr/bin/env bash
# The layering check: the generic DP engine builds from its own folders alone.
# Copies host/, fallback/, kernels/ and include/hevdp/engine.hpp into a
# scratch tree, compiles every engine source there with only that tree (and
# the system's headers) on the include path, so that an include of model/,
# cli/ or anything else fails the build, and links the tiny integrator model
# of the tests (tests/engine_only/tiny_model_backends.cpp) against those
# objects alone, with nothing of model/ or cli/, and runs it: reference, cpu
# and opencl (PoCL in CI) must give the same bits; and that the OpenCL
# headers reach no engine header outside host/opencl_*. Called by run-tests.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
# The engine names no front end's words in its messages: no CLI flag
# (--soc-grid) and no CLI command (`hevdp devices`) inside a string literal;
# it names fields by id as {soc_grid} (host/input_error.hpp).
if grep -nE '"[^"]*(--[a-z][a-z-]*|`hevdp [a-z])[^"]*"' host/*.cpp host/*.hpp fallback/* kernels/*; then
  echo "check-engine-includes: the engine's messages above name a front end's words" >&2
  exit 1
fi
jobs=${HEVDP_JOBS:-2}
scratch=$(mktemp -d /tmp/hevdp_engine_check.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
src="$scratch/src"
mkdir -p "$src/include/hevdp" "$src/tests" "$scratch/obj"
cp -r host fallback kernels "$src/"
cp include/hevdp/engine.hpp "$src/include/hevdp/"
cp tests/integrator_model.h tests/integrator_problem.hpp tests/engine_only/tiny_model_backends.cpp "$src/tests/"
# The embedded kernel sources, as CMake generates them (cmake/hevdp_embed.cmake).
kernel_files=("$src"/kernels/*)
cmake "-DOUT=$src/embedded_kernels.cpp" "-DFILES=$(IFS='|'; echo "${kernel_files[*]}")" -P cmake/embed_sources.cmake
cmake "-DOUT=$src/embedded_test_models.cpp" "-DFILES=$src/tests/integrator_model.h" -P cmake/embed_sources.cmake
# The engine's flags (CMakeLists.txt): bit identity needs no contraction and no
# fast-math. No optimization: this checks what the engine includes and links,
# and -O0 compiles it in a fraction of the time (the bits do not depend on it).
flags=(-std=c++17 -O0 -ffp-contract=off -fno-fast-math -fopenmp
       -DCL_HPP_TARGET_OPENCL_VERSION=120 -DCL_HPP_MINIMUM_OPENCL_VERSION=120 -DCL_HPP_ENABLE_EXCEPTIONS
       -I"$src" -I"$src/kernels" -I"$src/include")
sources=("$src"/host/*.cpp "$src/embedded_kernels.cpp")
for header in "$src"/fallback/*.hpp "$src"/host/*.hpp "$src/include/hevdp/engine.hpp"; do
  printf '#include "%s"\n' "${header#"$src/"}" > "$scratch/obj/$(basename "$header").cpp"  # each header stands alone
  sources+=("$scratch/obj/$(basename "$header").cpp")
done
# The OpenCL headers stay inside the OpenCL backend's files (host/opencl_*):
# no other engine header, engine.hpp included, pulls them in.
for header in "$src"/fallback/*.hpp "$src"/host/*.hpp "$src/include/hevdp/engine.hpp"; do
  case "$(basename "$header")" in opencl_*) continue ;; esac
  included=$(g++ "${flags[@]}" -H -fsyntax-only "$scratch/obj/$(basename "$header").cpp" 2>&1 >/dev/null)
  if grep -q '/CL/' <<< "$included"; then
    echo "check-engine-includes: ${header#"$src/"} includes the OpenCL headers" >&2
    exit 1
  fi
done
printf '%s\n' "${sources[@]}" |
  xargs -P "$jobs" -I{} sh -c 'g++ "$@" -c "{}" -o "'"$scratch"'/obj/$(basename "{}").o"' _ "${flags[@]}"
g++ "${flags[@]}" -I"$src/tests" "$src/tests/tiny_model_backends.cpp" "$src/embedded_test_models.cpp" \
  "$scratch"/obj/*.cpp.o -lfmt -lOpenCL -o "$scratch/tiny_model_backends"
"$scratch/tiny_model_backends"
echo "check-engine-includes: host/, fallback/, kernels/ build and run alone"
