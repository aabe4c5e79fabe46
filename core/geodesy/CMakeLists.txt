auvmag_core_library(geodesy
  SOURCES
    local_projection.cpp local_projection.hpp
  PUBLIC_LIBS auvmag_common
  PRIVATE_LIBS GeographicLib::GeographicLib)
