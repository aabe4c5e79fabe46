auvmag_widgets_library(calibration
  SOURCES
    CalibrationResultWidget.cpp CalibrationResultWidget.hpp
    FomListWidget.cpp FomListWidget.hpp
    FomQualityWidget.cpp FomQualityWidget.hpp
    HeadingRoseWidget.cpp HeadingRoseWidget.hpp
    ParameterDisplay.cpp ParameterDisplay.hpp
    ParameterStabilityChart.cpp ParameterStabilityChart.hpp
  LIBS auvmag::widgets_plots)
