# cli/links_no_qt_widgets: auvmag-report, the program behind `auvmag report`, needs Qt GUI (its
# QPainter), never Qt Widgets. Checked twice: the binary's NEEDED entries (readelf -d) and the link line the build
# system passes to the linker, since --as-needed drops a linked but unused library from NEEDED
# and would hide a Widgets dependency that a later change starts to use.
#   -DBINARY=path -DBUILD_DIR=dir -DLINK_RULES=build.ninja or .../auvmag-report.dir/link.txt
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/run_command.cmake)

set(widgets_regex "Qt6?Widgets|Qt6?::Widgets")

find_program(readelf_path readelf REQUIRED)
run(0 ${readelf_path} -d ${BINARY})
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${stdout}")
if(NOT needed MATCHES "libQt6Gui")
  message(FATAL_ERROR "${BINARY} does not need libQt6Gui: not the binary this test expects\n"
                      "${stdout}")
endif()
foreach(entry IN LISTS needed)
  if(entry MATCHES "${widgets_regex}")
    message(FATAL_ERROR "${BINARY} needs Qt Widgets: ${entry}")
  endif()
endforeach()

# The Ninja build statement of the binary (up to the blank line that ends its variables), or the
# Makefile generator's whole link command.
file(READ "${LINK_RULES}" rules)
if(LINK_RULES MATCHES "\\.ninja$")
  file(RELATIVE_PATH output "${BUILD_DIR}" "${BINARY}")
  string(REGEX REPLACE "([][+.*?^$()|\\\\])" "\\\\\\1" output_regex "${output}")
  string(REGEX MATCH "\nbuild ${output_regex}: [^\n]*\n(  [^\n]*\n)*" link_line "${rules}")
else()
  set(link_line "${rules}")
endif()
if(NOT link_line MATCHES "libQt6Gui")
  message(FATAL_ERROR "no link line naming libQt6Gui for ${BINARY} in ${LINK_RULES}")
endif()
string(REGEX MATCHALL "[^ \n]*(${widgets_regex})[^ \n]*" linked "${link_line}")
if(linked)
  list(REMOVE_DUPLICATES linked)
  string(REPLACE ";" "\n  " linked "${linked}")
  message(FATAL_ERROR "${BINARY} is linked with Qt Widgets (${LINK_RULES}):\n  ${linked}")
endif()
list(LENGTH needed n)
message(STATUS "${BINARY}: ${n} needed libraries and its link line, no Qt Widgets")
