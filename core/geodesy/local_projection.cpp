#include "geodesy/local_projection.hpp"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace auvmag::geodesy {
namespace {

const GeographicLib::TransverseMercator& unitScaleTm() {
  static const GeographicLib::TransverseMercator tm(GeographicLib::Constants::WGS84_a(),
                                                    GeographicLib::Constants::WGS84_f(), 1.0);
  return tm;
}

// Within this |Δlat| + |Δlon| (≈ 2 m) of its knot a sample is carried by the Jacobian: the
// neglected second-order term, |d|² tan(lat) / 2R, stays below 1 µm.
constexpr double kKnotDeg = 2e-5;
// The finite-difference step of the Jacobian.
constexpr double kStepDeg = 1e-6;

}  // namespace

LocalProjection::LocalProjection(double lat0_deg, double lon0_deg)
    : lat0_deg_(lat0_deg), lon0_deg_(lon0_deg) {
  double east_m = 0;
  unitScaleTm().Forward(lon0_deg, lat0_deg, lon0_deg, east_m, north0_m_);
}

LocalProjection::EastNorth LocalProjection::toLocal(double lat_deg, double lon_deg) const {
  EastNorth en;
  unitScaleTm().Forward(lon0_deg_, lat_deg, lon_deg, en.east_m, en.north_m);
  en.north_m -= north0_m_;
  return en;
}

LocalProjection::LatLon LocalProjection::toGeographic(double east_m, double north_m) const {
  LatLon ll;
  unitScaleTm().Reverse(lon0_deg_, east_m, north_m + north0_m_, ll.lat_deg, ll.lon_deg);
  return ll;
}

void LocalProjection::toLocal(const std::vector<double>& lat_deg,
                              const std::vector<double>& lon_deg, std::vector<double>& east_m,
                              std::vector<double>& north_m, const Progress* progress,
                              const std::vector<bool>* keep) const {
  const std::size_t n = std::min(lat_deg.size(), lon_deg.size());
  east_m.assign(n, std::numeric_limits<double>::quiet_NaN());
  north_m.assign(n, std::numeric_limits<double>::quiet_NaN());
  double knot_lat = std::numeric_limits<double>::quiet_NaN(), knot_lon = knot_lat;
  EastNorth knot;
  double de_dlat = 0, dn_dlat = 0, de_dlon = 0, dn_dlon = 0;
  constexpr std::size_t kReportEvery = std::size_t{1} << 16;
  for (std::size_t i = 0; i < n; ++i) {
    if (progress && i % kReportEvery == 0) progress->update(double(i) / double(n), "projecting");
    const double lat = lat_deg[i], lon = lon_deg[i];
    if (!std::isfinite(lat) || !std::isfinite(lon) || (keep && !(*keep)[i])) continue;
    if (!(std::abs(lat - knot_lat) + std::abs(lon - knot_lon) < kKnotDeg)) {
      knot_lat = lat;
      knot_lon = lon;
      knot = toLocal(lat, lon);
      const double lat1 = lat + (lat > 0 ? -kStepDeg : kStepDeg);  // stays within ±90°
      const EastNorth along_meridian = toLocal(lat1, lon);
      de_dlat = (along_meridian.east_m - knot.east_m) / (lat1 - lat);
      dn_dlat = (along_meridian.north_m - knot.north_m) / (lat1 - lat);
      const EastNorth along_parallel = toLocal(lat, lon + kStepDeg);
      de_dlon = (along_parallel.east_m - knot.east_m) / kStepDeg;
      dn_dlon = (along_parallel.north_m - knot.north_m) / kStepDeg;
    }
    const double dlat = lat - knot_lat, dlon = lon - knot_lon;
    east_m[i] = knot.east_m + de_dlat * dlat + de_dlon * dlon;
    north_m[i] = knot.north_m + dn_dlat * dlat + dn_dlon * dlon;
  }
}

}  // namespace auvmag::geodesy
