#include "processing/profiles.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/units.hpp"
#include "geodesy/local_projection.hpp"

namespace auvmag::processing {
namespace {

struct StraightRun {
  std::size_t first, last;
  double axis_deg;  ///< direction of travel modulo 180° (a line and its reciprocal agree)
  double length_m;
  double x0_m, y0_m, x1_m, y1_m;  ///< end points, local east/north
};

bool cross(const StraightRun& a, const StraightRun& b) {
  auto side = [](double ax, double ay, double bx, double by, double px, double py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  };
  const double d1 = side(a.x0_m, a.y0_m, a.x1_m, a.y1_m, b.x0_m, b.y0_m);
  const double d2 = side(a.x0_m, a.y0_m, a.x1_m, a.y1_m, b.x1_m, b.y1_m);
  const double d3 = side(b.x0_m, b.y0_m, b.x1_m, b.y1_m, a.x0_m, a.y0_m);
  const double d4 = side(b.x0_m, b.y0_m, b.x1_m, b.y1_m, a.x1_m, a.y1_m);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

double axisDistance(double a_deg, double b_deg) {
  const double d = std::fmod(std::abs(a_deg - b_deg), 180.0);
  return std::min(d, 180.0 - d);
}

// The axis (0–179°, 1° steps) along which the most run length lies, among `runs` farther than
// `away_deg` from `avoid_deg`; NaN when there is none.
double dominantAxis(const std::vector<StraightRun>& runs, double tolerance_deg, double avoid_deg,
                    double away_deg) {
  double best = NAN, best_length = 0;
  for (int axis = 0; axis < 180; ++axis) {
    if (std::isfinite(avoid_deg) && axisDistance(axis, avoid_deg) <= away_deg) continue;
    double length = 0;
    for (const auto& r : runs) {
      if (axisDistance(r.axis_deg, axis) <= tolerance_deg) length += r.length_m;
    }
    if (length > best_length) {
      best_length = length;
      best = axis;
    }
  }
  return best;
}

// A survey is flown along two axes (lines and tie lines); straight transits and the short legs
// joining one line to the next run along neither, are far shorter than the lines of their
// axis, or (when there are tie lines) cross no run of the other axis, so they are not profiles.
std::vector<StraightRun> onSurveyAxes(const std::vector<StraightRun>& runs,
                                      const ProfileOptions& options) {
  const double tol = options.axis_tolerance_deg;
  const double lines_axis = dominantAxis(runs, tol, NAN, 0.0);
  const double ties_axis = dominantAxis(runs, tol, lines_axis, 4.0 * tol);
  std::array<std::vector<StraightRun>, 2> on_axis;
  for (int a = 0; a < 2; ++a) {
    const double axis = a == 0 ? lines_axis : ties_axis;
    if (!std::isfinite(axis)) continue;
    std::vector<double> lengths;
    for (const auto& r : runs) {
      if (axisDistance(r.axis_deg, axis) <= tol) lengths.push_back(r.length_m);
    }
    const double median_m = upperMedian(std::move(lengths));
    for (const auto& r : runs) {
      if (axisDistance(r.axis_deg, axis) <= tol &&
          r.length_m >= options.min_length_fraction * median_m) {
        on_axis[a].push_back(r);
      }
    }
  }
  std::vector<StraightRun> kept;
  for (int a = 0; a < 2; ++a) {
    const auto& others = on_axis[1 - a];
    for (const auto& r : on_axis[a]) {
      if (others.empty() || std::any_of(others.begin(), others.end(),
                                        [&](const StraightRun& o) { return cross(r, o); })) {
        kept.push_back(r);
      }
    }
  }
  std::sort(kept.begin(), kept.end(),
            [](const StraightRun& a, const StraightRun& b) { return a.first < b.first; });
  return kept;
}

/// The samples in local east/north metres, cut into contiguous blocks, with their course.
struct Track {
  std::vector<double> x, y;
  std::vector<bool> ok;
  std::vector<std::size_t> block;
  std::vector<double> ce, cn;  ///< course unit vector, east and north; NaN where unknown
};

// Local east/north metres about the first fix; false when there is no fix.
bool projectAboutFirstFix(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
                          Track& track) {
  const std::size_t n = lat_deg.size();
  double lat0 = NAN, lon0 = NAN;
  for (std::size_t i = 0; i < n && !std::isfinite(lat0); ++i) {
    if (std::isfinite(lat_deg[i]) && std::isfinite(lon_deg[i])) {
      lat0 = lat_deg[i];
      lon0 = lon_deg[i];
    }
  }
  if (!std::isfinite(lat0)) return false;
  geodesy::LocalProjection(lat0, lon0).toLocal(lat_deg, lon_deg, track.x, track.y);
  return true;
}

// Contiguous blocks (no gap, no missing fix); the course is formed only within a block.
void splitIntoBlocks(const std::vector<double>& time_s, double max_step_s, Track& track) {
  const std::size_t n = time_s.size();
  const std::vector<double>& x = track.x;
  const std::vector<double>& y = track.y;
  std::vector<bool>& ok = track.ok;
  ok.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ok[i] = std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(time_s[i]);
  }
  track.block.assign(n, 0);
  std::size_t b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i] || (i > 0 && (!ok[i - 1] || time_s[i] - time_s[i - 1] > max_step_s))) ++b;
    track.block[i] = b;
  }
}

// Course unit vector per sample: from the sample half a baseline behind to the one half a
// baseline ahead (two pointers along the cumulative distance).
void findCourses(double course_baseline_m, Track& track) {
  const std::vector<double>& x = track.x;
  const std::vector<double>& y = track.y;
  const std::vector<bool>& ok = track.ok;
  const std::vector<std::size_t>& block = track.block;
  const std::size_t n = ok.size();
  std::vector<double> dist(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    dist[i] =
        dist[i - 1] + (ok[i] && ok[i - 1] ? std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]) : 0.0);
  }
  const double half = 0.5 * course_baseline_m;
  track.ce.assign(n, NAN);
  track.cn.assign(n, NAN);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) continue;
    if (lo > i) lo = i;
    while (lo < i && (block[lo] != block[i] || dist[i] - dist[lo] > half)) ++lo;
    if (hi < i) hi = i;
    while (hi + 1 < n && block[hi + 1] == block[i] && dist[hi] - dist[i] < half) ++hi;
    const double de = x[hi] - x[lo], dn = y[hi] - y[lo];
    const double len = std::hypot(de, dn);
    if (len >= 0.5 * course_baseline_m) {
      track.ce[i] = de / len;
      track.cn[i] = dn / len;
    }
  }
}

// Trims the ends that deviate from the final mean course (the run may have begun in the last
// degrees of a turn), then applies the length and duration thresholds.
void acceptRun(const Track& track, const std::vector<double>& time_s, const ProfileOptions& options,
               double cos_spread, std::size_t first, std::size_t last,
               std::vector<StraightRun>& runs) {
  const std::vector<double>& x = track.x;
  const std::vector<double>& y = track.y;
  const std::vector<double>& ce = track.ce;
  const std::vector<double>& cn = track.cn;
  double se = 0, sn = 0;
  for (std::size_t k = first; k <= last; ++k) {
    se += ce[k];
    sn += cn[k];
  }
  const double norm = std::hypot(se, sn);
  se /= norm;
  sn /= norm;
  while (first < last && ce[first] * se + cn[first] * sn < cos_spread) ++first;
  while (last > first && ce[last] * se + cn[last] * sn < cos_spread) --last;
  const double length = std::hypot(x[last] - x[first], y[last] - y[first]);
  if (length < options.min_length_m || time_s[last] - time_s[first] < options.min_duration_s) {
    return;
  }
  const double axis =
      std::fmod(radToDeg(std::atan2(x[last] - x[first], y[last] - y[first])) + 360.0, 180.0);
  runs.push_back({first, last, axis, length, x[first], y[first], x[last], y[last]});
}

std::vector<StraightRun> straightRuns(const Track& track, const std::vector<double>& time_s,
                                      const std::vector<double>& pitch_deg,
                                      const ProfileOptions& options) {
  const std::vector<double>& ce = track.ce;
  const std::vector<double>& cn = track.cn;
  const std::vector<std::size_t>& block = track.block;
  const std::size_t n = time_s.size();
  const double cos_spread = std::cos(degToRad(options.max_spread_deg));
  std::vector<StraightRun> runs;
  // NaN pitch does not end a run: pitch is a side channel, the track is the evidence.
  auto level = [&](std::size_t k) {
    return pitch_deg.empty() || !(std::abs(pitch_deg[k]) > options.max_pitch_deg);
  };
  std::size_t i = 0;
  while (i < n) {
    if (!std::isfinite(ce[i]) || !level(i)) {
      ++i;
      continue;
    }
    double se = ce[i], sn = cn[i];
    std::size_t j = i + 1;
    while (j < n && std::isfinite(ce[j]) && block[j] == block[i] && level(j)) {
      const double norm = std::hypot(se, sn);
      if ((ce[j] * se + cn[j] * sn) / norm < cos_spread) break;
      se += ce[j];
      sn += cn[j];
      ++j;
    }
    acceptRun(track, time_s, options, cos_spread, i, j - 1, runs);
    i = j;
  }
  return runs;
}

}  // namespace

Profiles detectProfiles(const std::vector<double>& time_s, const std::vector<double>& lat_deg,
                        const std::vector<double>& lon_deg, const std::vector<double>& pitch_deg,
                        const ProfileOptions& options) {
  const std::size_t n = time_s.size();
  if (lat_deg.size() != n || lon_deg.size() != n) {
    throw Error("profile detection needs lat and lon for every sample");
  }
  if (!pitch_deg.empty() && pitch_deg.size() != n)
    throw Error("profile detection: pitch has the wrong length");
  Profiles p;
  p.line.assign(n, -1);
  Track track;
  if (!projectAboutFirstFix(lat_deg, lon_deg, track)) return p;
  splitIntoBlocks(time_s, options.max_step_s, track);
  findCourses(options.course_baseline_m, track);
  std::vector<StraightRun> runs = straightRuns(track, time_s, pitch_deg, options);
  if (options.survey_axes_only) runs = onSurveyAxes(runs, options);
  for (const StraightRun& run : runs) {
    const auto id = static_cast<std::int32_t>(p.names.size());
    p.names.push_back("P" + std::to_string(id + 1));
    for (std::size_t k = run.first; k <= run.last; ++k) p.line[k] = id;
  }
  return p;
}

Profiles profilesOf(const io::DiveLog& log, const ProfileOptions& options) {
  if (!log.line.empty()) {
    Profiles p;
    p.line = log.line;
    p.names = log.line_names;
    p.from_log = true;
    return p;
  }
  if (!log.hasPosition()) {
    throw Error("the log has neither a line column nor lat/lon: profiles cannot be found");
  }
  return detectProfiles(log.time_s, log.lat_deg, log.lon_deg, log.pitch_deg, options);
}

}  // namespace auvmag::processing
