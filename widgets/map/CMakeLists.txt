auvmag_widgets_library(map
  SOURCES
    TrackMapView.cpp TrackMapView.hpp
    TrackView3D.cpp TrackView3D.hpp
  LIBS auvmag::widgets_vtk)
