auvmag_widgets_library(plots
  SOURCES
    TimeSeriesView.cpp TimeSeriesView.hpp
  LIBS auvmag::render)
