#include "calibration/fom.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/time.hpp"
#include "geomag/igrf.hpp"

namespace auvmag::calibration {

double sharedSeconds(const TimeInterval& a, const TimeInterval& b) {
  return std::max(0.0, std::min(a.end_s, b.end_s) - std::max(a.start_s, b.start_s));
}

bool overlapsAny(const TimeInterval& interval, const std::vector<TimeInterval>& listed) {
  return std::any_of(listed.begin(), listed.end(),
                     [&](const TimeInterval& f) { return sharedSeconds(interval, f) > 0.0; });
}

TimeInterval parseInterval(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos || text.find('/', slash + 1) != std::string_view::npos) {
    throw Error("--fom '" + std::string(text) + "': expected START/END, two ISO 8601 times");
  }
  const auto start = parseIsoTime(text.substr(0, slash));
  const auto end = parseIsoTime(text.substr(slash + 1));
  if (!start || !end) {
    throw Error("--fom '" + std::string(text) +
                "': START and END must be ISO 8601 UTC times (2022-10-12T09:00:00Z)");
  }
  if (!(*end > *start)) {
    throw Error("--fom '" + std::string(text) + "': END must be later than START");
  }
  return {*start, *end};
}

std::string formatInterval(const TimeInterval& interval) {
  return formatIsoTime(interval.start_s, 3) + "/" + formatIsoTime(interval.end_s, 3);
}

std::string referenceName(Reference reference) {
  return reference == Reference::Igrf ? "IGRF-14" : "column";
}

FitSamples extractSamples(const io::DiveLog& log, const TimeInterval& interval, Reference reference,
                          std::size_t min_samples) {
  const std::string name = formatInterval(interval);
  if (log.size() == 0) throw Error("the log holds no samples");
  const double first = log.time_s.front(), last = log.time_s.back();
  // Half a millisecond of slack: times on the command line are often copied rounded to ms.
  constexpr double slack_s = 5e-4;
  if (interval.start_s < first - slack_s || interval.end_s > last + slack_s) {
    throw Error("the FoM " + name + " is outside the log, which spans " + formatIsoTime(first, 3) +
                " to " + formatIsoTime(last, 3));
  }
  if (log.mag_x_nT.empty() || log.mag_y_nT.empty() || log.mag_z_nT.empty()) {
    throw Error("the log has no mag_x/mag_y/mag_z columns");
  }
  if (reference == Reference::Igrf &&
      (log.lat_deg.empty() || log.lon_deg.empty() || log.depth_m.empty())) {
    throw Error("the log has no lat/lon/depth: use --reference column with an f_ref column");
  }
  if (reference == Reference::Column && log.f_ref_nT.empty()) {
    throw Error("the log has no f_ref column: use --reference igrf (needs lat/lon/depth)");
  }

  FitSamples s;
  const bool with_heading = !log.heading_deg.empty();
  std::vector<geomag::GeodeticPoint> points;
  std::vector<double> years;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double t = log.time_s[i];
    if (t < interval.start_s - slack_s) continue;
    if (t > interval.end_s + slack_s) break;
    const Eigen::Vector3d h(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
    double f_ref = 0;
    bool ok = h.allFinite();
    if (reference == Reference::Column) {
      f_ref = log.f_ref_nT[i];
      ok = ok && std::isfinite(f_ref);
    } else {
      ok = ok && std::isfinite(log.lat_deg[i]) && std::isfinite(log.lon_deg[i]) &&
           std::isfinite(log.depth_m[i]);
    }
    if (!ok) {
      ++s.skipped_nan;
      continue;
    }
    s.h_mes_nT.push_back(h);
    s.f_ref_nT.push_back(f_ref);
    s.time_s.push_back(t);
    if (with_heading) s.heading_deg.push_back(log.heading_deg[i]);
    if (reference == Reference::Igrf) {
      points.push_back({log.lat_deg[i], log.lon_deg[i], -log.depth_m[i]});
      years.push_back(decimalYear(t));
    }
  }
  if (s.size() < min_samples) {
    throw Error("the FoM " + name + " holds only " + std::to_string(s.size()) +
                " usable samples (" + std::to_string(s.skipped_nan) +
                " with NaN skipped): at least " + std::to_string(min_samples) + " are needed");
  }
  if (reference == Reference::Igrf) {
    const geomag::Igrf& igrf = geomag::Igrf::igrf14();
    // Times increase, so the FoM's first and last samples bound them all.
    for (const double t : {s.time_s.front(), s.time_s.back()}) {
      igrf.requireValidTime(
          t, "the FoM " + name + " (IGRF reference; --reference column takes f_ref instead)");
    }
    s.f_ref_nT = igrf.totalField(points, years);
  }
  return s;
}

}  // namespace auvmag::calibration
