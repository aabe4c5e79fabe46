// IGRF at 1,000,000 survey-like samples: a 5 km square near 43°N 6°E, heights −10…−500 m,
// times spread over one day of 2024 (one time per sample). Peers on the same points:
//  - GeographicLib::SphericalHarmonic (Schmidt normalisation) with the same coefficients,
//    positions and frame rotation from GeographicLib::Geocentric (WGS84);
//  - a direct translation of igrf14syn's structure: coefficients re-interpolated over the
//    whole table at every call, recursion constants recomputed, full P/dP arrays.
// Each peer's largest difference from auvmag is reported as a counter (max_diff_nT).
#include <benchmark/benchmark.h>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/SphericalEngine.hpp>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/time.hpp"
#include "common/units.hpp"
#include "geomag/coefficients.hpp"
#include "geomag/igrf.hpp"
#include "geomag/track_field.hpp"

using auvmag::degToRad;
using auvmag::geomag::coefficientIndex;
using auvmag::geomag::Coefficients;
using auvmag::geomag::FieldNED;
using auvmag::geomag::GeodeticPoint;
using auvmag::geomag::Igrf;

namespace {

constexpr std::size_t kSamples = 1'000'000;
constexpr double kDay0_yr = 2024.0 + 170.0 / 366.0;  // 2024-06-19T00:00Z
constexpr double kDay_yr = 1.0 / 366.0;

struct Survey {
  std::vector<GeodeticPoint> points;
  std::vector<double> years;
};

const Survey& survey() {
  static const Survey s = [] {
    Survey out;
    std::mt19937_64 rng(20240619);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    out.points.reserve(kSamples);
    out.years.reserve(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      // 5 km ≈ 0.045° of latitude and 0.0615° of longitude at 43°N.
      out.points.push_back({43.0 + 0.045 * u(rng), 6.0 + 0.0615 * u(rng), -10.0 - 490.0 * u(rng)});
      out.years.push_back(kDay0_yr + kDay_yr * double(i) / kSamples);  // time-ordered log
    }
    return out;
  }();
  return s;
}

// auvmag's values with one time per sample, and with the single mid-day time given to
// GeographicLib.
const std::vector<FieldNED>& reference(bool one_time) {
  static const std::vector<FieldNED> per_sample =
      Igrf::igrf14().field(survey().points, survey().years);
  static const std::vector<FieldNED> mid_day =
      Igrf::igrf14().field(survey().points, std::vector<double>{kDay0_yr + 0.5 * kDay_yr});
  return one_time ? mid_day : per_sample;
}

void setRate(benchmark::State& state) {
  state.SetItemsProcessed(std::int64_t(state.iterations()) * kSamples);
  state.counters["points_per_s"] =
      benchmark::Counter(double(state.iterations()) * kSamples, benchmark::Counter::kIsRate);
}

double maxDiff(const std::vector<FieldNED>& a, bool one_time) {
  const auto& r = reference(one_time);
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d = std::max({d, std::abs(a[i].north_nT - r[i].north_nT), std::abs(a[i].east_nT - r[i].east_nT),
                  std::abs(a[i].down_nT - r[i].down_nT)});
  return d;
}

void BM_Auvmag_TimePerSample(benchmark::State& state) {
  const Survey& s = survey();
  const Igrf& igrf = Igrf::igrf14();
  for (auto _ : state) benchmark::DoNotOptimize(igrf.field(s.points, s.years));
  setRate(state);
}

void BM_Auvmag_OneTime(benchmark::State& state) {
  const Survey& s = survey();
  const Igrf& igrf = Igrf::igrf14();
  const std::vector<double> t{kDay0_yr + 0.5 * kDay_yr};
  for (auto _ : state) benchmark::DoNotOptimize(igrf.field(s.points, t));
  setRate(state);
}

void BM_Auvmag_TotalField_TimePerSample(benchmark::State& state) {
  const Survey& s = survey();
  const Igrf& igrf = Igrf::igrf14();
  for (auto _ : state) benchmark::DoNotOptimize(igrf.totalField(s.points, s.years));
  setRate(state);
}

// GeographicLib fed the coefficients of the middle of the day (one epoch for all samples,
// which favours the peer: over one day the field changes by < 0.3 nT).
void BM_GeographicLib_SphericalHarmonic(benchmark::State& state) {
  const Survey& s = survey();
  const int N = auvmag::geomag::kMaxDegree;
  const Coefficients c = Igrf::igrf14().coefficients(kDay0_yr + 0.5 * kDay_yr);
  std::vector<double> C(GeographicLib::SphericalEngine::coeff::Csize(N, N), 0.0);
  std::vector<double> S(GeographicLib::SphericalEngine::coeff::Ssize(N, N), 0.0);
  for (int m = 0; m <= N; ++m)
    for (int n = m; n <= N; ++n) {
      const int k = m * N - m * (m - 1) / 2 + n;  // GeographicLib's column-major index
      C[k] = c.g_nT[coefficientIndex(n, m)];
      if (m > 0) S[k - (N + 1)] = c.h_nT[coefficientIndex(n, m)];
    }
  const double a_km = Igrf::kReferenceRadius_km;
  const GeographicLib::SphericalHarmonic harm(C, S, N, a_km,
                                              GeographicLib::SphericalHarmonic::SCHMIDT);
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  std::vector<FieldNED> out(s.points.size());
  std::vector<double> M(9);
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const GeodeticPoint& p = s.points[i];
      double x, y, z, gx, gy, gz;
      earth.Forward(p.lat_deg, p.lon_deg, p.height_m, x, y, z, M);
      harm(x * 1e-3, y * 1e-3, z * 1e-3, gx, gy, gz);
      // B = −a ∇V (geocentric Cartesian, nT); M rotates local east/north/up to geocentric.
      const double bx = -a_km * gx, by = -a_km * gy, bz = -a_km * gz;
      const double e = M[0] * bx + M[3] * by + M[6] * bz;
      const double n = M[1] * bx + M[4] * by + M[7] * bz;
      const double u = M[2] * bx + M[5] * by + M[8] * bz;
      out[i] = {n, e, -u, std::sqrt(n * n + e * e + u * u)};
    }
    benchmark::DoNotOptimize(out.data());
  }
  setRate(state);
  state.counters["max_diff_nT"] = maxDiff(out, true);
}

// igrf14syn's algorithm, translated line by line into C++ (itype 1, one point per call).
struct Syn {
  std::vector<double> epochs;
  std::vector<std::vector<double>> g, h;
  std::vector<double> gsv, hsv;
  Syn() {
    const auto t =
        auvmag::geomag::parseCoefficientTable(auvmag::geomag::igrf14TableText(), "IGRF-14");
    epochs = t.epochs_yr;
    g = t.g_nT;
    h = t.h_nT;
    gsv = t.g_sv_nT_per_yr;
    hsv = t.h_sv_nT_per_yr;
  }
  FieldNED operator()(double date, double alt_km, double colat_deg, double elong_deg) const {
    const int nc = auvmag::geomag::kCoefficientCount;
    std::vector<double> gg(nc), hh(nc);
    int nmx;
    if (date < 2025.0) {
      const std::size_t ll = std::size_t((date - 1900.0) / 5.0);
      const double tc = (date - epochs[ll]) / 5.0;
      nmx = date < 1995.0 ? 10 : 13;
      for (int k = 0; k < nc; ++k) {
        gg[k] = g[ll][k] + tc * (g[ll + 1][k] - g[ll][k]);
        hh[k] = h[ll][k] + tc * (h[ll + 1][k] - h[ll][k]);
      }
    } else {
      nmx = 13;
      for (int k = 0; k < nc; ++k) {
        gg[k] = g.back()[k] + (date - 2025.0) * gsv[k];
        hh[k] = h.back()[k] + (date - 2025.0) * hsv[k];
      }
    }
    const double a2 = 40680631.6, b2 = 40408296.0;
    double ct = std::cos(degToRad(colat_deg)), st = std::sin(degToRad(colat_deg));
    const double one = a2 * st * st, two = b2 * ct * ct, three = one + two, rho = std::sqrt(three);
    const double r = std::sqrt(alt_km * (alt_km + 2.0 * rho) + (a2 * one + b2 * two) / three);
    const double cd = (alt_km + rho) / r, sd = (a2 - b2) / rho * ct * st / r;
    const double ct0 = ct;
    ct = ct * cd - st * sd;
    st = st * cd + ct0 * sd;
    std::vector<double> cl(nmx + 1), sl(nmx + 1), p(nc), q(nc);
    cl[1] = std::cos(degToRad(elong_deg));
    sl[1] = std::sin(degToRad(elong_deg));
    for (int m = 2; m <= nmx; ++m) {
      cl[m] = cl[m - 1] * cl[1] - sl[m - 1] * sl[1];
      sl[m] = sl[m - 1] * cl[1] + cl[m - 1] * sl[1];
    }
    const double ratio = 6371.2 / r;
    double x = 0, y = 0, z = 0, rr = ratio * ratio;
    p[0] = 1;
    q[0] = 0;
    for (int n = 1; n <= nmx; ++n) {
      rr *= ratio;
      for (int m = 0; m <= n; ++m) {
        const int k = coefficientIndex(n, m);
        if (n == m) {
          const double f = n == 1 ? 1.0 : std::sqrt(1.0 - 0.5 / n);
          const int j = coefficientIndex(n - 1, m - 1);
          p[k] = f * st * p[j];
          q[k] = f * (st * q[j] + ct * p[j]);
        } else {
          const double gn = std::sqrt(double(n * n - m * m));
          const double gm = std::sqrt(double((n - 1) * (n - 1) - m * m));
          const int j = coefficientIndex(n - 1, m);
          const double p2 = n - 2 >= m ? p[coefficientIndex(n - 2, m)] : 0.0;
          const double q2 = n - 2 >= m ? q[coefficientIndex(n - 2, m)] : 0.0;
          p[k] = ((2 * n - 1) * ct * p[j] - gm * p2) / gn;
          q[k] = ((2 * n - 1) * (ct * q[j] - st * p[j]) - gm * q2) / gn;
        }
        const double c = m == 0 ? 1.0 : cl[m], s = m == 0 ? 0.0 : sl[m];
        const double gc = gg[k] * c + hh[k] * s;
        x += rr * gc * q[k];
        z -= (n + 1) * rr * gc * p[k];
        // igrf14syn divides by sinθ here (and special-cases the pole); the survey is far away.
        if (m > 0) y += rr * m * (gg[k] * s - hh[k] * c) * p[k] / st;
      }
    }
    const double x0 = x;
    x = x * cd + z * sd;
    z = z * cd - x0 * sd;
    return {x, y, z, std::sqrt(x * x + y * y + z * z)};
  }
};

void BM_Igrf14synTranslation(benchmark::State& state) {
  const Survey& s = survey();
  const Syn syn;
  std::vector<FieldNED> out(s.points.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const GeodeticPoint& p = s.points[i];
      out[i] = syn(s.years[i], p.height_m * 1e-3, 90.0 - p.lat_deg, p.lon_deg);
    }
    benchmark::DoNotOptimize(out.data());
  }
  setRate(state);
  state.counters["max_diff_nT"] = maxDiff(out, false);
}

}  // namespace

// The survey path of `process`: F along a track from knots (geomag/track_field.hpp) against
// BM_Auvmag_TotalField_TimePerSample's synthesis at every sample, on a million samples of a
// lawnmower at 1.5 m/s, 10 Hz (100 m lines 20 m apart, depth 40–60 m), over one day.
void BM_Auvmag_AlongTrack(benchmark::State& state) {
  std::vector<double> time_s(kSamples), lat(kSamples), lon(kSamples), depth(kSamples);
  const double t0 = 1718755200;  // 2024-06-19T00:00Z
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double along_m = 0.15 * double(i), line = std::floor(along_m / 100);
    const double x = std::fmod(along_m, 100.0);
    const double east_m = std::fmod(line, 2.0) == 0 ? x : 100 - x;
    time_s[i] = t0 + 0.1 * double(i);
    lat[i] = 43.0 + std::fmod(line * 20, 5000.0) / 111132;
    lon[i] = 6.0 + east_m / (111320 * std::cos(degToRad(43.0)));
    depth[i] = 50 + 10 * std::sin(along_m / 300);
  }
  std::vector<GeodeticPoint> points(kSamples);
  std::vector<double> years(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) {
    points[i] = {lat[i], lon[i], -depth[i]};
    years[i] = auvmag::decimalYear(time_s[i]);
  }
  const std::vector<double> exact = Igrf::igrf14().totalField(points, years);
  std::vector<double> f;
  auvmag::geomag::TrackFieldStats stats;
  for (auto _ : state) {
    f = auvmag::geomag::totalFieldAlongTrack(Igrf::igrf14(), time_s, lat, lon, depth, &stats);
    benchmark::DoNotOptimize(f.data());
  }
  double d = 0;
  for (std::size_t i = 0; i < kSamples; ++i) d = std::max(d, std::abs(f[i] - exact[i]));
  setRate(state);
  state.counters["max_diff_nT"] = d;
  state.counters["knots"] = double(stats.knots);
}

BENCHMARK(BM_Auvmag_TimePerSample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Auvmag_AlongTrack)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Auvmag_OneTime)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Auvmag_TotalField_TimePerSample)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeographicLib_SphericalHarmonic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Igrf14synTranslation)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
