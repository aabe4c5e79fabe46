auvmag_add_test(project/project SOURCES test_project.cpp LIBS auvmag::core nlohmann_json::nlohmann_json)
