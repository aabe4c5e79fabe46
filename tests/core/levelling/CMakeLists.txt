auvmag_add_test(levelling/levelling SOURCES test_levelling.cpp level_survey.hpp LIBS auvmag::core)
auvmag_add_test(levelling/x2sys_solve SOURCES test_vs_x2sys.cpp level_survey.hpp
  LIBS auvmag::core)
auvmag_add_test(levelling/warnings SOURCES test_warnings.cpp LIBS auvmag::core)
# The day-long dive's crossings levelled, beside gmt x2sys_solve on the same COEs.
auvmag_add_benchmark(levelling SOURCES bench_levelling.cpp level_survey.hpp LIBS auvmag::core)
auvmag_add_test(levelling/micro SOURCES test_micro.cpp level_survey.hpp LIBS auvmag::core)
