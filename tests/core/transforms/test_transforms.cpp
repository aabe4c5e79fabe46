// Grid transforms against the closed-form field of a point dipole. The anomaly is t̂·b (the
// first-order total-field anomaly, exactly harmonic), b = 100·(3(m·r̂)r̂ − m)/r³ nT for m in
// A·m² and r in m (μ0/4π = 100 nT·m/A). Derivatives of the truth are central differences of
// the closed form (h = 1 mm, error ~h² ≪ the tolerance). The tolerance is the issue's: 2 % of
// the truth's peak over the interior, the grid less a 32-cell margin on every side.

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "geomag/igrf.hpp"
#include "gridding/utm.hpp"
#include "transforms/transforms.hpp"

using auvmag::degToRad;
using auvmag::gridding::Grid;
using namespace auvmag::transforms;

namespace {

constexpr int kSize = 256;
constexpr int kMargin = 32;
constexpr double kTolerance = 0.02;

// x east, y north, z down.
Eigen::Vector3d unitVector(double inclination_deg, double declination_deg) {
  const double inc = degToRad(inclination_deg), dec = degToRad(declination_deg);
  return {std::cos(inc) * std::sin(dec), std::cos(inc) * std::cos(dec), std::sin(inc)};
}

struct Dipole {
  Eigen::Vector3d at_m;  ///< east, north, depth below the grid's level
  Eigen::Vector3d moment_Am2;
  Eigen::Vector3d field_direction;  ///< t̂, the main field's unit vector
};

double anomaly_nT(const Dipole& d, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r = p - d.at_m;
  const double len = r.norm();
  const Eigen::Vector3d u = r / len;
  const Eigen::Vector3d b =
      100.0 * (3.0 * d.moment_Am2.dot(u) * u - d.moment_Am2) / (len * len * len);
  return d.field_direction.dot(b);
}

Grid emptyGrid() {
  Grid g;
  g.utm_zone = 31;
  g.west_m = 500000;
  g.north_m = 5000000;
  g.cell_m = 1;
  g.cols = g.rows = kSize;
  g.values.assign(static_cast<std::size_t>(kSize) * kSize, 0.0);
  return g;
}

// Off the cell centres, so no symmetry of the sampling helps.
Dipole dipole(double inclination_deg, double declination_deg, double moment_Am2 = 20) {
  const Grid g = emptyGrid();
  const Eigen::Vector3d t = unitVector(inclination_deg, declination_deg);
  return {{g.west_m + 128.3, g.north_m - 127.6, 5.0}, moment_Am2 * t, t};
}

using Sampler = std::function<double(const Eigen::Vector3d&)>;

Grid sampled(const Sampler& f) {
  Grid g = emptyGrid();
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) g.at(c, r) = f({g.centreEast(c), g.centreNorth(r), 0.0});
  }
  return g;
}

Sampler field(const Dipole& d) {
  return [d](const Eigen::Vector3d& p) { return anomaly_nT(d, p); };
}

constexpr double kH = 1e-3;

Sampler derivative(const Sampler& f, int axis) {
  return [f, axis](const Eigen::Vector3d& p) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[axis] = kH;
    return (f(p + step) - f(p - step)) / (2 * kH);
  };
}

Sampler secondDz(const Sampler& f) {
  return [f](const Eigen::Vector3d& p) {
    const Eigen::Vector3d step(0, 0, 1e-2);
    return (f(p + step) - 2 * f(p) + f(p - step)) / (step.z() * step.z());
  };
}

struct Misfit {
  double max_error, peak;
};

// Largest |result − truth| and largest |truth| over the interior.
Misfit misfit(const Grid& result, const Grid& truth) {
  Misfit m{0, 0};
  for (int r = kMargin; r < kSize - kMargin; ++r) {
    for (int c = kMargin; c < kSize - kMargin; ++c) {
      m.max_error = std::max(m.max_error, std::abs(result.at(c, r) - truth.at(c, r)));
      m.peak = std::max(m.peak, std::abs(truth.at(c, r)));
    }
  }
  return m;
}

void requireWithinTolerance(const Grid& result, const Grid& truth) {
  const Misfit m = misfit(result, truth);
  INFO("max error " << m.max_error << ", peak " << m.peak);
  REQUIRE(m.peak > 0);
  REQUIRE(m.max_error <= kTolerance * m.peak);
}

TransformOptions direction(double inclination_deg, double declination_deg) {
  TransformOptions o;
  o.field = {inclination_deg, declination_deg};
  return o;
}

}  // namespace

TEST_CASE("derivatives of a dipole's anomaly match the closed form", "[transforms]") {
  const Dipole d = dipole(60, 10);
  const Grid input = sampled(field(d));
  const Sampler dx = derivative(field(d), 0), dy = derivative(field(d), 1);
  const Sampler dz = derivative(field(d), 2);
  SECTION("dx") { requireWithinTolerance(transformGrid(input, Transform::Dx), sampled(dx)); }
  SECTION("dy") { requireWithinTolerance(transformGrid(input, Transform::Dy), sampled(dy)); }
  SECTION("dz") { requireWithinTolerance(transformGrid(input, Transform::Dz), sampled(dz)); }
  SECTION("dz2") {
    requireWithinTolerance(transformGrid(input, Transform::Dz2), sampled(secondDz(field(d))));
  }
  SECTION("thg") {
    const Sampler thg = [&](const Eigen::Vector3d& p) { return std::hypot(dx(p), dy(p)); };
    requireWithinTolerance(transformGrid(input, Transform::Thg), sampled(thg));
  }
  SECTION("as") {
    const Sampler as = [&](const Eigen::Vector3d& p) {
      return std::sqrt(dx(p) * dx(p) + dy(p) * dy(p) + dz(p) * dz(p));
    };
    requireWithinTolerance(transformGrid(input, Transform::As), sampled(as));
  }
}

TEST_CASE("a source too sharp for the cells does not ring along its row", "[transforms]") {
  // 1.2 m below 1 m cells: the anomaly is not band-limited, and a derivative that jumped at
  // the Nyquist wavenumber would ring, alternating cell by cell, along the source's row and
  // column to the grid's edges. Far from the source the closed form is ~0.
  Dipole d = dipole(60, 10);
  d.at_m.z() = 1.2;
  const Grid dx = transformGrid(sampled(field(d)), Transform::Dx);
  const Grid truth = sampled(derivative(field(d), 0));
  const int source_row = 127, source_col = 128;
  double peak = 0, far_error = 0;
  for (int r = kMargin; r < kSize - kMargin; ++r) {
    for (int c = kMargin; c < kSize - kMargin; ++c) {
      peak = std::max(peak, std::abs(truth.at(c, r)));
      if (std::hypot(c - source_col, r - source_row) < 40) continue;
      far_error = std::max(far_error, std::abs(dx.at(c, r) - truth.at(c, r)));
    }
  }
  INFO("far error " << far_error << " of a " << peak << " nT/m peak");
  REQUIRE(far_error < 1e-3 * peak);  // 3e-4 found; 1.1e-2 without the taper
}

TEST_CASE("tilt angle matches the closed form within 1 degree near the source", "[transforms]") {
  const Dipole d = dipole(60, 10);
  const Sampler dx = derivative(field(d), 0), dy = derivative(field(d), 1);
  const Sampler dz = derivative(field(d), 2);
  const Grid as = sampled([&](const Eigen::Vector3d& p) {
    return std::sqrt(dx(p) * dx(p) + dy(p) * dy(p) + dz(p) * dz(p));
  });
  const Grid truth = sampled([&](const Eigen::Vector3d& p) {
    return auvmag::radToDeg(std::atan2(dz(p), std::hypot(dx(p), dy(p))));
  });
  const Grid tilt = transformGrid(sampled(field(d)), Transform::Tilt);
  // Far from the source both derivatives vanish and the angle is noise over noise: compared
  // where the analytic signal is at least 1 % of its peak.
  const double as_peak = *std::max_element(as.values.begin(), as.values.end());
  double max_error_deg = 0;
  int compared = 0;
  for (std::size_t i = 0; i < tilt.values.size(); ++i) {
    if (as.values[i] < 0.01 * as_peak) continue;
    max_error_deg = std::max(max_error_deg, std::abs(tilt.values[i] - truth.values[i]));
    ++compared;
  }
  INFO("max tilt error " << max_error_deg << "° over " << compared << " cells");
  REQUIRE(compared > 400);
  REQUIRE(max_error_deg < 1.0);
  REQUIRE(*std::max_element(tilt.values.begin(), tilt.values.end()) > 80);
}

TEST_CASE("RTP gives the anomaly of a vertical field and moment", "[transforms]") {
  const auto check = [](double inclination_deg, double declination_deg) {
    INFO("I = " << inclination_deg << "°, D = " << declination_deg << "°");
    const Dipole d = dipole(inclination_deg, declination_deg);
    Dipole pole = d;
    pole.field_direction = {0, 0, 1};
    pole.moment_Am2 = {0, 0, d.moment_Am2.norm()};
    const Grid rtp = transformGrid(sampled(field(d)), Transform::Rtp,
                                   direction(inclination_deg, declination_deg));
    requireWithinTolerance(rtp, sampled(field(pole)));
  };
  check(60, 10);
  check(-45, -25);
  check(30, 80);
}

TEST_CASE("RTP is refused at low inclination", "[transforms]") {
  const Grid input = sampled(field(dipole(60, 10)));
  REQUIRE_THROWS_WITH(transformGrid(input, Transform::Rtp, direction(10, 0)),
                      Catch::Contains("inclination of 10.0°") && Catch::Contains("as"));
  REQUIRE_THROWS_AS(transformGrid(input, Transform::Rtp, direction(-14.9, 0)), auvmag::Error);
  TransformOptions lenient = direction(10, 0);
  lenient.min_rtp_inclination_deg = 5;
  REQUIRE_NOTHROW(transformGrid(input, Transform::Rtp, lenient));
  REQUIRE_NOTHROW(transformGrid(input, Transform::Dz, direction(0, 0)));
}

TEST_CASE("transform names round trip and an unknown one is refused", "[transforms]") {
  for (Transform t : {Transform::Rtp, Transform::Dx, Transform::Dy, Transform::Dz, Transform::Dz2,
                      Transform::Thg, Transform::As, Transform::Tilt}) {
    REQUIRE(parseTransform(transformName(t)) == t);
  }
  REQUIRE(std::string(transformUnits(Transform::Dz2)) == "nT/m^2");
  REQUIRE(std::string(transformUnits(Transform::Tilt)) == "deg");
  REQUIRE(std::string(transformUnits(Transform::Rtp)) == "nT");
  REQUIRE_THROWS_WITH(parseTransform("rpt"),
                      Catch::Contains("\"rpt\"") && Catch::Contains("rtp, dx, dy, dz, dz2"));
}

TEST_CASE("a plane's derivatives are its slopes, its vertical derivative 0", "[transforms]") {
  Grid plane = emptyGrid();
  for (int r = 0; r < plane.rows; ++r) {
    for (int c = 0; c < plane.cols; ++c) plane.at(c, r) = 40.0 + 0.3 * c + 0.2 * r;
  }
  // Rows run south: +0.2 nT per row is −0.2 nT/m northward.
  const Grid dx = transformGrid(plane, Transform::Dx), dy = transformGrid(plane, Transform::Dy);
  const Grid dz = transformGrid(plane, Transform::Dz), rtp = transformGrid(plane, Transform::Rtp);
  for (std::size_t i = 0; i < plane.values.size(); i += 97) {
    REQUIRE(dx.values[i] == Approx(0.3).margin(1e-9));
    REQUIRE(dy.values[i] == Approx(-0.2).margin(1e-9));
    REQUIRE(dz.values[i] == Approx(0).margin(1e-9));
    REQUIRE(rtp.values[i] == Approx(plane.values[i]).margin(1e-9));
  }
}

TEST_CASE("no-data cells stay no-data and the rest is still right", "[transforms]") {
  const Dipole d = dipole(60, 10);
  Grid input = sampled(field(d));
  // A hole well away from the source.
  for (int r = 60; r < 70; ++r) {
    for (int c = 180; c < 200; ++c) input.at(c, r) = Grid::kNoData;
  }
  const Grid as = transformGrid(input, Transform::As);
  const Grid dz = transformGrid(input, Transform::Dz);
  for (int r = 0; r < kSize; ++r) {
    for (int c = 0; c < kSize; ++c) {
      REQUIRE(std::isnan(as.at(c, r)) == std::isnan(input.at(c, r)));
    }
  }
  requireWithinTolerance(dz, sampled(derivative(field(d), 2)));
}

TEST_CASE("a transform reports its progress and stops when cancelled", "[transforms]") {
  const Grid input = sampled(field(dipole(60, 10)));
  std::vector<double> fractions;
  const auvmag::Progress progress(
      [&](double fraction, const std::string&) { fractions.push_back(fraction); });
  transformGrid(input, Transform::As, {}, &progress);
  REQUIRE(fractions.size() >= 4);
  REQUIRE(std::is_sorted(fractions.begin(), fractions.end()));
  REQUIRE(fractions.back() == 1.0);
  auvmag::Progress cancelled;
  cancelled.cancel();
  REQUIRE_THROWS_AS(transformGrid(input, Transform::As, {}, &cancelled), auvmag::Cancelled);
}

TEST_CASE("mainFieldDirection is the IGRF's at the grid centre, from grid north", "[transforms]") {
  const double unix_s = *auvmag::parseIsoTime("2024-06-01T00:00:00Z");
  const auvmag::gridding::UtmZone zone{31, true};
  // Zone 31's central meridian is 3°E; at 5°E, 45°N grid north is ≈ 2°·sin 45° east of true.
  double east_m = 0, north_m = 0;
  auvmag::gridding::toUtm(zone, 45.0, 5.0, east_m, north_m);
  Grid g = emptyGrid();
  g.west_m = east_m - 0.5 * g.cols * g.cell_m;
  g.north_m = north_m + 0.5 * g.rows * g.cell_m;
  const FieldDirection dir = mainFieldDirection(g, unix_s);
  const auvmag::geomag::FieldNED b =
      auvmag::geomag::Igrf::igrf14().field({45.0, 5.0, 0.0}, auvmag::decimalYear(unix_s));
  const double inc = auvmag::radToDeg(std::atan2(b.down_nT, std::hypot(b.north_nT, b.east_nT)));
  const double dec_true = auvmag::radToDeg(std::atan2(b.east_nT, b.north_nT));
  REQUIRE(dir.inclination_deg == Approx(inc).margin(1e-6));
  REQUIRE(dec_true - dir.declination_deg == Approx(1.414).margin(0.01));
  REQUIRE(dir.inclination_deg == Approx(61.5).margin(2));
  REQUIRE_THROWS_WITH(mainFieldDirection(g, *auvmag::parseIsoTime("1850-01-01")),
                      Catch::Contains("main field"));
}
