spanbench_add_test(sim_lidar_test SOURCES lidar_test.cpp wire_test.cpp LIBS spanbench_sim)
