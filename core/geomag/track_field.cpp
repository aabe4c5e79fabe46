#include "geomag/track_field.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"

namespace auvmag::geomag {
namespace {

// The largest length of a degree of latitude or of longitude at the equator on WGS84 (m):
// distances from it are never underestimated, so no sample is served beyond the radius.
constexpr double kMetresPerDegree = 111700.0;
// Finite-difference steps of the knot's gradient: small against the radius, large enough that
// the rounding of F (~10⁻¹¹ nT) stays far below the bound.
constexpr double kStep_m = 10.0;
constexpr double kStep_yr = 1e-4;

/// The UTC year holding a time, as Unix seconds and as a decimal year.
struct Year {
  double start_s = NAN, end_s = NAN, first_yr = 0;
  bool holds(double t) const { return t >= start_s && t < end_s; }
  double decimal(double t) const { return first_yr + (t - start_s) / (end_s - start_s); }
  static Year of(double t) {
    Year y;
    y.first_yr = std::floor(decimalYear(t));
    y.start_s = unixFromCivil(static_cast<int>(y.first_yr), 1, 1);
    y.end_s = unixFromCivil(static_cast<int>(y.first_yr) + 1, 1, 1);
    return y;
  }
};

/// F and its gradient at one sample; serves later samples near it in space and time.
class Knot {
 public:
  Knot(const Igrf& igrf, const GeodeticPoint& p, double t_s, const Year& year)
      : p_(p), t_s_(t_s), year_(year), y_(year.decimal(t_s)) {
    metres_per_lon_deg_ = kMetresPerDegree * std::cos(degToRad(p.lat_deg));
    auto f = [&](double dlat, double dlon, double dh, double dy) {
      return igrf.field({p.lat_deg + dlat, p.lon_deg + dlon, p.height_m + dh}, y_ + dy).total_nT;
    };
    f_nT_ = f(0, 0, 0, 0);
    const double s_lat = kStep_m / kMetresPerDegree, s_lon = kStep_m / metres_per_lon_deg_;
    d_lat_ = (f(s_lat, 0, 0, 0) - f(-s_lat, 0, 0, 0)) / (2 * s_lat);
    d_lon_ = (f(0, s_lon, 0, 0) - f(0, -s_lon, 0, 0)) / (2 * s_lon);
    d_h_ = (f(0, 0, kStep_m, 0) - f(0, 0, -kStep_m, 0)) / (2 * kStep_m);
    // One-sided in time, inside the knot's year: an epoch's change of rate is never straddled.
    const double dy = y_ + kStep_yr < year.first_yr + 1 ? kStep_yr : -kStep_yr;
    d_y_ = (f(0, 0, 0, dy) - f_nT_) / dy;
  }

  /// F at a sample, or NaN when the sample is beyond this knot's reach.
  double at(const GeodeticPoint& q, double t_s) const {
    if (!year_.holds(t_s) || std::abs(t_s - t_s_) > kKnotSpan_s) return NAN;
    const double dlat = q.lat_deg - p_.lat_deg;
    const double dlon = std::remainder(q.lon_deg - p_.lon_deg, 360.0);
    const double dh = q.height_m - p_.height_m;
    const double north_m = dlat * kMetresPerDegree, east_m = dlon * metres_per_lon_deg_;
    if (north_m * north_m + east_m * east_m + dh * dh > kKnotRadius_m * kKnotRadius_m) return NAN;
    return f_nT_ + d_lat_ * dlat + d_lon_ * dlon + d_h_ * dh + d_y_ * (year_.decimal(t_s) - y_);
  }

 private:
  GeodeticPoint p_;
  double t_s_;
  Year year_;
  double y_;
  double metres_per_lon_deg_ = 0;
  double f_nT_ = 0, d_lat_ = 0, d_lon_ = 0, d_h_ = 0, d_y_ = 0;
};

}  // namespace

std::vector<double> totalFieldAlongTrack(const Igrf& igrf, const std::vector<double>& time_s,
                                         const std::vector<double>& lat_deg,
                                         const std::vector<double>& lon_deg,
                                         const std::vector<double>& depth_m,
                                         TrackFieldStats* stats) {
  const std::size_t n = time_s.size();
  if (lat_deg.size() != n || lon_deg.size() != n || depth_m.size() != n)
    throw Error("IGRF along the track: time, lat, lon and depth differ in length");
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  TrackFieldStats counted;
  Year year;
  std::optional<Knot> knot;
  for (std::size_t i = 0; i < n; ++i) {
    const double lat = lat_deg[i], lon = lon_deg[i], depth = depth_m[i], t = time_s[i];
    if (!std::isfinite(lat) || !std::isfinite(lon) || !std::isfinite(depth) || std::abs(lat) > 90)
      continue;
    if (!year.holds(t)) year = Year::of(t);
    const GeodeticPoint p{lat, lon, -depth};
    if (std::abs(lat) > kExactAboveLat_deg) {
      out[i] = igrf.field(p, year.decimal(t)).total_nT;
      ++counted.exact_samples;
      continue;
    }
    double f = knot ? knot->at(p, t) : NAN;
    if (std::isnan(f)) {
      knot.emplace(igrf, p, t, year);
      ++counted.knots;
      f = knot->at(p, t);
    }
    out[i] = f;
  }
  if (stats) *stats = counted;
  return out;
}

}  // namespace auvmag::geomag
