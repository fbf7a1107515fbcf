spanbench_add_test(loop_test
  SOURCES json_test.cpp flight_source_test.cpp bound_test.cpp bound_noise_test.cpp
          bound_map_test.cpp grid_test.cpp
          summary_test.cpp
          map_noise_test.cpp experiment_config_test.cpp shard_inputs_test.cpp
          paper_test.cpp score_window_test.cpp integrity_test.cpp progress_test.cpp
          track_loss_test.cpp distribution_test.cpp
  LIBS spanbench_loop)
target_include_directories(loop_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/loop/src)
# Every method on every world and flight preset (a test per preset, so ctest runs them in
# parallel).
spanbench_add_test(presets_test
  SOURCES presets_test.cpp
  LIBS spanbench_loop)
# The bound against an efficient filter of its own model on the simulator's returns, over
# seeds (Monte Carlo).
spanbench_add_test(bound_validation_test
  SOURCES bound_validation_test.cpp
  LIBS spanbench_loop
  LABELS slow)
target_include_directories(bound_validation_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/loop/src)
