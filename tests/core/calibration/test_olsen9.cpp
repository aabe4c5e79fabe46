#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "calibration/olsen9.hpp"

using auvmag::calibration::Olsen9;

namespace {
Olsen9 sample() {
  Olsen9 p;
  p.S = {1.02, 0.985, 1.007};
  p.u_rad = {0.010, -0.006, 0.004};
  p.O_nT = {-310.0, 145.0, 220.0};
  return p;
}
}  // namespace

TEST_CASE("P has the unit-row lower-triangular form of docs/spec.md §3") {
  const Olsen9 p = sample();
  const Eigen::Matrix3d P = p.P();
  for (int i = 0; i < 3; ++i) REQUIRE(P.row(i).norm() == Approx(1.0).epsilon(1e-15));
  REQUIRE(P(0, 1) == 0.0);
  REQUIRE(P(0, 2) == 0.0);
  REQUIRE(P(1, 2) == 0.0);
  REQUIRE(P(1, 0) == Approx(-std::sin(0.010)));
  REQUIRE(P(2, 0) == Approx(std::sin(-0.006)));
  REQUIRE(P(2, 1) == Approx(std::sin(0.004)));
}

TEST_CASE("calibrate inverts measure") {
  const Olsen9 p = sample();
  const Eigen::Vector3d h(23600.0, 1150.0, 39800.0);
  const Eigen::Vector3d back = p.calibrate(p.measure(h));
  REQUIRE((back - h).norm() < 1e-9);
  REQUIRE(p.calibratedTotal(p.measure(h)) == Approx(h.norm()).epsilon(1e-14));
}

TEST_CASE("calibratedTotals is calibratedTotal of each vector, to the bit") {
  const Olsen9 p = sample();
  std::vector<Eigen::Vector3d> h;
  for (int k = 0; k < 360; k += 7) {
    const double a = k * M_PI / 180.0;
    h.push_back(p.measure({23600.0 * std::cos(a), 23600.0 * std::sin(a), 39800.0 - 50.0 * k}));
  }
  const std::vector<double> totals = p.calibratedTotals(h);
  REQUIRE(totals.size() == h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    INFO(i);
    REQUIRE(totals[i] == p.calibratedTotal(h[i]));
    REQUIRE(totals[i] == Approx(p.calibrate(h[i]).norm()).epsilon(1e-15));
  }
  REQUIRE(totals[0] == Approx(std::hypot(23600.0, 39800.0)).epsilon(1e-14));
  REQUIRE(p.calibratedTotals({}).empty());
}

TEST_CASE("an affine distortion is an Olsen model for the total field") {
  const Olsen9 truth = sample();
  // A rotation of the sensor triad does not change |H|, so M = S·P·R must give back S, u, O.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d(1, 1, 0).normalized()))
                                .toRotationMatrix();
  const Olsen9 p = Olsen9::fromAffine(truth.SP() * R, truth.O_nT);
  REQUIRE((p.vector() - truth.vector()).cwiseAbs().maxCoeff() < 1e-12);

  // A soft-iron matrix with no particular structure: totals agree for any field direction.
  Eigen::Matrix3d M;
  M << 1.03, 0.02, -0.01,  //
      -0.015, 0.97, 0.03,  //
      0.005, -0.02, 1.01;
  const Eigen::Vector3d o(50.0, -80.0, 120.0);
  const Olsen9 q = Olsen9::fromAffine(M, o);
  for (const Eigen::Vector3d& h :
       {Eigen::Vector3d(23600, 1150, 39800), Eigen::Vector3d(-30000, 2e4, 1e3),
        Eigen::Vector3d(0, 0, -48000)}) {
    REQUIRE(q.calibratedTotal(M * h + o) == Approx(h.norm()).epsilon(1e-13));
  }
}
