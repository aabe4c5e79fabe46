auvmag_core_library(transforms
  SOURCES
    transforms.cpp transforms.hpp
  PUBLIC_LIBS auvmag_gridding auvmag_common
  PRIVATE_LIBS auvmag_continuation auvmag_geomag)
