spanbench_add_test(secant_test SOURCES secant_test.cpp LIBS spanbench_localizer spanbench_worlds)
spanbench_add_test(secant_sim_test
  SOURCES secant_sim_test.cpp
  LIBS spanbench_loop)
spanbench_add_test(secant_keyframe_test
  SOURCES secant_keyframe_test.cpp secant_tilt_test.cpp
  LIBS spanbench_localizer)
# secant_keyframe_test.cpp also tests an internal piece (the towers from the map).
target_include_directories(secant_keyframe_test PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)
