// Crossover statistics against hand-computed values, and the files they are written to.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "crossovers/statistics.hpp"
#include "test_output.hpp"

namespace xo = auvmag::crossovers;

namespace {

xo::CrossoverResult threeCrossings() {
  xo::CrossoverResult r;
  r.field = "anomaly";
  r.line_names = {"L1", "L2", "T1"};
  // Differences: L1−T1 = +2, L2−T1 = −1, L1−L2 = +5.
  r.crossings.push_back({1714554000.25, 1714557000.5, 0, 2, 43.05, 5.95, 10.0, 8.0});
  r.crossings.push_back({1714555000.0, 1714557100.0, 1, 2, 43.06, 5.96, 7.0, 8.0});
  r.crossings.push_back({1714554100.0, 1714555100.0, 0, 1, 43.07, 5.97, 12.0, 7.0});
  r.skipped_nan = 4;
  return r;
}

}  // namespace

TEST_CASE("summary: count, STD, max |d|, mean of the differences") {
  const xo::CrossoverSummary s = xo::summarize(threeCrossings());
  CHECK(s.field == "anomaly");
  CHECK(s.count == 3);
  CHECK(s.mean_nT == Approx(2.0));
  // deviations 0, −3, 3: sum of squares 18 over n − 1 = 2 → 9.
  CHECK(s.std_nT == Approx(3.0));
  CHECK(s.max_abs_nT == Approx(5.0));
  CHECK(s.skipped_nan == 4);

  const xo::CrossoverSummary none = xo::summarize(xo::CrossoverResult{});
  CHECK(none.count == 0);
  CHECK(std::isnan(none.std_nT));
  CHECK(std::isnan(none.mean_nT));
}

TEST_CASE("per profile: differences signed as seen from the profile") {
  const auto p = xo::perProfile(threeCrossings());
  REQUIRE(p.size() == 3);
  // L1: +2, +5. L2: −1, −5. T1: −2, +1.
  CHECK(p[0].line == "L1");
  CHECK(p[0].n == 2);
  CHECK(p[0].mean_nT == Approx(3.5));
  CHECK(p[0].std_nT == Approx(std::sqrt(4.5)));
  CHECK(p[0].rms_nT == Approx(std::sqrt(14.5)));
  CHECK(p[1].line == "L2");
  CHECK(p[1].mean_nT == Approx(-3.0));
  CHECK(p[1].rms_nT == Approx(std::sqrt(13.0)));
  CHECK(p[2].line == "T1");
  CHECK(p[2].mean_nT == Approx(-0.5));
  CHECK(p[2].std_nT == Approx(std::sqrt(4.5)));
}

TEST_CASE("crossovers.csv, summary JSON and the per-profile table") {
  const std::string dir = auvmag::testing::freshOutputDir("crossovers_statistics").string();
  const xo::CrossoverResult r = threeCrossings();
  xo::writeCrossoversCsv(dir + "/crossovers_three.csv", r);
  const std::string csv = auvmag::testing::fileText(dir + "/crossovers_three.csv");
  CHECK(csv.rfind("time_a,time_b,line_a,line_b,lat,lon,value_a,value_b,difference\n"
                  "2024-05-01T09:00:00.250000Z,2024-05-01T09:50:00.500000Z,L1,T1,"
                  "43.050000000,5.950000000,10.000000,8.000000,2.000000\n",
                  0) == 0);

  xo::writeSummaryJson(dir + "/crossovers_three.json", xo::summarize(r));
  const auto j = nlohmann::json::parse(auvmag::testing::fileText(dir + "/crossovers_three.json"));
  CHECK(j.at("field") == "anomaly");
  CHECK(j.at("count") == 3);
  CHECK(j.at("std_nT").get<double>() == Approx(3.0));
  CHECK(j.at("max_abs_nT").get<double>() == Approx(5.0));
  CHECK(j.at("mean_nT").get<double>() == Approx(2.0));

  xo::writeSummaryJson(dir + "/crossovers_none.json", xo::summarize(xo::CrossoverResult{}));
  CHECK(nlohmann::json::parse(auvmag::testing::fileText(dir + "/crossovers_none.json"))
            .at("std_nT")
            .is_null());

  xo::writePerProfileCsv(dir + "/crossovers_lines.csv", xo::perProfile(r));
  CHECK(auvmag::testing::fileText(dir + "/crossovers_lines.csv")
            .rfind("line,n,mean_nT,std_nT,rms_nT\n"
                   "L1,2,3.500000,2.121320,3.807887\n",
                   0) == 0);
}
