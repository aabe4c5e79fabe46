auvmag_widgets_library(targets
  SOURCES
    TargetReviewWidget.cpp TargetReviewWidget.hpp
    TargetTableModel.cpp TargetTableModel.hpp
    TargetSettingsBox.cpp TargetSettingsBox.hpp
    TargetProfilePlot.cpp TargetProfilePlot.hpp
    TargetProfiles.cpp TargetProfiles.hpp
  LIBS auvmag::render)
