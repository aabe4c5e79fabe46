auvmag_add_test(common/time SOURCES test_time.cpp LIBS auvmag::core)
auvmag_add_test(common/atomic_file SOURCES test_atomic_file.cpp LIBS auvmag::core)
auvmag_add_test(common/statistics SOURCES test_statistics.cpp LIBS auvmag::core)
auvmag_add_test(common/units SOURCES test_units.cpp LIBS auvmag::core)
