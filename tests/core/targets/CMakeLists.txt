auvmag_add_test(targets/dipole_model SOURCES test_dipole_model.cpp LIBS auvmag_targets)
auvmag_add_test(targets/dipole_fit SOURCES test_dipole_fit.cpp dipole_survey.hpp
  LIBS auvmag_targets)
auvmag_add_test(targets/euler SOURCES test_euler.cpp LIBS auvmag_targets)
# 100 fits of ~300 samples, Ceres' automatic derivatives against numeric ones on the same data.
auvmag_add_benchmark(dipole_fit SOURCES bench_dipole_fit.cpp dipole_survey.hpp
  LIBS auvmag_targets)
auvmag_add_test(targets/target_list SOURCES test_target_list.cpp LIBS auvmag_targets)
