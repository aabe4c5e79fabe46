// The real MagNav record (tests/data/magnav/sgl_flux_a.csv: an airborne fluxgate with a
// scalar reference, MagNav.jl test data): a short straight flight, the kind of "manoeuvre"
// that cannot determine a full calibration. The fit must finish, stay plausible and say so.
#include <catch2/catch.hpp>
#include <cmath>

#include "calibration/fom.hpp"
#include "calibration/fom_quality.hpp"
#include "common/units.hpp"
#include "io/dive_log.hpp"

using namespace auvmag::calibration;

TEST_CASE("MagNav sgl_flux_a with --reference column: finite, plausible, warned") {
  const auto log =
      auvmag::io::readDiveLog({std::string(AUVMAG_TEST_DATA_DIR) + "/magnav/sgl_flux_a.csv"});
  REQUIRE(log.size() == 1000);
  const TimeInterval all{log.time_s.front(), log.time_s.back()};
  REQUIRE_THROWS_WITH(extractSamples(log, all, Reference::Igrf),
                      "the log has no lat/lon/depth: use --reference column with an f_ref column");
  const FitSamples s = extractSamples(log, all, Reference::Column);
  REQUIRE(s.size() == 1000);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport());
  for (const auto& w : r.warnings) INFO(w);
  REQUIRE(r.isSolutionUsable());
  // A straight flight: poor, for the undetermined combinations and for a residual (39 nT RMS)
  // 16 times the 2.5 nT noise of its sample-to-sample steps (the aircraft's own field is not an
  // Olsen9 distortion), yet below the offset-only fit (41.3 nT).
  REQUIRE(r.quality.verdict == Verdict::Poor);
  REQUIRE(r.quality.reasons.size() == 2);
  REQUIRE(r.quality.reasons[0].find("not determined by the manoeuvre") != std::string::npos);
  REQUIRE(r.quality.reasons[1].find("times the sensor noise") != std::string::npos);
  REQUIRE(r.quality.calibrated_rms_nT == Approx(39.06).margin(0.05));
  REQUIRE(r.quality.sphere_rms_nT == Approx(41.32).margin(0.05));
  REQUIRE(r.quality.noise_nT == Approx(2.48).margin(0.02));
  const auto v = r.params.vector(), sd = r.sigma.vector();
  REQUIRE(v.allFinite());
  REQUIRE(sd.allFinite());
  for (int k = 0; k < 3; ++k) REQUIRE(std::abs(v[k] - 1.0) <= 0.2);
  for (int k = 3; k < 6; ++k) REQUIRE(std::abs(v[k]) <= auvmag::degToRad(10.0));
  for (int k = 6; k < 9; ++k) REQUIRE(std::abs(v[k]) <= 20000.0);
  REQUIRE(r.observability.held_directions.size() >= 3);
  bool says_undetermined = false;
  for (const auto& w : r.warnings)
    says_undetermined |= w.find("not determined") != std::string::npos;
  REQUIRE(says_undetermined);
  REQUIRE(r.observability.sphere_coverage < 0.1);
  // The calibration still removes most of the raw misfit on this record (252 -> 61 nT).
  const ResidualStats st = residualStats(s, r.params);
  REQUIRE(st.std_raw_nT == Approx(252.3).margin(1.0));
  REQUIRE(st.std_cal_nT < 0.3 * st.std_raw_nT);

  const FomQuality q = assessFom(log, all);
  REQUIRE(q.heading_source == "mag_xy");
  REQUIRE_FALSE(q.has_position);
  REQUIRE(q.heading_coverage_deg < 180.0);
}
