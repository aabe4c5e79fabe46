#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/olsen9_units.hpp"

using namespace auvmag::calibration;

namespace {

Olsen9 example() {
  Olsen9 p;
  p.S = {1.02, 0.98, 1.001};
  p.u_rad = {0.01, -0.02, 0.005};
  p.O_nT = {120.5, -35.25, 8.0};
  return p;
}

}  // namespace

TEST_CASE("display values: S as is, u in degrees, O in nT, in kNames order") {
  const Olsen9 p = example();
  REQUIRE(displayValue(p, 0) == 1.02);
  REQUIRE(displayValue(p, 2) == 1.001);
  // 0.01 rad × 180/π = 0.5729577951308232°.
  REQUIRE(displayValue(p, 3) == Approx(0.5729577951308232).epsilon(1e-15));
  REQUIRE(displayValue(p, 4) == Approx(-1.1459155902616465).epsilon(1e-15));
  REQUIRE(displayValue(p, 7) == -35.25);
  REQUIRE(std::string(displayUnit(1)).empty());
  REQUIRE(std::string(displayUnit(5)) == "deg");
  REQUIRE(std::string(displayUnit(8)) == "nT");
  REQUIRE(displayDecimals(0) == 6);
  REQUIRE(displayDecimals(4) == 4);
  REQUIRE(displayDecimals(6) == 2);
  REQUIRE(std::string(displayGroup(2)) == "S");
  REQUIRE(std::string(displayGroup(3)) == "u_deg");
  REQUIRE(std::string(displayGroup(8)) == "O_nT");
}

TEST_CASE("fromDisplayValues is the inverse of displayValue") {
  Eigen::Matrix<double, 9, 1> values;
  values << 1.1, 0.9, 1.0, 90.0, -45.0, 0.5, 10.0, -20.0, 30.0;
  const Olsen9 p = fromDisplayValues(values);
  REQUIRE(p.S == Eigen::Vector3d(1.1, 0.9, 1.0));
  REQUIRE(p.u_rad[0] == Approx(1.5707963267948966).epsilon(1e-15));
  REQUIRE(p.u_rad[1] == Approx(-0.7853981633974483).epsilon(1e-15));
  REQUIRE(p.O_nT == Eigen::Vector3d(10.0, -20.0, 30.0));
  for (int k = 0; k < Olsen9::kSize; ++k) {
    REQUIRE(displayValue(p, k) == Approx(values[k]).epsilon(1e-15));
  }
}

TEST_CASE("displayJson groups the parameters as params.json does, NaN as null") {
  Olsen9 p = example();
  p.O_nT[2] = std::nan("");
  const auto j = displayJson<nlohmann::ordered_json>(p);
  REQUIRE(j.size() == 3);
  REQUIRE(j.begin().key() == "S");
  REQUIRE((++j.begin()).key() == "u_deg");
  REQUIRE(j["S"].dump() == "[1.02,0.98,1.001]");
  REQUIRE(j["u_deg"][0].get<double>() == displayValue(p, 3));
  REQUIRE(j["O_nT"].dump() == "[120.5,-35.25,null]");
}
