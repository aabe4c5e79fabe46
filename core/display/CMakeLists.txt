auvmag_core_library(display
  SOURCES
    min_max_decimator.cpp min_max_decimator.hpp
    map_geometry.cpp map_geometry.hpp
    hill_shade.cpp hill_shade.hpp
  PUBLIC_LIBS auvmag_common)
