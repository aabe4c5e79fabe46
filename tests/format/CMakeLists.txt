# format/clang_format: every first-party C++ file is as clang-format leaves it under the
# repository's .clang-format (Google, 100 columns). clang-format 14 is Debian 12's; other
# versions break some lines differently, so it is preferred where several are installed.
find_program(AUVMAG_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
add_test(NAME format/clang_format
  COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AUVMAG_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(format/clang_format PROPERTIES TIMEOUT 300)
