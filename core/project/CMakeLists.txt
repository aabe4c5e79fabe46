auvmag_core_library(project
  SOURCES
    project.cpp project.hpp
    run.cpp run.hpp
    manifest.cpp manifest.hpp
    staleness.cpp staleness.hpp
  PUBLIC_LIBS auvmag_pipeline auvmag_export
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
