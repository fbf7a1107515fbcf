find_package(OpenCV REQUIRED COMPONENTS core imgcodecs videoio)
spanbench_add_test(render_test
  SOURCES renderer_test.cpp views_test.cpp video_test.cpp
  LIBS spanbench_render opencv_videoio opencv_core)
spanbench_add_test(plot_test
  SOURCES plot_test.cpp
  LIBS spanbench_plot)
# render_flight.cpp is the CLI's sim → renderer glue; compiled in to test it directly.
spanbench_add_test(render_cli_test
  SOURCES cli_test.cpp ${PROJECT_SOURCE_DIR}/tools/cli/render_flight.cpp
  LIBS spanbench_sim spanbench_worlds opencv_imgcodecs opencv_core)
target_include_directories(render_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
add_dependencies(render_cli_test spanbench)
