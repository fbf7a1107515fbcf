# spanbench_plot: gnuplot driven from C++ (data files in a temporary directory) → PNG.
add_library(spanbench_plot
  src/error_plot.cpp
  src/gnuplot.cpp
  src/series_plot.cpp
  src/stanford_plot.cpp
  src/trajectory_errors.cpp
)
target_include_directories(spanbench_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(spanbench_plot
  PUBLIC spanbench_worlds spanbench_sim spanbench_common Eigen3::Eigen)
spanbench_configure_target(spanbench_plot)
