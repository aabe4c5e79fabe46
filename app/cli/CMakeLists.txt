add_executable(auvmag
  main.cpp
  terminal_progress.cpp terminal_progress.hpp
  read_options.cpp read_options.hpp
  verbs.hpp
  verb_info.cpp
  verb_igrf.cpp
  verb_simulate.cpp
  verb_calibrate.cpp
  verb_process.cpp
  verb_continue.cpp
  verb_transform.cpp
  verb_crossovers.cpp
  verb_level.cpp
  verb_fom.cpp
  verb_grid.cpp
  verb_targets.cpp
  verb_run.cpp
  run_campaign.cpp run_campaign.hpp
  verb_report.cpp)
target_link_libraries(auvmag PRIVATE auvmag::core auvmag::render CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_link_libraries(auvmag PRIVATE auvmag_warnings)
install(TARGETS auvmag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
