# widgets/targets: the target review's table, profiles and widget on hand-made targets.
auvmag_add_test(widgets/target_review OWN_MAIN
  SOURCES test_target_review.cpp ../offscreen_main.cpp
  LIBS auvmag::widgets_targets Qt6::Test)
