auvmag_add_test(simulation/field SOURCES test_field.cpp LIBS auvmag::core)
auvmag_add_test(simulation/track SOURCES test_track.cpp LIBS auvmag::core)
auvmag_add_test(simulation/simulator SOURCES test_simulator.cpp
  LIBS auvmag::core nlohmann_json::nlohmann_json)
auvmag_add_benchmark(simulate SOURCES bench_simulate.cpp LIBS auvmag::core)
