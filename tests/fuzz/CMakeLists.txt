# libFuzzer targets (configure with clang and -DAUVMAG_FUZZ=ON; tests/fuzz/run_fuzz.sh does it).
# auvmag_core itself is instrumented too, so the fuzzer sees coverage inside the reader and the
# sanitizers watch every byte it touches.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AUVMAG_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(auvmag_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(auvmag_core PRIVATE -fsanitize=fuzzer-no-link ${auvmag_sanitizers})

add_executable(fuzz_csv_reader fuzz_csv_reader.cpp)
target_link_libraries(fuzz_csv_reader PRIVATE auvmag::core)
target_compile_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
target_link_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
