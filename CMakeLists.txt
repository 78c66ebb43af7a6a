cmake_minimum_required(VERSION 3.21)  # find_program(NO_CACHE)
project(hevdp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Bit identity with the OpenCL kernels: no contraction into FMA, no fast-math.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(OpenCL REQUIRED)

# Embeds source files into a generated C++ file (see cmake/embed_sources.cmake).
function(hevdp_embed_sources out)
  string(REPLACE ";" "|" files "${ARGN}")  # a list would split into several arguments
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} "-DOUT=${out}" "-DFILES=${files}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_sources.cmake
    VERBATIM
    DEPENDS ${ARGN} ${CMAKE_SOURCE_DIR}/cmake/embed_sources.cmake
    COMMENT "Embedding kernel sources")
endfunction()
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_kernels.cpp
  ${CMAKE_SOURCE_DIR}/kernels/dp_common.h
  ${CMAKE_SOURCE_DIR}/kernels/dp_lanes.h
  ${CMAKE_SOURCE_DIR}/kernels/dp_vector_lanes.h
  ${CMAKE_SOURCE_DIR}/kernels/bellman_stage.cl
  ${CMAKE_SOURCE_DIR}/model/p2_physics.h
  ${CMAKE_SOURCE_DIR}/model/p2_lanes.h)

# Generic DP engine (host/) and its scalar reference stage (fallback/): no vehicle knowledge.
file(GLOB DP_SOURCES CONFIGURE_DEPENDS host/*.cpp fallback/*.cpp)
add_library(hevdp_dp STATIC ${DP_SOURCES} ${CMAKE_BINARY_DIR}/embedded_kernels.cpp)
target_include_directories(hevdp_dp PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/kernels)
target_link_libraries(hevdp_dp PUBLIC fmt::fmt OpenMP::OpenMP_CXX OpenCL::OpenCL)
target_compile_definitions(hevdp_dp PUBLIC
  CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)

# Vehicles, cycles and the p2 driveability problem.
file(GLOB MODEL_SOURCES CONFIGURE_DEPENDS model/*.cpp)
add_library(hevdp_model STATIC ${MODEL_SOURCES})
# The vectorized stage loops (fallback/line_lanes.hpp) need GCC to turn the
# shared headers' selects into vector blends: no errno from sqrt, no
# floating-point traps assumed (the code never reads the flags), no jump
# threading (it turns selects back into branches). None of these changes a
# result bit: IEEE + - * / sqrt and comparisons give the same values.
set(HEVDP_LINE_LANES_FLAGS -fno-math-errno -fno-trapping-math)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang (the sanitizer and fuzz builds) has no such flag
  list(APPEND HEVDP_LINE_LANES_FLAGS -fno-thread-jumps)
endif()
set_source_files_properties(model/p2_line_lanes.cpp PROPERTIES COMPILE_OPTIONS "${HEVDP_LINE_LANES_FLAGS}")
target_include_directories(hevdp_model PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(hevdp_model PUBLIC hevdp_dp Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)

# MPI spreads sweeps, tunings and studies over processes (mpirun -n N hevdp ...);
# without it hevdp builds and runs as a single process.
set(HEVDP_MPI AUTO CACHE STRING "Build with MPI: AUTO (when found), ON (required) or OFF")
set_property(CACHE HEVDP_MPI PROPERTY STRINGS AUTO ON OFF)
if(HEVDP_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(HEVDP_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
endif()
set(HEVDP_WITH_MPI ${MPI_CXX_FOUND})

# Figures and reports: plot/hevdp_plot.py needs a Python 3 with matplotlib.
# Debian's python3-matplotlib lives with /usr/bin/python3, which need not be the
# first python3 on PATH, so look for one that imports it.
set(HEVDP_PYTHON "" CACHE FILEPATH "Python 3 interpreter with matplotlib for hevdp plot")
if(NOT HEVDP_PYTHON)
  foreach(candidate /usr/bin/python3 python3)
    find_program(python_candidate NAMES ${candidate} NO_CACHE)
    if(python_candidate)
      execute_process(COMMAND ${python_candidate} -c "import matplotlib, markdown"
                      RESULT_VARIABLE import_failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT import_failed)
        set(HEVDP_PYTHON ${python_candidate} CACHE FILEPATH "" FORCE)
        break()
      endif()
    endif()
    unset(python_candidate)
  endforeach()
endif()
if(NOT HEVDP_PYTHON)
  message(WARNING "no Python 3 with matplotlib and markdown found: `hevdp plot` will fail "
                  "(scripts/install-deps.sh installs python3-matplotlib and python3-markdown)")
  set(plot_python python3)
else()
  set(plot_python ${HEVDP_PYTHON})
endif()

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(FILTER CLI_SOURCES EXCLUDE REGEX ".*/(main|process_group_mpi)\\.cpp$")
add_library(hevdp_cli STATIC ${CLI_SOURCES})
target_link_libraries(hevdp_cli PUBLIC hevdp_model CLI11::CLI11)
target_compile_definitions(hevdp_cli PRIVATE
  HEVDP_PYTHON="${plot_python}" HEVDP_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/plot/hevdp_plot.py")
if(HEVDP_WITH_MPI)
  target_sources(hevdp_cli PRIVATE cli/process_group_mpi.cpp)
  target_link_libraries(hevdp_cli PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hevdp_cli PUBLIC HEVDP_WITH_MPI)
endif()
add_executable(hevdp cli/main.cpp)
target_link_libraries(hevdp PRIVATE hevdp_cli)
message(STATUS "hevdp: MPI ${HEVDP_WITH_MPI}, plot interpreter ${plot_python}")

option(HEVDP_BUILD_TESTS "Build the GoogleTest suite" ON)
if(HEVDP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# libFuzzer targets of the cycle and vehicle loaders: clang only (scripts/fuzz.sh).
option(HEVDP_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(HEVDP_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

option(HEVDP_BUILD_BENCH "Build the Google Benchmark programs" ON)
if(HEVDP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
