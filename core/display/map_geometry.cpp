#include "display/map_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "common/statistics.hpp"

namespace auvmag::display {

std::array<double, 2> percentileRange(const std::vector<double>& values, double low_pct,
                                      double high_pct) {
  if (!(0 <= low_pct && low_pct <= high_pct && high_pct <= 100))
    throw std::invalid_argument("saturation percentiles must satisfy 0 <= low <= high <= 100");
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return {quantile(finite, low_pct / 100.0), quantile(std::move(finite), high_pct / 100.0)};
}

bool insidePolygon(const std::vector<MapPoint>& polygon, double east_m, double north_m) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const MapPoint& a = polygon[i];
    const MapPoint& b = polygon[j];
    // Half-open in north, so a vertex on the ray is counted once.
    if ((a.north_m > north_m) != (b.north_m > north_m)) {
      const double cross_east =
          a.east_m + (north_m - a.north_m) / (b.north_m - a.north_m) * (b.east_m - a.east_m);
      if (east_m < cross_east) inside = !inside;
    }
  }
  return inside;
}

std::vector<std::size_t> pointsInside(const std::vector<MapPoint>& polygon,
                                      const std::vector<double>& east_m,
                                      const std::vector<double>& north_m) {
  std::vector<std::size_t> inside;
  if (polygon.size() < 3) return inside;
  const std::size_t n = std::min(east_m.size(), north_m.size());
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(east_m[i]) && std::isfinite(north_m[i]) &&
        insidePolygon(polygon, east_m[i], north_m[i]))
      inside.push_back(i);
  return inside;
}

}  // namespace auvmag::display
