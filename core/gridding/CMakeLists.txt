auvmag_core_library(gridding
  SOURCES
    grid.hpp
    utm.cpp utm.hpp
    block_median.cpp block_median.hpp
    interpolate.cpp interpolate.hpp
    tiles.cpp tiles.hpp
  PUBLIC_LIBS auvmag_common
  PRIVATE_LIBS CGAL::CGAL GeographicLib::GeographicLib)
