# auvmag::core: pure C++ (no Qt Widgets, no VTK; tests/core/no_gui_in_core checks it).
# Each concern folder adds its sources to this one library with target_sources().
add_library(auvmag_core STATIC
  common/error.cpp common/error.hpp
  common/progress.cpp common/progress.hpp
  common/time.cpp common/time.hpp
  common/atomic_file.cpp common/atomic_file.hpp)
add_library(auvmag::core ALIAS auvmag_core)
target_include_directories(auvmag_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(auvmag_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)
target_link_libraries(auvmag_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json FastFloat::fast_float GeographicLib::GeographicLib)
target_compile_definitions(auvmag_core PUBLIC
  AUVMAG_VERSION="${PROJECT_VERSION}"
  AUVMAG_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/auvmag")

add_subdirectory(io)
add_subdirectory(geomag)
add_subdirectory(calibration)
add_subdirectory(simulation)
