// fitDipole on the closed form sampled as a survey would (dipole_survey.hpp): 5 lines 5 m
// apart at 0.15 m, 3 m altitude, the source buried 1 m (4 m below the sensors), I = 60°,
// D = 1°; positions, depths, moments and their σ against the truth.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "common/error.hpp"
#include "dipole_survey.hpp"
#include "simulation/field.hpp"
#include "targets/dipole_fit.hpp"
#include "targets/dipole_fit_internal.hpp"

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

TEST_CASE("the exact total-field anomaly |F + B| − |F| of a strong dipole fits as well") {
  // The model projects B on the main field's direction; the data (the simulator's, a real
  // survey's) hold the change of |F|, larger by up to |B|²/(2|F|): 5 nT at 700 nT in 48 µT.
  const double f_nT = 48000;
  for (const auto& [moment_Am2, inclination_deg, declination_deg] :
       {std::tuple{300.0, 60.0, 1.0}, {200.0, -20.0, 100.0}, {50.0, 0.0, 0.0}}) {
    CAPTURE(moment_Am2, inclination_deg, declination_deg);
    const DipoleModel truth = buriedDipole(moment_Am2, inclination_deg, declination_deg, kField);
    auto samples = dipoleSurvey(truth, {});
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d r(samples.north_m[i] - truth.north_m, samples.east_m[i] - truth.east_m,
                              samples.depth_m[i] - truth.depth_m);
      const Eigen::Vector3d b = auvmag::simulation::dipoleField_nT(truth.moment_ned_Am2, r);
      samples.anomaly_nT[i] = (f_nT * kField + b).norm() - f_nT;
    }
    const DipoleFit fit = fitDipole(samples, kField, truth.east_m, truth.north_m);
    CAPTURE(fit.rms_nT, horizontalError_m(fit, truth), fit.model.depth_m - truth.depth_m,
            fit.model.moment_ned_Am2.norm() / moment_Am2 - 1);
    CHECK(fit.converged);
    CHECK(horizontalError_m(fit, truth) < 0.1);
    CHECK(std::abs(fit.model.depth_m - truth.depth_m) < 0.1);
    CHECK(std::abs(fit.model.moment_ned_Am2.norm() - moment_Am2) < 0.03 * moment_Am2);
  }
}

namespace {

/// Over 40 noise draws: the spread of the fitted east, depth and |m|, and the mean σ the fit
/// reported for them.
struct MonteCarlo {
  double spread_east = 0, spread_depth = 0, spread_moment = 0;
  double sigma_east = 0, sigma_depth = 0, sigma_moment = 0;
};

MonteCarlo monteCarlo(const DipoleModel& truth, DipoleSurveyPlan plan) {
  constexpr int kDraws = 40;
  std::vector<double> east, depth, moment;
  MonteCarlo mc;
  for (int k = 0; k < kDraws; ++k) {
    plan.seed = 100 + static_cast<unsigned>(k);
    const DipoleFit fit = fitDipole(dipoleSurvey(truth, plan), kField, truth.east_m, truth.north_m);
    REQUIRE(fit.converged);
    east.push_back(fit.model.east_m);
    depth.push_back(fit.model.depth_m);
    moment.push_back(fit.model.moment_ned_Am2.norm());
    mc.sigma_east += std::sqrt(fit.covariance(0, 0)) / kDraws;
    mc.sigma_depth += fit.sigma_depth_m / kDraws;
    mc.sigma_moment += fit.sigma_moment_Am2 / kDraws;
  }
  const auto spread = [](const std::vector<double>& v) {
    double mean = 0, ss = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    for (double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / static_cast<double>(v.size() - 1));
  };
  mc.spread_east = spread(east);
  mc.spread_depth = spread(depth);
  mc.spread_moment = spread(moment);
  return mc;
}

}  // namespace

TEST_CASE("the σ are honest: over 40 noise draws the spread matches the reported σ ± 35 %") {
  const DipoleModel truth = buriedDipole(10, 40, 30, kField);
  DipoleSurveyPlan plan;
  plan.noise_nT = 1;
  // White noise, noise correlated along track (AR(1) 0.8 from one 0.15 m sample to the next:
  // 3 times the white σ), and white noise through tmi_filt's 0.3 Hz low-pass.
  for (const auto& [correlation, lowpass_Hz] : {std::pair{0.0, 0.0}, {0.8, 0.0}, {0.0, 0.3}}) {
    plan.noise_correlation = correlation;
    plan.lowpass_Hz = lowpass_Hz;
    const MonteCarlo mc = monteCarlo(truth, plan);
    CAPTURE(correlation, lowpass_Hz, mc.spread_east, mc.sigma_east, mc.spread_depth, mc.sigma_depth,
            mc.spread_moment, mc.sigma_moment);
    CHECK(mc.spread_east == Approx(mc.sigma_east).epsilon(0.35));
    CHECK(mc.spread_depth == Approx(mc.sigma_depth).epsilon(0.35));
    CHECK(mc.spread_moment == Approx(mc.sigma_moment).epsilon(0.35));
    // Not vacuous: at 1 nT on a 30 nT anomaly the σ are centimetres, not zero.
    CHECK(mc.sigma_east > 0.005);
    CHECK(mc.sigma_depth > 0.005);
  }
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

TEST_CASE("the closed-form Jacobian agrees with Ceres' automatic derivatives") {
  using auvmag::targets::detail::Differentiation;
  using auvmag::targets::detail::fitDipoleWith;
  DipoleModel truth = buriedDipole(40, -30, 120, kField);
  truth.gradient_east_nT_per_m = 0.4;
  truth.gradient_north_nT_per_m = -0.7;
  DipoleSurveyPlan plan;
  plan.noise_nT = 0.5;
  const auto samples = dipoleSurvey(truth, plan);
  const DipoleFit analytic = fitDipoleWith(samples, kField, truth.east_m - 1, truth.north_m + 2, 20,
                                           Differentiation::Analytic);
  const DipoleFit automatic = fitDipoleWith(samples, kField, truth.east_m - 1, truth.north_m + 2,
                                            20, Differentiation::Automatic);
  CHECK(analytic.converged);
  CHECK(automatic.converged);
  CHECK(analytic.model.east_m == Approx(automatic.model.east_m).margin(1e-6));
  CHECK(analytic.model.north_m == Approx(automatic.model.north_m).margin(1e-6));
  CHECK(analytic.model.depth_m == Approx(automatic.model.depth_m).margin(1e-6));
  // The covariance is (JᵀJ)⁻¹ s² of each one's own Jacobian: equal only if the Jacobians are.
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) {
      CAPTURE(i, j);
      const double scale = std::sqrt(automatic.covariance(i, i) * automatic.covariance(j, j));
      CHECK(analytic.covariance(i, j) == Approx(automatic.covariance(i, j)).margin(1e-6 * scale));
    }
  }
}

TEST_CASE("tmi_filt's 0.3 Hz low-pass broadens a dipole 4 m below: 0.13 m deeper, 8 % larger") {
  // The model is not filtered, the data are: a shallow source's anomaly, shorter than the
  // filter's 5 m wavelength at 1.5 m/s, comes out deeper and stronger. 1 Hz removes the bias.
  for (const auto& [lowpass_Hz, depth_m, moment] :
       {std::tuple{0.3, 0.2, 0.1}, {1.0, 0.005, 0.005}}) {
    CAPTURE(lowpass_Hz);
    const DipoleModel truth = buriedDipole(50, 60, 1, kField);
    DipoleSurveyPlan plan;
    plan.half_length_m = 40;  // filtered over 80 m, fitted on the middle 24 m
    auto line = dipoleSurvey(truth, plan);
    const auto sections = auvmag::processing::butterworthLowPass(3, lowpass_Hz, 10);
    const std::size_t per_line = line.size() / static_cast<std::size_t>(plan.lines);
    auvmag::targets::DipoleSamples near;
    for (int l = 0; l < plan.lines; ++l) {
      const auto first = line.anomaly_nT.begin() + static_cast<std::ptrdiff_t>(l * per_line);
      std::vector<double> x(first, first + static_cast<std::ptrdiff_t>(per_line));
      auvmag::processing::filtfilt(sections, x);
      for (std::size_t k = 0; k < per_line; ++k) {
        const std::size_t i = l * per_line + k;
        if (std::abs(line.east_m[i] - truth.east_m) >= 12) continue;
        near.east_m.push_back(line.east_m[i]);
        near.north_m.push_back(line.north_m[i]);
        near.depth_m.push_back(line.depth_m[i]);
        near.anomaly_nT.push_back(x[k]);
      }
    }
    const DipoleFit fit = fitDipole(near, kField, truth.east_m, truth.north_m);
    CAPTURE(fit.model.depth_m - truth.depth_m, fit.model.moment_ned_Am2.norm() / 50 - 1);
    CHECK(fit.converged);
    CHECK(fit.model.depth_m > truth.depth_m);
    CHECK(fit.model.depth_m - truth.depth_m < depth_m);
    CHECK(fit.model.moment_ned_Am2.norm() / 50 - 1 < moment);
    CHECK(horizontalError_m(fit, truth) < 0.2);
  }
}
