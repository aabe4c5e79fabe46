# widgets/calibration: the result views against calibrateFoms and params.json (offscreen).
auvmag_add_test(widgets/result_views OWN_MAIN
  SOURCES test_result_views.cpp ../offscreen_main.cpp
  LIBS auvmag::widgets_calibration Qt6::Test nlohmann_json::nlohmann_json)
