// processed.csv (docs/spec.md §4): the column order, empty cells for NaN and for no profile, the
// round trip of every value at the written precision, and bad files refused with a location.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/time.hpp"
#include "processing/processed_csv.hpp"
#include "test_output.hpp"

using namespace auvmag::processing;

namespace {

// A folder per file: the test cases run as separate, possibly parallel, ctest tests.
std::string freshPath(const std::string& name) {
  return (auvmag::testing::freshOutputDir("processing_csv/" + name) / name).string();
}

ProcessedSurvey sample() {
  ProcessedSurvey s;
  const double t0 = *auvmag::parseIsoTime("2024-05-01T09:00:59.900Z");
  for (int i = 0; i < 4; ++i) {
    s.time_s.push_back(t0 + 0.1 * i);
    s.lat_deg.push_back(43.0512345678 + 1e-6 * i);
    s.lon_deg.push_back(-5.9512345678 - 1e-6 * i);
    s.depth_m.push_back(55.25 + i);
  }
  s.lat_deg[2] = NAN;
  s.line = {-1, 0, 0, 1};
  s.line_names = {"L1", "tie, 2"};
  s.field_names = {"tmi_raw", "tmi_cal", "tmi_filt", "igrf_f", "anomaly", "base_var"};
  s.fields = {{47001.1234, 47002.5, 47003.5, 47004.5},
              {47000.0, 47001.0, NAN, 47003.0},
              {47000.5, 47001.5, 47002.5, 47003.5},
              {46990.0, 46990.1, 46990.2, 46990.3},
              {NAN, -1.25, 1.25, 0.0},
              {0.1, 0.2, 0.3, 0.4}};
  return s;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("processed_csv: docs/spec.md §4 column order, ISO times, empty cells") {
  const std::string path = freshPath("processed_order.csv");
  writeProcessedCsv(path, sample());
  std::istringstream in(auvmag::testing::fileText(path));
  std::string header, r0, r1, r2, r3;
  std::getline(in, header);
  std::getline(in, r0);
  std::getline(in, r1);
  std::getline(in, r2);
  std::getline(in, r3);
  CHECK(header == "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly,base_var");
  CHECK(r0 ==
        "2024-05-01T09:00:59.900Z,43.05123457,-5.95123457,55.250,,47001.123,47000.000,"
        "47000.500,46990.000,,0.100");
  // 59.9 s + 0.1 s carries into the next minute.
  CHECK(r1.rfind("2024-05-01T09:01:00.000Z,", 0) == 0);
  CHECK(r2 ==
        "2024-05-01T09:01:00.100Z,,-5.95123657,57.250,L1,47003.500,,47002.500,46990.200,"
        "1.250,0.300");
  CHECK(r3.find(",\"tie, 2\",") != std::string::npos);
}

TEST_CASE("processed_csv: round trip") {
  const std::string path = freshPath("processed_round_trip.csv");
  const ProcessedSurvey a = sample();
  writeProcessedCsv(path, a);
  const ProcessedSurvey b = readProcessedCsv(path);
  REQUIRE(b.size() == 4);
  CHECK(b.field_names == a.field_names);
  CHECK(b.line_names == a.line_names);
  CHECK(b.line == a.line);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(b.time_s[i] == Approx(a.time_s[i]).margin(5e-4));
    CHECK(std::isnan(b.lat_deg[i]) == std::isnan(a.lat_deg[i]));
    if (!std::isnan(a.lat_deg[i])) CHECK(b.lat_deg[i] == Approx(a.lat_deg[i]).margin(5e-9));
    CHECK(b.lon_deg[i] == Approx(a.lon_deg[i]).margin(5e-9));
    CHECK(b.depth_m[i] == Approx(a.depth_m[i]).margin(5e-4));
    for (std::size_t k = 0; k < a.fields.size(); ++k) {
      const double x = a.fields[k][i], y = b.fields[k][i];
      CHECK(std::isnan(x) == std::isnan(y));
      if (!std::isnan(x)) CHECK(y == Approx(x).margin(5e-4));
    }
  }
  CHECK(b.field("anomaly")[2] == Approx(1.25));
  CHECK_THROWS_WITH(b.field("nope"), Catch::Contains("tmi_filt"));
}

TEST_CASE("processed_csv: extra columns and numeric times are read, bad files are located") {
  const std::string ok = freshPath("processed_extra.csv");
  write(ok,
        "# comment\nTime,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly,alt\n"
        "1714554000.5,43,6,50,A,1,2,3,4,5,7.5\n");
  const ProcessedSurvey s = readProcessedCsv(ok);
  REQUIRE(s.size() == 1);
  CHECK(s.time_s[0] == 1714554000.5);
  CHECK(s.field("alt")[0] == 7.5);
  CHECK(s.line_names == std::vector<std::string>{"A"});

  auto fails = [](const std::string& text, std::size_t line, std::size_t column) {
    const std::string path = freshPath("processed_bad.csv");
    write(path, text);
    try {
      readProcessedCsv(path);
    } catch (const auvmag::InputError& e) {
      INFO(e.what());
      CHECK(e.line() == line);
      CHECK(e.column() == column);
      return;
    }
    FAIL("accepted:\n" << text);
  };
  const std::string h = "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly\n";
  fails("time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f\n", 1, 0);
  fails(h + "2024-05-01T09:00:00Z,43,6,50,A,1,2,x,4,5\n", 2, 8);
  fails(h + "2024-05-01T09:00:00Z,43,6,50,A,1,2,3,4\n", 2, 10);
  fails(h + "2024-13-01T09:00:00Z,43,6,50,A,1,2,3,4,5\n", 2, 1);
  fails("", 0, 0);
  // Rows out of time order (a shuffled file) would join samples that are not neighbours.
  fails(h + "2024-05-01T09:00:01Z,43,6,50,A,1,2,3,4,5\n2024-05-01T09:00:02Z,43,6,50,A,1,2,3,4,5\n"
            "2024-05-01T09:00:00Z,43,6,50,A,1,2,3,4,5\n",
        4, 1);
  CHECK_THROWS_AS(readProcessedCsv(freshPath("does_not_exist.csv")), auvmag::Error);
}

TEST_CASE("processed_csv: the flag column after the §4 columns, read back bit for bit") {
  const std::string path = freshPath("processed_flag.csv");
  ProcessedSurvey s = sample();
  // spike; masked; lag edge + masked; skipped.
  s.flag = {1, 2, 6, 8};
  writeProcessedCsv(path, s);
  std::istringstream in(auvmag::testing::fileText(path));
  std::string header, r0;
  std::getline(in, header);
  std::getline(in, r0);
  CHECK(header == "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly,flag,base_var");
  CHECK(r0.substr(r0.size() - 9) == ",,1,0.100");
  const ProcessedSurvey back = readProcessedCsv(path);
  CHECK(back.flag == s.flag);
  CHECK(back.field_names == s.field_names);
  CHECK(back.field("base_var")[3] == 0.4);

  // Without it, no flag; a flag that is no 0–255 integer is refused where it is.
  writeProcessedCsv(path, sample());
  CHECK(auvmag::testing::fileText(path).find("flag") == std::string::npos);
  CHECK(readProcessedCsv(path).flag.empty());
  write(path,
        "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly,flag\n"
        "2024-05-01T09:00:00Z,43,5,10,L1,1,2,3,4,5,0\n"
        "2024-05-01T09:00:01Z,43,5,10,L1,1,2,3,4,5,2.5\n");
  CHECK_THROWS_WITH(readProcessedCsv(path),
                    Catch::Contains(":3:11") && Catch::Contains("not an integer 0–255"));
}
