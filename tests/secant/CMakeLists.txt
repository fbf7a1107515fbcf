spanbench_add_test(secant_test SOURCES secant_test.cpp LIBS spanbench_localizer spanbench_worlds)
spanbench_add_test(secant_sim_test
  SOURCES secant_sim_test.cpp
  LIBS spanbench_loop)
