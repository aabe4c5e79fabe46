auvmag_widgets_library(map
  SOURCES
    LocalProjection.cpp LocalProjection.hpp
    LogChannels.cpp LogChannels.hpp
    TrackMapView.cpp TrackMapView.hpp
  LIBS auvmag::widgets_vtk)
