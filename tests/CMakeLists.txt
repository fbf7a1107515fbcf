include(GoogleTest)

# spanbench_add_test(<name> SOURCES ... LIBS ... [LABELS slow]): one GoogleTest executable, tests
# registered with ctest one by one. Tests run from the source root so they can read presets and
# configs. `slow` marks the minute-long closed loops: `ctest -LE slow` is the inner loop.
function(spanbench_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SPANBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET spanbench)
    target_compile_definitions(${name} PRIVATE SPANBENCH_CLI="$<TARGET_FILE:spanbench>")
  endif()
  spanbench_configure_target(${name})
  if(ARG_LABELS)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(common)
add_subdirectory(worlds)
add_subdirectory(sim)
if(SPANBENCH_CHEAP_ROOMS_ONLY)
  return()
endif()
add_subdirectory(scoring)
add_subdirectory(render)
add_subdirectory(localizer)
add_subdirectory(secant)
add_subdirectory(loop)
add_subdirectory(experiment)
add_subdirectory(secant_plus)
add_subdirectory(lio)
add_subdirectory(bad_input)
add_subdirectory(python)

# The documentation's promises (tools/check-docs): relative links and *.md references resolve,
# README.md within its limits and its headline tables equal to the pages tools/run results wrote.
add_test(NAME docs_check COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check-docs)
