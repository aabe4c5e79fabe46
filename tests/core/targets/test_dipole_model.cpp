// modelledAnomaly_nT against values worked by hand from B = 100 (3 (m·r̂) r̂ − m) / |r|³ nT.
#include <catch2/catch.hpp>
#include <cmath>

#include "simulation/field.hpp"
#include "targets/target.hpp"

using auvmag::targets::DipoleModel;
using auvmag::targets::modelledAnomaly_nT;

namespace {

DipoleModel verticalUnitDipoleAt2m() {
  DipoleModel m;
  m.east_m = 1000;
  m.north_m = 2000;
  m.depth_m = 12;
  m.moment_ned_Am2 = Eigen::Vector3d(0, 0, 1);
  m.field_unit_ned = Eigen::Vector3d(0, 0, 1);
  return m;
}

}  // namespace

TEST_CASE("vertical dipole under a vertical field, directly above: 2·100·1/2³ = 25 nT") {
  const DipoleModel m = verticalUnitDipoleAt2m();
  CHECK(modelledAnomaly_nT(m, 1000, 2000, 10) == Approx(25.0).epsilon(1e-12));
  // Directly below it is the same (the field of a dipole is even in r).
  CHECK(modelledAnomaly_nT(m, 1000, 2000, 14) == Approx(25.0).epsilon(1e-12));
}

TEST_CASE("vertical dipole, sensor 2 m east and 2 m above: r = (0, 2, −2), |r|³ = 16√2") {
  DipoleModel m = verticalUnitDipoleAt2m();
  // 3 (m·r̂) r̂ − m = (0, −1.5, 0.5); over 16√2 m³, times 100.
  const double r3 = 16 * std::sqrt(2.0);
  CHECK(modelledAnomaly_nT(m, 1002, 2000, 10) == Approx(100 * 0.5 / r3).epsilon(1e-12));
  m.field_unit_ned = Eigen::Vector3d(0, 1, 0);  // a horizontal field pointing east
  CHECK(modelledAnomaly_nT(m, 1002, 2000, 10) == Approx(-100 * 1.5 / r3).epsilon(1e-12));
  CHECK(100 * 0.5 / r3 == Approx(2.2097).epsilon(1e-4));
}

TEST_CASE("horizontal dipole seen from above: the field opposes the moment, −100/2³ nT") {
  DipoleModel m = verticalUnitDipoleAt2m();
  m.moment_ned_Am2 = Eigen::Vector3d(1, 0, 0);
  m.field_unit_ned = Eigen::Vector3d(1, 0, 0);
  CHECK(modelledAnomaly_nT(m, 1000, 2000, 10) == Approx(-12.5).epsilon(1e-12));
  // Under a vertical field that moment gives nothing right above it.
  m.field_unit_ned = Eigen::Vector3d(0, 0, 1);
  CHECK(modelledAnomaly_nT(m, 1000, 2000, 10) == Approx(0.0).margin(1e-12));
}

TEST_CASE("background level and gradient are measured from the source's horizontal position") {
  DipoleModel m = verticalUnitDipoleAt2m();
  m.moment_ned_Am2.setZero();
  m.background_nT = 10;
  m.gradient_east_nT_per_m = 0.5;
  m.gradient_north_nT_per_m = -0.25;
  CHECK(modelledAnomaly_nT(m, 1002, 2004, 10) == Approx(10 + 0.5 * 2 - 0.25 * 4).epsilon(1e-12));
  m.moment_ned_Am2 = Eigen::Vector3d(0, 0, 1);
  CHECK(modelledAnomaly_nT(m, 1002, 2000, 10) ==
        Approx(100 * 0.5 / (16 * std::sqrt(2.0)) + 10 + 1).epsilon(1e-12));
}

TEST_CASE("the fitted model is the simulator's dipole field projected on the main field") {
  DipoleModel m = verticalUnitDipoleAt2m();
  m.moment_ned_Am2 = Eigen::Vector3d(30, -12, 55);
  m.field_unit_ned = Eigen::Vector3d(0.5, 0.01, 0.866).normalized();
  for (const auto& sensor : {Eigen::Vector3d(2001.5, 998.2, 9.1), Eigen::Vector3d(1995, 1003, 7),
                             Eigen::Vector3d(2000, 1000, 10.5)}) {
    // simulation's frame: r = sensor − source in NED.
    const Eigen::Vector3d r(sensor.x() - m.north_m, sensor.y() - m.east_m, sensor.z() - m.depth_m);
    const double expected =
        auvmag::simulation::dipoleField_nT(m.moment_ned_Am2, r).dot(m.field_unit_ned);
    CHECK(modelledAnomaly_nT(m, sensor.y(), sensor.x(), sensor.z()) ==
          Approx(expected).epsilon(1e-12));
  }
}
