auvmag_core_library(report
  SOURCES
    report.cpp report.hpp
    campaign_report.cpp campaign_report.hpp
    target_chapter.cpp
  PUBLIC_LIBS auvmag_project auvmag_io auvmag_gridding
  PRIVATE_LIBS auvmag_pipeline nlohmann_json::nlohmann_json)
