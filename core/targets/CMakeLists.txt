auvmag_core_library(targets
  SOURCES
  dipole_model.cpp target.hpp
  dipole_fit.cpp dipole_fit.hpp
  euler.cpp euler.hpp
  detect.hpp
  PUBLIC_LIBS auvmag_gridding auvmag_io auvmag_processing auvmag_common
  PRIVATE_LIBS Ceres::ceres)
