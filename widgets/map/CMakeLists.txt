auvmag_widgets_library(map
  SOURCES
    TrackMapView.cpp TrackMapView.hpp TrackMapScene.cpp TrackMapScene.hpp
    TrackMapInteraction.cpp TrackMapOverlays.cpp MapColourBars.cpp MapColourBars.hpp
    TrackView3D.cpp TrackView3D.hpp
  LIBS auvmag::widgets_vtk)
