#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "calibration/sphere_fit.hpp"
#include "common/error.hpp"

using auvmag::calibration::fitOffsetOnly;
using auvmag::calibration::fitSphere;

namespace {

std::vector<Eigen::Vector3d> directions(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    out.push_back(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
  }
  return out;
}

}  // namespace

TEST_CASE("fitSphere: the six axis points of a sphere give its centre and radius exactly") {
  const Eigen::Vector3d o(15000.0, 38900.0, -5900.0);
  std::vector<Eigen::Vector3d> h;
  for (int k = 0; k < 3; ++k) {
    h.push_back(o + 48000.0 * Eigen::Vector3d::Unit(k));
    h.push_back(o - 48000.0 * Eigen::Vector3d::Unit(k));
  }
  const auto fit = fitSphere(h);
  CHECK(fit.offset_nT.x() == Approx(15000.0).margin(1e-6));
  CHECK(fit.offset_nT.y() == Approx(38900.0).margin(1e-6));
  CHECK(fit.offset_nT.z() == Approx(-5900.0).margin(1e-6));
  CHECK(fit.radius_nT == Approx(48000.0).epsilon(1e-12));
  CHECK(fit.residual_rms_nT < 1e-6);
}

TEST_CASE("fitSphere: noisy directions give the centre within the noise") {
  const Eigen::Vector3d o(-20000.0, 5000.0, 31000.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 50.0);
  std::vector<Eigen::Vector3d> h;
  for (const auto& u : directions(2000, 11)) {
    h.push_back(o + 45000.0 * u + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  const auto fit = fitSphere(h);
  CHECK((fit.offset_nT - o).norm() < 10.0);
  CHECK(fit.radius_nT == Approx(45000.0).margin(10.0));
  CHECK(fit.residual_rms_nT == Approx(50.0).margin(5.0));
}

TEST_CASE("fitSphere: a rotation about one axis only does not determine the offset") {
  std::vector<Eigen::Vector3d> h;
  for (int i = 0; i < 72; ++i) {
    const double a = i * M_PI / 36.0;
    h.push_back(Eigen::Vector3d(20000.0 * std::cos(a) + 500.0, 20000.0 * std::sin(a), 43000.0));
  }
  CHECK_THROWS_WITH(fitSphere(h), Catch::Contains("do not determine the offset"));
  CHECK_THROWS_WITH(fitSphere({h[0], h[1], h[2]}), Catch::Contains("at least 4"));
}

TEST_CASE("fitOffsetOnly: a varying reference field and its offset are recovered") {
  const Eigen::Vector3d o(12.0, -18.0, 25000.0);
  std::vector<Eigen::Vector3d> h;
  std::vector<double> f;
  int i = 0;
  for (const auto& u : directions(500, 5)) {
    const double field = 47000.0 + 300.0 * std::sin(0.1 * i++);
    f.push_back(field);
    h.push_back(o + field * u);
  }
  const auto fit = fitOffsetOnly(h, f);
  CHECK((fit.offset_nT - o).norm() < 1e-6);
  CHECK(fit.residual_rms_nT < 1e-6);
  // A fit against a reference 100 nT too small leaves a residual that a sphere of free radius
  // would not: the offset-only model has no scale.
  std::vector<double> wrong = f;
  for (double& w : wrong) w -= 100.0;
  CHECK(fitOffsetOnly(h, wrong).residual_rms_nT == Approx(100.0).margin(1.0));
  CHECK_THROWS_WITH(fitOffsetOnly(h, {1.0, 2.0}), Catch::Contains("different lengths"));
}
