#include "targets/dipole_fit.hpp"

#include "common/error.hpp"

namespace auvmag::targets {

DipoleFit fitDipole(const DipoleSamples&, const Eigen::Vector3d&, double, double, double) {
  throw Error("fitDipole: the dipole inversion is not built yet (branch dipole, in progress)");
}

}  // namespace auvmag::targets
