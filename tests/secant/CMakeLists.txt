spanbench_add_test(secant_test SOURCES secant_test.cpp LIBS spanbench_localizer)
spanbench_add_test(secant_sim_test
  SOURCES secant_sim_test.cpp ${PROJECT_SOURCE_DIR}/tools/cli/flight_adapter.cpp
  LIBS spanbench_localizer spanbench_sim spanbench_worlds)
target_include_directories(secant_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
