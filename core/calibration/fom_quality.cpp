#include "calibration/fom_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "geodesy/local_projection.hpp"
#include "geomag/igrf.hpp"

namespace auvmag::calibration {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void range(const std::vector<double>& v, std::size_t begin, std::size_t end, double& lo,
           double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    if (!std::isfinite(v[i])) continue;
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
  }
  if (lo > hi) lo = hi = kNaN;
}

// Fills the heading histogram, coverage, gap and turn of q; returns the unwrapped headings.
std::vector<double> measureHeadings(const io::DiveLog& log, std::size_t begin, std::size_t end,
                                    const FieldOffset& offset, FomQuality& q) {
  std::vector<double> unwrapped(end - begin, kNaN);
  std::array<int, 360> visited{};
  double previous = kNaN, held = kNaN, lo = kNaN, hi = kNaN;
  for (std::size_t i = begin; i < end; ++i) {
    const double h = coverageHeading(log, i, offset);
    if (!std::isfinite(h)) continue;
    ++q.heading_histogram[std::min<std::size_t>(35, std::size_t(h / 10.0))];
    ++visited[std::min<std::size_t>(359, std::size_t(h))];
    const double u = std::isnan(previous) ? h : previous + headingStep_deg(h, previous);
    unwrapped[i - begin] = previous = u;
    held = followWithPlay_deg(held, u);
    lo = std::isnan(lo) ? held : std::min(lo, held);
    hi = std::isnan(hi) ? held : std::max(hi, held);
  }
  q.heading_coverage_deg =
      10.0 * std::count_if(q.heading_histogram.begin(), q.heading_histogram.end(),
                           [](std::size_t c) { return c > 0; });
  q.heading_gap_deg = largestGap_deg(visited);
  q.heading_turn_deg = std::isnan(lo) ? 0.0 : hi - lo;
  return unwrapped;
}

}  // namespace

FomQuality assessSamples(const io::DiveLog& log, std::size_t begin, std::size_t end,
                         const FieldOffset& offset) {
  FomQuality q;
  end = std::min(end, log.size());
  if (begin >= end) throw Error("the manoeuvre holds no samples");
  q.interval = {log.time_s[begin], log.time_s[end - 1]};
  q.samples = end - begin;
  q.duration_s = q.interval.end_s - q.interval.start_s;

  q.heading_source = log.heading_deg.empty() ? "mag_xy" : "heading";
  const std::vector<double> unwrapped = measureHeadings(log, begin, end, offset, q);

  q.pitch_min_deg = q.pitch_max_deg = q.roll_min_deg = q.roll_max_deg = kNaN;
  if (!log.pitch_deg.empty()) range(log.pitch_deg, begin, end, q.pitch_min_deg, q.pitch_max_deg);
  if (!log.roll_deg.empty()) range(log.roll_deg, begin, end, q.roll_min_deg, q.roll_max_deg);

  q.igrf_range_nT = q.igrf_gradient_nT_per_m = kNaN;
  q.depth_min_m = q.depth_max_m = kNaN;
  if (!log.depth_m.empty()) range(log.depth_m, begin, end, q.depth_min_m, q.depth_max_m);
  if (log.hasPosition()) {
    double lat_lo, lat_hi, lon_lo, lon_hi;
    range(log.lat_deg, begin, end, lat_lo, lat_hi);
    range(log.lon_deg, begin, end, lon_lo, lon_hi);
    if (std::isfinite(lat_lo) && std::isfinite(lon_lo)) {
      q.has_position = true;
      const double lat0 = 0.5 * (lat_lo + lat_hi), lon0 = 0.5 * (lon_lo + lon_hi);
      const geodesy::LocalProjection local(lat0, lon0);
      q.extent_north_m = local.toLocal(lat_hi, lon0).north_m - local.toLocal(lat_lo, lon0).north_m;
      q.extent_east_m = local.toLocal(lat0, lon_hi).east_m - local.toLocal(lat0, lon_lo).east_m;
      q.footprint_m = std::hypot(q.extent_east_m, q.extent_north_m);
      const double depth =
          std::isfinite(q.depth_min_m) ? 0.5 * (q.depth_min_m + q.depth_max_m) : 0.0;
      const double year = decimalYear(0.5 * (q.interval.start_s + q.interval.end_s));
      const auto& igrf = geomag::Igrf::igrf14();
      if (year >= igrf.firstYear() && year <= igrf.lastYear()) {
        const double step_m = 100.0;
        const auto north = local.toGeographic(0, step_m), south = local.toGeographic(0, -step_m);
        const auto east = local.toGeographic(step_m, 0), west = local.toGeographic(-step_m, 0);
        const std::vector<geomag::GeodeticPoint> points = {{lat_lo, lon_lo, -depth},
                                                           {lat_lo, lon_hi, -depth},
                                                           {lat_hi, lon_lo, -depth},
                                                           {lat_hi, lon_hi, -depth},
                                                           {north.lat_deg, north.lon_deg, -depth},
                                                           {south.lat_deg, south.lon_deg, -depth},
                                                           {east.lat_deg, east.lon_deg, -depth},
                                                           {west.lat_deg, west.lon_deg, -depth}};
        const std::vector<double> f = igrf.totalField(points, {year});
        q.igrf_range_nT = *std::max_element(f.begin(), f.begin() + 4) -
                          *std::min_element(f.begin(), f.begin() + 4);
        q.igrf_gradient_nT_per_m = std::hypot(f[4] - f[5], f[6] - f[7]) / (2.0 * step_m);
      }
    }
  }

  std::vector<Eigen::Vector3d> h;
  if (!log.mag_x_nT.empty()) {
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d v(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
      if (v.allFinite()) h.push_back(v - offset.offset_nT);
    }
  }
  directionCoverage(h, q.sphere_coverage, q.max_angle_from_mean_deg);
  q.kind = classifyFom(unwrapped, q.sphere_coverage);
  return q;
}

FomQuality assessFom(const io::DiveLog& log, const TimeInterval& interval) {
  return assessFom(log, interval, estimateFieldOffset(log));
}

FomQuality assessFom(const io::DiveLog& log, const TimeInterval& interval,
                     const FieldOffset& offset) {
  // The same half-millisecond slack as extractSamples (times copied rounded to ms).
  constexpr double slack_s = 5e-4;
  const auto first =
      std::lower_bound(log.time_s.begin(), log.time_s.end(), interval.start_s - slack_s);
  const auto last =
      std::upper_bound(log.time_s.begin(), log.time_s.end(), interval.end_s + slack_s);
  if (first >= last) throw Error("no sample of the log lies in " + formatInterval(interval));
  return assessSamples(log, first - log.time_s.begin(), last - log.time_s.begin(), offset);
}

}  // namespace auvmag::calibration
