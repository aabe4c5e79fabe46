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

TEST_CASE("median and upper median of odd and even counts against hand-worked values") {
  REQUIRE(auvmag::median({7, 1, 3}) == 3);
  REQUIRE(auvmag::upperMedian({7, 1, 3}) == 3);
  // Sorted 1 2 4 10: the middles are 2 and 4.
  REQUIRE(auvmag::median({4, 10, 1, 2}) == 3);
  REQUIRE(auvmag::upperMedian({4, 10, 1, 2}) == 4);
  REQUIRE(auvmag::median({-2.5}) == -2.5);
  REQUIRE(std::isnan(auvmag::median({})));
  REQUIRE(std::isnan(auvmag::upperMedian({})));
}

TEST_CASE("median absolute deviation against hand-worked values") {
  // Median 3; |deviations| 2 1 0 1 97 have median 1, untouched by the outlier.
  REQUIRE(auvmag::medianAbsoluteDeviation({1, 2, 3, 4, 100}) == 1);
  // Median 2.5; |deviations| 1.5 0.5 0.5 1.5 have median 1.
  REQUIRE(auvmag::medianAbsoluteDeviation({4, 1, 3, 2}) == 1);
  REQUIRE(std::isnan(auvmag::medianAbsoluteDeviation({})));
}

TEST_CASE("quantiles interpolate linearly between order statistics") {
  // Sorted 1 2 3 4 10 (n − 1 = 4): q 0.25 is rank 1, q 0.9 rank 3.6 = 4 + 0.6 × 6.
  const std::vector<double> v{4, 1, 3, 2, 10};
  REQUIRE(auvmag::quantile(v, 0.0) == 1);
  REQUIRE(auvmag::quantile(v, 0.25) == 2);
  REQUIRE(auvmag::quantile(v, 0.5) == 3);
  REQUIRE(auvmag::quantile(v, 0.9) == Approx(7.6).epsilon(1e-15));
  REQUIRE(auvmag::quantile(v, 1.0) == 10);
  REQUIRE(auvmag::quantile(v, 2.0) == 10);
  REQUIRE(auvmag::quantile(v, -1.0) == 1);
  // Even count 1 2 3 4: rank 1.5 is halfway between 2 and 3.
  REQUIRE(auvmag::quantile({3, 1, 4, 2}, 0.5) == 2.5);
  REQUIRE(auvmag::quantile({5.0}, 0.3) == 5);
  REQUIRE(std::isnan(auvmag::quantile({}, 0.5)));
}
