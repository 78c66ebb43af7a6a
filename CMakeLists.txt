cmake_minimum_required(VERSION 3.21)  # find_program(NO_CACHE)
project(hevdp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Each target's files compiled in batches (CMake's unity build): the heavy
# headers (nlohmann/json, CLI11, fmt, Eigen) are parsed once per batch, not
# once per file, which takes about 40 % off a whole build. Sources with
# flags of their own (the vector builds of the lanes) stay apart. A
# developer's -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

# Bit identity with the OpenCL kernels: no contraction into FMA, no fast-math.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)
# The glue around the numerics (the application layer, the CLI, the export,
# the Python bindings) runs no hot loop: -O1 compiles it in about half the
# time of -O3. The test programs' own files (their checks, not the stages
# they check, which are the libraries') at -O0, in about 60 % of -O1's time.
# The engine, the models and their stages stay at the build type's level.
# The bits do not depend on it: no contraction and SSE2 arithmetic at every
# level (README, Floating point).
function(hevdp_glue target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()
function(hevdp_test_program target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O0>)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(OpenCL REQUIRED)
# --export-dp writes HDF5 through its C++ API (Debian: libhdf5-dev, the serial build).
# Off only for builds on machines that lack it (bench/gpu_check.sh): there
# --export-dp is refused before the solve, naming the option.
option(HEVDP_HDF5 "Build --export-dp (the HDF5 C++ API)" ON)
if(HEVDP_HDF5)
  find_package(HDF5 REQUIRED COMPONENTS CXX)
endif()

include(GNUInstallDirs)
include(cmake/hevdp_embed.cmake)
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS kernels/*.h kernels/*.cl)
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_kernels.cpp ${KERNEL_SOURCES})
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_p2_headers.cpp
  ${CMAKE_SOURCE_DIR}/model/p2/p2_physics.h
  ${CMAKE_SOURCE_DIR}/model/p2/p2_lanes.h)
# The series hybrid (model/shev/): its shared headers and its built-in data.
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_shev.cpp
  ${CMAKE_SOURCE_DIR}/model/shev/shev_physics.h
  ${CMAKE_SOURCE_DIR}/model/shev/shev_lanes.h
  ${CMAKE_SOURCE_DIR}/model/shev/shev-wltp3.json)

# The rooms' layering, enforced by the compiler: each library has its own
# room on its include path (build/rooms/<room>/<room> links to the source
# folder) and hands it up to the libraries that use it, never down, so that
# an include of a higher room fails to compile. The engine (host, fallback,
# kernels) sees only itself; the models (model) see the engine; the export
# (export) the engine; the application layer (app) the models and the
# export; the command line (cli) all of them. scripts/check-engine-includes.sh
# checks the engine a second way.
set(HEVDP_ROOMS_DIR ${CMAKE_BINARY_DIR}/rooms)
function(hevdp_room target room)
  file(MAKE_DIRECTORY ${HEVDP_ROOMS_DIR}/${room})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${room} ${HEVDP_ROOMS_DIR}/${room}/${room} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${HEVDP_ROOMS_DIR}/${room}>)
endfunction()

# The libraries are position independent so that the Python module (python/)
# can link them; installed as hevdp::engine and hevdp::p2 (cmake/install.cmake).
# Generic DP engine (host/) and its scalar reference stage (fallback/): no vehicle knowledge.
file(GLOB DP_SOURCES CONFIGURE_DEPENDS host/*.cpp fallback/*.cpp)
add_library(hevdp_dp STATIC ${DP_SOURCES} ${CMAKE_BINARY_DIR}/embedded_kernels.cpp)
foreach(room host fallback kernels)
  hevdp_room(hevdp_dp ${room})
endforeach()
target_include_directories(hevdp_dp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/kernels>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hevdp/detail>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hevdp/detail/kernels>)
target_link_libraries(hevdp_dp PUBLIC fmt::fmt OpenMP::OpenMP_CXX OpenCL::OpenCL)
# A model's shared header is compiled in its user's code too: the same
# floating-point rules there, or its reference and kernels part ways.
target_compile_options(hevdp_dp INTERFACE -ffp-contract=off -fno-fast-math)
target_compile_definitions(hevdp_dp PUBLIC
  CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_HPP_ENABLE_EXCEPTIONS)

# The built-in cycles (model/cycles/builtin_cycles.cpp), so that the binary needs no data files.
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_cycles.cpp
  ${CMAKE_SOURCE_DIR}/model/cycles/artemis_urban.csv
  ${CMAKE_SOURCE_DIR}/model/cycles/artemis_rural_road.csv
  ${CMAKE_SOURCE_DIR}/model/cycles/artemis_motorway_130.csv
  ${CMAKE_SOURCE_DIR}/model/cycles/artemis_motorway_150.csv
  ${CMAKE_SOURCE_DIR}/model/cycles/udds.csv)

# Vehicles, cycles and the p2 driveability problem.
file(GLOB MODEL_SOURCES CONFIGURE_DEPENDS model/*/*.cpp)
# The built-in vehicles and their study factors travel inside the binary.
hevdp_embed_sources(${CMAKE_BINARY_DIR}/embedded_vehicles.cpp
  ${CMAKE_SOURCE_DIR}/model/vehicles/p2-table1-em4hev.json
  ${CMAKE_SOURCE_DIR}/model/vehicles/p2-table1-parametric.json
  ${CMAKE_SOURCE_DIR}/model/vehicles/study_factors.json)
# The models' files and data (vehicles, cycles, file helpers, the studies'
# orchestration, the rules' and the series hybrid's data I/O) run no hot
# loop but are most of the models' build (nlohmann/json at -O3): compiled as
# glue, into the same library.
set(MODEL_GLUE_SOURCES ${MODEL_SOURCES})
list(FILTER MODEL_GLUE_SOURCES INCLUDE REGEX
     "/model/(vehicles|cycles|files|studies)/|/controller_rules\\.cpp$|/shev_data\\.cpp$")
list(REMOVE_ITEM MODEL_SOURCES ${MODEL_GLUE_SOURCES})
add_library(hevdp_model_glue OBJECT ${MODEL_GLUE_SOURCES})
add_library(hevdp_model STATIC ${MODEL_SOURCES} $<TARGET_OBJECTS:hevdp_model_glue>
  ${CMAKE_BINARY_DIR}/embedded_p2_headers.cpp ${CMAKE_BINARY_DIR}/embedded_shev.cpp
  ${CMAKE_BINARY_DIR}/embedded_cycles.cpp ${CMAKE_BINARY_DIR}/embedded_vehicles.cpp)
# The vectorized stage loops (fallback/line_lanes.hpp) need GCC to turn the
# shared headers' selects into vector blends: no errno from sqrt, no
# floating-point traps assumed (the code never reads the flags), no jump
# threading (it turns selects back into branches). None of these changes a
# result bit: IEEE + - * / sqrt and comparisons give the same values.
set(HEVDP_LINE_LANES_FLAGS -fno-math-errno -fno-trapping-math)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # clang (the sanitizer and fuzz builds) has no such flag
  list(APPEND HEVDP_LINE_LANES_FLAGS -fno-thread-jumps)
endif()
set_source_files_properties(model/p2/p2_line_lanes.cpp model/shev/shev_lanes.cpp
                            PROPERTIES COMPILE_OPTIONS "${HEVDP_LINE_LANES_FLAGS}")
hevdp_room(hevdp_model model)
target_link_libraries(hevdp_model PUBLIC hevdp_dp Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(hevdp_model_glue PRIVATE ${HEVDP_ROOMS_DIR}/model)
target_link_libraries(hevdp_model_glue PRIVATE hevdp_dp Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
hevdp_glue(hevdp_model_glue)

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

# The source revision for `hevdp --version` and the result folders, taken when
# CMake configures (reconfigure to refresh it); a tarball without .git says so.
set(hevdp_revision "unknown (not built from a git checkout)")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE git_describe
                  RESULT_VARIABLE git_failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT git_failed AND git_describe)
    set(hevdp_revision ${git_describe})
  endif()
  # A commit or checkout writes the reflog: configure again, so that the revision follows.
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE git_dir RESULT_VARIABLE git_failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT git_failed AND EXISTS ${git_dir}/logs/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_dir}/logs/HEAD)
  endif()
endif()
configure_file(cmake/build_info.cpp.in ${CMAKE_BINARY_DIR}/build_info.cpp @ONLY)

# The HDF5 export of a solution (docs/export.md): generic to the engine.
file(GLOB EXPORT_SOURCES CONFIGURE_DEPENDS export/*.cpp)
if(NOT HEVDP_HDF5)
  list(FILTER EXPORT_SOURCES EXCLUDE REGEX "dp_export_(writer|reader)\\.cpp$")
  list(APPEND EXPORT_SOURCES ${CMAKE_SOURCE_DIR}/export/without_hdf5/dp_export_unavailable.cpp)
endif()
add_library(hevdp_export STATIC ${EXPORT_SOURCES})
target_link_libraries(hevdp_export PUBLIC hevdp_dp)
hevdp_room(hevdp_export export)
if(HEVDP_HDF5)
  target_include_directories(hevdp_export PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(hevdp_export PRIVATE ${HDF5_DEFINITIONS})
  target_link_libraries(hevdp_export PUBLIC ${HDF5_LIBRARIES})
endif()
hevdp_glue(hevdp_export)
# The application layer: typed requests in, results in memory out (app/run_requests.hpp),
# for every front end.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX ".*/process_group_mpi\\.cpp$")
add_library(hevdp_app STATIC ${APP_SOURCES} ${CMAKE_BINARY_DIR}/build_info.cpp)
target_link_libraries(hevdp_app PUBLIC hevdp_model hevdp_export)
hevdp_room(hevdp_app app)
hevdp_glue(hevdp_app)
# The command line: CLI11 options bound to the requests, files and tables written.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(FILTER CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(hevdp_cli STATIC ${CLI_SOURCES})
set_target_properties(hevdp_dp hevdp_model hevdp_model_glue hevdp_export hevdp_app hevdp_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hevdp_cli PUBLIC hevdp_app CLI11::CLI11)
hevdp_room(hevdp_cli cli)
hevdp_glue(hevdp_cli)
target_compile_definitions(hevdp_cli PRIVATE
  HEVDP_PYTHON="${plot_python}" HEVDP_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/plot/hevdp_plot.py")
add_executable(hevdp cli/main.cpp)
target_link_libraries(hevdp PRIVATE hevdp_cli)
# MPI reaches only the process group and main(): the rest compiles the same
# with and without it (so a compiler cache serves both builds).
if(HEVDP_WITH_MPI)
  add_library(hevdp_mpi STATIC app/process_group_mpi.cpp)
  target_link_libraries(hevdp_mpi PUBLIC hevdp_app MPI::MPI_CXX)
  target_compile_definitions(hevdp_mpi PUBLIC HEVDP_WITH_MPI)
  target_link_libraries(hevdp PRIVATE hevdp_mpi)
  # The program as a build without MPI makes it (scripts/check-without-mpi.sh).
  add_executable(hevdp-single-process cli/main.cpp)
  target_link_libraries(hevdp-single-process PRIVATE hevdp_cli)
endif()
# Writes model/vehicles/*.json from the generators and ../shared/data.
add_executable(hevdp-make-vehicles tools/make_vehicles.cpp)
target_link_libraries(hevdp-make-vehicles PRIVATE hevdp_model)
# Writes model/shev/shev-wltp3.json from ../shared/data/shev.
add_executable(hevdp-make-shev-data tools/make_shev_data.cpp)
target_link_libraries(hevdp-make-shev-data PRIVATE hevdp_model)
if(HEVDP_WITH_MPI)
  set(mpi_state ON)
else()
  set(mpi_state OFF)
endif()
message(STATUS "hevdp ${PROJECT_VERSION} (revision ${hevdp_revision}): MPI ${mpi_state}, plot interpreter ${plot_python}")

include(cmake/install.cmake)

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

# The Python module (python/): AUTO builds it when pybind11 and a Python with
# its headers are found.
set(HEVDP_PYTHON_MODULE AUTO CACHE STRING "Build the Python module: AUTO, ON (required) or OFF")
set_property(CACHE HEVDP_PYTHON_MODULE PROPERTY STRINGS AUTO ON OFF)
if(NOT HEVDP_PYTHON_MODULE STREQUAL "OFF")
  add_subdirectory(python)
endif()

# The MATLAB/Octave front end (matlab/, docs/matlab.md): AUTO builds Octave's
# MEX when mkoctfile is found; HEVDP_MATLAB_MEX=ON builds MATLAB's.
set(HEVDP_OCTAVE_MEX AUTO CACHE STRING "Build the Octave MEX front end: AUTO, ON (required) or OFF")
set_property(CACHE HEVDP_OCTAVE_MEX PROPERTY STRINGS AUTO ON OFF)
option(HEVDP_MATLAB_MEX "Build the MEX front end for MATLAB (needs MATLAB)" OFF)
add_subdirectory(matlab)
