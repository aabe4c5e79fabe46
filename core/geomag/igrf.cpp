#include "geomag/igrf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/time.hpp"
#include "common/units.hpp"

namespace auvmag::geomag {
namespace {

// WGS84 semi-axes squared (km²).
constexpr double kWgs84A_km = 6378.137;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kWgs84B_km = kWgs84A_km * (1.0 - kWgs84F);
constexpr double kA2_km2 = kWgs84A_km * kWgs84A_km;
constexpr double kB2_km2 = kWgs84B_km * kWgs84B_km;

// Points per piece of work for a core: ~20 ms each, so a thread's start costs nothing.
constexpr std::size_t kPointsPerPiece = 20000;

// Time-linear piece of the model: c(t) = c0 + rate·(t − t0) for t in [t0, t1].
struct Segment {
  double t0_yr = 0;
  double t1_yr = 0;
  int degree = 0;
  std::array<double, kCoefficientCount> g0_nT{}, h0_nT{};
  std::array<double, kCoefficientCount> g_rate_nT_per_yr{}, h_rate_nT_per_yr{};
};

int effectiveDegree(const std::vector<double>& g, const std::vector<double>& h, int degree) {
  for (int n = degree; n >= 1; --n)
    for (int m = 0; m <= n; ++m)
      if (g[coefficientIndex(n, m)] != 0 || h[coefficientIndex(n, m)] != 0) return n;
  return 0;
}

// Constants of the Schmidt semi-normalised recursions, per (n, m):
//   P(n,n) = diag(n)·sinθ·P(n−1,n−1)                                    (n ≥ 1)
//   P(n,m) = a(n,m)·cosθ·P(n−1,m) − b(n,m)·P(n−2,m)                     (m < n)
struct Recursion {
  std::array<double, kMaxDegree + 1> diag{};
  std::array<double, kCoefficientCount> a{}, b{};
  Recursion() {
    diag[1] = 1.0;  // P(1,1) = sinθ: Schmidt's factor √2 cancels the general formula's 1/√2
    for (int n = 2; n <= kMaxDegree; ++n) diag[n] = std::sqrt((2.0 * n - 1.0) / (2.0 * n));
    for (int n = 1; n <= kMaxDegree; ++n)
      for (int m = 0; m < n; ++m) {
        const double denom = std::sqrt(double(n * n - m * m));
        a[coefficientIndex(n, m)] = (2.0 * n - 1.0) / denom;
        b[coefficientIndex(n, m)] = std::sqrt(double((n - 1) * (n - 1) - m * m)) / denom;
      }
  }
};

const Recursion& recursion() {
  static const Recursion r;
  return r;
}

struct Geocentric {
  double x_nT, y_nT, z_nT;  // −B_θ, B_φ, −B_r
};

// One Legendre recursion, summed as it goes. Besides P(n,m) and dP(n,m)/dθ it carries
// S(n,m) = P(n,m)/sinθ (m ≥ 1), which obeys the same recursion in n and is seeded without a
// division, so B_φ stays finite at the poles (where it is the limit along the meridian lon).
Geocentric synthesize(const Coefficients& c, double radius_km, double cos_theta, double sin_theta,
                      double cos_lon, double sin_lon) {
  const Recursion& rec = recursion();
  const int nmax = c.degree;
  std::array<double, kMaxDegree + 1> rn{};  // (a/r)^(n+2)
  const double ratio = Igrf::kReferenceRadius_km / radius_km;
  rn[0] = ratio * ratio;
  for (int n = 1; n <= nmax; ++n) rn[n] = rn[n - 1] * ratio;

  double x = 0, y = 0, z = 0;
  double p_mm = 1, dp_mm = 0;   // P(m,m), dP(m,m)/dθ
  double cos_m = 1, sin_m = 0;  // cos(mλ), sin(mλ)
  for (int m = 0; m <= nmax; ++m) {
    double s_mm = 0;  // S(m,m)
    if (m > 0) {
      const double d = rec.diag[m];
      s_mm = d * p_mm;
      dp_mm = d * (sin_theta * dp_mm + cos_theta * p_mm);
      p_mm = s_mm * sin_theta;
      const double cm = cos_m * cos_lon - sin_m * sin_lon;
      sin_m = sin_m * cos_lon + cos_m * sin_lon;
      cos_m = cm;
    }
    double p1 = p_mm, dp1 = dp_mm, s1 = s_mm;
    double p2 = 0, dp2 = 0, s2 = 0;
    for (int n = m; n <= nmax; ++n) {
      double p = p1, dp = dp1, s = s1;
      if (n > m) {
        const int k = coefficientIndex(n, m);
        const double a = rec.a[k], b = rec.b[k];
        p = a * cos_theta * p1 - b * p2;
        dp = a * (cos_theta * dp1 - sin_theta * p1) - b * dp2;
        s = a * cos_theta * s1 - b * s2;
        p2 = p1, dp2 = dp1, s2 = s1;
        p1 = p, dp1 = dp, s1 = s;
      }
      const int k = coefficientIndex(n, m);
      const double gc = c.g_nT[k] * cos_m + c.h_nT[k] * sin_m;
      const double gs = c.g_nT[k] * sin_m - c.h_nT[k] * cos_m;
      x += rn[n] * gc * dp;
      y += rn[n] * m * gs * s;
      z -= rn[n] * (n + 1) * gc * p;
    }
  }
  return {x, y, z};
}

FieldNED withTotal(double x, double y, double z) {
  return {x, y, z, std::sqrt(x * x + y * y + z * z)};
}

void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(std::string("IGRF: ") + what + " is not a finite number");
}

void requireLatitude(double lat_deg) {
  requireFinite(lat_deg, "latitude");
  if (lat_deg < -90.0 || lat_deg > 90.0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "IGRF: latitude %.6f° is outside [-90°, 90°]", lat_deg);
    throw Error(buf);
  }
}

// Geodetic (WGS84) → geocentric spherical, as igrf14syn: `cd`, `sd` are the cosine and sine of
// the angle between the geodetic and geocentric verticals, used again to rotate the result.
struct Spherical {
  double radius_km, cos_theta, sin_theta, cd, sd;
};

Spherical toSpherical(const GeodeticPoint& p) {
  requireLatitude(p.lat_deg);
  requireFinite(p.lon_deg, "longitude");
  requireFinite(p.height_m, "height");
  // The model describes the field of the core seen from near the surface; the series diverges
  // towards the centre, so a height of −7000 km (a sign or unit error) must not give 6e19 nT.
  constexpr double kLowest_m = -20e3, kHighest_m = 10000e3;
  if (!(p.height_m >= kLowest_m && p.height_m <= kHighest_m)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "IGRF: height %.1f m is outside the model's domain, -20 km to 10,000 km above "
                  "the ellipsoid (a dive sample's height is -depth, in metres)",
                  p.height_m);
    throw Error(buf);
  }
  const double h_km = p.height_m * 1e-3;
  const double lat = degToRad(p.lat_deg);
  // Geodetic colatitude: cosθ = sin(lat), sinθ = cos(lat); exact 0 at the poles.
  const double ct = std::sin(lat);
  const double st = std::abs(p.lat_deg) == 90.0 ? 0.0 : std::cos(lat);
  const double one = kA2_km2 * st * st;
  const double two = kB2_km2 * ct * ct;
  const double three = one + two;
  const double rho = std::sqrt(three);
  const double r = std::sqrt(h_km * (h_km + 2.0 * rho) + (kA2_km2 * one + kB2_km2 * two) / three);
  const double cd = (h_km + rho) / r;
  const double sd = (kA2_km2 - kB2_km2) / rho * ct * st / r;
  return {r, ct * cd - st * sd, st * cd + ct * sd, cd, sd};
}

}  // namespace

struct Igrf::Table {
  std::string name;
  double first_yr = 0, last_yr = 0;
  std::vector<Segment> segments;  // contiguous, in time order

  bool covers(double t_yr) const { return t_yr >= first_yr && t_yr <= last_yr; }

  /// The exact time and the model's range as times: a rounded decimal year (2030.0000 for
  /// 2030-01-01T00:00:01Z) hides how far outside a time is.
  std::string outside(double unix_s) const {
    char years[96];
    std::snprintf(years, sizeof years, " (decimal years %.1f to %.1f)", first_yr, last_yr);
    const std::string time = std::isfinite(unix_s) ? formatIsoTime(unix_s) : "a time of NaN";
    return time + " is outside the range of " + name + ", valid from " +
           formatIsoTime(unixFromDecimalYear(first_yr)) + " to " +
           formatIsoTime(unixFromDecimalYear(last_yr)) + years;
  }

  const Segment& at(double t_yr) const {
    if (!covers(t_yr)) throw Error(outside(unixFromDecimalYear(t_yr)));
    const auto it = std::upper_bound(segments.begin(), segments.end(), t_yr,
                                     [](double t, const Segment& s) { return t < s.t0_yr; });
    return *(it - 1);
  }
};

namespace {

void formAt(const Segment& s, double t_yr, Coefficients& c) {
  const double dt = t_yr - s.t0_yr;
  const int count = coefficientIndex(s.degree, s.degree) + 1;
  c.degree = s.degree;
  for (int k = 0; k < count; ++k) {
    c.g_nT[k] = s.g0_nT[k] + s.g_rate_nT_per_yr[k] * dt;
    c.h_nT[k] = s.h0_nT[k] + s.h_rate_nT_per_yr[k] * dt;
  }
}

FieldNED geodeticField(const Coefficients& c, const GeodeticPoint& p) {
  const Spherical s = toSpherical(p);
  const double lon = degToRad(p.lon_deg);
  const Geocentric b =
      synthesize(c, s.radius_km, s.cos_theta, s.sin_theta, std::cos(lon), std::sin(lon));
  return withTotal(b.x_nT * s.cd + b.z_nT * s.sd, b.y_nT, b.z_nT * s.cd - b.x_nT * s.sd);
}

Segment makeSegment(double t0, double t1, int degree, const std::vector<double>& g0,
                    const std::vector<double>& h0, const std::vector<double>& g_rate,
                    const std::vector<double>& h_rate) {
  Segment s;
  s.t0_yr = t0;
  s.t1_yr = t1;
  s.degree = degree;
  std::copy(g0.begin(), g0.end(), s.g0_nT.begin());
  std::copy(h0.begin(), h0.end(), s.h0_nT.begin());
  std::copy(g_rate.begin(), g_rate.end(), s.g_rate_nT_per_yr.begin());
  std::copy(h_rate.begin(), h_rate.end(), s.h_rate_nT_per_yr.begin());
  return s;
}

}  // namespace

Igrf Igrf::fromText(const std::string& text, const std::string& name) {
  const CoefficientTable t = parseCoefficientTable(text, name);
  auto table = std::make_shared<Table>();
  table->name = name;
  table->first_yr = t.epochs_yr.front();
  table->last_yr = t.sv_end_yr;
  const std::size_t epochs = t.epochs_yr.size();
  std::vector<int> degree(epochs);
  for (std::size_t e = 0; e < epochs; ++e)
    degree[e] = effectiveDegree(t.g_nT[e], t.h_nT[e], t.degree);
  const std::vector<double> zero(kCoefficientCount, 0.0);
  for (std::size_t e = 0; e + 1 < epochs; ++e) {
    const double span = t.epochs_yr[e + 1] - t.epochs_yr[e];
    std::vector<double> g_rate(kCoefficientCount), h_rate(kCoefficientCount);
    for (int k = 0; k < kCoefficientCount; ++k) {
      g_rate[k] = (t.g_nT[e + 1][k] - t.g_nT[e][k]) / span;
      h_rate[k] = (t.h_nT[e + 1][k] - t.h_nT[e][k]) / span;
    }
    // An interval ending at a higher-degree epoch (1995–2000) grows those terms from zero.
    table->segments.push_back(makeSegment(t.epochs_yr[e], t.epochs_yr[e + 1],
                                          std::max(degree[e], degree[e + 1]), t.g_nT[e], t.h_nT[e],
                                          g_rate, h_rate));
  }
  if (!t.g_sv_nT_per_yr.empty()) {
    const int sv_degree = effectiveDegree(t.g_sv_nT_per_yr, t.h_sv_nT_per_yr, t.degree);
    table->segments.push_back(makeSegment(t.epochs_yr.back(), t.sv_end_yr,
                                          std::max(degree.back(), sv_degree), t.g_nT.back(),
                                          t.h_nT.back(), t.g_sv_nT_per_yr, t.h_sv_nT_per_yr));
  } else if (epochs == 1) {
    table->segments.push_back(
        makeSegment(t.epochs_yr[0], t.epochs_yr[0], degree[0], t.g_nT[0], t.h_nT[0], zero, zero));
  }
  Igrf igrf;
  igrf.table_ = std::move(table);
  return igrf;
}

Igrf Igrf::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open IGRF coefficient file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("cannot read IGRF coefficient file " + path);
  return fromText(text.str(), path);
}

const Igrf& Igrf::igrf14() {
  static const Igrf model = fromText(std::string(igrf14TableText()), "IGRF-14");
  return model;
}

void Igrf::requireValidTime(double unix_s, const std::string& what) const {
  if (!table_->covers(decimalYear(unix_s))) throw Error(what + ": " + table_->outside(unix_s));
}

double Igrf::firstYear() const { return table_->first_yr; }
double Igrf::lastYear() const { return table_->last_yr; }

Coefficients Igrf::coefficients(double decimal_year) const {
  Coefficients c;
  formAt(table_->at(decimal_year), decimal_year, c);
  return c;
}

FieldNED Igrf::field(const GeodeticPoint& p, double decimal_year) const {
  return geodeticField(coefficients(decimal_year), p);
}

FieldNED Igrf::fieldGeocentric(double radius_km, double geocentric_lat_deg, double lon_deg,
                               double decimal_year) const {
  requireLatitude(geocentric_lat_deg);
  requireFinite(lon_deg, "longitude");
  if (!(radius_km > 0) || !std::isfinite(radius_km))
    throw Error("IGRF: radius must be a positive number of km");
  const Coefficients c = coefficients(decimal_year);
  const double lat = degToRad(geocentric_lat_deg);
  const double lon = degToRad(lon_deg);
  const double st = std::abs(geocentric_lat_deg) == 90.0 ? 0.0 : std::cos(lat);
  const Geocentric b = synthesize(c, radius_km, std::sin(lat), st, std::cos(lon), std::sin(lon));
  return withTotal(b.x_nT, b.y_nT, b.z_nT);
}

std::vector<FieldNED> Igrf::field(const std::vector<GeodeticPoint>& points,
                                  const std::vector<double>& decimal_years) const {
  if (decimal_years.size() != 1 && decimal_years.size() != points.size())
    throw Error("IGRF: " + std::to_string(decimal_years.size()) + " times for " +
                std::to_string(points.size()) + " points (give one time, or one per point)");
  std::vector<FieldNED> out(points.size());
  // Each point's field depends on its own time and place only, so pieces on separate cores
  // give the sequential loop's numbers; a day-long dive is ~0.8 M points.
  parallelPieces(points.size(), kPointsPerPiece, [&](std::size_t begin, std::size_t end) {
    Coefficients c;
    const Segment* segment = nullptr;
    double formed_yr = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const double t = decimal_years.size() == 1 ? decimal_years[0] : decimal_years[i];
      if (segment == nullptr || t != formed_yr) {
        if (segment == nullptr || !(t >= segment->t0_yr && t <= segment->t1_yr))
          segment = &table_->at(t);
        formAt(*segment, t, c);
        formed_yr = t;
      }
      out[i] = geodeticField(c, points[i]);
    }
  });
  return out;
}

std::vector<double> Igrf::totalField(const std::vector<GeodeticPoint>& points,
                                     const std::vector<double>& decimal_years) const {
  const std::vector<FieldNED> b = field(points, decimal_years);
  std::vector<double> f(b.size());
  std::transform(b.begin(), b.end(), f.begin(), [](const FieldNED& v) { return v.total_nT; });
  return f;
}

}  // namespace auvmag::geomag
