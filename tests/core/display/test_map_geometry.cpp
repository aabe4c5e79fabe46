// The map's numerics: saturation percentiles (NumPy's linear interpolation) and the
// lasso's even-odd point-in-polygon rule.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "display/map_geometry.hpp"

using namespace auvmag::display;

TEST_CASE("Percentiles interpolate linearly between order statistics, ignoring NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // numpy.percentile([4, nan, 1, 3, 2, 10], [0, 25, 90, 100]) over the finite values
  // [1, 2, 3, 4, 10] = 1, 2, 7.6, 10.
  const std::vector<double> values{4, nan, 1, 3, 2, 10};
  CHECK(percentileRange(values, 0, 100) == std::array<double, 2>{1, 10});
  const auto r = percentileRange(values, 25, 90);
  CHECK(r[0] == Approx(2.0).epsilon(1e-15));
  CHECK(r[1] == Approx(7.6).epsilon(1e-15));
  CHECK(percentileRange({5.0}, 10, 90) == std::array<double, 2>{5, 5});
  const auto none = percentileRange({nan, nan}, 0, 100);
  CHECK(std::isnan(none[0]));
  CHECK(std::isnan(none[1]));
  CHECK_THROWS_AS(percentileRange(values, -1, 50), std::invalid_argument);
  CHECK_THROWS_AS(percentileRange(values, 60, 50), std::invalid_argument);
  CHECK_THROWS_AS(percentileRange(values, 0, 100.5), std::invalid_argument);
}

TEST_CASE("Even-odd rule: a square, a concave U and a self-crossing bow tie") {
  const std::vector<MapPoint> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  CHECK(insidePolygon(square, 5, 5));
  CHECK_FALSE(insidePolygon(square, 11, 5));
  CHECK_FALSE(insidePolygon(square, 5, -0.1));
  // A U open to the north: the notch 4 … 6 east above 2 north is outside.
  const std::vector<MapPoint> u{{0, 0}, {10, 0}, {10, 10}, {6, 10},
                                {6, 2}, {4, 2},  {4, 10},  {0, 10}};
  CHECK(insidePolygon(u, 2, 8));
  CHECK(insidePolygon(u, 8, 8));
  CHECK_FALSE(insidePolygon(u, 5, 8));
  CHECK(insidePolygon(u, 5, 1));
  // The bow tie (0,0)-(10,10)-(10,0)-(0,10) holds the left and right triangles only.
  const std::vector<MapPoint> bow{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  CHECK(insidePolygon(bow, 2, 5));
  CHECK(insidePolygon(bow, 8, 5));
  CHECK_FALSE(insidePolygon(bow, 5, 2));
  CHECK_FALSE(insidePolygon(bow, 5, 8));
  // A ray through a vertex counts it once: (5, 10) is the apex of this triangle.
  const std::vector<MapPoint> triangle{{0, 0}, {10, 0}, {5, 10}};
  CHECK(insidePolygon(triangle, 5, 5));
  CHECK_FALSE(insidePolygon(triangle, -1, 10));
}

TEST_CASE("pointsInside returns ascending indices, skipping NaN points") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<MapPoint> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<double> east{1, 20, 5, nan, 9, 5};
  const std::vector<double> north{1, 5, 5, 5, 9.5, nan};
  CHECK(pointsInside(square, east, north) == std::vector<std::size_t>{0, 2, 4});
  CHECK(pointsInside({{0, 0}, {10, 10}}, east, north).empty());  // not a polygon
}
