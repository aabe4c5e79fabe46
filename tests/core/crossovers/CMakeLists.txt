auvmag_add_test(crossovers/crossovers SOURCES test_crossovers.cpp
  LIBS auvmag::core GeographicLib::GeographicLib)
auvmag_add_test(crossovers/statistics SOURCES test_statistics.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
# 100 survey lines of 1 km crossed by 20 tie lines at 10 Hz (about 800,000 samples).
auvmag_add_benchmark(crossovers SOURCES bench_crossovers.cpp bench_survey.hpp
  LIBS auvmag::core GeographicLib::GeographicLib)
# The same survey written for tests/core/crossovers/bench_vs_x2sys.sh: processed.csv for
# `auvmag crossovers` and one x y z track per profile for GMT's x2sys_cross.
add_executable(bench_crossovers_write_survey bench_write_survey.cpp bench_survey.hpp)
target_link_libraries(bench_crossovers_write_survey PRIVATE auvmag::core
  GeographicLib::GeographicLib auvmag_warnings)
