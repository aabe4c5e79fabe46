auvmag_widgets_library(plots
  SOURCES
    TimeSeriesView.cpp TimeSeriesView.hpp TimeSeriesViewParts.hpp
    TimeSeriesViewPaint.cpp TimeSeriesViewInput.cpp
  LIBS auvmag::render)
