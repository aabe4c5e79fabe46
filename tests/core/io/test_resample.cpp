// Interpolation onto sample times: linear, angles through unit vectors, step labels, gaps.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/resample.hpp"

using namespace auvmag::io;

TEST_CASE("bracketTimes: inside, exact, outside and across a long gap") {
  const std::vector<double> src = {0, 1, 2, 6, 7};
  const std::vector<double> dst = {-0.5, 0, 0.25, 2, 3, 6, 6.5, 7, 7.5};
  const auto b = bracketTimes(src, dst, 2.0);
  CHECK(!b[0].valid());
  CHECK(b[1].index == 0);
  CHECK(b[1].w == 0);
  CHECK(b[2].index == 0);
  CHECK(b[2].w == 0.25);
  CHECK(b[3].index == 2);  // exactly on the sample before the gap
  CHECK(b[3].w == 0);
  CHECK(!b[4].valid());  // inside the 4 s gap
  CHECK(b[5].index == 3);
  CHECK(b[6].w == 0.5);
  CHECK(b[7].index == 4);  // the last sample
  CHECK(!b[8].valid());
  const auto runs = missingRuns(b);
  REQUIRE(runs.size() == 3);
  CHECK(runs[1].first == 4);
  CHECK(runs[1].last == 4);
  CHECK(runs[2].first == 8);
}

TEST_CASE("interpolateLinear and interpolateStep") {
  const std::vector<double> src_t = {0, 2};
  const auto b = bracketTimes(src_t, {0, 0.5, 1, 2, 3}, 5.0);
  const auto v = interpolateLinear({10, 20}, b);
  CHECK(v[0] == 10);
  CHECK(v[1] == 12.5);
  CHECK(v[2] == 15);
  CHECK(v[3] == 20);
  CHECK(std::isnan(v[4]));
  const auto s = interpolateStep({7, 8}, b, -1);
  CHECK(s == std::vector<std::int32_t>{7, 7, 7, 8, -1});
}

TEST_CASE("interpolateAngle passes through north and keeps ranges") {
  const auto b = bracketTimes({0, 1}, {0, 0.5, 0.75, 1}, 2.0);
  const auto h = interpolateAngle({359, 1}, b, true);
  CHECK(h[0] == Approx(359));
  CHECK(h[1] == Approx(0).margin(1e-12));
  CHECK(h[2] == Approx(0.5).epsilon(1e-4));  // small-angle: nearly linear through 0
  CHECK(h[3] == Approx(1));
  const auto h2 = interpolateAngle({350, 10}, b, true);
  CHECK(h2[1] == Approx(0).margin(1e-12));
  const auto r = interpolateAngle({179, -179}, b, false);
  CHECK(std::abs(r[1]) == Approx(180));
  CHECK(r[1] == 180);  // (−180, 180]
  CHECK(wrap360(-1e-17) == 0);
  CHECK(wrap360(-90) == 270);
  CHECK(wrap360(720.5) == 0.5);
}
