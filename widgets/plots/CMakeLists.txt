auvmag_widgets_library(plots
  SOURCES
    MinMaxDecimator.cpp MinMaxDecimator.hpp
    TimeSeriesView.cpp TimeSeriesView.hpp
  LIBS auvmag::render)
