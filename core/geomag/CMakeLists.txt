# IGRF synthesis. The coefficient table is compiled in: resources/igrf14coeffs.txt becomes a
# raw string literal in a generated source, split into 4000-character pieces because some
# compilers limit the length of one literal (MSVC: 16 kB). Editing the text file re-runs CMake
# (CMAKE_CONFIGURE_DEPENDS), which regenerates the source and so rebuilds the library.
set(igrf14_txt "${AUVMAG_RESOURCE_DIR}/igrf14coeffs.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${igrf14_txt}")
file(READ "${igrf14_txt}" igrf14_text)
string(FIND "${igrf14_text}" ")igrf\"" igrf14_delimiter_at)
if(NOT igrf14_delimiter_at EQUAL -1)
  message(FATAL_ERROR "${igrf14_txt} contains the raw-string delimiter )igrf\"")
endif()
string(LENGTH "${igrf14_text}" igrf14_length)
set(AUVMAG_IGRF14_CHUNKS "")
set(igrf14_pos 0)
while(igrf14_pos LESS igrf14_length)
  string(SUBSTRING "${igrf14_text}" ${igrf14_pos} 4000 igrf14_chunk)
  string(APPEND AUVMAG_IGRF14_CHUNKS "    R\"igrf(${igrf14_chunk})igrf\"\n")
  math(EXPR igrf14_pos "${igrf14_pos} + 4000")
endwhile()
configure_file(igrf14_table.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/igrf14_table.cpp" @ONLY)

auvmag_core_library(geomag
  SOURCES
    coefficients.cpp coefficients.hpp
    igrf.cpp igrf.hpp
    track_field.cpp track_field.hpp
    "${CMAKE_CURRENT_BINARY_DIR}/igrf14_table.cpp"
  PUBLIC_LIBS auvmag_common)
