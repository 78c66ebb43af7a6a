# `cmake --install`: the hevdp program, the libraries as hevdp::engine (the
# generic DP engine and its backends) and hevdp::p2 (vehicles, cycles, the p2
# problem, solves, studies and tuning), their headers and the CMake package
# (find_package(hevdp CONFIG REQUIRED); docs/api.md).
include(CMakePackageConfigHelpers)

set_target_properties(hevdp_dp PROPERTIES EXPORT_NAME engine OUTPUT_NAME hevdp_engine)
set_target_properties(hevdp_model PROPERTIES EXPORT_NAME p2 OUTPUT_NAME hevdp_p2)
add_library(hevdp::engine ALIAS hevdp_dp)
add_library(hevdp::p2 ALIAS hevdp_model)

# The public headers are include/hevdp/engine.hpp, p2.hpp and shev.hpp;
# the others are what those include, installed so that they compile.
set(HEVDP_ENGINE_HEADERS
  host/backend.hpp host/dp_grid.hpp host/dp_memory_estimate.hpp host/dp_memory_layout.hpp host/dp_model.hpp
  host/dp_policy_store.hpp host/dp_problem.hpp host/dp_solver.hpp host/dp_stop.hpp host/dp_value_array.hpp host/input_error.hpp
  host/opencl_stage.hpp host/opencl_stage_kernels.hpp host/opencl_device.hpp host/opencl_device_info.hpp host/opencl_options.hpp host/progress_relay.hpp
  fallback/reference_stage.hpp fallback/shared_header_model.hpp fallback/line_lanes.hpp fallback/line_stage.hpp fallback/prepared_controls.hpp
  fallback/stage_counters.hpp fallback/structure_aware_stage.hpp fallback/plane_lanes.hpp fallback/plane_stage.hpp
  kernels/dp_common.h kernels/dp_lanes.h)
set(HEVDP_P2_HEADERS
  model/builtin_cycles.hpp model/builtin_vehicles.hpp model/cycle.hpp model/errors.hpp model/p2_lanes.h
  model/p2_model.hpp model/p2_params.hpp model/p2_physics.h model/p2_problem.hpp model/p2_results.hpp model/p2_solve.hpp
  model/p2_study.hpp model/p2_tuning.hpp model/vehicle.hpp model/vehicle_io.hpp
  model/shev/shev_data.hpp model/shev/shev_lanes.h model/shev/shev_model.hpp model/shev/shev_physics.h
  model/shev/shev_problem.hpp model/shev/shev_solve.hpp)
foreach(header ${HEVDP_ENGINE_HEADERS} ${HEVDP_P2_HEADERS})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hevdp/${dir} COMPONENT devel)
endforeach()
install(FILES include/hevdp/engine.hpp include/hevdp/p2.hpp include/hevdp/shev.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hevdp
        COMPONENT devel)

install(TARGETS hevdp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `hevdp plot` and `study --report` run these (cli/plot_runner.cpp looks beside the program).
install(FILES plot/hevdp_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hevdp/plot)
install(DIRECTORY plot/hevdp_figures DESTINATION ${CMAKE_INSTALL_DATADIR}/hevdp/plot FILES_MATCHING PATTERN "*.py")
install(TARGETS hevdp_dp hevdp_model EXPORT hevdpTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)
set(HEVDP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hevdp)
install(EXPORT hevdpTargets NAMESPACE hevdp:: DESTINATION ${HEVDP_CMAKE_DIR} COMPONENT devel)
configure_package_config_file(cmake/hevdpConfig.cmake.in ${CMAKE_BINARY_DIR}/hevdpConfig.cmake
                              INSTALL_DESTINATION ${HEVDP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hevdpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hevdpConfig.cmake ${CMAKE_BINARY_DIR}/hevdpConfigVersion.cmake
              cmake/hevdp_embed.cmake cmake/embed_sources.cmake
        DESTINATION ${HEVDP_CMAKE_DIR} COMPONENT devel)
