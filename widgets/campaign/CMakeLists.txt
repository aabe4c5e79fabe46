auvmag_widgets_library(campaign
  SOURCES
    DiveTableModel.cpp DiveTableModel.hpp
    DiveListWidget.cpp DiveListWidget.hpp
  LIBS auvmag::render)
