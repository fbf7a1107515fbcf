# spanbench_sim: Embree scene, VLP-16 and IMU models, flights, faults, flight recordings.
find_package(embree 3 REQUIRED)

add_library(spanbench_sim
  src/embree_scene.cpp
  src/faults.cpp
  src/footprint_bound.cpp
  src/footprint_geometry.cpp
  src/flight.cpp
  src/flight_config.cpp
  src/flight_sampler.cpp
  src/conditions.cpp
  src/conditions_vegetation.cpp
  src/controlled_flight.cpp
  src/flight_control_config.cpp
  src/flight_policy.cpp
  src/position_controller.cpp
  src/turbulence.cpp
  src/conductor_sway.cpp
  src/imu.cpp
  src/imu_errors.cpp
  src/lidar.cpp
  src/lidar_config.cpp
  src/lidar_culling.cpp
  src/lidar_effects.cpp
  src/lidar_firing.cpp
  src/lidar_weather.cpp
  src/kitti_export.cpp
  src/pcd_io.cpp
  src/recorder.cpp
  src/recording.cpp
  src/returns.cpp
  src/return_effects.cpp
  src/canopy.cpp
  src/atmosphere.cpp
  src/self_occlusion.cpp
  src/spline.cpp
  src/throughput.cpp
  src/scoring.cpp
)
add_library(spanbench::sim ALIAS spanbench_sim)
target_include_directories(spanbench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spanbench_sim PUBLIC spanbench_worlds spanbench_common embree TBB::tbb
                                            Eigen3::Eigen yaml-cpp)
spanbench_configure_target(spanbench_sim)

# spanbench_mcap: flights as ROS 2 recordings in MCAP (export, and a reader of anyone's), the
# format, CDR and the messages written by hand: no ROS dependency, so in every build (the fuzz
# build's too). Chunks in zstd or lz4 by Debian's libzstd-dev and liblz4-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPANBENCH_CODECS REQUIRED IMPORTED_TARGET libzstd liblz4)
add_library(spanbench_mcap STATIC
  src/mcap_bytes.cpp
  src/mcap_file.cpp
  src/mcap_read.cpp
  src/mcap_write.cpp
  src/mcap_writer.cpp
  src/ros2_cloud.cpp
  src/ros2_msgs.cpp
  src/ros2_viz.cpp
)
add_library(spanbench::mcap ALIAS spanbench_mcap)
target_include_directories(spanbench_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(spanbench_mcap PUBLIC spanbench_sim PRIVATE PkgConfig::SPANBENCH_CODECS)
spanbench_configure_target(spanbench_mcap)

# spanbench_rosbag: flights as ROS 1 bags (export, and a reader of anyone's bags as a
# FrameSource). Debian's librosbag-storage-dev (tools/run installs it); ROS headers only in
# src/rosbag_*.cpp. Not in the cheap (sanitizer/fuzz) builds.
if(NOT SPANBENCH_CHEAP_ROOMS_ONLY)
  find_package(RosbagStorage REQUIRED)
elseif(SPANBENCH_FUZZ)
  find_package(RosbagStorage)  # the message decoding's fuzz target, when the headers are there
endif()
# spanbench_rosbag_messages: the messages' own decoding (bounded deserialization, clouds, IMU
# samples, poses; ROS message headers and roscpp_serialization, no rosbag_storage code), also
# in the fuzz build.
if(RosbagStorage_FOUND)
  add_library(spanbench_rosbag_messages STATIC src/rosbag_decode.cpp src/rosbag_cloud.cpp)
  target_include_directories(spanbench_rosbag_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(spanbench_rosbag_messages PUBLIC spanbench_sim RosbagStorage::RosbagStorage)
  spanbench_configure_target(spanbench_rosbag_messages)
endif()
if(NOT SPANBENCH_CHEAP_ROOMS_ONLY)
  add_library(spanbench_rosbag src/rosbag_write.cpp src/rosbag_read.cpp)
  add_library(spanbench::rosbag ALIAS spanbench_rosbag)
  target_link_libraries(spanbench_rosbag PUBLIC spanbench_sim
                        PRIVATE spanbench_rosbag_messages RosbagStorage::RosbagStorage)
  spanbench_configure_target(spanbench_rosbag)
endif()
