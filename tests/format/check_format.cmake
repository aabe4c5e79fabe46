# Runs `clang-format --dry-run -Werror` on every .cpp and .hpp under core/, app/, widgets/ and
# tests/ of SOURCE_DIR (not tests/data, not build folders) with the .clang-format of SOURCE_DIR,
# and fails naming each file it would change and its first such line.
# Inputs: CLANG_FORMAT (the program), SOURCE_DIR (the repository).
# By hand: cmake -DCLANG_FORMAT=clang-format -DSOURCE_DIR=. -P tests/format/check_format.cmake

file(REAL_PATH "${SOURCE_DIR}" SOURCE_DIR)
set(patterns)
foreach(dir core app widgets tests)
  list(APPEND patterns "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.hpp")
endforeach()
file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}" ${patterns})
list(FILTER files EXCLUDE REGEX "^tests/data/")
list(FILTER files EXCLUDE REGEX "(^|/)build[^/]*/")
list(SORT files)
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "no .cpp or .hpp file under ${SOURCE_DIR}/{core,app,widgets,tests}")
endif()

set(unformatted)
foreach(file IN LISTS files)
  # --style=file: the .clang-format found from the file upwards, i.e. SOURCE_DIR's.
  execute_process(COMMAND "${CLANG_FORMAT}" --style=file --dry-run -Werror "${file}"
                  WORKING_DIRECTORY "${SOURCE_DIR}"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    # The first diagnostic, "file:line:col: error: code should be clang-formatted ...".
    string(REGEX MATCH "^[^\n]*" first "${err}")
    list(APPEND unformatted "${first}")
  endif()
endforeach()

list(LENGTH unformatted bad)
if(bad GREATER 0)
  # NOTICE prints the lines as they are (FATAL_ERROR would re-wrap them).
  foreach(line IN LISTS unformatted)
    message(NOTICE "${line}")
  endforeach()
  execute_process(COMMAND "${CLANG_FORMAT}" --version OUTPUT_VARIABLE version)
  string(STRIP "${version}" version)
  message(FATAL_ERROR "${bad} of ${count} files are not clang-formatted (${version}); "
                      "format them with: clang-format -i FILE...")
endif()
message(STATUS "${count} files clang-formatted")
