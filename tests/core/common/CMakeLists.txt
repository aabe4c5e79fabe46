auvmag_add_test(common/time SOURCES test_time.cpp LIBS auvmag::core)
