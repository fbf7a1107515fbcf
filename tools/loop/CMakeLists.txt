# spanbench_shard_inputs: what spanbench merge reads from a shard (report.json, run.json),
# checked; free of the closed loop's libraries, so the fuzz build has it too.
add_library(spanbench_shard_inputs STATIC src/shard_inputs.cpp)
target_include_directories(spanbench_shard_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spanbench_shard_inputs PUBLIC spanbench_common yaml-cpp)
spanbench_configure_target(spanbench_shard_inputs)
if(SPANBENCH_CHEAP_ROOMS_ONLY)
  return()
endif()

# spanbench_loop: the closed loop as typed calls (map, fly, localize, score, experiment, report,
# snapshots). The CLI and the tests link it; nothing here parses argv.
add_library(spanbench_loop
  src/experiment_cache.cpp
  src/experiment_config.cpp
  src/experiment_run.cpp
  src/grid.cpp
  src/frames.cpp
  src/json.cpp
  src/localize.cpp
  src/map.cpp
  src/map_truth.cpp
  src/method_variants.cpp
  src/paper_config.cpp
  src/paper_markdown.cpp
  src/progress.cpp
  src/bound.cpp
  src/bound_noise.cpp
  src/bound_summary.cpp
  src/integrity.cpp
  src/track_loss.cpp
  src/render_scan.cpp
  src/report.cpp
  src/report_markdown.cpp
  src/report_distribution.cpp
  src/report_merge.cpp
  src/report_summary.cpp
  src/snapshot.cpp
  src/tower_faces.cpp
  src/world_scan.cpp
)
target_include_directories(spanbench_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spanbench_loop PUBLIC spanbench_worlds spanbench_sim spanbench_localizer
                                            spanbench_render spanbench_plot spanbench_shard_inputs)
spanbench_configure_target(spanbench_loop)
