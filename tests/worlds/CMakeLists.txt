if(SPANBENCH_CHEAP_ROOMS_ONLY)
  # recipe_test runs the CLI, which the cheap (sanitizer) build does not build.
  spanbench_add_test(worlds_test
    SOURCES catenary_test.cpp conductor_state_test.cpp generator_test.cpp sampler_test.cpp
      vegetation_test.cpp
    LIBS spanbench_worlds)
  return()
endif()
spanbench_add_test(worlds_test
  SOURCES catenary_test.cpp conductor_state_test.cpp generator_test.cpp recipe_test.cpp
    sampler_test.cpp
    vegetation_test.cpp
  LIBS spanbench_worlds)
add_dependencies(worlds_test spanbench)
