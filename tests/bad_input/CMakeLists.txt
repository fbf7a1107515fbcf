# The bad-input corpus: every class of malformed config, data file, command line and output
# ends with exit 2 and one line naming file and key (or option), or exit 3 naming the path for
# an output that cannot be written; the readers on truncated and lying files in process.
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
spanbench_add_test(bad_input_readers_test SOURCES readers_test.cpp
                   LIBS spanbench_sim spanbench_localizer pcl_io pcl_common)
target_include_directories(bad_input_readers_test PRIVATE ${PCL_INCLUDE_DIRS})
spanbench_add_test(bad_input_cli_test SOURCES config_cases_test.cpp data_cases_test.cpp
                   output_cases_test.cpp force_cases_test.cpp LIBS spanbench_sim spanbench_localizer)
add_dependencies(bad_input_cli_test spanbench)
