auvmag_add_test(pipeline/steps SOURCES test_steps.cpp LIBS auvmag::core)
