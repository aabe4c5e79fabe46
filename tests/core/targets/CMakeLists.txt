auvmag_add_test(targets/target_list SOURCES test_target_list.cpp LIBS auvmag_targets)
