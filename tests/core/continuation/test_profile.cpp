// Profile continuation against a source whose field is exactly two-dimensional: an infinite
// horizontal line of induced dipoles crossing the profile at right angles. Integrating the
// point-dipole field along the line gives B = μ0/(2π) (2 (m'·ρ̂) ρ̂ − m') / ρ², with m' the
// moment per metre (A·m²/m), ρ the offset in the plane of the profile and
// μ0/(2π) = 200 nT·m²/(A·m/m·m) (twice μ0/(4π) = 100 nT·m³/(A·m²)).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "common/error.hpp"
#include "common/units.hpp"
#include "continuation/upward.hpp"

using namespace auvmag::continuation;
using auvmag::degToRad;

namespace {

constexpr double kMu0Over2Pi = 200.0;

// Profile along north, line along east; main field inclination 60°, declination 2° (NED).
const double kTn = std::cos(degToRad(60)) * std::cos(degToRad(2));
const double kTd = std::sin(degToRad(60));

// t̂·b at `above_m` above the profile's level, which is 5 m above the line at distance 37.3 m.
// Only the north and down parts of the induced moment (40 A·m²/m) make a field.
double lineAnomaly(double distance_m, double above_m) {
  const double mn = 40.0 * kTn, md = 40.0 * kTd;
  const double x = distance_m - 37.3, z = -(5.0 + above_m);
  const double rho2 = x * x + z * z, rho = std::sqrt(rho2);
  const double ux = x / rho, uz = z / rho;
  const double mdotu = mn * ux + md * uz;
  const double bn = kMu0Over2Pi * (2 * mdotu * ux - mn) / rho2;
  const double bd = kMu0Over2Pi * (2 * mdotu * uz - md) / rho2;
  return kTn * bn + kTd * bd;
}

std::vector<double> sample(const std::vector<double>& d, double above_m) {
  std::vector<double> v;
  for (double x : d) v.push_back(lineAnomaly(x, above_m));
  return v;
}

double peak(const std::vector<double>& v) {
  double p = 0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

void checkAgainstTruth(const char* what, const std::vector<double>& d) {
  const std::vector<double> low = sample(d, 0.0);
  for (double dh : {5.0, 10.0, 20.0}) {
    const std::vector<double> up = continueProfileUpward(d, low, dh);
    const std::vector<double> truth = sample(d, dh);
    double max_err = 0, sum2 = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      max_err = std::max(max_err, std::abs(up[i] - truth[i]));
      sum2 += (up[i] - truth[i]) * (up[i] - truth[i]);
    }
    const double p = peak(truth), rms = std::sqrt(sum2 / d.size());
    std::printf(
        "%-22s dh %4.0f m: peak %8.3f nT  max error %7.4f nT (%.3f %%)  RMS %7.4f nT "
        "(%.4f %%)\n",
        what, dh, p, max_err, 100 * max_err / p, rms, 100 * rms / p);
    CHECK(max_err < 0.02 * p);
    CHECK(rms < 0.002 * p);
    CHECK(p < 0.6 * peak(low));
  }
}

}  // namespace

TEST_CASE("profile continuation of a line source matches its field at the higher level") {
  std::vector<double> d;
  for (double x = -600; x <= 600; x += 0.25) d.push_back(x);
  REQUIRE(peak(sample(d, 0.0)) > 200);
  checkAgainstTruth("line source, regular", d);
}

TEST_CASE("irregularly spaced profiles are resampled and interpolated back") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> step(0.12, 0.32);
  std::vector<double> d{-610.0};
  while (d.back() < 590) d.push_back(d.back() + step(rng));
  checkAgainstTruth("line source, irregular", d);
}

TEST_CASE("profile: NaN values stay NaN, 0 m and constants are unchanged") {
  std::vector<double> d, v;
  for (int i = 0; i < 400; ++i) {
    d.push_back(2.0 * i);
    v.push_back(-12.5);
  }
  v[7] = std::nan("");
  const std::vector<double> up = continueProfileUpward(d, v, 30.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i == 7) {
      REQUIRE(std::isnan(up[i]));
    } else {
      REQUIRE(up[i] == Approx(-12.5).margin(1e-9));
    }
  }
  const std::vector<double> same = continueProfileUpward(d, v, 0.0);
  REQUIRE(std::isnan(same[7]));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i != 7) REQUIRE(same[i] == v[i]);
  }
  std::vector<double> line;
  for (double x : d) line.push_back(4.0 - 0.03 * x);
  const std::vector<double> up_line = continueProfileUpward(d, line, 50.0);
  for (std::size_t i = 0; i < d.size(); ++i) REQUIRE(up_line[i] == Approx(line[i]).margin(1e-9));
}

TEST_CASE("profile: bad requests are refused with a message") {
  const std::vector<double> d{0, 1, 2, 3}, v{1, 2, 3, 4};
  CHECK_THROWS_WITH(continueProfileUpward(d, v, -1.0), Catch::Contains("downward"));
  CHECK_THROWS_WITH(continueProfileUpward(d, {1, 2, 3}, 1.0), Catch::Contains("4 distances"));
  CHECK_THROWS_WITH(continueProfileUpward({0, 1, 1, 3}, v, 1.0), Catch::Contains("distance 3"));
  CHECK_THROWS_WITH(continueProfileUpward({0, 1, 2, std::nan("")}, v, 1.0),
                    Catch::Contains("distance 4"));
  CHECK_THROWS_WITH(continueProfileUpward(d, {1, std::nan(""), std::nan(""), std::nan("")}, 1.0),
                    Catch::Contains("two values"));
  CHECK_THROWS_WITH(continueProfileUpward({0, 1e-6, 2e-6, 1e9}, v, 1.0),
                    Catch::Contains("too long"));
  CHECK_THROWS_WITH(continueProfileUpward(d, v, 1e12), Catch::Contains("too many"));
}
