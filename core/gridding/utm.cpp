#include "gridding/utm.hpp"

#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "common/parallel.hpp"

namespace auvmag::gridding {
namespace {

constexpr double kFalseEasting_m = 500000.0;
constexpr double kFalseNorthingSouth_m = 10000000.0;

double centralMeridian_deg(int zone) { return 6.0 * zone - 183.0; }

}  // namespace

UtmZone utmZoneAt(double lat_deg, double lon_deg) {
  if (!(std::abs(lat_deg) <= 84.0) || !std::isfinite(lon_deg)) {
    throw Error("no UTM zone at latitude " + std::to_string(lat_deg) + ", longitude " +
                std::to_string(lon_deg) +
                " (UTM covers 80S to 84N; polar grids are not supported)");
  }
  UtmZone z;
  z.zone = GeographicLib::UTMUPS::StandardZone(lat_deg, lon_deg);
  z.northern = lat_deg >= 0;
  if (z.zone < 1 || z.zone > 60) {
    throw Error("no UTM zone at latitude " + std::to_string(lat_deg) + " (polar, UPS)");
  }
  return z;
}

UtmZone surveyZone(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg) {
  double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min;
  double lon_min = lat_min, lon_max = -lat_min;
  double lon_ref = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = std::min(lat_deg.size(), lon_deg.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double lat = lat_deg[i];
    double lon = lon_deg[i];
    if (!std::isfinite(lat) || !std::isfinite(lon)) continue;
    if (std::isnan(lon_ref)) lon_ref = lon;
    lon = lon_ref + std::remainder(lon - lon_ref, 360.0);
    lat_min = std::min(lat_min, lat);
    lat_max = std::max(lat_max, lat);
    lon_min = std::min(lon_min, lon);
    lon_max = std::max(lon_max, lon);
  }
  if (std::isnan(lon_ref))
    throw Error("no sample has a position (lat, lon): cannot choose a UTM zone");
  const double lon_centre = std::remainder(0.5 * (lon_min + lon_max), 360.0);
  return utmZoneAt(0.5 * (lat_min + lat_max), lon_centre);
}

void toUtm(const UtmZone& zone, double lat_deg, double lon_deg, double& east_m, double& north_m) {
  double x = 0, y = 0;
  GeographicLib::TransverseMercator::UTM().Forward(centralMeridian_deg(zone.zone), lat_deg, lon_deg,
                                                   x, y);
  east_m = x + kFalseEasting_m;
  north_m = zone.northern ? y : y + kFalseNorthingSouth_m;
}

void fromUtm(const UtmZone& zone, double east_m, double north_m, double& lat_deg, double& lon_deg) {
  const double y = zone.northern ? north_m : north_m - kFalseNorthingSouth_m;
  GeographicLib::TransverseMercator::UTM().Reverse(centralMeridian_deg(zone.zone),
                                                   east_m - kFalseEasting_m, y, lat_deg, lon_deg);
}

double gridConvergence_deg(const UtmZone& zone, double east_m, double north_m) {
  const double y = zone.northern ? north_m : north_m - kFalseNorthingSouth_m;
  double lat_deg = 0, lon_deg = 0, gamma_deg = 0, scale = 0;
  GeographicLib::TransverseMercator::UTM().Reverse(centralMeridian_deg(zone.zone),
                                                   east_m - kFalseEasting_m, y, lat_deg, lon_deg,
                                                   gamma_deg, scale);
  return gamma_deg;
}

void toUtm(const UtmZone& zone, const std::vector<double>& lat_deg,
           const std::vector<double>& lon_deg, std::vector<double>& east_m,
           std::vector<double>& north_m) {
  const std::size_t n = std::min(lat_deg.size(), lon_deg.size());
  east_m.assign(n, std::numeric_limits<double>::quiet_NaN());
  north_m.assign(n, std::numeric_limits<double>::quiet_NaN());
  // A microsecond a sample: a sixth of gridding ten million of them, shared over the cores.
  parallelPieces(n, 1 << 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (std::isfinite(lat_deg[i]) && std::isfinite(lon_deg[i])) {
        toUtm(zone, lat_deg[i], lon_deg[i], east_m[i], north_m[i]);
      }
    }
  });
}

}  // namespace auvmag::gridding
