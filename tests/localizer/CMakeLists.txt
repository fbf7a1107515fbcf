spanbench_add_test(localizer_test
  SOURCES csm_test.cpp
  LIBS spanbench_localizer)
