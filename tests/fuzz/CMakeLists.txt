# libFuzzer targets for the two loaders (clang only): scripts/fuzz.sh builds and runs them.
# Each compiles only its loader's sources, so that the build stays short.
set(fuzz_flags -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined,float-cast-overflow
               -fno-sanitize-recover=all)
set(cycle_csv_sources ${CMAKE_SOURCE_DIR}/model/cycles/cycle.cpp ${CMAKE_SOURCE_DIR}/model/files/input_file.cpp
                      ${CMAKE_SOURCE_DIR}/model/files/numeric_csv.cpp)
set(vehicle_json_sources ${CMAKE_SOURCE_DIR}/model/vehicles/vehicle_io.cpp ${CMAKE_SOURCE_DIR}/model/files/input_file.cpp
                         ${CMAKE_SOURCE_DIR}/host/atomic_write.cpp)
foreach(loader cycle_csv vehicle_json)
  add_executable(${loader}_fuzz ${loader}_fuzz.cpp ${${loader}_sources})
  target_include_directories(${loader}_fuzz PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/model
                                                    ${CMAKE_SOURCE_DIR}/kernels)
  target_link_libraries(${loader}_fuzz PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_options(${loader}_fuzz PRIVATE ${fuzz_flags})
  target_link_options(${loader}_fuzz PRIVATE ${fuzz_flags})
endforeach()
# Both in one build, side by side (scripts/fuzz.sh).
add_custom_target(fuzzers)
add_dependencies(fuzzers cycle_csv_fuzz vehicle_json_fuzz)
