// fitDipole on the closed form sampled as a survey would (dipole_survey.hpp): 5 lines 5 m
// apart at 0.15 m, 3 m altitude, the source buried 1 m (4 m below the sensors), I = 60°,
// D = 1°; positions, depths, moments and their σ against the truth.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "common/error.hpp"
#include "dipole_survey.hpp"
#include "targets/dipole_fit.hpp"

using auvmag::targets::DipoleFit;
using auvmag::targets::DipoleModel;
using auvmag::targets::fitDipole;
using auvmag::targets::modelledAnomaly_nT;
using auvmag::testing::buriedDipole;
using auvmag::testing::dipoleSurvey;
using auvmag::testing::DipoleSurveyPlan;
using auvmag::testing::fieldUnit;

namespace {

const Eigen::Vector3d kField = fieldUnit(60, 1);

double horizontalError_m(const DipoleFit& fit, const DipoleModel& truth) {
  return std::hypot(fit.model.east_m - truth.east_m, fit.model.north_m - truth.north_m);
}

}  // namespace

TEST_CASE("noise-free samples: the dipole comes back to 1 mm") {
  struct Case {
    double moment_Am2, inclination_deg, declination_deg;
  };
  const std::vector<Case> cases = {
      {1, 60, 1}, {30, 90, 0}, {300, 0, 90}, {100, -30, 120}, {5, 10, 200}};
  for (const Case& c : cases) {
    CAPTURE(c.moment_Am2, c.inclination_deg, c.declination_deg);
    const DipoleModel truth =
        buriedDipole(c.moment_Am2, c.inclination_deg, c.declination_deg, kField);
    const auto samples = dipoleSurvey(truth, {});
    const DipoleFit fit = fitDipole(samples, kField, truth.east_m + 1, truth.north_m - 1);
    CHECK(fit.converged);
    CHECK(horizontalError_m(fit, truth) < 1e-3);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 1e-3);
    CHECK((fit.model.moment_ned_Am2 - truth.moment_ned_Am2).norm() < 1e-4 * c.moment_Am2);
    CHECK(fit.rms_nT < 1e-6);
    CHECK(fit.explained > 1 - 1e-9);
  }
}

TEST_CASE("noisy samples: the dipole within 0.1 m and 3 % at 60× the noise, 0.3 m at 30×") {
  struct Case {
    double moment_Am2, inclination_deg, declination_deg, noise_nT;
    double h_m, depth_m, moment;  // tolerances
  };
  // Peak anomalies from 3 nT (1 A·m² at 4 m) to 940 nT. A moment near the main field's
  // direction trades its tilt against the horizontal position (σ_h ≈ 0.09 m at 100× the
  // noise), hence the looser tier.
  const std::vector<Case> cases = {
      {1, 60, 1, 0.1, 0.3, 0.15, 0.06}, {10, 90, 0, 0.3, 0.3, 0.15, 0.06},
      {30, 0, 45, 0.5, 0.1, 0.1, 0.03}, {100, -45, 270, 1, 0.1, 0.1, 0.03},
      {300, 60, 1, 1, 0.1, 0.1, 0.03},  {300, 20, 160, 1, 0.1, 0.1, 0.03},
      {10, 0, 90, 0.1, 0.1, 0.1, 0.03}};
  unsigned seed = 11;
  for (const Case& c : cases) {
    CAPTURE(c.moment_Am2, c.inclination_deg, c.declination_deg, c.noise_nT);
    const DipoleModel truth =
        buriedDipole(c.moment_Am2, c.inclination_deg, c.declination_deg, kField);
    DipoleSurveyPlan plan;
    plan.noise_nT = c.noise_nT;
    plan.seed = seed++;
    const DipoleFit fit = fitDipole(dipoleSurvey(truth, plan), kField, truth.east_m, truth.north_m);
    CHECK(fit.converged);
    CHECK(horizontalError_m(fit, truth) < c.h_m);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < c.depth_m);
    CHECK(std::abs(fit.model.moment_ned_Am2.norm() - c.moment_Am2) < c.moment * c.moment_Am2);
    CHECK(fit.rms_nT == Approx(c.noise_nT).epsilon(0.1));
    // The errors are within 4σ of what the fit claims.
    CHECK(horizontalError_m(fit, truth) < 4 * fit.sigma_h_m);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 4 * fit.sigma_depth_m);
    CHECK(std::abs(fit.model.moment_ned_Am2.norm() - c.moment_Am2) < 4 * fit.sigma_moment_Am2);
  }
}

TEST_CASE("a start 3 m off the source still converges to it") {
  const DipoleModel truth = buriedDipole(20, 60, 1, kField);
  DipoleSurveyPlan plan;
  plan.noise_nT = 0.2;
  const auto samples = dipoleSurvey(truth, plan);
  for (const auto& offset : {Eigen::Vector2d(3, 0), Eigen::Vector2d(0, -3),
                             Eigen::Vector2d(-2.1, 2.1), Eigen::Vector2d(3, 3)}) {
    CAPTURE(offset.x(), offset.y());
    const DipoleFit fit =
        fitDipole(samples, kField, truth.east_m + offset.x(), truth.north_m + offset.y());
    CHECK(fit.converged);
    CHECK(horizontalError_m(fit, truth) < 0.1);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 0.1);
  }
}

TEST_CASE("strong dipoles between short lines are not caught in a shallower basin") {
  // Cases where the best start of the scan alone led Ceres to a source 2–3 m too shallow
  // (residual 10³–10⁴ × the truth's): 9 m lines, the source between two of them.
  struct Case {
    double moment_Am2, inclination_deg, declination_deg, north_m, noise_nT;
  };
  const std::vector<Case> cases = {{290.4, 38.8, 292, 1.02, 0.21},
                                   {249.8, -28.8, 168, 0.98, 0.89},
                                   {226.4, 8.9, 161, -1.69, 0.65},
                                   {31.5, -9.3, 3, -2.47, 0.49}};
  unsigned seed = 40;
  for (const Case& c : cases) {
    CAPTURE(c.moment_Am2, c.inclination_deg, c.declination_deg);
    const DipoleModel truth =
        buriedDipole(c.moment_Am2, c.inclination_deg, c.declination_deg, kField);
    DipoleSurveyPlan plan;
    plan.half_length_m = 4.5;
    plan.source_north_m = c.north_m;
    plan.noise_nT = c.noise_nT;
    plan.seed = seed++;
    const DipoleFit fit =
        fitDipole(dipoleSurvey(truth, plan), kField, truth.east_m + 0.7, truth.north_m - 0.7);
    CHECK(fit.converged);
    CHECK(horizontalError_m(fit, truth) < 0.1);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 0.1);
    CHECK(fit.rms_nT == Approx(c.noise_nT).epsilon(0.15));
  }
}

TEST_CASE("the σ are honest: over 40 noise draws the spread matches the reported σ ± 35 %") {
  const DipoleModel truth = buriedDipole(10, 40, 30, kField);
  constexpr int kDraws = 40;
  std::vector<double> east, depth, moment;
  double sigma_east = 0, sigma_depth = 0, sigma_moment = 0;
  DipoleSurveyPlan plan;
  plan.noise_nT = 1;
  for (int k = 0; k < kDraws; ++k) {
    plan.seed = 100 + static_cast<unsigned>(k);
    const DipoleFit fit = fitDipole(dipoleSurvey(truth, plan), kField, truth.east_m, truth.north_m);
    REQUIRE(fit.converged);
    east.push_back(fit.model.east_m);
    depth.push_back(fit.model.depth_m);
    moment.push_back(fit.model.moment_ned_Am2.norm());
    sigma_east += std::sqrt(fit.covariance(0, 0)) / kDraws;
    sigma_depth += fit.sigma_depth_m / kDraws;
    sigma_moment += fit.sigma_moment_Am2 / kDraws;
  }
  const auto spread = [](const std::vector<double>& v) {
    double mean = 0, ss = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    for (double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / static_cast<double>(v.size() - 1));
  };
  CAPTURE(spread(east), sigma_east, spread(depth), sigma_depth, spread(moment), sigma_moment);
  CHECK(spread(east) == Approx(sigma_east).epsilon(0.35));
  CHECK(spread(depth) == Approx(sigma_depth).epsilon(0.35));
  CHECK(spread(moment) == Approx(sigma_moment).epsilon(0.35));
  // Not vacuous: at 1 nT on a 30 nT anomaly the σ are centimetres, not zero.
  CHECK(sigma_east > 0.005);
  CHECK(sigma_depth > 0.005);
}

TEST_CASE("the background level and gradient are recovered beside the dipole") {
  DipoleModel truth = buriedDipole(50, 60, 1, kField);
  truth.background_nT = -42;
  truth.gradient_east_nT_per_m = 0.8;
  truth.gradient_north_nT_per_m = -0.3;
  DipoleSurveyPlan plan;
  plan.noise_nT = 0.3;
  const DipoleFit fit = fitDipole(dipoleSurvey(truth, plan), kField, truth.east_m, truth.north_m);
  CHECK(fit.converged);
  CHECK(fit.model.background_nT == Approx(-42).margin(0.1));
  CHECK(fit.model.gradient_east_nT_per_m == Approx(0.8).margin(0.01));
  CHECK(fit.model.gradient_north_nT_per_m == Approx(-0.3).margin(0.01));
  CHECK(horizontalError_m(fit, truth) < 0.1);
  CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 0.1);
}

TEST_CASE("fewer than 10 samples, or a non-finite one, is refused") {
  const DipoleModel truth = buriedDipole(10, 60, 1, kField);
  auto samples = dipoleSurvey(truth, {});
  auto few = samples;
  for (auto* v : {&few.east_m, &few.north_m, &few.depth_m, &few.anomaly_nT}) v->resize(9);
  CHECK_THROWS_AS(fitDipole(few, kField, truth.east_m, truth.north_m), auvmag::Error);
  CHECK_THROWS_WITH(fitDipole(few, kField, truth.east_m, truth.north_m),
                    Catch::Contains("9 samples, at least 10"));
  samples.anomaly_nT[5] = std::nan("");
  CHECK_THROWS_WITH(fitDipole(samples, kField, truth.east_m, truth.north_m),
                    Catch::Contains("sample 5 is not finite"));
}

TEST_CASE("no dipole: noise alone is barely explained, a plane gets no moment") {
  DipoleModel nothing = buriedDipole(0, 60, 1, kField);
  nothing.background_nT = 12;
  DipoleSurveyPlan plan;
  plan.noise_nT = 0.5;
  const DipoleFit noise =
      fitDipole(dipoleSurvey(nothing, plan), kField, nothing.east_m, nothing.north_m);
  CAPTURE(noise.explained, noise.model.moment_ned_Am2.norm());
  CHECK(noise.explained < 0.1);
  nothing.gradient_east_nT_per_m = 1.5;
  const auto samples = dipoleSurvey(nothing, plan);
  const DipoleFit plane = fitDipole(samples, kField, nothing.east_m, nothing.north_m);
  // What dipole there is only chases the noise: nowhere does it add more than 3σ of it.
  DipoleModel dipole_only = plane.model;
  dipole_only.background_nT = dipole_only.gradient_east_nT_per_m =
      dipole_only.gradient_north_nT_per_m = 0;
  double largest_nT = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    largest_nT =
        std::max(largest_nT, std::abs(modelledAnomaly_nT(dipole_only, samples.east_m[i],
                                                         samples.north_m[i], samples.depth_m[i])));
  }
  CAPTURE(plane.explained, plane.model.moment_ned_Am2.norm(), largest_nT);
  CHECK(plane.model.moment_ned_Am2.norm() < 1);
  CHECK(largest_nT < 3 * plan.noise_nT);
  CHECK(plane.model.gradient_east_nT_per_m == Approx(1.5).margin(0.02));
}
