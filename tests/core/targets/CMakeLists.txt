# The closed form is checked against the simulator's dipole (simulation/field.hpp) too.
auvmag_add_test(targets/dipole_model SOURCES test_dipole_model.cpp
  LIBS auvmag_targets auvmag_simulation)
auvmag_add_test(targets/dipole_fit SOURCES test_dipole_fit.cpp dipole_survey.hpp
  LIBS auvmag_targets auvmag_simulation)
auvmag_add_test(targets/dipole_lowpass SOURCES test_dipole_lowpass.cpp dipole_survey.hpp
  LIBS auvmag_targets)
auvmag_add_test(targets/euler SOURCES test_euler.cpp LIBS auvmag_targets auvmag_transforms)
# 100 fits of ~300 samples: the closed-form Jacobian against Ceres' automatic and numeric ones.
auvmag_add_benchmark(dipole_fit SOURCES bench_dipole_fit.cpp dipole_survey.hpp
  LIBS auvmag_targets)
auvmag_add_test(targets/target_list SOURCES test_target_list.cpp LIBS auvmag_targets)
auvmag_add_test(targets/detect SOURCES test_detect.cpp detection_dive.hpp LIBS auvmag::core)
# Picking plus inversion of 100 targets on the day-long dive, the bucket index against a scan.
auvmag_add_benchmark(targets SOURCES bench_targets.cpp detection_dive.hpp LIBS auvmag::core)
auvmag_add_test(targets/features SOURCES test_features.cpp LIBS auvmag_targets)
auvmag_add_test(targets/detect_lowpass SOURCES test_detect_lowpass.cpp detection_dive.hpp
  LIBS auvmag::core)
auvmag_add_test(targets/fit_samples SOURCES test_fit_samples.cpp LIBS auvmag_targets)
