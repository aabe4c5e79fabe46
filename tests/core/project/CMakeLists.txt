auvmag_add_test(project/project SOURCES test_project.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(project/cleaning_json SOURCES test_cleaning_json.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(project/staleness SOURCES test_staleness.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)

# One minute of libFuzzer on the params.json and project readers, in the clang build the dive-log
# fuzzer uses (tests/fuzz/run_fuzz.sh); the lock keeps the two from configuring it at once.
add_test(NAME project/fuzz_json_inputs
  COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzz.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/fuzz-build 60 fuzz_json_inputs)
set_tests_properties(project/fuzz_json_inputs PROPERTIES LABELS fuzz TIMEOUT 900
  RESOURCE_LOCK fuzz-build)
auvmag_add_test(project/target_detection_key SOURCES test_target_detection_key.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(project/run_targets SOURCES test_run_targets.cpp LIBS auvmag::core GDAL::GDAL nlohmann_json::nlohmann_json)
auvmag_add_test(project/transforms_key SOURCES test_transforms_key.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(project/campaign_json SOURCES test_campaign_json.cpp LIBS auvmag::core)
auvmag_add_test(project/campaign_run SOURCES test_campaign_run.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(project/run_log_summary SOURCES test_run_log.cpp LIBS auvmag::core)
