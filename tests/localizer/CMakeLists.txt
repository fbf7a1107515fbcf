spanbench_add_test(localizer_test
  SOURCES csm_test.cpp wire_fit_test.cpp map_builder_test.cpp map_clouds_test.cpp methods_test.cpp
          cli_test.cpp imu_bias_test.cpp config_test.cpp max_grid_test.cpp degeneracy_test.cpp
          spatial_hash_test.cpp map_towers_test.cpp wire_trim_test.cpp
  LIBS spanbench_localizer spanbench_worlds)
# max_grid_test.cpp tests an internal piece of the matcher.
target_include_directories(localizer_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)

# Packaging: an outside project finds the installed spanbench and links spanbench::localizer.
add_test(NAME localizer_install_outside_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/outside_project
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)

# Closed loop on simulated flights (links sim and worlds; the library itself does not).
# The map builder on sampled worlds: one test per drawn world.
spanbench_add_test(localizer_map_sampled_test
  SOURCES map_sampled_worlds_test.cpp
  LIBS spanbench_loop
  LABELS slow)

spanbench_add_test(localizer_sim_test
  SOURCES sim_loop_test.cpp map_worlds_test.cpp imu_bias_sim_test.cpp
  LIBS spanbench_loop)
