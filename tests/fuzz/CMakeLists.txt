# libFuzzer targets (configure with clang and -DAUVMAG_FUZZ=ON; tests/fuzz/run_fuzz.sh does it).
# The reader's libraries are instrumented too, so the fuzzer sees coverage inside the reader and
# the sanitizers watch every byte it touches; only they are built, not the rest of the core.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AUVMAG_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(auvmag_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib auvmag_common auvmag_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${auvmag_sanitizers})
endforeach()

add_executable(fuzz_csv_reader fuzz_csv_reader.cpp)
target_link_libraries(fuzz_csv_reader PRIVATE auvmag::io auvmag_warnings)
target_compile_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
target_link_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
