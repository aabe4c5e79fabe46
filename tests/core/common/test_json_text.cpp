#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/json_text.hpp"

TEST_CASE("jsonNumber writes a finite value as a number and no value as null") {
  using Json = nlohmann::ordered_json;
  REQUIRE(auvmag::jsonNumber<Json>(2.5).dump() == "2.5");
  REQUIRE(auvmag::jsonNumber<Json>(-0.1).get<double>() == -0.1);
  REQUIRE(auvmag::jsonNumber<Json>(std::nan("")).is_null());
  REQUIRE(auvmag::jsonNumber<nlohmann::json>(std::numeric_limits<double>::infinity()).dump() ==
          "null");
}
