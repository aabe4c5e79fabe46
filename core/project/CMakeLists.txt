auvmag_core_library(project
  SOURCES
    project.cpp project.hpp
    cleaning_json.cpp cleaning_json.hpp
    key_reader.hpp
    campaign_status.cpp campaign_status.hpp
    detection_json.cpp detection_json.hpp
    run.cpp run.hpp
    log_summary.cpp log_summary.hpp
    manifest.cpp manifest.hpp manifest_file.hpp
    staleness.cpp staleness.hpp
    campaign.hpp campaign_json.cpp campaign_run.cpp campaign_merge.cpp
  PUBLIC_LIBS auvmag_pipeline auvmag_export nlohmann_json::nlohmann_json)
