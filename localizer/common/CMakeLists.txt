# spanbench_common: header-only helpers every room uses — validated YAML reading with
# file:line:key errors (config_reader.hpp), atomic file writes (atomic_file.hpp) and the one
# exact YAML number writer (yaml_number.hpp). Installed with the localizer, which uses them.
add_library(spanbench_common INTERFACE)
add_library(spanbench::common ALIAS spanbench_common)
target_include_directories(spanbench_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(spanbench_common INTERFACE yaml-cpp Eigen3::Eigen)
target_compile_features(spanbench_common INTERFACE cxx_std_17)
