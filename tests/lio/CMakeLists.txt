# lio: the plane test, the k-nearest search, the iterated update and the deskew (internal
# pieces of the library) on analytic scenes.
spanbench_add_test(lio_test
  SOURCES map_test.cpp update_test.cpp deskew_test.cpp config_test.cpp
  LIBS spanbench_localizer)
target_include_directories(lio_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)
# lio in the closed loop on a simulated flight of the default world.
spanbench_add_test(lio_sim_test
  SOURCES flight_test.cpp
  LIBS spanbench_loop
  LABELS slow)
target_include_directories(lio_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)
