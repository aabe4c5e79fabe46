# GUI tests: the real MainWindow, TrackMapView and Job under xvfb-run (GUI) or without a
# display (Job needs only QCoreApplication).

auvmag_add_test(widgets/job OWN_MAIN
  SOURCES test_job.cpp
  LIBS auvmag::widgets_jobs Qt6::Test)

auvmag_add_test(widgets/workstation GUI OWN_MAIN
  SOURCES test_workstation.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(test_widgets_workstation PRIVATE
  AUVMAG_SAMPLE_DIR="${AUVMAG_RESOURCE_DIR}/sample")
vtk_module_autoinit(TARGETS test_widgets_workstation MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

auvmag_add_test(widgets/map_view GUI OWN_MAIN
  SOURCES test_map_view.cpp
  LIBS auvmag::widgets_map GeographicLib::GeographicLib Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_view MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_benchmark(map_grid SOURCES bench_map_grid.cpp LIBS auvmag::widgets_map)
vtk_module_autoinit(TARGETS bench_map_grid MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

auvmag_add_test(widgets/workstation_flow GUI OWN_MAIN
  SOURCES test_workstation_flow.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test nlohmann_json::nlohmann_json)
target_compile_definitions(test_widgets_workstation_flow PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(test_widgets_workstation_flow auvmag)
vtk_module_autoinit(TARGETS test_widgets_workstation_flow MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

auvmag_add_test(widgets/result_views OWN_MAIN
  SOURCES test_result_views.cpp
  LIBS auvmag::widgets_calibration auvmag::widgets_crossovers Qt6::Test nlohmann_json::nlohmann_json)

# widgets/plots: TimeSeriesView geometry, mouse and rendering (offscreen).
auvmag_add_test(widgets/time_series OWN_MAIN
  SOURCES test_time_series.cpp
  LIBS auvmag::widgets_plots Qt6::Test)
auvmag_add_benchmark(time_series
  SOURCES bench_time_series.cpp
  LIBS auvmag::widgets_plots)

auvmag_add_benchmark(workstation GUI
  SOURCES bench_workstation.cpp
  LIBS auvmag::workstation_ui auvmag::widgets Qt6::Test)
target_compile_definitions(bench_workstation PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(bench_workstation auvmag)
vtk_module_autoinit(TARGETS bench_workstation MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# The French translation loaded as the workstation loads it (translations/auvmag_fr.ts).
auvmag_add_test(widgets/translation_fr GUI OWN_MAIN
  SOURCES test_translation_fr.cpp
  LIBS auvmag::workstation_ui auvmag::widgets)
vtk_module_autoinit(TARGETS test_widgets_translation_fr MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)

# widgets/report: the QA report's figure primitives and PDF pages (offscreen).
auvmag_add_test(widgets/report_pdf OWN_MAIN SOURCES test_report_pdf.cpp LIBS auvmag::widgets_report)
