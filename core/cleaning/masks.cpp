#include <algorithm>
#include <cmath>

#include "cleaning/cleaning.hpp"
#include "common/error.hpp"
#include "io/log_channels.hpp"

namespace auvmag::cleaning {
namespace {

std::string maskName(const Mask& mask) {
  const char* kind = mask.kind == MaskKind::Time      ? "time"
                     : mask.kind == MaskKind::Polygon ? "polygon"
                                                      : "range";
  return std::string(kind) + " mask \"" + mask.reason + "\"";
}

/// Longitude difference folded into [−180, 180), so a polygon across the antimeridian works.
double lonOffset(double lon, double lon0) { return std::remainder(lon - lon0, 360.0); }

/// Point-in-polygon by ray casting in (lat, lon − lon0): an equirectangular projection about
/// the first vertex is an affine map of these, and an affine map keeps inside inside.
std::vector<bool> insidePolygon(const Mask& mask, const io::DiveLog& log) {
  const auto& poly = mask.polygon_deg;
  if (poly.size() < 3) {
    throw Error(maskName(mask) + ": a polygon needs at least 3 vertices, it has " +
                std::to_string(poly.size()));
  }
  if (!log.hasPosition()) throw Error(maskName(mask) + ": the log has no lat/lon");
  const double lon0 = poly.front().second;
  std::vector<double> py(poly.size()), px(poly.size());
  for (std::size_t k = 0; k < poly.size(); ++k) {
    py[k] = poly[k].first;
    px[k] = lonOffset(poly[k].second, lon0);
  }
  const auto [ymin, ymax] = std::minmax_element(py.begin(), py.end());
  const auto [xmin, xmax] = std::minmax_element(px.begin(), px.end());
  std::vector<bool> out(log.size(), false);
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double y = log.lat_deg[i], x = lonOffset(log.lon_deg[i], lon0);
    if (!(y >= *ymin && y <= *ymax && x >= *xmin && x <= *xmax)) continue;
    bool inside = false;
    for (std::size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
      if ((py[a] > y) != (py[b] > y) &&
          x < px[b] + (px[a] - px[b]) * (y - py[b]) / (py[a] - py[b])) {
        inside = !inside;
      }
    }
    out[i] = inside;
  }
  return out;
}

std::vector<bool> inRange(const Mask& mask, const io::DiveLog& log,
                          const ChainFields& chain_fields) {
  std::vector<double> own;
  const std::vector<double>* values = &chainOrLogChannel(mask.channel, log, chain_fields, own);
  if (values->size() != log.size()) {
    std::string names;
    for (const std::string& c : log.channelNames()) names += (names.empty() ? "" : ", ") + c;
    for (const auto& f : chain_fields) names += ", " + f.first;
    throw Error(maskName(mask) + ": no channel \"" + mask.channel + "\" (there are " + names + ")");
  }
  if (!(mask.min <= mask.max)) throw Error(maskName(mask) + ": min is above max");
  std::vector<bool> out(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    out[i] = (*values)[i] >= mask.min && (*values)[i] <= mask.max;
  }
  return out;
}

}  // namespace

const std::vector<double>& chainOrLogChannel(const std::string& name, const io::DiveLog& log,
                                             const ChainFields& chain_fields,
                                             std::vector<double>& own) {
  for (const auto& [field, values] : chain_fields) {
    if (field == name) return *values;
  }
  own = io::channelValues(log, name);
  return own;
}

std::vector<bool> maskSamples(const Mask& mask, const io::DiveLog& log,
                              const ChainFields& chain_fields) {
  switch (mask.kind) {
    case MaskKind::Time: {
      if (!(mask.start_s <= mask.end_s)) throw Error(maskName(mask) + ": start_s is after end_s");
      std::vector<bool> out(log.size());
      for (std::size_t i = 0; i < log.size(); ++i) {
        out[i] = log.time_s[i] >= mask.start_s && log.time_s[i] <= mask.end_s;
      }
      return out;
    }
    case MaskKind::Polygon:
      return insidePolygon(mask, log);
    case MaskKind::Range:
      return inRange(mask, log, chain_fields);
  }
  return {};
}

void recordMasks(const std::vector<Mask>& masks, const io::DiveLog& nav,
                 const ChainFields& chain_fields, CleaningReport& report) {
  const std::size_t n = nav.size();
  report.flag.resize(n, 0);
  report.masked_samples.clear();
  report.mask_runs.clear();
  for (const Mask& m : masks) {
    const std::vector<bool> inside = maskSamples(m, nav, chain_fields);
    report.masked_samples.push_back(
        static_cast<std::size_t>(std::count(inside.begin(), inside.end(), true)));
    auto& runs = report.mask_runs.emplace_back();
    for (std::size_t i = 0; i < n; ++i) {
      if (!inside[i]) continue;
      report.flag[i] |= kFlagMasked;
      if (!runs.empty() && runs.back().second + 1 == i) {
        runs.back().second = i;
      } else {
        runs.emplace_back(i, i);
      }
    }
  }
}

}  // namespace auvmag::cleaning
