#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>

#include "common/units.hpp"
#include "simulation/field.hpp"

using namespace auvmag::simulation;
using auvmag::degToRad;
using auvmag::kPi;

TEST_CASE("dipole field on the axis is 2 mu0/(4 pi) m/r^3") {
  // 300 A·m² pointing down, 5 m below it: 2 · 1e-7 T·m/A · 300 A·m² / 125 m³ = 4.8e-7 T.
  const Eigen::Vector3d b = dipoleField_nT({0, 0, 300}, {0, 0, 5});
  REQUIRE(b.z() == Approx(480.0).epsilon(1e-12));
  REQUIRE(std::abs(b.x()) < 1e-12);
  REQUIRE(std::abs(b.y()) < 1e-12);
  // The field is the same on the other side of the dipole (odd r̂ twice).
  REQUIRE(dipoleField_nT({0, 0, 300}, {0, 0, -5}).z() == Approx(480.0).epsilon(1e-12));
}

TEST_CASE("dipole field in the equatorial plane is -mu0/(4 pi) m/r^3") {
  // 1e-7 · 300 / 125 T = 240 nT, opposite to the moment.
  const Eigen::Vector3d b = dipoleField_nT({0, 0, 300}, {5, 0, 0});
  REQUIRE(b.z() == Approx(-240.0).epsilon(1e-12));
  REQUIRE(std::abs(b.x()) < 1e-12);
}

TEST_CASE("dipole field at an oblique offset computed by hand") {
  // m = (100, −50, 200) A·m², r = (3, 4, 12) m: |r| = 13, m·r = 2500,
  // B = 100 nT·m³/(A·m²) · (3·2500·r/13² − m) / 13³.
  const Eigen::Vector3d b = dipoleField_nT({100, -50, 200}, {3, 4, 12});
  REQUIRE(b.x() == Approx(100.0 * (7500.0 * 3 / 169 - 100) / 2197).epsilon(1e-12));
  REQUIRE(b.y() == Approx(100.0 * (7500.0 * 4 / 169 + 50) / 2197).epsilon(1e-12));
  REQUIRE(b.z() == Approx(100.0 * (7500.0 * 12 / 169 - 200) / 2197).epsilon(1e-12));
  REQUIRE(b.x() == Approx(1.50824).epsilon(1e-5));
}

TEST_CASE("a dipole set adds its dipoles and drops only what is below the cutoff") {
  Dipole a;
  a.position_ned_m = {0, 0, 60};
  a.moment_ned_Am2 = {0, 0, 300};
  Dipole c;
  c.position_ned_m = {40, -30, 61};
  c.moment_ned_Am2 = {2, 1, 3};
  const DipoleSet set({a, c}, -500, 500, -500, 500);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(1, 2, 55), Eigen::Vector3d(38, -29, 57), Eigen::Vector3d(-200, 300, 50)}) {
    const Eigen::Vector3d direct = dipoleField_nT(a.moment_ned_Am2, p - a.position_ned_m) +
                                   dipoleField_nT(c.moment_ned_Am2, p - c.position_ned_m);
    REQUIRE((set.field_nT(p) - direct).norm() < 2 * DipoleSet::kCutoff_nT);
  }
  // 5 m above the 300 A·m² dipole.
  REQUIRE(set.field_nT({0, 0, 55}).z() == Approx(480.0).margin(0.05));
}

TEST_CASE("the geological trend is source-free and decays upwards") {
  const std::vector<GeologyWave> waves = {{3000, 40, 25, 0.7}, {1200, 130, 10, 2.0}};
  const Eigen::Vector3d p(120, -340, 55);
  const double h = 0.05;
  Eigen::Matrix3d grad;  // grad(i, j) = ∂B_i/∂x_j
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    dp[j] = h;
    grad.col(j) = (geologyField_nT(waves, p + dp) - geologyField_nT(waves, p - dp)) / (2 * h);
  }
  const double scale = grad.cwiseAbs().maxCoeff();
  REQUIRE(scale > 1e-3);
  REQUIRE(std::abs(grad.trace()) < 1e-6 * scale);                           // div B = 0
  REQUIRE((grad - grad.transpose()).cwiseAbs().maxCoeff() < 1e-6 * scale);  // curl B = 0
  // One wave: |B| = a·e^{k·depth} everywhere.
  const std::vector<GeologyWave> one = {{2000, 0, 30, 0}};
  const double k = 2 * kPi / 2000;
  REQUIRE(geologyField_nT(one, {10, 20, 60}).norm() ==
          Approx(30 * std::exp(k * 60)).epsilon(1e-12));
  REQUIRE(geologyField_nT(one, {10, 20, 0}).norm() == Approx(30).epsilon(1e-12));
}

TEST_CASE("body-to-NED rotation follows heading and pitch nose up and roll starboard down") {
  const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0);
  REQUIRE((bodyToNed(degToRad(90), 0, 0) * x - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
  REQUIRE((bodyToNed(0, degToRad(10), 0) * x).z() == Approx(-std::sin(degToRad(10))));
  REQUIRE((bodyToNed(0, 0, degToRad(10)) * y).z() == Approx(std::sin(degToRad(10))));
  const Eigen::Matrix3d r = bodyToNed(degToRad(200), -degToRad(15), degToRad(25));
  REQUIRE((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  REQUIRE(r.determinant() == Approx(1.0));
}

TEST_CASE("the diurnal variation is lowest near local noon and a few nT per hour") {
  const DiurnalModel m;           // 8 nT (24 h) + 3 nT (12 h)
  const double day = 1714521600;  // 2024-05-01T00:00Z
  const double noon_utc = day + 12 * 3600;
  REQUIRE(diurnal_nT(m, noon_utc, 0) == Approx(-11.0));
  REQUIRE(diurnal_nT(m, noon_utc, 0) < diurnal_nT(m, noon_utc - 4 * 3600, 0));
  // 90° E: local noon is 6 h earlier in UTC.
  REQUIRE(diurnal_nT(m, noon_utc - 6 * 3600, 90) == Approx(-11.0));
  for (double h = 0; h < 24; h += 0.5) {
    const double rate =
        std::abs(diurnal_nT(m, day + (h + 1) * 3600, 0) - diurnal_nT(m, day + h * 3600, 0));
    REQUIRE(rate < 6.0);
  }
}
