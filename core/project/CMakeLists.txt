auvmag_core_library(project
  SOURCES
    project.cpp project.hpp
  PUBLIC_LIBS auvmag_calibration auvmag_processing auvmag_crossovers
  PRIVATE_LIBS auvmag_gridding auvmag_export nlohmann_json::nlohmann_json)
