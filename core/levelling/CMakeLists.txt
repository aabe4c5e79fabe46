auvmag_core_library(levelling
  SOURCES
  levelling.cpp levelling.hpp
  solve.cpp
  warnings.cpp warnings.hpp
  PUBLIC_LIBS auvmag_crossovers)
