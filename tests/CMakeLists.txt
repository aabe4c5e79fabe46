# Tests mirror the source tree: tests/core/<concern>/ for core/<concern>/, tests/app/ for the
# CLI, tests/widgets/<concern>/ for widgets/<concern>/ and tests/widgets/workstation/ for
# app/workstation. Each test executable is registered as "<module>/<name>".
include(Catch)

set(AUVMAG_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Catch2's main compiled once, shared by every test executable.
add_library(auvmag_catch_main OBJECT catch_main.cpp)
target_link_libraries(auvmag_catch_main PUBLIC Catch2::Catch2 PRIVATE auvmag_warnings)

# auvmag_add_test(<module/name> SOURCES ... [LIBS ...] [GUI] [OWN_MAIN])
#   GUI: needs a display (VTK/OpenGL); runs under xvfb-run and is registered as one ctest test.
#   OWN_MAIN: the sources provide main() (e.g. to create a QApplication first).
function(auvmag_add_test name)
  cmake_parse_arguments(T "GUI;OWN_MAIN" "" "SOURCES;LIBS" ${ARGN})
  string(REPLACE "/" "_" target "test_${name}")
  add_executable(${target} ${T_SOURCES})
  if(NOT T_OWN_MAIN)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:auvmag_catch_main>)
  endif()
  target_link_libraries(${target} PRIVATE Catch2::Catch2 ${T_LIBS} auvmag_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${target} PRIVATE
    AUVMAG_TEST_DATA_DIR="${AUVMAG_TEST_DATA_DIR}"
    AUVMAG_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  if(T_GUI)
    add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${target}>)
    set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 300)
  else()
    catch_discover_tests(${target} TEST_PREFIX "${name}/" PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# auvmag_add_benchmark(<name> SOURCES ... [LIBS ...] [GUI]): a Google Benchmark executable
# bench_<name>; `cmake --build build --target bench` runs them all (GUI ones under xvfb-run).
# Benchmarks are never ctest tests.
add_custom_target(bench)
function(auvmag_add_benchmark name)
  cmake_parse_arguments(B "GUI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(bench_${name} ${B_SOURCES})
  target_link_libraries(bench_${name} PRIVATE benchmark::benchmark ${B_LIBS} auvmag_warnings)
  target_compile_definitions(bench_${name} PRIVATE
    AUVMAG_TEST_DATA_DIR="${AUVMAG_TEST_DATA_DIR}"
    AUVMAG_BENCH_WORK_DIR="${CMAKE_BINARY_DIR}/bench-work")
  # add_custom_command(TARGET bench ...) is refused from subdirectories: one run target each.
  set(display)
  if(B_GUI)
    set(display xvfb-run -a -s "-screen 0 1600x1000x24")
  endif()
  add_custom_target(run_bench_${name}
    COMMAND ${display} $<TARGET_FILE:bench_${name}> --benchmark_counters_tabular=true
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR} VERBATIM)
  add_dependencies(bench run_bench_${name})
endfunction()

file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-output")

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(widgets)
add_subdirectory(format)
add_subdirectory(slurm)
