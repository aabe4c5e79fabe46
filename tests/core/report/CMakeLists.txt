auvmag_add_test(report/report SOURCES test_report.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
