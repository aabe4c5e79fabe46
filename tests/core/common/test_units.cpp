#include <catch2/catch.hpp>
#include <cmath>

#include "common/units.hpp"

using auvmag::degToRad;
using auvmag::kPi;
using auvmag::radToDeg;

TEST_CASE("π and the degree/radian conversions against hand-worked values") {
  STATIC_REQUIRE(degToRad(180.0) == kPi);
  REQUIRE(kPi == std::acos(-1.0));
  REQUIRE(degToRad(90.0) == kPi / 2);
  REQUIRE(degToRad(-45.0) == -kPi / 4);
  REQUIRE(radToDeg(1.0) == Approx(57.29577951308232).epsilon(1e-15));
  REQUIRE(radToDeg(kPi / 6) == Approx(30.0).epsilon(1e-15));
  REQUIRE(radToDeg(degToRad(123.456)) == Approx(123.456).epsilon(1e-15));
  REQUIRE(degToRad(0.0) == 0.0);
}
