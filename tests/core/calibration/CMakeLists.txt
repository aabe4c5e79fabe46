auvmag_add_test(calibration/olsen9 SOURCES test_olsen9.cpp LIBS auvmag::core)
