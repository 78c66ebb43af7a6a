find_package(GTest REQUIRED)
include(GoogleTest)

# Shared data lives beside the project; tests fail (not skip) when it is missing.
set(HEVDP_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with the shared test data")

# The tests' own model, embedded for the OpenCL build like the real ones.
hevdp_embed_sources(${CMAKE_CURRENT_BINARY_DIR}/embedded_test_models.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/integrator_model.h
  ${CMAKE_CURRENT_SOURCE_DIR}/min_energy_model.h
  ${CMAKE_CURRENT_SOURCE_DIR}/plane_model.h
  ${CMAKE_CURRENT_SOURCE_DIR}/plane_lanes.h)
# The plane-form test model's vector loops, built as a model's (CMakeLists.txt).
add_library(hevdp_test_models STATIC ${CMAKE_CURRENT_BINARY_DIR}/embedded_test_models.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plane_model_lanes.cpp)
target_link_libraries(hevdp_test_models PUBLIC hevdp_dp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/plane_model_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "${HEVDP_LINE_LANES_FLAGS}")

# The brute-force oracle (tests/oracle): its own target, linked to nothing of
# the project, so that it cannot include the shared physics or the DP headers
# it is meant to check; oracle_brute_force_test compares the solver with it.
add_library(hevdp_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/oracle/p2_brute_force.cpp)
target_link_libraries(hevdp_oracle PRIVATE nlohmann_json::nlohmann_json)

# The test programs of the application layer and the CLI link those; the
# others link the models and the engine alone (so that the sanitizer's build,
# scripts/sanitize.sh, compiles no more than what it runs).
set(tests_of_the_application app_request_test cli_test dp_export_test input_error_test output_dir_test report_test
    shev_conditions_test)
# Test programs whose own files instantiate the stages' templates and run
# them on real grids (the full-grid reference above all): at -O0 the whole
# suite took 12 minutes instead of 6.7 on 2 cores; -O1 runs them as fast as -O3.
set(tests_that_instantiate_stages checkpoint_test impossible_stages_test opencl_test p2_solve_test plane_stage_test
    shev_test structure_aware_test)
# Off in the sanitizer's build: it runs none of the tests that run the program.
option(HEVDP_TESTS_BUILD_PROGRAM "Build the hevdp program with the test programs (some run it)" ON)

# What a test program's own files are compiled with: the libraries, where the
# data and the programs are, and the optimisation level (`level`: glue or
# test_program, CMakeLists.txt).
function(hevdp_test_settings target level)
  target_link_libraries(${target} PRIVATE hevdp_model hevdp_test_models GTest::gtest_main)
  if(level STREQUAL "glue")
    hevdp_glue(${target})
  else()
    hevdp_test_program(${target})
  endif()
  target_compile_definitions(${target} PRIVATE
    HEVDP_SHARED_DATA="${HEVDP_SHARED_DATA}"
    HEVDP_BINARY="$<TARGET_FILE:hevdp>"
    HEVDP_MAKE_VEHICLES="$<TARGET_FILE:hevdp-make-vehicles>"
    HEVDP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # A precompiled header that does not fit (other flags) is parsed as text: say so.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Winvalid-pch>)
endfunction()

# The headers of tests/test_pch.hpp, precompiled once per level and reused by
# every test program of that level: they took more than half of each
# program's build. (The levels differ in Release builds only.)
set(test_levels test_program)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  list(APPEND test_levels glue)
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "// The owner of the tests' precompiled header.\n")
foreach(level ${test_levels})
  add_library(hevdp_${level}_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  hevdp_test_settings(hevdp_${level}_pch ${level})
  target_precompile_headers(hevdp_${level}_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_pch.hpp)
endforeach()

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT HEVDP_HDF5)
  # A build without the export (CMakeLists.txt) has nothing for these to read.
  message(STATUS "HEVDP_HDF5=OFF: the export's tests (dp_export_test, dp_export_h5py, dp_export_octave) are not built")
  list(FILTER TEST_SOURCES EXCLUDE REGEX "/dp_export_test\\.cpp$")
endif()
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name IN_LIST tests_of_the_application)
    target_link_libraries(${name} PRIVATE hevdp_cli)
  endif()
  # analytic_optimum_test's model and stages are compiled in its own file, and
  # it solves large grids with them: the build type's level.
  if(name STREQUAL "analytic_optimum_test")
    target_link_libraries(${name} PRIVATE hevdp_model hevdp_test_models GTest::gtest_main)
  else()
    set(level test_program)
    if(name IN_LIST tests_that_instantiate_stages AND "glue" IN_LIST test_levels)
      set(level glue)
    endif()
    hevdp_test_settings(${name} ${level})
    target_precompile_headers(${name} REUSE_FROM hevdp_${level}_pch)
  endif()
  if(HEVDP_TESTS_BUILD_PROGRAM)
    add_dependencies(${name} hevdp hevdp-make-vehicles)
  endif()
  if(name STREQUAL "cli_test" AND HEVDP_WITH_MPI)
    target_compile_definitions(${name} PRIVATE HEVDP_WITH_MPI)  # the hevdp binary runs under mpirun
  endif()
  if(name STREQUAL "oracle_brute_force_test")
    target_link_libraries(${name} PRIVATE hevdp_oracle)
  endif()
  if(name STREQUAL "controller_test")
    # Its tests read one Artemis study and the rules fitted on it: made once
    # (controller_fixture below), not once per test process.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED controller_study
                         ENVIRONMENT HEVDP_CONTROLLER_FIXTURE=${CMAKE_CURRENT_BINARY_DIR}/controller_fixture)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# One target for a chosen set of test programs, so that one build compiles
# them side by side (`cmake --build --target a b` builds one target after
# the other): scripts/sanitize.sh names the ones it runs.
set(HEVDP_TEST_PROGRAM_SET "" CACHE STRING "The test programs the target test_program_set builds")
if(HEVDP_TEST_PROGRAM_SET)
  add_custom_target(test_program_set)
  add_dependencies(test_program_set ${HEVDP_TEST_PROGRAM_SET})
endif()

# The tiny model through every backend (reference, cpu, opencl: the same
# bits), linked against the engine alone: hevdp_dp and the tests' models,
# whose include paths hold no room above the engine's (CMakeLists.txt).
add_executable(engine_only_tiny_model ${CMAKE_CURRENT_SOURCE_DIR}/engine_only/tiny_model_backends.cpp)
target_include_directories(engine_only_tiny_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_only_tiny_model PRIVATE hevdp_test_models)
hevdp_test_program(engine_only_tiny_model)
add_test(NAME engine_only_tiny_model COMMAND engine_only_tiny_model)

set(controller_fixture ${CMAKE_CURRENT_BINARY_DIR}/controller_fixture)
add_test(NAME controller_fixture
         COMMAND sh -c "rm -rf '${controller_fixture}' && '$<TARGET_FILE:hevdp>' study --backend cpu -q --mission artemis --out '${controller_fixture}/dp' && '$<TARGET_FILE:hevdp>' controller fit -q --from '${controller_fixture}/dp' --out '${controller_fixture}/rules'")
set_tests_properties(controller_fixture PROPERTIES FIXTURES_SETUP controller_study TIMEOUT 900)

# The figure and report generator's own tests (plot/tests, Python unittest).
add_test(NAME plot_unittests
         COMMAND ${plot_python} -m unittest discover -s ${CMAKE_SOURCE_DIR}/plot/tests -t ${CMAKE_SOURCE_DIR}/plot)
set_tests_properties(plot_unittests PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# The bad-input corpus against the built binary (tests/bad_inputs/cases.txt).
add_test(NAME bad_input_corpus
         COMMAND ${plot_python} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_corpus.py
                 --hevdp $<TARGET_FILE:hevdp> --cases ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases.txt
                 --data ${HEVDP_SHARED_DATA}/cycles --vehicle ${CMAKE_SOURCE_DIR}/model/vehicles/p2-table1-em4hev.json)
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

if(HEVDP_HDF5)
  # --export-dp read back with h5py (Debian's python3-h5py; missing, the test fails):
  # tests/dp_export/check_h5py.py, with dp_export_dump writing the solver's own arrays of one stage.
  add_executable(dp_export_dump ${CMAKE_CURRENT_SOURCE_DIR}/dp_export/dump_stage.cpp)
  target_link_libraries(dp_export_dump PRIVATE hevdp_cli)
  hevdp_test_program(dp_export_dump)
  add_test(NAME dp_export_h5py COMMAND ${plot_python} ${CMAKE_CURRENT_SOURCE_DIR}/dp_export/check_h5py.py -v)
  set_tests_properties(dp_export_h5py PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONDONTWRITEBYTECODE=1;HEVDP_BINARY=$<TARGET_FILE:hevdp>;DP_EXPORT_DUMP=$<TARGET_FILE:dp_export_dump>;HEVDP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  # ... and with Octave's own HDF5 reader (Debian's octave; missing, the test fails).
  add_test(NAME dp_export_octave COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dp_export/check_octave.sh)
  set_tests_properties(dp_export_octave PROPERTIES TIMEOUT 300 ENVIRONMENT
    "HEVDP_BINARY=$<TARGET_FILE:hevdp>;DP_EXPORT_DUMP=$<TARGET_FILE:dp_export_dump>")
endif()
