auvmag_add_test(geodesy/local_projection SOURCES test_local_projection.cpp
  LIBS auvmag::core GeographicLib::GeographicLib)
