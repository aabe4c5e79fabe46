auvmag_add_test(processing/butterworth SOURCES test_butterworth.cpp LIBS auvmag_processing)
auvmag_add_test(processing/profiles SOURCES test_profiles.cpp LIBS auvmag::core)
auvmag_add_test(processing/iaga2002 SOURCES test_iaga2002.cpp LIBS auvmag_processing)
auvmag_add_test(processing/processed_csv SOURCES test_processed_csv.cpp LIBS auvmag_processing)
auvmag_add_test(processing/process SOURCES test_process.cpp LIBS auvmag::core)

auvmag_add_benchmark(process SOURCES bench_process.cpp LIBS auvmag::core)

add_test(NAME processing/cli_process
  COMMAND ${CMAKE_COMMAND} -DAUVMAG=$<TARGET_FILE:auvmag>
          -DOUT=${CMAKE_BINARY_DIR}/test-output/cli_process
          -DIAGA=${AUVMAG_TEST_DATA_DIR}/processing/base_linear.iaga
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_process.cmake)
set_tests_properties(processing/cli_process PROPERTIES TIMEOUT 300)
auvmag_add_test(processing/level_pins SOURCES test_level_pins.cpp LIBS auvmag::core)
auvmag_add_test(processing/process_memory SOURCES test_process_memory.cpp LIBS auvmag::core)
