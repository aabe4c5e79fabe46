auvmag_core_library(calibration
  SOURCES
  olsen9.cpp olsen9.hpp
  olsen9_cost.cpp olsen9_cost.hpp
  olsen9_units.cpp olsen9_units.hpp
  fit.cpp fit.hpp fit_internal.hpp
  fit_observability.cpp fit_covariance.cpp fit_bounds.cpp
  fit_quality.cpp fit_quality.hpp
  sphere_fit.cpp sphere_fit.hpp
  fom.cpp fom.hpp
  fom_directions.cpp fom_directions.hpp
  fom_kind.cpp fom_kind.hpp
  fom_quality.cpp fom_quality.hpp
  fom_detect.cpp fom_detect.hpp
  multi_fom.cpp multi_fom.hpp
  params_json.cpp params_json.hpp
  # Ceres is public: olsen9_cost.hpp derives from ceres::CostFunction (GradientChecker tests).
  PUBLIC_LIBS auvmag_io auvmag_geomag Ceres::ceres
  PRIVATE_LIBS auvmag_geodesy nlohmann_json::nlohmann_json)
