auvmag_core_library(cleaning
  SOURCES
  cleaning.hpp
  despike.cpp
  masks.cpp
  lag.cpp
  PUBLIC_LIBS auvmag_io auvmag_common)
