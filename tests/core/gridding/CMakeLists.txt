auvmag_add_test(gridding/utm SOURCES test_utm.cpp
  LIBS auvmag::gridding GeographicLib::GeographicLib)
auvmag_add_test(gridding/interpolate SOURCES test_interpolate.cpp LIBS auvmag::gridding)
# Runs Debian's gdal_grid (gdal-bin) as the peer implementation.
auvmag_add_test(gridding/gdal_grid_peer SOURCES test_gdal_grid_peer.cpp gdal_grid_peer.hpp
  LIBS auvmag::gridding GDAL::GDAL)

auvmag_add_benchmark(grid SOURCES bench_grid.cpp gdal_grid_peer.hpp
  LIBS auvmag::gridding GDAL::GDAL)
# Runs Debian's gmt blockmedian (gmt) as the peer implementation.
auvmag_add_test(gridding/block_median SOURCES test_block_median.cpp LIBS auvmag::gridding)
auvmag_add_test(gridding/tiles SOURCES test_tiles.cpp LIBS auvmag::gridding)
auvmag_add_benchmark(grid_truth SOURCES bench_grid_truth.cpp
  LIBS auvmag::gridding auvmag::processing)
