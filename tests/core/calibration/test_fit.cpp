#include <ceres/gradient_checker.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "calibration/fit.hpp"
#include "calibration/olsen9_cost.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "synthetic_fom.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {
bool anyWarningContains(const FitResult& r, const std::string& text) {
  for (const auto& w : r.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}
std::string allWarnings(const FitResult& r) {
  std::string s;
  for (const auto& w : r.warnings) s += w + "\n";
  return s;
}
}  // namespace

TEST_CASE("noise-free full attitude coverage recovers the true parameters") {
  const Olsen9 truth = trueParams();
  const FitSamples s = makeSamples(Geometry::FullSphere, 2000, truth, 0.0, 1);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  REQUIRE(r.termination == FitTermination::Convergence);
  // The summary says what happened in words, and names its statistic.
  const std::string summary = r.briefReport();
  CHECK_THAT(summary, Catch::StartsWith("Olsen9 fit on 2000 samples: converged after " +
                                        std::to_string(r.iterations) + " iteration"));
  CHECK_THAT(summary,
             Catch::Contains("; residual RMS ") && Catch::Contains(" nT (sqrt(RSS / (n - 9)))"));
  CHECK(summary.find("CONVERGENCE") == std::string::npos);
  const auto err = (r.params.vector() - truth.vector()).cwiseAbs();
  // S dimensionless, u radians: 1e-6; offsets in nT: 1e-6 relative to the 48,000 nT field.
  REQUIRE(err.head<6>().maxCoeff() < 1e-6);
  REQUIRE(err.tail<3>().maxCoeff() < 1e-6 * 48000.0);
  REQUIRE(r.residual_std_nT < 1e-6);
  REQUIRE(r.warnings.empty());
  REQUIRE(r.observability.sphere_coverage > 0.9);
  REQUIRE(r.observability.relative_singular_values.back() > 0.02);
}

TEST_CASE("with noise the residual STD is the noise and sigma covers the true error") {
  const Olsen9 truth = trueParams();
  const double noise_nT = 2.0;
  const FitSamples s = makeSamples(Geometry::Figure8, 6000, truth, noise_nT, 7);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  REQUIRE(r.has_covariance);
  REQUIRE(r.residual_std_nT == Approx(noise_nT).epsilon(0.05));
  const auto est = r.params.vector(), tru = truth.vector(), sd = r.sigma.vector();
  for (int k = 0; k < 9; ++k) {
    INFO(Olsen9::kNames[k] << " est " << est[k] << " true " << tru[k] << " sigma " << sd[k]);
    REQUIRE(sd[k] > 0.0);
    REQUIRE(std::abs(est[k] - tru[k]) < 3.5 * sd[k]);
  }
  // Correlation matrix: unit diagonal, symmetric, entries in [-1, 1].
  for (int a = 0; a < 9; ++a) {
    REQUIRE(r.correlation(a, a) == Approx(1.0));
    for (int b = 0; b < 9; ++b) {
      REQUIRE(std::abs(r.correlation(a, b)) <= 1.0 + 1e-12);
      REQUIRE(r.correlation(a, b) == Approx(r.correlation(b, a)).margin(1e-12));
    }
  }
  const ResidualStats st = residualStats(s, r.params);
  REQUIRE(st.std_cal_nT == Approx(noise_nT).epsilon(0.05));
  REQUIRE(st.std_raw_nT > 100.0);
  REQUIRE(st.heading_effect_removed_pct > 90.0);
}

TEST_CASE("the analytic Jacobian matches finite differences (ceres::GradientChecker)") {
  const Olsen9 truth = trueParams();
  const FitSamples s = makeSamples(Geometry::FullSphere, 40, truth, 0.0, 3);
  const Olsen9Cost cost(s.h_mes_nT.data(), s.f_ref_nT.data(), s.size());
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = 1e-7;
  const ceres::GradientChecker checker(
      &cost, static_cast<std::vector<const ceres::Manifold*>*>(nullptr), nd);
  for (const Olsen9& at : {Olsen9{}, truth}) {
    Eigen::Matrix<double, 9, 1> theta = at.vector();
    // Non-zero angles so that every term of the derivative is exercised.
    theta[3] += 0.02;
    theta[4] -= 0.03;
    theta[5] += 0.04;
    const double* params[1] = {theta.data()};
    ceres::GradientChecker::ProbeResults results;
    INFO(results.error_log);
    REQUIRE(checker.Probe(params, 1e-5, &results));
    REQUIRE(results.maximum_relative_error < 1e-5);
  }
}

TEST_CASE("a level spin leaves the vertical terms undetermined: named and held at the prior") {
  const Olsen9 truth = trueParams();
  const FitSamples s = makeSamples(Geometry::LevelSpin, 3000, truth, 0.5, 11);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  // The one combination a level spin cannot see: the vertical component against the overall
  // horizontal scale (|H|² = h² + z² fixes only one of them).
  REQUIRE(r.observability.held_directions.size() == 1);
  REQUIRE(anyWarningContains(r,
                             "S3 and O3 (vertical sensitivity and offset) are not determined "
                             "by this manoeuvre: held at their prior"));
  REQUIRE(r.observability.held[2]);
  REQUIRE(r.observability.held[8]);
  for (int k : {0, 1, 3, 4, 5, 6, 7}) REQUIRE(!r.observability.held[k]);
  REQUIRE(std::abs(r.params.S[2] - 1.0) < 0.01);
  // The horizontal terms are still recovered, and the calibrated field still fits.
  REQUIRE(std::abs(r.params.O_nT[0] - truth.O_nT[0]) < 5.0);
  REQUIRE(std::abs(r.params.O_nT[1] - truth.O_nT[1]) < 5.0);
  REQUIRE(r.residual_std_nT < 1.0);
  REQUIRE(r.observability.sphere_coverage < 0.2);
}

TEST_CASE("a small cap of orientations leaves most parameters held, none absurd") {
  const Olsen9 truth = trueParams();
  const FitSamples s = makeSamples(Geometry::SmallCap, 2000, truth, 0.5, 5);
  const FitResult r = fitOlsen9(s);
  INFO(r.briefReport() << "\n" << allWarnings(r));
  REQUIRE(r.isSolutionUsable());
  REQUIRE(r.observability.held_directions.size() >= 3);
  REQUIRE(anyWarningContains(r, "not determined by this manoeuvre: held at their prior"));
  REQUIRE(r.observability.max_angle_from_mean_deg < 15.0);
  const auto v = r.params.vector();
  for (int k = 0; k < 3; ++k) REQUIRE(std::abs(v[k] - 1.0) <= 0.2);
  for (int k = 3; k < 6; ++k) REQUIRE(std::abs(v[k]) <= auvmag::degToRad(10.0));
  for (int k = 6; k < 9; ++k) REQUIRE(std::abs(v[k]) <= 20000.0);
}

TEST_CASE("the Huber loss resists spikes that pull the plain fit off") {
  const Olsen9 truth = trueParams();
  FitSamples s = makeSamples(Geometry::Figure8, 4000, truth, 1.0, 13);
  for (std::size_t i = 0; i < s.size(); i += 40) s.f_ref_nT[i] += 800.0;
  FitOptions huber;
  huber.loss = RobustLoss::Huber;
  huber.huber_nT = 3.0;
  const FitResult robust = fitOlsen9(s, huber);
  const FitResult plain = fitOlsen9(s);
  REQUIRE(robust.isSolutionUsable());
  // The spikes (all positive) bias a plain fit's overall scale: compare the calibrated field
  // with the true one on the spike-free samples.
  const FitSamples clean = makeSamples(Geometry::Figure8, 4000, truth, 0.0, 13);
  auto meanError = [&](const Olsen9& p) {
    double sum = 0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
      sum += p.calibratedTotal(clean.h_mes_nT[i]) - clean.f_ref_nT[i];
    }
    return sum / clean.size();
  };
  const double err_robust = meanError(robust.params), err_plain = meanError(plain.params);
  INFO("mean calibrated error robust " << err_robust << " nT, plain " << err_plain << " nT");
  INFO(robust.briefReport() << "\n" << allWarnings(robust));
  REQUIRE(std::abs(err_robust) < 1.0);
  REQUIRE(std::abs(err_plain) > 10.0);
  REQUIRE((robust.params.O_nT - truth.O_nT).norm() < 2.0);
}

TEST_CASE("NaN samples are skipped and counted; too few samples is an error") {
  const Olsen9 truth = trueParams();
  FitSamples s = makeSamples(Geometry::FullSphere, 500, truth, 0.0, 17);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 100; i < 130; ++i) s.h_mes_nT[i].x() = nan;
  s.f_ref_nT[300] = nan;
  const FitResult r = fitOlsen9(s);
  REQUIRE(r.samples == 469);
  REQUIRE(r.skipped_nan == 31);
  REQUIRE(anyWarningContains(r, "31 samples with NaN"));
  REQUIRE((r.params.vector() - truth.vector()).head<6>().cwiseAbs().maxCoeff() < 1e-6);

  FitSamples few = makeSamples(Geometry::FullSphere, 60, truth, 0.0, 19);
  for (std::size_t i = 0; i < 20; ++i) few.f_ref_nT[i] = nan;
  REQUIRE_THROWS_WITH(fitOlsen9(few), Catch::Contains("only 40 usable samples") &&
                                          Catch::Contains("20 with NaN skipped") &&
                                          Catch::Contains("at least 50"));
  FitSamples negative = makeSamples(Geometry::FullSphere, 100, truth, 0.0, 19);
  negative.f_ref_nT[5] = -1.0;
  REQUIRE_THROWS_AS(fitOlsen9(negative), auvmag::Error);
}

TEST_CASE("a cancelled progress stops the fit with Cancelled") {
  const FitSamples s = makeSamples(Geometry::FullSphere, 500, trueParams(), 0.0, 23);
  auvmag::Progress progress;
  progress.cancel();
  REQUIRE_THROWS_AS(fitOlsen9(s, {}, &progress), auvmag::Cancelled);
}

TEST_CASE("the information-matrix covariance agrees with ceres::Covariance") {
  const Olsen9 truth = trueParams();
  for (const RobustLoss loss : {RobustLoss::None, RobustLoss::Huber}) {
    for (const Geometry g : {Geometry::Figure8, Geometry::LevelSpin}) {
      const FitSamples s = makeSamples(g, 2000, truth, 1.5, 61);
      FitOptions fast, reference;
      fast.loss = reference.loss = loss;
      fast.huber_nT = reference.huber_nT = 2.0;
      reference.covariance_method = FitOptions::CovarianceMethod::Ceres;
      const FitResult a = fitOlsen9(s, fast), b = fitOlsen9(s, reference);
      REQUIRE(a.has_covariance);
      REQUIRE(b.has_covariance);
      const auto sa = a.sigma.vector(), sb = b.sigma.vector();
      for (int k = 0; k < 9; ++k) {
        INFO(Olsen9::kNames[k] << " " << sa[k] << " vs " << sb[k]);
        REQUIRE(sa[k] == Approx(sb[k]).epsilon(1e-6));
      }
      REQUIRE((a.correlation - b.correlation).cwiseAbs().maxCoeff() < 1e-6);
    }
  }
}

TEST_CASE("sigma is calibrated: over 40 noisy manoeuvres (error/sigma)² averages 1") {
  const Olsen9 truth = trueParams();
  Eigen::Matrix<double, 9, 1> sum = Eigen::Matrix<double, 9, 1>::Zero();
  const int runs = 40;
  for (int seed = 100; seed < 100 + runs; ++seed) {
    const FitResult r = fitOlsen9(makeSamples(Geometry::Figure8, 3000, truth, 2.0, seed));
    const Eigen::Matrix<double, 9, 1> z =
        (r.params.vector() - truth.vector()).cwiseQuotient(r.sigma.vector());
    sum += z.cwiseProduct(z);
  }
  for (int k = 0; k < 9; ++k) {
    INFO(Olsen9::kNames[k] << ": mean (error/sigma)^2 = " << sum[k] / runs);
    // chi-square with 40 degrees of freedom over 40: 1 ± 0.22 (one sigma).
    REQUIRE(sum[k] / runs > 0.6);
    REQUIRE(sum[k] / runs < 1.5);
  }
}
