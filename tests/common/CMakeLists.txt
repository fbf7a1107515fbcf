spanbench_add_test(common_test SOURCES config_reader_test.cpp output_claims_test.cpp
                   LIBS spanbench_common)
# The data readers in process (PCD, TUM, imu.csv, map.yaml + towers.pcd, world.yaml + .ply):
# the prior map's reader is spanbench_map_io in the cheap (sanitizer) build.
if(SPANBENCH_CHEAP_ROOMS_ONLY)
  set(SPANBENCH_MAP_IO_LIB spanbench_map_io)
else()
  set(SPANBENCH_MAP_IO_LIB spanbench_localizer)
endif()
spanbench_add_test(common_data_readers_test SOURCES data_readers_test.cpp
                   LIBS spanbench_sim spanbench_worlds ${SPANBENCH_MAP_IO_LIB})
