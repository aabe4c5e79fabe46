#include "geodesy/local_projection.hpp"

#include <cmath>

namespace auvmag::geodesy {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWgs84A_m = 6378137.0;
constexpr double kWgs84F = 1.0 / 298.257223563;

struct Radii {
  double meridian_m;  ///< north-south radius of curvature at lat0
  double parallel_m;  ///< radius of the parallel at lat0 (normal radius × cos lat0)
};

Radii radiiAt(double lat0_deg) {
  const double e2 = kWgs84F * (2 - kWgs84F);
  const double phi0 = lat0_deg * kPi / 180;
  const double s = std::sin(phi0);
  const double w = std::sqrt(1 - e2 * s * s);
  return {kWgs84A_m * (1 - e2) / (w * w * w), kWgs84A_m / w * std::cos(phi0)};
}

}  // namespace

LocalProjection::EastNorth LocalProjection::toLocal(double lat_deg, double lon_deg) const {
  const Radii r = radiiAt(lat0_deg);
  // Across the antimeridian the longitude difference must stay the short way round.
  const double dlon_deg = std::remainder(lon_deg - lon0_deg, 360.0);
  return {r.parallel_m * dlon_deg * kPi / 180, r.meridian_m * (lat_deg - lat0_deg) * kPi / 180};
}

LocalProjection::LatLon LocalProjection::toGeographic(double east_m, double north_m) const {
  const Radii r = radiiAt(lat0_deg);
  const double lon_deg = lon0_deg + east_m / r.parallel_m * 180 / kPi;
  return {lat0_deg + north_m / r.meridian_m * 180 / kPi, std::remainder(lon_deg, 360.0)};
}

}  // namespace auvmag::geodesy
