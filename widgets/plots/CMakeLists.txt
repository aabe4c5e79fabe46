auvmag_widgets_library(plots
  SOURCES
    AxisTicks.cpp AxisTicks.hpp
    TimeSeriesView.cpp TimeSeriesView.hpp)
