// The known-targets CSV: columns found by name in any order and case, comments and extra
// columns skipped, and every refusal located at its file, line and column.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "io/targets.hpp"
#include "test_output.hpp"

using namespace auvmag;
using Catch::Matchers::Contains;

namespace {

// A folder per file: the test cases run as separate, possibly parallel, ctest tests.
std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = auvmag::testing::freshOutputDir("io_targets/" + name);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void expectRefused(const std::string& name, const std::string& text, std::size_t line,
                   std::size_t column, const std::string& part) {
  const std::string path = writeFile(name, text);
  INFO(name);
  try {
    io::readTargetsCsv(path);
    FAIL("no exception");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == path);
    CHECK(e.line() == line);
    CHECK(e.column() == column);
    CHECK_THAT(e.reason(), Contains(part));
    CHECK_THAT(std::string(e.what()),
               Contains(line ? path + ":" + std::to_string(line) + ":" : path + ": "));
  }
}

}  // namespace

TEST_CASE("Targets are read whatever the column order, case and extra columns") {
  const std::string path = writeFile("targets.csv",
                                     "# targets of the 2024 survey\n"
                                     "\n"
                                     "LON,depth_m,Name,Lat\n"
                                     "5.951234,32.5,wreck A,43.051\n"
                                     "# removed: old buoy\n"
                                     "-0.5,12,\"mooring, north\",-12.25\n"
                                     "  359.5 , 0 , far east ,  0  \n");
  const std::vector<io::Target> t = io::readTargetsCsv(path);
  REQUIRE(t.size() == 3);
  CHECK(t[0].name == "wreck A");
  CHECK(t[0].lat_deg == 43.051);
  CHECK(t[0].lon_deg == 5.951234);
  CHECK(t[1].name == "mooring, north");
  CHECK(t[1].lat_deg == -12.25);
  CHECK(t[1].lon_deg == -0.5);
  CHECK(t[2].name == "far east");
  CHECK(t[2].lat_deg == 0.0);
  CHECK(t[2].lon_deg == 359.5);
}

TEST_CASE("A semicolon-separated targets file and a header without rows") {
  const std::vector<io::Target> t =
      io::readTargetsCsv(writeFile("semicolon.csv", "name;lat;lon\nbuoy;48.5;-4.25\n"));
  REQUIRE(t.size() == 1);
  CHECK(t[0].lat_deg == 48.5);
  CHECK(t[0].lon_deg == -4.25);
  CHECK(io::readTargetsCsv(writeFile("header_only.csv", "# none yet\nname,lat,lon\n")).empty());
}

TEST_CASE("Bad targets files are refused with file, line and column") {
  expectRefused("empty.csv", "", 0, 0, "empty file");
  expectRefused("comments_only.csv", "# nothing\n\n   \n", 0, 0, "empty file");
  expectRefused("no_lon.csv", "# x\nname,lat,longitude\nA,1,2\n", 2, 0, "missing column 'lon'");
  expectRefused("no_name.csv", "lat,lon\n1,2\n", 1, 0, "missing column 'name'");
  expectRefused("bad_lat.csv", "name,lat,lon\nA,43.0,5.0\nB,43.o,5.0\n", 3, 2,
                "bad number for lat: \"43.o\"");
  expectRefused("bad_lon.csv", "name,lon,lat\nA,,43\n", 2, 2, "bad number for lon");
  expectRefused("nan_lat.csv", "name,lat,lon\nA,nan,5\n", 2, 2, "bad number for lat");
  expectRefused("lat_range.csv", "name,lon,lat\nA,5,91.5\n", 2, 3, "latitude out of range");
  expectRefused("lon_range.csv", "name,lat,lon\nA,5,-200\n", 2, 3, "longitude out of range");
  expectRefused("short_row.csv", "name,lat,lon\nA,5\n", 2, 3, "missing field 'lon'");
  expectRefused("empty_name.csv", "lat,lon,name\n1,2,\"\"\n", 2, 3, "empty target name");
  const std::string absent =
      (auvmag::testing::freshOutputDir("io_targets/absent") / "absent.csv").string();
  CHECK_THROWS_WITH(io::readTargetsCsv(absent), Contains(absent) && Contains("cannot open"));
}
