cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's MPI dependency probes it.
project(auvmag VERSION 0.1.0
        DESCRIPTION "AUV magnetometer calibration and magnetic anomaly mapping"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")

# AUVMAG_CORE_ONLY builds just the GUI-free core and its fuzz target (used by the libFuzzer
# build with clang, which needs none of Qt or VTK).
option(AUVMAG_CORE_ONLY "Build only auvmag::core (and the fuzz targets)" OFF)
option(AUVMAG_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(FastFloat REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(Ceres REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# Debian's GeographicLib ships only a Find module with variables: wrap it once.
add_library(auvmag_geographiclib INTERFACE)
target_include_directories(auvmag_geographiclib SYSTEM INTERFACE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(auvmag_geographiclib INTERFACE ${GeographicLib_LIBRARIES})
add_library(GeographicLib::GeographicLib ALIAS auvmag_geographiclib)

set(AUVMAG_RESOURCE_DIR "${CMAKE_SOURCE_DIR}/resources")
# The one data folder, relative to the install prefix: the install() destination of the
# resources and translations, and (core/CMakeLists.txt) the compile definition of the same name,
# from which the workstation finds its translations at <bindir>/../${AUVMAG_INSTALL_DATADIR}.
# Relative, not absolute, so that an unpacked package runs from any root (packaging/deb_install).
set(AUVMAG_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/auvmag")
# The programs behind the `auvmag` front (app/cli/CMakeLists.txt), out of the PATH.
set(AUVMAG_INSTALL_VERBDIR "${CMAKE_INSTALL_LIBEXECDIR}/auvmag")

# The warnings of all first-party code, one set for every target: each links it PRIVATE.
add_library(auvmag_warnings INTERFACE)
target_compile_options(auvmag_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)

add_subdirectory(core)

if(AUVMAG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(NOT AUVMAG_CORE_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test
               LinguistTools)
  qt_standard_project_setup()
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersSources FiltersGeneral
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
    InteractionStyle InteractionWidgets)
  find_package(Catch2 REQUIRED)
  find_package(benchmark REQUIRED)

  add_subdirectory(widgets)
  add_subdirectory(app)

  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(translations)
  add_subdirectory(packaging)

  install(FILES resources/igrf14coeffs.txt DESTINATION ${AUVMAG_INSTALL_DATADIR})
  install(DIRECTORY resources/sample DESTINATION ${AUVMAG_INSTALL_DATADIR})
  # The interface messages cite (docs/spec.md), and the provenance and attribution of the data
  # installed with it (docs/data.md: the IGRF-14 coefficients are CC BY 4.0).
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()
