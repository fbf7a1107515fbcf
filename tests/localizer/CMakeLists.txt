spanbench_add_test(localizer_test
  SOURCES csm_test.cpp wire_fit_test.cpp map_builder_test.cpp methods_test.cpp
  LIBS spanbench_localizer)
# The synthetic flight generator is shared with `spanbench bench localizer`.
target_include_directories(localizer_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
