auvmag_core_library(crossovers
  SOURCES
  crossovers.cpp crossovers.hpp
  statistics.cpp statistics.hpp
  PUBLIC_LIBS auvmag_processing
  PRIVATE_LIBS GeographicLib::GeographicLib nlohmann_json::nlohmann_json)
