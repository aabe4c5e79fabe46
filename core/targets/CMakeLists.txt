auvmag_core_library(targets
  SOURCES
  dipole_model.cpp target.cpp target.hpp
  pick.cpp pick.hpp
  features.cpp features.hpp
  dipole_fit.cpp dipole_fit.hpp
  euler.cpp euler.hpp
  detect.hpp
  PUBLIC_LIBS auvmag_gridding auvmag_io auvmag_processing auvmag_common
  PRIVATE_LIBS Ceres::ceres)
