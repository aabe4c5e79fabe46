auvmag_add_test(calibration/olsen9 SOURCES test_olsen9.cpp LIBS auvmag::core)
auvmag_add_test(calibration/olsen9_units SOURCES test_olsen9_units.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(calibration/fit SOURCES test_fit.cpp LIBS auvmag::core)
auvmag_add_test(calibration/sphere_fit SOURCES test_sphere_fit.cpp LIBS auvmag::core)
auvmag_add_test(calibration/fit_quality SOURCES test_fit_quality.cpp LIBS auvmag::core)
auvmag_add_test(calibration/fom SOURCES test_fom.cpp LIBS auvmag::core)
auvmag_add_test(calibration/multi_fom SOURCES test_multi_fom.cpp LIBS auvmag::core)
auvmag_add_test(calibration/params_json SOURCES test_params_json.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(calibration/magnav SOURCES test_magnav.cpp LIBS auvmag::core)

auvmag_add_benchmark(calibration_fit SOURCES bench_fit.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
target_compile_definitions(bench_calibration_fit PRIVATE
  AUVMAG_REFERENCE_FIT_PY="${CMAKE_CURRENT_SOURCE_DIR}/reference_fit.py"
  AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(bench_calibration_fit auvmag)
auvmag_add_test(calibration/presets SOURCES test_presets.cpp LIBS auvmag::core)
auvmag_add_test(calibration/real_records SOURCES test_real_records.cpp LIBS auvmag::core)
auvmag_add_test(calibration/fom_detect SOURCES test_fom_detect.cpp LIBS auvmag::core)
