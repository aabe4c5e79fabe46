auvmag_widgets_library(report
  SOURCES
    ReportFigures.cpp ReportFigures.hpp
    ReportPdf.cpp ReportPdf.hpp
  LIBS auvmag::widgets_plots)
