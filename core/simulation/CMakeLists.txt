auvmag_core_library(simulation
  SOURCES
  config.hpp
  field.cpp field.hpp
  presets.cpp presets.hpp
  simulator.cpp simulator.hpp
  track.cpp track.hpp
  write.cpp write.hpp
  PUBLIC_LIBS auvmag_calibration auvmag_io auvmag_geomag
  PRIVATE_LIBS nlohmann_json::nlohmann_json GeographicLib::GeographicLib)
