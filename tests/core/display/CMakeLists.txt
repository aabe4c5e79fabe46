auvmag_add_test(display/min_max_decimator SOURCES test_min_max_decimator.cpp LIBS auvmag::core)
auvmag_add_test(display/map_geometry SOURCES test_map_geometry.cpp LIBS auvmag::core)
