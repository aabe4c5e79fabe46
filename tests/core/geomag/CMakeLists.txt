auvmag_add_test(geomag/igrf SOURCES test_igrf.cpp LIBS auvmag::core GeographicLib::GeographicLib)
auvmag_add_test(geomag/coefficients SOURCES test_coefficients.cpp LIBS auvmag::core)
# Speed of the survey path (one field per dive sample) against GeographicLib's
# SphericalHarmonic and a straight translation of igrf14syn, on the same points.
auvmag_add_benchmark(igrf SOURCES bench_igrf.cpp LIBS auvmag::core GeographicLib::GeographicLib)
auvmag_add_test(geomag/track_field SOURCES test_track_field.cpp LIBS auvmag::core)
