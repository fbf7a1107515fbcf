# tools/: the renderer and plots, the closed-loop library, the spanbench CLI (thin wrappers).
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(loop)
add_executable(spanbench
  cli/main.cpp
  cli/args.cpp
  cli/bench_cmd.cpp
  cli/bench_localizer_cmd.cpp
  cli/bench_render_cmd.cpp
  cli/bench_sim_cmd.cpp
  cli/bound_cmd.cpp
  cli/clean_cmd.cpp
  cli/export_cmd.cpp
  cli/export_view.cpp
  cli/flight_input.cpp
  cli/fly_cmd.cpp
  cli/localize_cmd.cpp
  cli/map_cmd.cpp
  cli/output_claim.cpp
  cli/plot_cmd.cpp
  cli/render_cmd.cpp
  cli/render_options.cpp
  cli/run_cmd.cpp
  cli/score_cmd.cpp
  cli/world_cmd.cpp
)
target_include_directories(spanbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_definitions(spanbench PRIVATE SPANBENCH_VERSION="${PROJECT_VERSION}"
  SPANBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPANBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(spanbench PRIVATE spanbench_loop spanbench_rosbag spanbench_mcap)
spanbench_configure_target(spanbench)

# `cmake --install build [--prefix P]`: the CLI, and the configs and world presets it finds from
# any folder in P/share/spanbench (tools/cli/main.cpp, SetDataRoots).
# The localizer library installs itself into lib/ (localizer/CMakeLists.txt).
set_target_properties(spanbench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS spanbench RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION share/spanbench)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/worlds/presets DESTINATION share/spanbench/worlds)

# The Python module (tools/python; SPANBENCH_WITH_PYTHON). Its results reach tests/python.
add_subdirectory(python)
if(SPANBENCH_PYTHON_BUILT)  # spanbench run hands experiments with python: methods to it
  target_compile_definitions(spanbench PRIVATE
    SPANBENCH_PYTHON_EXECUTABLE="${SPANBENCH_PYTHON_EXECUTABLE}"
    SPANBENCH_PYTHON_INSTALL_DIR="${SPANBENCH_PYTHON_INSTALL_DIR}")
endif()
set(SPANBENCH_PYTHON_BUILT ${SPANBENCH_PYTHON_BUILT} PARENT_SCOPE)
set(SPANBENCH_PYTHON_EXECUTABLE ${SPANBENCH_PYTHON_EXECUTABLE} PARENT_SCOPE)
set(SPANBENCH_PYTHON_PATH ${SPANBENCH_PYTHON_PATH} PARENT_SCOPE)
