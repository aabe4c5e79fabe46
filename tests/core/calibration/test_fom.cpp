#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "calibration/fom.hpp"
#include "calibration/fom_detect.hpp"
#include "calibration/fom_quality.hpp"
#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "synthetic_log.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {
// Transit 300 s, a 120 s spin (3 deg/s, pitch ±15°, roll ±20°), transit 300 s.
auvmag::io::DiveLog spinLog(const Olsen9& truth) {
  return makeLog({{300, 0, 1, 1}, {120, 3.0, 15, 20, 0.5}, {300, 0, 1, 1}}, truth);
}
const double kStart = auvmag::unixFromCivil(2024, 5, 1) + 9 * 3600.0;
}  // namespace

TEST_CASE("parseInterval reads START/END and refuses anything else") {
  const TimeInterval i = parseInterval("2024-05-01T09:05:00Z/2024-05-01T09:07:00.5Z");
  REQUIRE(i.start_s == Approx(kStart + 300.0));
  REQUIRE(i.end_s - i.start_s == Approx(120.5));
  REQUIRE_THROWS_WITH(parseInterval("2024-05-01T09:05:00Z"), Catch::Contains("START/END"));
  REQUIRE_THROWS_WITH(parseInterval("yesterday/today"), Catch::Contains("ISO 8601"));
  REQUIRE_THROWS_WITH(parseInterval("2024-05-01T09:07:00Z/2024-05-01T09:05:00Z"),
                      Catch::Contains("later than START"));
}

TEST_CASE("against the IGRF, a spin in a synthetic log recovers the true parameters") {
  const Olsen9 truth = trueParams();
  const auto log = spinLog(truth);
  const TimeInterval fom{kStart + 300.0, kStart + 420.0};
  const FitSamples s = extractSamples(log, fom, Reference::Igrf);
  REQUIRE(s.size() == 1201);
  REQUIRE(s.skipped_nan == 0);
  // The IGRF reference is the same field the log was generated from (height = -depth).
  for (std::size_t i = 0; i < s.size(); i += 100) {
    REQUIRE(s.f_ref_nT[i] == Approx(log.f_ref_nT[3000 + i]).margin(1e-6));
  }
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport());
  const auto err = (r.params.vector() - truth.vector()).cwiseAbs();
  REQUIRE(err.head<6>().maxCoeff() < 1e-6);
  REQUIRE(err.tail<3>().maxCoeff() < 1e-3);
  const ResidualStats st = residualStats(s, r.params);
  REQUIRE(st.std_cal_nT < 1e-4);
  REQUIRE(st.std_raw_nT > 50.0);
  REQUIRE(st.heading_effect_removed_pct > 99.9);
}

TEST_CASE("extractSamples refuses what it cannot calibrate on, with clear messages") {
  const auto log = spinLog(trueParams());
  SECTION("an interval outside the log") {
    REQUIRE_THROWS_WITH(
        extractSamples(log, {kStart + 600, kStart + 900}, Reference::Igrf),
        Catch::Contains("is outside the log, which spans 2024-05-01T09:00:00.000Z"));
  }
  SECTION("too few samples") {
    REQUIRE_THROWS_WITH(
        extractSamples(log, {kStart + 10, kStart + 13}, Reference::Igrf),
        Catch::Contains("holds only 31 usable samples") && Catch::Contains("at least 50"));
  }
  SECTION("no position with the IGRF reference") {
    auto no_pos = log;
    no_pos.lat_deg.clear();
    no_pos.lon_deg.clear();
    no_pos.depth_m.clear();
    REQUIRE_THROWS_WITH(
        extractSamples(no_pos, {kStart + 300, kStart + 420}, Reference::Igrf),
        "the log has no lat/lon/depth: use --reference column with an f_ref column");
    // ... while the f_ref column still works.
    REQUIRE(extractSamples(no_pos, {kStart + 300, kStart + 420}, Reference::Column).size() == 1201);
  }
  SECTION("no f_ref with the column reference") {
    auto no_ref = log;
    no_ref.f_ref_nT.clear();
    REQUIRE_THROWS_WITH(extractSamples(no_ref, {kStart + 300, kStart + 420}, Reference::Column),
                        Catch::Contains("no f_ref column"));
  }
  SECTION("NaN stretches inside the FoM are skipped and counted") {
    auto gappy = log;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 3100; i < 3150; ++i) gappy.lat_deg[i] = nan;
    for (std::size_t i = 3300; i < 3310; ++i) gappy.mag_z_nT[i] = nan;
    const FitSamples s = extractSamples(gappy, {kStart + 300, kStart + 420}, Reference::Igrf);
    REQUIRE(s.skipped_nan == 60);
    REQUIRE(s.size() == 1141);
    const FitResult r = fitOlsen9(s);
    REQUIRE(r.skipped_nan == 60);
    REQUIRE(r.warnings.front() == "60 samples with NaN (gaps in a channel) were skipped");
  }
}

TEST_CASE("FoM quality: duration, footprint, heading coverage, attitude, IGRF gradient") {
  const auto log = spinLog(trueParams());
  const FomQuality q = assessFom(log, {kStart + 300.0, kStart + 420.0});
  REQUIRE(q.samples == 1201);
  REQUIRE(q.duration_s == Approx(120.0));
  REQUIRE(q.heading_source == "heading");
  REQUIRE(q.heading_coverage_deg == 360.0);
  std::size_t total = 0;
  for (std::size_t c : q.heading_histogram) total += c;
  REQUIRE(total == 1201);
  // A 0.5 m/s circle of 120 s: circumference 60 m, diameter 60/π = 19.1 m.
  REQUIRE(q.has_position);
  REQUIRE(q.extent_north_m == Approx(60.0 / auvmag::kPi).epsilon(0.02));
  REQUIRE(q.extent_east_m == Approx(60.0 / auvmag::kPi).epsilon(0.02));
  REQUIRE(q.pitch_max_deg == Approx(15.0).margin(0.1));
  REQUIRE(q.roll_min_deg == Approx(-20.0).margin(0.1));
  // Main-field gradient at mid-latitudes: a few nT/km.
  REQUIRE(q.igrf_gradient_nT_per_m > 0.001);
  REQUIRE(q.igrf_gradient_nT_per_m < 0.01);
  REQUIRE(q.igrf_range_nT < 0.01 * 30.0);

  const FomQuality transit = assessFom(log, {kStart, kStart + 290.0});
  REQUIRE(transit.heading_coverage_deg == 10.0);
  REQUIRE(transit.extent_east_m == Approx(1.5 * 290).epsilon(0.01));
}

TEST_CASE("fom detect finds the spin and nothing in the transits") {
  const auto log = spinLog(trueParams());
  const auto found = detectFoms(log);
  REQUIRE(found.size() == 1);
  const FomQuality& q = found[0];
  INFO(auvmag::formatIsoTime(q.interval.start_s)
       << " to " << auvmag::formatIsoTime(q.interval.end_s));
  // 300° of heading at 3 °/s take 100 s; windows starting up to 20 s into the spin also
  // reach it, so the merged candidate spans about the whole spin.
  REQUIRE(q.interval.start_s >= kStart + 295.0);
  REQUIRE(q.interval.start_s <= kStart + 305.0);
  REQUIRE(q.interval.end_s >= kStart + 410.0);
  REQUIRE(q.interval.end_s <= kStart + 425.0);
  REQUIRE(q.heading_coverage_deg >= 300.0);

  DetectOptions small;
  small.max_footprint_m = 10.0;
  REQUIRE(detectFoms(log, small).empty());
  DetectOptions quick;
  quick.max_duration_s = 60.0;
  REQUIRE(detectFoms(log, quick).empty());
}
