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

TEST_CASE("a key given twice in one object is refused at its line and column") {
  using Json = nlohmann::json;
  const std::string text =
      "{\n  \"a\": 1,\n  \"b\": {\"x\": 1, \"y\": [1, {\"x\": 2}]},\n  \"a\": 2\n}\n";
  try {
    auvmag::parseJsonText<Json>(text, "p.json");
    FAIL("accepted");
  } catch (const auvmag::InputError& e) {
    CHECK(e.line() == 4);
    CHECK(e.column() == 3);
    CHECK(e.reason() == "key \"a\" is given twice in one object: keep one");
  }
  // The same name in different objects, in strings and escaped quotes is not a duplicate.
  const std::string fine = R"({"x": 1, "o": {"x": 2}, "s": "\"x\": 3", "t": {"x\"": 1, "x": 2}})";
  CHECK(auvmag::parseJsonText<Json>(fine, "f.json")["o"]["x"] == 2);
  std::string key;
  CHECK(auvmag::duplicateKeyAt(R"({"k": [ {"a": 1, "a": 2} ]})", key) == 17);
  CHECK(key == "a");
  CHECK(auvmag::duplicateKeyAt("[1, 2, {}]", key) == std::string_view::npos);
}
