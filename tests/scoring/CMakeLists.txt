spanbench_add_test(scoring_test SOURCES scoring_test.cpp LIBS spanbench_sim)
