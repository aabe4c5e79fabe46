# widgets/map: TrackMapView and TrackView3D under xvfb-run.
auvmag_add_test(widgets/map_view GUI OWN_MAIN
  SOURCES test_map_view.cpp map_main.cpp
  LIBS auvmag::widgets_map GeographicLib::GeographicLib Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_view MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_benchmark(map_grid SOURCES bench_map_grid.cpp LIBS auvmag::widgets_map)
vtk_module_autoinit(TARGETS bench_map_grid MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_test(widgets/map_layers GUI OWN_MAIN
  SOURCES test_map_layers.cpp map_main.cpp
  LIBS auvmag::widgets_map Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_layers MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_test(widgets/map_detail GUI OWN_MAIN
  SOURCES test_map_detail.cpp map_main.cpp
  LIBS auvmag::widgets_map Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_detail MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_test(widgets/map_picks GUI OWN_MAIN
  SOURCES test_map_picks.cpp map_main.cpp
  LIBS auvmag::widgets_map Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_picks MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
auvmag_add_test(widgets/map_dives GUI OWN_MAIN
  SOURCES test_map_dives.cpp map_main.cpp
  LIBS auvmag::widgets_map Qt6::Test)
vtk_module_autoinit(TARGETS test_widgets_map_dives MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore)
