#pragma once
// The numerics of the map views: saturated colour ranges and lasso hit tests.

#include <array>
#include <cstddef>
#include <vector>

namespace auvmag::display {

/// The low_pct and high_pct percentiles (0 … 100) of the finite values, linearly interpolated
/// between order statistics (NumPy's default): (0, 100) is (min, max). NaN, NaN when no value
/// is finite. Throws std::invalid_argument unless 0 <= low_pct <= high_pct <= 100.
std::array<double, 2> percentileRange(const std::vector<double>& values, double low_pct,
                                      double high_pct);

struct MapPoint {
  double east_m = 0;
  double north_m = 0;
};

/// Whether (east_m, north_m) lies inside the closed polygon by the even-odd rule (a point of
/// the boundary may fall either way).
bool insidePolygon(const std::vector<MapPoint>& polygon, double east_m, double north_m);

/// Indices (ascending) of the points inside the polygon by the even-odd rule; NaN points are
/// never inside.
std::vector<std::size_t> pointsInside(const std::vector<MapPoint>& polygon,
                                      const std::vector<double>& east_m,
                                      const std::vector<double>& north_m);

}  // namespace auvmag::display
