# cli/verb_programs: the `auvmag` front and the programs it execs (app/cli/verb_table.hpp).
#  - The front loads the C library only; auvmag-core neither GDAL, Qt nor VTK; auvmag-maps no
#    Qt nor VTK; auvmag-report no VTK (ldd: every library loaded, not only the NEEDED ones).
#  - Every verb the front's --help lists answers its own --help through the front.
#  - Installed as bin/auvmag and ${VERB_DIR}/auvmag-core, the front finds its program; alone,
#    it says which program is missing and exits 1.
#   -DFRONT= -DCORE= -DMAPS= -DREPORT= (paths) -DVERB_DIR=libexec/auvmag -DOUT=dir
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

find_program(ldd_path ldd REQUIRED)
# expect_not_loaded(BINARY REGEX): none of the libraries ldd lists for BINARY matches REGEX.
function(expect_not_loaded binary regex)
  run(0 ${ldd_path} ${binary})
  # The first word of each line: the library's name (the "=> path" after it is where).
  string(REGEX REPLACE "[\t ]*([^\t\n ]+)[^\n]*\n" "\\1;" loaded "${stdout}")
  list(REMOVE_ITEM loaded "")
  list(LENGTH loaded n)
  foreach(library IN LISTS loaded)
    if(library MATCHES "${regex}")
      message(FATAL_ERROR "${binary} loads ${library} (of ${n} libraries):\n${stdout}")
    endif()
  endforeach()
  get_filename_component(name "${binary}" NAME)
  message(STATUS "${name}: ${n} libraries, none matching ${regex}")
endfunction()
expect_not_loaded(${FRONT} "libstdc\\+\\+|libgdal|libQt6|libvtk|libceres|libglog")
expect_not_loaded(${CORE} "libgdal|libQt6|libvtk|libproj|libgeos")
expect_not_loaded(${MAPS} "libQt6|libvtk")
expect_not_loaded(${REPORT} "libvtk")

run(0 ${FRONT} --help)
string(REGEX REPLACE ".*\nSubcommands:\n" "" listed "${stdout}")
string(REGEX MATCHALL "\n?  [a-z]+ " verbs "${listed}")
list(LENGTH verbs n)
if(n LESS 14)
  message(FATAL_ERROR "auvmag --help lists ${n} verbs, expected at least 14:\n${stdout}")
endif()
foreach(verb IN LISTS verbs)
  string(STRIP "${verb}" verb)
  run(0 ${FRONT} -q ${verb} --help)
  if(NOT stdout MATCHES "Usage: auvmag ${verb} ")
    message(FATAL_ERROR "auvmag ${verb} --help printed no usage of ${verb}:\n${stdout}")
  endif()
endforeach()

# The installed layout: the front finds the program through ${VERB_DIR}, relative to itself.
set(prefix "${OUT}/prefix")
file(COPY ${FRONT} DESTINATION ${prefix}/bin)
file(COPY ${CORE} DESTINATION ${prefix}/${VERB_DIR})
run(0 ${prefix}/bin/auvmag igrf 43.05 5.95 -60 2024-05-01)
if(NOT stdout MATCHES "^-?[0-9.]+ -?[0-9.]+ -?[0-9.]+ [0-9.]+\n$")
  message(FATAL_ERROR "the installed front's igrf printed '${stdout}'")
endif()
# A verb of a program that is not there: exit 1 naming both places looked in.
run(1 ${prefix}/bin/auvmag -q grid nothing.csv --cell 1 --out nothing.tif)
if(NOT stderr MATCHES "^auvmag: error: neither [^\n]*/bin/auvmag-maps nor [^\n]*/bin/\\.\\./${VERB_DIR}/auvmag-maps exists: the installation is incomplete; reinstall auvmag\n$")
  message(FATAL_ERROR "a missing auvmag-maps: '${stderr}'")
endif()
