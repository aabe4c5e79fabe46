// The plausibility limits of fitOlsen9, scaled to the manoeuvre's reference field: a hard-iron
// offset is judged against the field the sensor measures (a MEMS sensor next to a battery can
// read offsets larger than the Earth's field), sensitivities and angles against their nominal
// values; and the warning for the run-away a constant reference allows.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "calibration/fit_internal.hpp"

namespace auvmag::calibration::fit_detail {
namespace {

// Sensitivities and angles of a working sensor: |S − 1| up to 0.2 and |u| up to 10° are
// plausible. Ceres searches a box 1.5 times wider, which also keeps the model defined
// (sin²u2 + sin²u3 < 1) and the sensitivities away from the run-away below.
constexpr double kAbsurdS = 0.2, kAbsurdU_rad = degToRad(10.0);
constexpr double kBoxFactor = 1.5;

}  // namespace

Plausibility plausibility(const FitSamples& s, const FitOptions& options) {
  double f_max = 0;
  for (double f : s.f_ref_nT) f_max = std::max(f_max, f);
  Plausibility p;
  p.s = kAbsurdS;
  p.u_rad = kAbsurdU_rad;
  p.o_nT = options.offset_limit_factor * f_max;
  return p;
}

Plausibility searchBox(const Plausibility& absurd) {
  return {kBoxFactor * absurd.s, kBoxFactor * absurd.u_rad, kBoxFactor * absurd.o_nT};
}

bool isAbsurd(const Vector9& theta, int k, const Plausibility& p) {
  const double v = theta[k];
  if (k < 3) return std::abs(v - 1.0) > p.s;
  if (k < 6) return std::abs(v) > p.u_rad;
  return std::abs(v) > p.o_nT;
}

std::string describeLimits(const Plausibility& p) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "|S-1| " << p.s << std::setprecision(0) << ", |u| "
    << radToDeg(p.u_rad) << " deg, |O| " << p.o_nT << " nT";
  return s.str();
}

bool sensitivitiesRanAway(const Vector9& theta, const Plausibility& p) {
  int beyond = 0, above = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(theta[k] - 1.0) > p.s) ++beyond;
    if (theta[k] > 1.0) ++above;
  }
  return beyond >= 2 && (above == 3 || above == 0);
}

std::string runAwayWarning() {
  return "the sensitivities ran away together (S1, S2, S3 left the plausible band on the same "
         "side): with a constant or nearly constant reference the model fits best with S and O "
         "growing without bound (|H_cal| tends to the constant |S^-1 O|), a collapsing residual "
         "that means nothing; the fit was kept within the band, and a reference that varies "
         "along the manoeuvre (or a smaller offset limit) would settle it";
}

}  // namespace auvmag::calibration::fit_detail
