# The spanbench CLI: thin subcommands over the room libraries.
add_subdirectory(render)
add_subdirectory(plot)
add_executable(spanbench
  cli/main.cpp
  cli/args.cpp
  cli/world_cmd.cpp
  cli/experiment_config.cpp
  cli/experiment_report.cpp
  cli/experiment_run.cpp
  cli/run_cmd.cpp
  cli/fly_cmd.cpp
  cli/bench_cmd.cpp
  cli/bench_sim_cmd.cpp
  cli/score_cmd.cpp
)
target_include_directories(spanbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(spanbench PRIVATE spanbench_worlds spanbench_sim)
spanbench_configure_target(spanbench)
target_sources(spanbench PRIVATE cli/render_cmd.cpp cli/render_flight.cpp cli/plot_cmd.cpp
                                 cli/bench_render_cmd.cpp cli/render_scan.cpp cli/snapshot.cpp)
target_link_libraries(spanbench PRIVATE spanbench_render spanbench_plot)
target_sources(spanbench PRIVATE cli/map_cmd.cpp cli/map_truth.cpp cli/localize_cmd.cpp
                                 cli/flight_adapter.cpp cli/bench_localizer_cmd.cpp)
target_link_libraries(spanbench PRIVATE spanbench_localizer)
