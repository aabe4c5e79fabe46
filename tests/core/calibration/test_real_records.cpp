// Calibration on data the project did not make, and on its simulated counterpart: a hard-iron
// offset as large as the field must neither be held as "implausible" nor make the coverage of
// field directions look like a small cap.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "calibration/fit.hpp"
#include "calibration/fom.hpp"
#include "common/units.hpp"
#include "io/dive_log.hpp"
#include "synthetic_fom.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {
std::string allWarnings(const FitResult& r) {
  std::string s;
  for (const auto& w : r.warnings) s += w + "\n";
  return s;
}
}  // namespace

// tests/data/real/ck_explorer_rotation/ck_acc_mag.csv (docs/data.md): a MEMS magnetometer
// turned by hand through every orientation, hard-iron offsets about (15, 39, −6) µT against a
// 30.9 µT field, f_ref constant.
TEST_CASE("CK-Explorer rotation record: the physical solution, every combination determined") {
  const auto log = auvmag::io::readDiveLog(
      {std::string(AUVMAG_TEST_DATA_DIR) + "/real/ck_explorer_rotation/ck_acc_mag.csv"});
  const TimeInterval all{log.time_s.front(), log.time_s.back()};
  const FitSamples s = extractSamples(log, all, Reference::Column);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  // Good: 388 nT against 818 nT for offsets alone and 29,485 nT uncalibrated, 1.9 times the
  // 208 nT noise of this MEMS sensor's sample-to-sample steps.
  REQUIRE(r.quality.verdict == Verdict::Good);
  REQUIRE(r.quality.reasons.empty());
  REQUIRE(r.quality.sphere_rms_nT == Approx(818.4).margin(1.0));
  REQUIRE(r.quality.raw_rms_nT == Approx(29485).margin(5.0));
  REQUIRE(r.quality.noise_nT == Approx(208.2).margin(1.0));
  REQUIRE(r.quality.calibrated_rms_nT < 0.5 * r.quality.sphere_rms_nT);
  REQUIRE(r.observability.held_directions.empty());
  for (int k = 0; k < 9; ++k) REQUIRE_FALSE(r.observability.held[k]);
  // Once the offset is removed the directions cover most of the sphere (88–90 % by the
  // record's README), not the 20 % cap of the raw vectors.
  REQUIRE(r.observability.sphere_coverage > 0.8);

  // 388 nT: the residual STD of a plain scipy Levenberg–Marquardt fit of the same model from a
  // closed-form sphere-fit start (the record's README, /work/shared/data/real/
  // ck_explorer_rotation/README.md, reproduced when the record was converted).
  const ResidualStats st = residualStats(s, r.params);
  REQUIRE(st.std_raw_nT == Approx(17466).margin(2.0));
  REQUIRE(st.std_cal_nT <= 1.05 * 388.0);

  // The README's physical solution: S ≈ (1.025, 0.974, 0.999), O ≈ (14809, 38922, −5887) nT.
  const Eigen::Vector3d S_readme(1.025, 0.974, 0.999), O_readme(14809.0, 38922.0, -5887.0);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(std::abs(r.params.S[k] - S_readme[k]) <= 0.01);
    REQUIRE(std::abs(r.params.O_nT[k] - O_readme[k]) <= 300.0);
  }
}

TEST_CASE("a simulated hard-iron offset of ~40 uT is recovered, not held") {
  Olsen9 truth = trueParams();
  truth.O_nT = {-22000.0, 41000.0, 17000.0};
  const FitSamples s = makeSamples(Geometry::FullSphere, 2000, truth, 0.0, 3);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  REQUIRE(r.warnings.empty());
  const auto err = (r.params.vector() - truth.vector()).cwiseAbs();
  REQUIRE(err.head<6>().maxCoeff() < 1e-6);
  REQUIRE(err.tail<3>().maxCoeff() < 1e-6 * 48000.0);
  REQUIRE(r.observability.sphere_coverage > 0.9);
}

TEST_CASE("a simulated large offset with noise on a figure-8 keeps the horizontal terms") {
  Olsen9 truth = trueParams();
  truth.O_nT = {38000.0, -25000.0, 12000.0};
  const FitSamples s = makeSamples(Geometry::Figure8, 3000, truth, 0.5, 7);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  for (int k = 0; k < 9; ++k) REQUIRE_FALSE(r.observability.held[k]);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(std::abs(r.params.S[k] - truth.S[k]) < 1e-3);
    REQUIRE(std::abs(r.params.O_nT[k] - truth.O_nT[k]) < 20.0);
  }
  REQUIRE(r.residual_std_nT < 1.0);
}

TEST_CASE("offsets beyond the limit relative to the field: refused start, run-away warned") {
  Olsen9 truth = trueParams();
  truth.O_nT = {-22000.0, 41000.0, 17000.0};
  // makeSamples sees one Earth field: the reference is constant, as in the real records.
  const FitSamples s = makeSamples(Geometry::FullSphere, 2000, truth, 0.0, 3);
  FitOptions options;
  // 0.5 × 48,000 nT = 24,000 nT: O2 = 41,000 nT is beyond it, so the algebraic start is
  // refused and the search box (36,000 nT) cannot reach the truth; the fit then runs towards
  // the minimum at infinity of a constant reference and must say so.
  options.offset_limit_factor = 0.5;
  const FitResult r = fitOlsen9(s, options);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  bool says = false;
  for (const auto& w : r.warnings) {
    says |= w.find("the sensitivities ran away together") != std::string::npos;
  }
  REQUIRE(says);
  for (int k = 0; k < 3; ++k) REQUIRE(std::abs(r.params.S[k] - 1.0) <= 0.3);
  // O2 is beyond the limit for the offset-only baseline too, so the verdict rests on the holds
  // and the residual against the noise: never good.
  REQUIRE(r.quality.verdict != Verdict::Good);

  // The prior is judged by the same relative limit.
  options.prior.O_nT = {30000.0, 0.0, 0.0};
  REQUIRE_THROWS_WITH(fitOlsen9(s, options), "the prior value of O1 is not plausible");
  options.prior = Olsen9{};
  options.offset_limit_factor = 0.0;
  REQUIRE_THROWS_WITH(fitOlsen9(s, options), "the offset limit factor must be a positive number");
}

// tests/data/real/fusion_ximu3 (docs/data.md): a hand-held x-IMU3 whose field directions stay
// within 76° of their mean (14 % of the sphere), against a constant f_ref. Four combinations
// are undetermined: the verdict is poor, and the fit still beats offsets alone.
TEST_CASE("x-IMU3 hand-held record: poor, below the offset-only fit, never reported good") {
  const auto log = auvmag::io::readDiveLog(
      {std::string(AUVMAG_TEST_DATA_DIR) + "/real/fusion_ximu3/fusion_ximu3.csv"});
  const TimeInterval all{log.time_s.front(), log.time_s.back()};
  const FitSamples s = extractSamples(log, all, Reference::Column);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  REQUIRE(r.quality.verdict == Verdict::Poor);
  REQUIRE(r.quality.reasons.front().find("4 of the 9 parameter combinations") == 0);
  REQUIRE(r.quality.raw_rms_nT == Approx(3203.4).margin(1.0));
  REQUIRE(r.quality.sphere_rms_nT == Approx(1517.7).margin(1.0));
  REQUIRE(r.quality.calibrated_rms_nT < r.quality.sphere_rms_nT);
  // The record repeats each reading until the next: the noise is taken between distinct
  // readings, not zero.
  REQUIRE(r.quality.noise_nT == Approx(353.9).margin(2.0));
  const ResidualStats st = residualStats(s, r.params);
  REQUIRE(st.std_raw_nT == Approx(2047.6).margin(1.0));
  REQUIRE(st.std_cal_nT < 0.75 * st.std_raw_nT);
}
