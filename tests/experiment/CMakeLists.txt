spanbench_add_test(run_cli_test SOURCES run_cli_test.cpp grid_cli_test.cpp paper_cli_test.cpp LIBS yaml-cpp)
add_dependencies(run_cli_test spanbench)
spanbench_add_test(results_cli_test SOURCES results_cli_test.cpp LIBS yaml-cpp)
add_dependencies(results_cli_test spanbench)
