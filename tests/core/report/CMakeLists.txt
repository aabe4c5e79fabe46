auvmag_add_test(report/report SOURCES test_report.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(report/report_targets SOURCES test_report_targets.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_test(report/campaign_report SOURCES test_campaign_report.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
