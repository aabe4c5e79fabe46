auvmag_add_test(transforms/transforms SOURCES test_transforms.cpp
  LIBS auvmag_transforms auvmag_geomag auvmag_gridding)
# transformGrid in-process, and `auvmag transform --op dz` against `gmt grdfft -D` as processes.
auvmag_add_benchmark(transforms SOURCES bench_transforms.cpp
  LIBS auvmag_transforms auvmag_export GDAL::GDAL)
target_compile_definitions(bench_transforms PRIVATE AUVMAG_CLI="$<TARGET_FILE:auvmag>")
add_dependencies(bench_transforms auvmag)
