auvmag_core_library(processing
  SOURCES
  processed_csv.cpp processed_csv.hpp
  butterworth.cpp butterworth.hpp
  profiles.cpp profiles.hpp
  iaga2002.cpp iaga2002.hpp
  process.cpp process.hpp
  clean_step.cpp clean_step.hpp
  PUBLIC_LIBS auvmag_calibration auvmag_cleaning auvmag_io auvmag_geomag
  PRIVATE_LIBS auvmag_geodesy FastFloat::fast_float)
