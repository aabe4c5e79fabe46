auvmag_core_library(cleaning
  SOURCES
  cleaning.hpp
  despike.cpp
  masks.cpp
  lag.cpp
  summary.cpp summary.hpp
  PUBLIC_LIBS auvmag_io auvmag_common)
