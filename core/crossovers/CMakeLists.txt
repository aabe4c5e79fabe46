auvmag_core_library(crossovers
  SOURCES
  crossovers.cpp crossovers.hpp
  statistics.cpp statistics.hpp
  PUBLIC_LIBS auvmag_processing
  PRIVATE_LIBS auvmag_geodesy nlohmann_json::nlohmann_json)
