auvmag_core_library(targets
  SOURCES
  dipole_model.cpp dipole_field.hpp target.cpp target.hpp
  dipole_fit.cpp dipole_fit.hpp dipole_fit_internal.hpp
  euler.cpp euler.hpp
  pick.cpp pick.hpp
  features.cpp features.hpp
  detect.cpp detect.hpp
  fit_samples.cpp fit_samples.hpp
  PUBLIC_LIBS auvmag_gridding auvmag_io auvmag_processing auvmag_common
  PRIVATE_LIBS Ceres::ceres auvmag_transforms)
