spanbench_add_test(localizer_test
  SOURCES csm_test.cpp wire_fit_test.cpp map_builder_test.cpp
  LIBS spanbench_localizer)
