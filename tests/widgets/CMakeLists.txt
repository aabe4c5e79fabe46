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
