auvmag_widgets_library(plots
  SOURCES
    TimeSeriesView.cpp TimeSeriesView.hpp TimeSeriesViewParts.hpp
    TimeSeriesViewLayout.cpp TimeSeriesViewPaint.cpp TimeSeriesViewInput.cpp
    TimeSeriesViewChannels.cpp LogChannels.cpp LogChannels.hpp
  LIBS auvmag::render)
