# The analytic fields come from the simulator's dipole formula (simulation/field.hpp).
auvmag_add_test(continuation/upward SOURCES test_upward.cpp
  LIBS auvmag_continuation auvmag_simulation)
auvmag_add_test(continuation/profile SOURCES test_profile.cpp LIBS auvmag_continuation)
auvmag_add_benchmark(continuation SOURCES bench_continuation.cpp LIBS auvmag_continuation)
