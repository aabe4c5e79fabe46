# widgets/crossovers: the crossover review on hand-made crossings (offscreen).
auvmag_add_test(widgets/crossover_review OWN_MAIN
  SOURCES test_crossover_review.cpp ../offscreen_main.cpp
  LIBS auvmag::widgets_crossovers Qt6::Test)
