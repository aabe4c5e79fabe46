// The magnetometer–navigation lag. Two adjacent profiles flown in opposite directions over
// the same ground see the same anomalies, but a lag L moves every sample along its own track
// by −L·v: forward on one profile, backward on the other, so their profiles slide apart by
// 2·L·v. The lag is the shift that best re-aligns them. Lines a few metres apart do not see
// quite the same anomalies: a feature crossing them obliquely is offset along track from one
// line to the next, which biases a single pair by up to seconds (1.3 s on the nemosens
// preset's 20 m lines), with opposite signs on the two sides of a line. So each line is
// aligned with both its neighbours at once (the pairs either side of it), and the estimates
// of all such lines are averaged.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "cleaning/cleaning.hpp"
#include "common/error.hpp"

namespace auvmag::cleaning {
namespace {

constexpr double kEarthRadius_m = 6371008.8;
constexpr double kDegToRad = M_PI / 180.0;

/// One profile in a local equirectangular frame (metres east and north of a common origin).
struct Run {
  std::vector<std::size_t> samples;
  double ux = 0, uy = 0;  ///< unit vector from the first to the last sample
  double length_m = 0, cx = 0, cy = 0;
};

struct Frame {
  double lat0, lon0, cos0;
  double x(double lon) const {
    return std::remainder(lon - lon0, 360.0) * kDegToRad * cos0 * kEarthRadius_m;
  }
  double y(double lat) const { return (lat - lat0) * kDegToRad * kEarthRadius_m; }
};

std::vector<Run> runsOf(const io::DiveLog& log, const std::vector<double>& field_nT,
                        const std::vector<std::int32_t>& line, const Frame& f) {
  std::vector<Run> runs;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] < 0 || !std::isfinite(field_nT[i]) || !std::isfinite(log.lat_deg[i]) ||
        !std::isfinite(log.lon_deg[i]))
      continue;
    const auto id = static_cast<std::size_t>(line[i]);
    if (id >= runs.size()) runs.resize(id + 1);
    runs[id].samples.push_back(i);
  }
  for (Run& r : runs) {
    if (r.samples.size() < 2) continue;
    const std::size_t a = r.samples.front(), b = r.samples.back();
    const double dx = f.x(log.lon_deg[b]) - f.x(log.lon_deg[a]);
    const double dy = f.y(log.lat_deg[b]) - f.y(log.lat_deg[a]);
    r.length_m = std::hypot(dx, dy);
    if (r.length_m <= 0) continue;
    r.ux = dx / r.length_m, r.uy = dy / r.length_m;
    r.cx = f.x(log.lon_deg[a]) + 0.5 * dx, r.cy = f.y(log.lat_deg[a]) + 0.5 * dy;
  }
  runs.erase(std::remove_if(runs.begin(), runs.end(), [](const Run& r) { return r.length_m <= 0; }),
             runs.end());
  std::sort(runs.begin(), runs.end(),
            [](const Run& a, const Run& b) { return a.samples.front() < b.samples.front(); });
  return runs;
}

/// Along-axis position s, along-axis speed v and field of a run's samples.
struct Profile {
  std::vector<double> s, v, f;
};

Profile profileOf(const Run& r, double ux, double uy, const io::DiveLog& log,
                  const std::vector<double>& field_nT, const Frame& fr) {
  Profile p;
  const std::size_t n = r.samples.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = r.samples[k];
    p.s.push_back(ux * fr.x(log.lon_deg[i]) + uy * fr.y(log.lat_deg[i]));
    p.f.push_back(field_nT[i]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
    const double dt = log.time_s[r.samples[b]] - log.time_s[r.samples[a]];
    p.v.push_back(dt > 0 ? (p.s[b] - p.s[a]) / dt : 0.0);
  }
  return p;
}

/// A profile's field against its along-axis position shifted by a trial lag.
class Shifted {
 public:
  Shifted(const Profile& p, double lag_s) : points_(p.s.size()) {
    for (std::size_t k = 0; k < p.s.size(); ++k) points_[k] = {p.s[k] - lag_s * p.v[k], p.f[k]};
    if (!std::is_sorted(points_.begin(), points_.end())) std::sort(points_.begin(), points_.end());
  }
  /// The field at position s (linear), NaN outside the profile.
  double at(double s) const {
    const auto hi = std::lower_bound(points_.begin(), points_.end(), s,
                                     [](const auto& p, double v) { return p.first < v; });
    if (hi == points_.begin() || hi == points_.end()) return NAN;
    const auto lo = hi - 1;
    const double w = hi->first > lo->first ? (s - lo->first) / (hi->first - lo->first) : 0.0;
    return lo->second + w * (hi->second - lo->second);
  }

 private:
  std::vector<std::pair<double, double>> points_;
};

/// Variance of the middle profile's field minus a neighbour's at its positions, both shifted
/// by lag_s, about a straight line in along-track position: an offset between the lines does
/// not count, nor a drift over the line (the diurnal variation runs along track in opposite
/// senses on the two lines, and against an anomaly's slopes it would pull the lag). NaN
/// without overlap.
double misfit(const Profile& middle, const Shifted& other, double lag_s) {
  double n = 0, ss = 0, sd = 0, sss = 0, ssd = 0, sdd = 0;
  const double s0 = middle.s.empty() ? 0.0 : middle.s.front();
  for (std::size_t k = 0; k < middle.s.size(); ++k) {
    const double d = middle.f[k] - other.at(middle.s[k] - lag_s * middle.v[k]);
    if (!std::isfinite(d)) continue;
    const double s = middle.s[k] - s0;
    n += 1, ss += s, sd += d, sss += s * s, ssd += s * d, sdd += d * d;
  }
  if (n < 20) return NAN;
  const double var_s = sss / n - (ss / n) * (ss / n), var_d = sdd / n - (sd / n) * (sd / n);
  const double cov = ssd / n - (ss / n) * (sd / n);
  return var_s > 0 ? var_d - cov * cov / var_s : var_d;
}

struct LineLag {
  double lag_s = NAN;
  /// Inverse variance (up to a common factor): the cost's curvature at its minimum over the
  /// cost there, so a line over sharp shared anomalies counts more than one over noise.
  double weight = 0;
};

LineLag tripleLag(const Profile& middle, const Profile& left, const Profile& right,
                  double search_s) {
  auto cost = [&](double lag) {
    return misfit(middle, Shifted(left, lag), lag) + misfit(middle, Shifted(right, lag), lag);
  };
  double best = NAN, best_cost = INFINITY;
  double step = std::max(search_s / 20.0, 0.01), lo = -search_s, hi = search_s;
  for (int pass = 0; pass < 2; ++pass) {
    for (double lag = lo; lag <= hi + 1e-9; lag += step) {
      const double c = cost(lag);
      if (c < best_cost) best_cost = c, best = lag;
    }
    if (!std::isfinite(best) || (pass == 0 && std::abs(std::abs(best) - search_s) < 1e-9))
      return {};
    lo = best - step, hi = best + step, step /= 10.0;
  }
  const double cm = cost(best - step), c0 = best_cost, cp = cost(best + step);
  const double denom = cm - 2 * c0 + cp;
  if (!(denom > 0) || !(c0 > 0)) return {};
  return {best + 0.5 * step * (cm - cp) / denom, denom / (step * step) / c0};
}

/// Signed distance of run b's centre from run a's line, to a's left positive.
double across(const Run& a, const Run& b) { return a.ux * (b.cy - a.cy) - a.uy * (b.cx - a.cx); }

struct Combined {
  double lag_s = NAN;
  double sigma_s = NAN;  ///< NaN for fewer than 2 lines
};

/// The weighted mean of the lines' lags and its standard error from their scatter about it.
Combined combine(const std::vector<LineLag>& lags) {
  Combined c;
  double sw = 0, swl = 0;
  for (const LineLag& l : lags) sw += l.weight, swl += l.weight * l.lag_s;
  if (lags.empty()) return c;
  c.lag_s = swl / sw;
  if (lags.size() < 2) return c;
  double ss = 0;
  for (const LineLag& l : lags) {
    ss += l.weight * l.weight * (l.lag_s - c.lag_s) * (l.lag_s - c.lag_s);
  }
  const auto m = static_cast<double>(lags.size());
  c.sigma_s = std::sqrt(ss * m / (m - 1)) / sw;
  return c;
}

}  // namespace

LagEstimate estimateLag(const io::DiveLog& log, const std::vector<double>& field_nT,
                        const std::vector<std::int32_t>& line, const LagSettings& settings) {
  if (!log.hasPosition()) throw Error("the lag estimate needs lat/lon");
  if (!(settings.search_s > 0)) throw Error("lag search_s must be > 0");
  std::size_t first = 0;
  while (first < log.size() && !std::isfinite(log.lat_deg[first])) ++first;
  if (first == log.size()) return {};
  const Frame fr{log.lat_deg[first], log.lon_deg[first], std::cos(log.lat_deg[first] * kDegToRad)};
  const std::vector<Run> runs = runsOf(log, field_nT, line, fr);
  std::vector<LineLag> lags;
  for (std::size_t k = 0; k + 2 < runs.size(); ++k) {
    const Run &a = runs[k], &b = runs[k + 1], &c = runs[k + 2];
    const double ab = a.ux * b.ux + a.uy * b.uy, ac = a.ux * c.ux + a.uy * c.uy;
    const double d_ab = across(b, a), d_cb = across(b, c);
    const double reach = 0.25 * b.length_m;
    if (ab > -0.9 || ac < 0.9 || d_ab * d_cb >= 0 || std::abs(d_ab) > reach ||
        std::abs(d_cb) > reach)
      continue;
    const LineLag lag = tripleLag(profileOf(b, b.ux, b.uy, log, field_nT, fr),
                                  profileOf(a, b.ux, b.uy, log, field_nT, fr),
                                  profileOf(c, b.ux, b.uy, log, field_nT, fr), settings.search_s);
    if (std::isfinite(lag.lag_s)) lags.push_back(lag);
  }
  LagEstimate e;
  e.pairs = lags.size();
  const Combined all = combine(lags);
  e.lag_s = e.pairs ? all.lag_s : 0.0;
  e.sigma_s = all.sigma_s;
  return e;
}

void applyLag(io::DiveLog& log, double lag_s, std::vector<std::uint8_t>& flag) {
  const std::size_t n = log.size();
  flag.resize(n, 0);
  if (lag_s == 0 || n == 0) return;
  std::vector<std::vector<double>*> channels;
  for (std::vector<double>* c : {&log.lat_deg, &log.lon_deg, &log.depth_m, &log.altitude_m}) {
    if (c->size() == n) channels.push_back(c);
  }
  const std::vector<std::vector<double>> before = [&] {
    std::vector<std::vector<double>> copy;
    for (const auto* c : channels) copy.push_back(*c);
    return copy;
  }();
  const bool has_lon = log.lon_deg.size() == n;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = log.time_s[i] - lag_s;
    if (t < log.time_s.front() || t > log.time_s.back()) {
      for (auto* c : channels) (*c)[i] = NAN;
      flag[i] |= kFlagLagEdge;
      continue;
    }
    while (j + 1 < n && log.time_s[j + 1] < t) ++j;
    while (j > 0 && log.time_s[j] > t) --j;
    const std::size_t k = std::min(j + 1, n - 1);
    const double span = log.time_s[k] - log.time_s[j];
    const double w = span > 0 ? (t - log.time_s[j]) / span : 0.0;
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const double a = before[c][j], b = before[c][k];
      const bool lon = has_lon && channels[c] == &log.lon_deg;
      (*channels[c])[i] =
          lon ? std::remainder(a + w * std::remainder(b - a, 360.0), 360.0) : a + w * (b - a);
    }
  }
}

}  // namespace auvmag::cleaning
