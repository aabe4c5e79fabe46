auvmag_core_library(gridding
  SOURCES
    grid.hpp
    utm.cpp utm.hpp
    interpolate.cpp interpolate.hpp
  PUBLIC_LIBS auvmag_common
  PRIVATE_LIBS CGAL::CGAL GeographicLib::GeographicLib)
