# The cheap-room builds (asan, fuzz) take only the prior map's PCL-free reader and writer.
if(SPANBENCH_CHEAP_ROOMS_ONLY)
  add_library(spanbench_map_io STATIC src/map_io.cpp src/pcd_io.cpp src/wire_model.cpp)
  target_include_directories(spanbench_map_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(spanbench_map_io PUBLIC spanbench_common Eigen3::Eigen yaml-cpp)
  spanbench_configure_target(spanbench_map_io)
  return()
endif()

# The localizer library users embed: methods, prior map, motion model. PCL stays private and
# is confined to ndt_aligner.cpp / gicp_aligner.cpp.
find_package(PCL 1.10 REQUIRED COMPONENTS common kdtree search registration)
# Shared, so PCL and TBB stay private dependencies of the installed library.
add_library(spanbench_localizer SHARED
  src/cloud.cpp
  src/config_yaml.cpp
  src/config_yaml_eskf.cpp
  src/config_yaml_map.cpp
  src/csm_lattice.cpp
  src/csm_localizer.cpp
  src/csm_matcher.cpp
  src/csm_refine.cpp
  src/csm_search.cpp
  src/csm_structure.cpp
  src/degeneracy.cpp
  src/eskf.cpp
  src/factory.cpp
  src/gicp_aligner.cpp
  src/iterated_update.cpp
  src/lio_deskew.cpp
  src/lio_localizer.cpp
  src/lio_map.cpp
  src/lio_update.cpp
  src/secant_plus_features.cpp
  src/tower_search.cpp
  src/likelihood_grid.cpp
  src/map_builder.cpp
  src/map_ground_towers.cpp
  src/map_io.cpp
  src/max_grid.cpp
  src/method_common.cpp
  src/motion.cpp
  src/imu_bias.cpp
  src/ndt_aligner.cpp
  src/pcd_io.cpp
  src/scan_to_map.cpp
  src/secant_conductor.cpp
  src/secant_correction.cpp
  src/secant_towers.cpp
  src/secant_localizer.cpp
  src/secant_match.cpp
  src/secant_plus_localizer.cpp
  src/types.cpp
  src/wire_bundle.cpp
  src/wire_trim.cpp
  src/wire_candidates.cpp
  src/wire_clustering.cpp
  src/wire_fit.cpp
  src/wire_index.cpp
  src/wire_model.cpp
  src/wire_residuals.cpp
  src/wire_span.cpp
)
add_library(spanbench::localizer ALIAS spanbench_localizer)
target_include_directories(spanbench_localizer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(spanbench_localizer
  PUBLIC spanbench_common Eigen3::Eigen yaml-cpp
  PRIVATE TBB::tbb ${PCL_LIBRARIES})
target_include_directories(spanbench_localizer SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(spanbench_localizer PRIVATE ${PCL_DEFINITIONS})
spanbench_configure_target(spanbench_localizer)
# GCC 12 reports false -Warray-bounds inside Eigen code instantiated by PCL's registration.
set_source_files_properties(src/gicp_aligner.cpp src/ndt_aligner.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-array-bounds)

# Install + export: an outside project does find_package(spanbench) and links spanbench::localizer.
include(CMakePackageConfigHelpers)
set_target_properties(spanbench_localizer PROPERTIES EXPORT_NAME localizer)
set_target_properties(spanbench_common PROPERTIES EXPORT_NAME common)
install(TARGETS spanbench_localizer spanbench_common EXPORT spanbenchTargets COMPONENT localizer
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin
  INCLUDES DESTINATION include)
install(DIRECTORY include/ common/include/ DESTINATION include COMPONENT localizer)
install(EXPORT spanbenchTargets NAMESPACE spanbench:: DESTINATION lib/cmake/spanbench
  COMPONENT localizer)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/spanbenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/spanbenchConfig.cmake INSTALL_DESTINATION lib/cmake/spanbench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/spanbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spanbenchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/spanbenchConfigVersion.cmake
  DESTINATION lib/cmake/spanbench COMPONENT localizer)
