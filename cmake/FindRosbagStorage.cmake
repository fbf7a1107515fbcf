# FindRosbagStorage: ROS 1 rosbag_storage (Debian's librosbag-storage-dev, 1.15) with the message
# headers spanbench writes and reads (sensor_msgs, nav_msgs, tf2_msgs, geometry_msgs, std_msgs).
# No pkg-config file names what the Debian packaging needs: the headers of pluginlib,
# class_loader, rcutils, rcpputils and ament_index_cpp sit one folder deeper than the system
# include root (/usr/include/pluginlib/pluginlib/...; pluginlib includes ament_index_cpp).
# Defines RosbagStorage::RosbagStorage (includes as SYSTEM, so their warnings stay out of ours)
# and RosbagStorage_FOUND.
include(FindPackageHandleStandardArgs)

find_path(RosbagStorage_INCLUDE_DIR rosbag/bag.h)
set(_rosbag_vars RosbagStorage_INCLUDE_DIR)
set(_rosbag_includes)
foreach(_probe pluginlib/class_loader.hpp class_loader/class_loader.hpp rcutils/allocator.h
               rcpputils/asserts.hpp ament_index_cpp/get_package_prefix.hpp)
  # Each package holds a same-named folder of headers: <root>/<pkg>/<pkg>/<header>.
  get_filename_component(_pkg ${_probe} DIRECTORY)
  find_path(RosbagStorage_${_pkg}_INCLUDE_DIR ${_probe} PATH_SUFFIXES ${_pkg})
  list(APPEND _rosbag_vars RosbagStorage_${_pkg}_INCLUDE_DIR)
  list(APPEND _rosbag_includes ${RosbagStorage_${_pkg}_INCLUDE_DIR})
endforeach()
foreach(_hdr sensor_msgs/PointCloud2.h sensor_msgs/Imu.h nav_msgs/Odometry.h
             tf2_msgs/TFMessage.h geometry_msgs/PoseStamped.h std_msgs/String.h)
  string(MAKE_C_IDENTIFIER ${_hdr} _id)
  find_path(RosbagStorage_${_id}_DIR ${_hdr})
  list(APPEND _rosbag_vars RosbagStorage_${_id}_DIR)
endforeach()

set(_rosbag_libs)
foreach(_lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(RosbagStorage_${_lib}_LIBRARY ${_lib})
  list(APPEND _rosbag_vars RosbagStorage_${_lib}_LIBRARY)
  list(APPEND _rosbag_libs ${RosbagStorage_${_lib}_LIBRARY})
endforeach()

find_package_handle_standard_args(RosbagStorage REQUIRED_VARS ${_rosbag_vars})

if(RosbagStorage_FOUND AND NOT TARGET RosbagStorage::RosbagStorage)
  add_library(RosbagStorage::RosbagStorage INTERFACE IMPORTED)
  set_target_properties(RosbagStorage::RosbagStorage PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${RosbagStorage_INCLUDE_DIR};${_rosbag_includes}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${RosbagStorage_INCLUDE_DIR};${_rosbag_includes}"
    INTERFACE_LINK_LIBRARIES "${_rosbag_libs}")
endif()
mark_as_advanced(${_rosbag_vars})
