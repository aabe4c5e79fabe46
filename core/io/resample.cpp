#include "io/resample.hpp"

#include <cmath>

#include "common/units.hpp"

namespace auvmag::io {

double wrap360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0) w += 360.0;
  // fmod of a tiny negative number plus 360 rounds to 360 itself.
  return w >= 360.0 ? 0.0 : w;
}

std::vector<Bracket> bracketTimes(const std::vector<double>& source_s,
                                  const std::vector<double>& target_s, double max_gap_s) {
  std::vector<Bracket> out(target_s.size());
  const std::size_t n = source_s.size();
  if (n == 0) return out;
  std::size_t i = 0;
  for (std::size_t k = 0; k < target_s.size(); ++k) {
    const double t = target_s[k];
    if (t < source_s[0] || t > source_s[n - 1]) continue;
    while (i + 1 < n && source_s[i + 1] <= t) ++i;
    Bracket& b = out[k];
    if (source_s[i] == t || i + 1 == n) {
      b.index = static_cast<std::uint32_t>(i);
      b.w = 0;
      continue;
    }
    const double dt = source_s[i + 1] - source_s[i];
    if (dt > max_gap_s) continue;
    b.index = static_cast<std::uint32_t>(i);
    b.w = (t - source_s[i]) / dt;
  }
  return out;
}

std::vector<double> interpolateLinear(const std::vector<double>& source,
                                      const std::vector<Bracket>& brackets) {
  std::vector<double> out(brackets.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < brackets.size(); ++k) {
    const Bracket& b = brackets[k];
    if (!b.valid()) continue;
    const double a = source[b.index];
    out[k] = b.w == 0 ? a : a + b.w * (source[b.index + 1] - a);
  }
  return out;
}

std::vector<double> interpolateAngle(const std::vector<double>& source_deg,
                                     const std::vector<Bracket>& brackets, bool wrap_360) {
  std::vector<double> out(brackets.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < brackets.size(); ++k) {
    const Bracket& b = brackets[k];
    if (!b.valid()) continue;
    double deg = source_deg[b.index];
    if (b.w != 0) {
      const double a0 = degToRad(source_deg[b.index]), a1 = degToRad(source_deg[b.index + 1]);
      const double c = (1 - b.w) * std::cos(a0) + b.w * std::cos(a1);
      const double s = (1 - b.w) * std::sin(a0) + b.w * std::sin(a1);
      deg = radToDeg(std::atan2(s, c));
    }
    if (wrap_360) {
      deg = wrap360(deg);
    } else {
      deg = std::remainder(deg, 360.0);
      if (deg == -180.0) deg = 180.0;
    }
    out[k] = deg;
  }
  return out;
}

std::vector<std::int32_t> interpolateStep(const std::vector<std::int32_t>& source,
                                          const std::vector<Bracket>& brackets,
                                          std::int32_t missing) {
  std::vector<std::int32_t> out(brackets.size(), missing);
  for (std::size_t k = 0; k < brackets.size(); ++k)
    if (brackets[k].valid()) out[k] = source[brackets[k].index];
  return out;
}

std::vector<IndexRun> missingRuns(const std::vector<Bracket>& brackets) {
  std::vector<IndexRun> runs;
  for (std::size_t k = 0; k < brackets.size(); ++k) {
    if (brackets[k].valid()) continue;
    if (!runs.empty() && runs.back().last + 1 == k) {
      runs.back().last = k;
    } else {
      runs.push_back({k, k});
    }
  }
  return runs;
}

}  // namespace auvmag::io
