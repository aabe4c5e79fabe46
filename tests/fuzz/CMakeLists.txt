# libFuzzer targets (configure with clang and -DAUVMAG_FUZZ=ON; tests/fuzz/run_fuzz.sh does it).
# The readers' libraries are instrumented too, so the fuzzer sees coverage inside the readers
# and the sanitizers watch every byte they touch.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AUVMAG_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(auvmag_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib auvmag_common auvmag_io auvmag_calibration auvmag_project)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${auvmag_sanitizers})
endforeach()

add_executable(fuzz_csv_reader fuzz_csv_reader.cpp)
target_link_libraries(fuzz_csv_reader PRIVATE auvmag::io auvmag_warnings)
target_compile_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
target_link_options(fuzz_csv_reader PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})

# params.json and project files (the first byte of an input chooses which).
add_executable(fuzz_json_inputs fuzz_json_inputs.cpp)
target_link_libraries(fuzz_json_inputs PRIVATE auvmag::project auvmag::calibration auvmag_warnings)
target_compile_options(fuzz_json_inputs PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
target_link_options(fuzz_json_inputs PRIVATE -fsanitize=fuzzer ${auvmag_sanitizers})
