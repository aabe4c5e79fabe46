target_sources(auvmag_core PRIVATE
  olsen9.cpp olsen9.hpp
  olsen9_cost.cpp olsen9_cost.hpp
  fit.cpp fit.hpp
  fom.cpp fom.hpp
  fom_quality.cpp fom_quality.hpp
  fom_detect.cpp fom_detect.hpp
  multi_fom.cpp multi_fom.hpp
  params_json.cpp params_json.hpp)
# Ceres is public: olsen9_cost.hpp derives from ceres::CostFunction (GradientChecker tests).
target_link_libraries(auvmag_core PUBLIC Ceres::ceres)
