auvmag_widgets_library(map
  SOURCES
    LocalProjection.cpp LocalProjection.hpp
    LogChannels.cpp LogChannels.hpp
    MapGeometry.cpp MapGeometry.hpp
    TrackMapView.cpp TrackMapView.hpp
    TrackView3D.cpp TrackView3D.hpp
  LIBS auvmag::widgets_vtk)
