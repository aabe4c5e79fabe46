# widgets/plots: decimator exactness, TimeSeriesView geometry, mouse and rendering (offscreen).
auvmag_add_test(widgets/time_series OWN_MAIN
  SOURCES test_time_series.cpp
  LIBS auvmag::widgets_plots Qt6::Test)
auvmag_add_benchmark(time_series
  SOURCES bench_time_series.cpp
  LIBS auvmag::widgets_plots)
