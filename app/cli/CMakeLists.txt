# The command line: `auvmag`, a front that links only the C library, and the programs it execs,
# one per group of verbs with the same dependencies (verb_table.hpp), so that a verb loads only
# the shared libraries it uses. The programs are built beside the front and installed in
# ${AUVMAG_INSTALL_VERBDIR}, where the front looks for them relative to itself.
file(RELATIVE_PATH auvmag_verb_dir_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${AUVMAG_INSTALL_VERBDIR}")

add_executable(auvmag front.cpp verb_table.hpp)
target_compile_definitions(auvmag PRIVATE AUVMAG_VERSION="${PROJECT_VERSION}"
                           AUVMAG_VERB_DIR="${auvmag_verb_dir_from_bindir}")
# No exceptions, no RTTI, no C++ library calls: nothing of libstdc++ is needed at run time.
target_compile_options(auvmag PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(auvmag PRIVATE auvmag_warnings)
install(TARGETS auvmag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_library(auvmag_cli STATIC
  verb_main.cpp verb_main.hpp verbs.hpp verb_table.hpp
  terminal_progress.cpp terminal_progress.hpp
  read_options.cpp read_options.hpp)
target_link_libraries(auvmag_cli PUBLIC auvmag_io auvmag_common CLI11::CLI11
                      PRIVATE auvmag_warnings)

# auvmag_verb_program(<name> SOURCES ... LIBS ...)
function(auvmag_verb_program name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES})
  target_link_libraries(${name} PRIVATE auvmag_cli ${P_LIBS} nlohmann_json::nlohmann_json
                        auvmag_warnings)
  # A library on the link line that none of the program's code calls (GDAL through
  # auvmag_project for auvmag-core) is not loaded: whatever the toolchain's default.
  target_link_options(${name} PRIVATE LINKER:--as-needed)
  # Building `auvmag` builds what it execs: the tests and benchmarks name only the front.
  add_dependencies(auvmag ${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${AUVMAG_INSTALL_VERBDIR})
endfunction()

auvmag_verb_program(auvmag-core
  SOURCES main_core.cpp verb_info.cpp verb_igrf.cpp verb_simulate.cpp verb_fom.cpp
          verb_calibrate.cpp verb_process.cpp verb_crossovers.cpp verb_level.cpp
  # auvmag_project for `process --cleaning FILE` (project/cleaning_json) only.
  LIBS auvmag_simulation auvmag_calibration auvmag_processing auvmag_pipeline auvmag_levelling
       auvmag_project)
auvmag_verb_program(auvmag-maps
  SOURCES main_maps.cpp verb_grid.cpp verb_targets.cpp verb_continue.cpp verb_transform.cpp
          verb_run.cpp run_campaign.cpp run_campaign.hpp
  LIBS auvmag::core)
auvmag_verb_program(auvmag-report
  SOURCES main_report.cpp verb_report.cpp
  LIBS auvmag::core auvmag::render)
