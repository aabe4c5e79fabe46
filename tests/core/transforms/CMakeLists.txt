auvmag_add_test(transforms/transforms SOURCES test_transforms.cpp
  LIBS auvmag_transforms auvmag_geomag auvmag_gridding)
