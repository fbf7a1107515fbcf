# secant_plus: Jacobians and filter on analytic catenaries (internal pieces of the library).
spanbench_add_test(secant_plus_test
  SOURCES jacobian_test.cpp filter_test.cpp config_test.cpp wire_index_test.cpp
          tower_planes_cloud_test.cpp tower_search_test.cpp level_planes_test.cpp
  LIBS spanbench_localizer)
target_include_directories(secant_plus_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)
# secant_plus on sampled worlds (realistic, no start hold, both maps): one test per world.
spanbench_add_test(secant_plus_any_world_test
  SOURCES any_world_test.cpp
  LIBS spanbench_loop
  LABELS slow)
# Closed loop and consistency on simulated flights.
spanbench_add_test(secant_plus_sim_test
  SOURCES flight_test.cpp map_offset_test.cpp shape_test.cpp
  LIBS spanbench_loop
  LABELS slow)
target_include_directories(secant_plus_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)
