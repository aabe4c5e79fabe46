auvmag_widgets_library(crossovers
  SOURCES
    CrossoverReviewWidget.cpp CrossoverReviewWidget.hpp
    CrossoverTableModel.cpp CrossoverTableModel.hpp)
