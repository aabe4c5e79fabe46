auvmag_widgets_library(plots
  SOURCES
    AxisTicks.cpp AxisTicks.hpp
    MinMaxDecimator.cpp MinMaxDecimator.hpp
    TimeSeriesView.cpp TimeSeriesView.hpp)
