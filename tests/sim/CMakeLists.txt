spanbench_add_test(sim_lidar_test SOURCES lidar_test.cpp scene_test.cpp wire_test.cpp
                   footprint_bound_test.cpp LIBS spanbench_sim)
spanbench_add_test(sim_flight_test SOURCES flight_test.cpp imu_test.cpp flight_sampler_test.cpp
                   LIBS spanbench_sim)
spanbench_add_test(sim_recording_test SOURCES recording_test.cpp LIBS spanbench_sim)
spanbench_add_test(sim_returns_test SOURCES return_effects_test.cpp canopy_test.cpp
                   LIBS spanbench_sim)
spanbench_add_test(sim_sensor_faults_test SOURCES scan_seam_test.cpp atmosphere_test.cpp
                   LIBS spanbench_sim)
# The MCAP reader in process: also in the sanitizer build.
spanbench_add_test(sim_mcap_reader_test SOURCES mcap_reader_test.cpp LIBS spanbench_mcap)
if(SPANBENCH_CHEAP_ROOMS_ONLY)
  # The CLI tests need the spanbench binary, which the cheap (sanitizer) build does not build.
  spanbench_add_test(sim_conditions_test SOURCES imu_errors_test.cpp conditions_flight_test.cpp
                     gap_placement_test.cpp LIBS spanbench_sim)
  return()
endif()
spanbench_add_test(sim_cli_test SOURCES cli_test.cpp LIBS spanbench_sim)
add_dependencies(sim_cli_test spanbench)
target_compile_definitions(sim_cli_test PRIVATE SPANBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
spanbench_add_test(sim_conditions_test SOURCES imu_errors_test.cpp ideal_conditions_test.cpp
                   conditions_flight_test.cpp gap_placement_test.cpp
                   LIBS spanbench_sim)
add_dependencies(sim_conditions_test spanbench)
spanbench_add_test(sim_flight_control_test SOURCES turbulence_test.cpp conductor_sway_test.cpp
                   flight_control_test.cpp
                   flight_policy_test.cpp LIBS spanbench_sim)
# Flights as ROS bags and KITTI folders; the independent reader is python3-rosbag,
# found here (Debian's /usr/bin/python3 has it; a pyenv python on PATH usually does not).
find_package(RosbagStorage REQUIRED)
set(SPANBENCH_ROSBAG_PYTHON "")
foreach(_py /usr/bin/python3 python3)
  execute_process(COMMAND ${_py} -c "import rosbag" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(SPANBENCH_ROSBAG_PYTHON ${_py})
    break()
  endif()
endforeach()
if(NOT SPANBENCH_ROSBAG_PYTHON)
  message(WARNING "no python3 with the rosbag module (python3-rosbag): the bag test that reads "
                  "the export with it will skip")
endif()
spanbench_add_test(sim_rosbag_test SOURCES rosbag_test.cpp bag_formats_test.cpp bag_decode_test.cpp
                   bag_export_test.cpp
                   LIBS spanbench_rosbag spanbench_rosbag_messages spanbench_loop
                        RosbagStorage::RosbagStorage)
target_compile_definitions(sim_rosbag_test PRIVATE
                           SPANBENCH_ROSBAG_PYTHON="${SPANBENCH_ROSBAG_PYTHON}")
add_dependencies(sim_rosbag_test spanbench)
# Flights as ROS 2 recordings (MCAP): the export, its layout, and the reader on others' files.
# The independent reader is npm's @mcap/core run by node, installed into the build on first use.
spanbench_add_test(sim_mcap_test SOURCES mcap_test.cpp mcap_formats_test.cpp mcap_node_test.cpp
                   mcap_view_test.cpp
                   LIBS spanbench_mcap spanbench_loop z)
target_compile_definitions(sim_mcap_test PRIVATE SPANBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(sim_mcap_test spanbench)
