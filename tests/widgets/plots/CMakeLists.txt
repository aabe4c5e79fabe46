# widgets/plots: decimator exactness, TimeSeriesView geometry, mouse and rendering (offscreen).
auvmag_add_test(widgets/time_series OWN_MAIN
  SOURCES test_time_series.cpp
  LIBS auvmag::widgets_plots Qt6::Test)
# What the analyst reads: ticks, texts in English and French, palette, read-out, channels.
auvmag_add_test(widgets/time_series_layout OWN_MAIN
  SOURCES test_time_series_layout.cpp
  LIBS auvmag::widgets_plots)
target_compile_definitions(test_widgets_time_series_layout PRIVATE
  AUVMAG_QM_DIR="${PROJECT_BINARY_DIR}/translations")
add_dependencies(test_widgets_time_series_layout auvmag_workstation_ui_lrelease)
auvmag_add_benchmark(time_series
  SOURCES bench_time_series.cpp
  LIBS auvmag::widgets_plots)
