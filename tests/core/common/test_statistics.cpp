#include <catch2/catch.hpp>
#include <cmath>

#include "common/statistics.hpp"

TEST_CASE("sample standard deviation and peak-to-peak against hand-worked values") {
  // mean 5, squared deviations 9+1+1+9 = 20, n-1 = 3.
  REQUIRE(auvmag::sampleStd({2, 4, 6, 8}) == Approx(std::sqrt(20.0 / 3.0)).epsilon(1e-15));
  REQUIRE(auvmag::peakToPeak({3, -2.5, 7, 1}) == 9.5);
  REQUIRE(std::isnan(auvmag::sampleStd({1.0})));
  REQUIRE(std::isnan(auvmag::peakToPeak({})));
}
