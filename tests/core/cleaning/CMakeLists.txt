auvmag_add_test(cleaning/despike SOURCES test_despike.cpp LIBS auvmag::core)
auvmag_add_test(cleaning/masks SOURCES test_masks.cpp LIBS auvmag::core)
auvmag_add_test(cleaning/lag SOURCES test_lag.cpp LIBS auvmag::core)

auvmag_add_benchmark(despike SOURCES bench_despike.cpp LIBS auvmag_cleaning)
