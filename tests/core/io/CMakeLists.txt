auvmag_add_test(io/dive_log SOURCES test_dive_log.cpp LIBS auvmag::core)
auvmag_add_test(io/bad_input SOURCES test_bad_input.cpp LIBS auvmag::core)
auvmag_add_test(io/plausibility SOURCES test_plausibility.cpp LIBS auvmag::core)
auvmag_add_test(io/resample SOURCES test_resample.cpp LIBS auvmag::core)
auvmag_add_test(io/csv_tokenizer SOURCES test_csv_tokenizer.cpp LIBS auvmag::core)
auvmag_add_test(io/targets SOURCES test_targets.cpp LIBS auvmag::core)
auvmag_add_test(io/log_channels SOURCES test_log_channels.cpp LIBS auvmag::core)
auvmag_add_test(io/read_selection SOURCES test_read_selection.cpp LIBS auvmag::core)

# Writes a 750,000-row docs/spec.md §1 log (~90 MB) once into the bench work dir, then measures
# readDiveLog against a plain getline + stod reader of the same file.
auvmag_add_benchmark(io_read SOURCES bench_read.cpp LIBS auvmag::core FastFloat::fast_float)

# One minute of libFuzzer on the CSV reader, in its own clang build (tests/fuzz/run_fuzz.sh).
find_program(AUVMAG_CLANGXX clang++ REQUIRED)
add_test(NAME io/fuzz_csv_reader
  COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzz.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/fuzz-build 60)
set_tests_properties(io/fuzz_csv_reader PROPERTIES LABELS fuzz TIMEOUT 600
  RESOURCE_LOCK fuzz-build)
