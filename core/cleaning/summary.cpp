#include "cleaning/summary.hpp"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

#include "common/format.hpp"
#include "common/time.hpp"

namespace auvmag::cleaning {
namespace {

/// A setting as the user typed it: shortest form, C locale ("2.5", "1e+06").
std::string formatNumber(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << v;
  return s.str();
}

}  // namespace

const char* maskKindName(MaskKind kind) {
  switch (kind) {
    case MaskKind::Time:
      return "time";
    case MaskKind::Polygon:
      return "polygon";
    case MaskKind::Range:
      return "range";
  }
  return "";
}

const char* actionName(FlagAction action) {
  return action == FlagAction::Exclude ? "exclude" : "interpolate";
}

std::string maskExtent(const Mask& m) {
  switch (m.kind) {
    case MaskKind::Time:
      return formatIsoTime(m.start_s) + " – " + formatIsoTime(m.end_s);
    case MaskKind::Polygon: {
      if (m.polygon_deg.empty()) return "no vertices";
      double lat0 = INFINITY, lat1 = -INFINITY, lon0 = INFINITY, lon1 = -INFINITY;
      for (const auto& [lat, lon] : m.polygon_deg) {
        lat0 = std::min(lat0, lat), lat1 = std::max(lat1, lat);
        lon0 = std::min(lon0, lon), lon1 = std::max(lon1, lon);
      }
      return std::to_string(m.polygon_deg.size()) + " vertices, lat " + formatFixed(lat0, 5) + "…" +
             formatFixed(lat1, 5) + "°, lon " + formatFixed(lon0, 5) + "…" + formatFixed(lon1, 5) +
             "°";
    }
    case MaskKind::Range: {
      const bool low = std::isfinite(m.min), high = std::isfinite(m.max);
      const std::string lo = formatNumber(m.min), hi = formatNumber(m.max);
      if (low && high) return lo + " ≤ " + m.channel + " ≤ " + hi;
      if (low) return m.channel + " ≥ " + lo;
      if (high) return m.channel + " ≤ " + hi;
      return "all of " + m.channel;
    }
  }
  return "";
}

std::string lagText(const CleaningSettings& s, const CleaningReport& r) {
  switch (s.lag.mode) {
    case LagMode::None:
      return "none";
    case LagMode::Fixed:
      return formatFixed(r.lag_s, 3) + " s (fixed)";
    case LagMode::Estimate: {
      const LagEstimate& e = r.lag_estimate;
      if (e.pairs == 0) return "not estimated (no opposite-direction neighbours), none applied";
      const std::string sigma = std::isfinite(e.sigma_s) ? " ± " + formatFixed(e.sigma_s, 3) : "";
      return formatFixed(e.lag_s, 3) + sigma + " s (estimated from " + std::to_string(e.pairs) +
             (e.pairs == 1 ? " line" : " lines") +
             (r.lag_s == 0 && e.lag_s != 0 ? "; within 2σ of zero, not applied)" : ")");
    }
  }
  return "";
}

std::vector<std::string> cleaningSummary(const CleaningSettings& s, const CleaningReport& r) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < s.despike.size() && k < r.spikes_found.size(); ++k) {
    const DespikeSettings& d = s.despike[k];
    out.push_back("despike " + d.channel + ": " + std::to_string(r.spikes_found[k]) +
                  " spikes (threshold " + formatNumber(d.threshold_nT) + " nT, width " +
                  std::to_string(d.width_samples) + ", " + actionName(d.action) + ")");
  }
  if (r.spikes_kept || r.spikes_added) {
    out.push_back("spikes by hand: " + std::to_string(r.spikes_kept) + " kept, " +
                  std::to_string(r.spikes_added) + " added");
  }
  for (std::size_t k = 0; k < s.masks.size() && k < r.masked_samples.size(); ++k) {
    const Mask& m = s.masks[k];
    out.push_back(std::string("mask ") + maskKindName(m.kind) + " \"" + m.reason + "\": " +
                  std::to_string(r.masked_samples[k]) + " samples (" + maskExtent(m) + ")");
  }
  if (s.lag.mode != LagMode::None) out.push_back("lag " + lagText(s, r));
  if (!out.empty()) {
    std::size_t left_out = 0;
    for (const std::uint8_t f : r.flag) left_out += (f & (kFlagMasked | kFlagLagEdge)) != 0;
    std::size_t spikes = 0;
    for (const std::uint8_t f : r.flag) spikes += (f & kFlagSpike) != 0;
    out.push_back("flagged: " + std::to_string(spikes) + " spike samples, " +
                  std::to_string(left_out) + " masked or off the navigation");
  }
  return out;
}

}  // namespace auvmag::cleaning
