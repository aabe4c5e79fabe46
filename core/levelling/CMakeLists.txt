auvmag_core_library(levelling
  SOURCES
  levelling.cpp levelling.hpp
  solve.cpp
  warnings.cpp warnings.hpp
  micro.cpp micro.hpp
  PUBLIC_LIBS auvmag_crossovers auvmag_gridding
  PRIVATE_LIBS auvmag_continuation)
