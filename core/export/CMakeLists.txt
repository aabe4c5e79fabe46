auvmag_core_library(export
  SOURCES
    gdal_support.cpp gdal_support.hpp
    geotiff.cpp geotiff.hpp
    geopackage.cpp geopackage.hpp
  PUBLIC_LIBS auvmag_gridding auvmag_cleaning
  PRIVATE_LIBS GDAL::GDAL auvmag_targets)
