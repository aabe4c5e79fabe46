auvmag_widgets_library(map
  SOURCES
    TrackMapView.cpp TrackMapView.hpp TrackMapScene.cpp TrackMapScene.hpp
    TrackMapInteraction.cpp TrackMapCleaning.cpp TrackMapDives.cpp TrackMapPicks.cpp TrackMapOverlays.cpp TrackMapLayers.cpp MapLayerPanel.cpp MapLayerPanel.hpp
    MapColourBars.cpp MapColourBars.hpp ColourScale.cpp ColourScale.hpp MapLegend.cpp MapLegend.hpp
    TrackView3D.cpp TrackView3D.hpp
  LIBS auvmag::widgets_vtk auvmag::render)
