spanbench_add_test(render_test
  SOURCES renderer_test.cpp views_test.cpp
  LIBS spanbench_render)
spanbench_add_test(plot_test
  SOURCES plot_test.cpp
  LIBS spanbench_plot)
