# auvmag::core: pure C++ (no Qt, no VTK; tests/core/no_gui_in_core checks it), one static
# library per concern folder so that the layering is visible and enforced by the linker:
#   common <- io, geomag, geodesy <- calibration <- simulation; common <- display.
# auvmag::core is all of them, which is what the CLI and the workstation link.

# auvmag_core_library(<concern> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
function(auvmag_core_library concern)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target auvmag_${concern})
  add_library(${target} STATIC ${L_SOURCES})
  add_library(auvmag::${concern} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC_LIBS} PRIVATE ${L_PRIVATE_LIBS} auvmag_warnings)
endfunction()

auvmag_core_library(common
  SOURCES
    common/error.cpp common/error.hpp
    common/progress.cpp common/progress.hpp
    common/time.cpp common/time.hpp
    common/atomic_file.cpp common/atomic_file.hpp
    common/path_guard.cpp common/path_guard.hpp
    common/statistics.cpp common/statistics.hpp
    common/text_position.cpp common/text_position.hpp
    common/json_text.hpp common/json_duplicates.cpp
    common/units.hpp
    common/format.cpp common/format.hpp
    common/sha256.cpp common/sha256.hpp
    common/parallel.cpp common/parallel.hpp
  PUBLIC_LIBS Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS OpenSSL::Crypto)
# The version and the data folder (relative to the install prefix, see ../CMakeLists.txt), for
# every target that links the core.
target_compile_definitions(auvmag_common PUBLIC
  AUVMAG_VERSION="${PROJECT_VERSION}"
  AUVMAG_INSTALL_DATADIR="${AUVMAG_INSTALL_DATADIR}")

add_subdirectory(io)
add_subdirectory(geomag)
add_subdirectory(geodesy)
add_subdirectory(display)
add_subdirectory(calibration)
add_subdirectory(simulation)

add_subdirectory(cleaning)
add_subdirectory(processing)
add_subdirectory(crossovers)
add_subdirectory(gridding)
add_subdirectory(export)
add_subdirectory(continuation)
add_subdirectory(transforms)
add_subdirectory(levelling)
add_subdirectory(pipeline)
add_subdirectory(project)
add_subdirectory(report)
add_subdirectory(targets)

add_library(auvmag_core INTERFACE)
add_library(auvmag::core ALIAS auvmag_core)
target_link_libraries(auvmag_core INTERFACE
  auvmag_common auvmag_io auvmag_geomag auvmag_geodesy auvmag_display auvmag_calibration
  auvmag_cleaning auvmag_simulation auvmag_processing auvmag_crossovers auvmag_levelling
  auvmag_gridding auvmag_export
  auvmag_continuation auvmag_transforms auvmag_pipeline auvmag_project auvmag_report
  auvmag_targets)
