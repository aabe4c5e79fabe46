#include "targets/pick.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/statistics.hpp"

namespace auvmag::targets {
namespace {

bool isLocalMaximum(const gridding::Grid& g, int c, int r) {
  const double v = g.at(c, r);
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (dr == 0 && dc == 0) continue;
      const int cc = c + dc, rr = r + dr;
      if (cc < 0 || rr < 0 || cc >= g.cols || rr >= g.rows) continue;
      const double u = g.at(cc, rr);
      // Of two equal neighbours the first in row-major order is the maximum, so a flat top
      // gives one pick, not two.
      const bool before = dr < 0 || (dr == 0 && dc < 0);
      if (u > v || (u == v && before)) return false;
    }
  return true;
}

}  // namespace

gridding::Grid hanningSmoothed(const gridding::Grid& grid) {
  gridding::Grid out = grid;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      if (!std::isfinite(grid.at(c, r))) continue;
      double sum = 0, weight = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= grid.cols || rr >= grid.rows) continue;
          const double v = grid.at(cc, rr);
          const double w = (dc ? 1.0 : 2.0) * (dr ? 1.0 : 2.0);
          if (std::isfinite(v)) sum += w * v, weight += w;
        }
      out.at(c, r) = sum / weight;
    }
  return out;
}

double robustNoise(const gridding::Grid& grid) {
  std::vector<double> finite;
  finite.reserve(grid.values.size());
  for (double v : grid.values)
    if (std::isfinite(v)) finite.push_back(v);
  return 1.4826 * medianAbsoluteDeviation(std::move(finite));
}

PickResult pickMaxima(const gridding::Grid& as, double threshold_nT_per_m, double noise_factor,
                      double min_separation_m) {
  PickResult result;
  result.noise_nT_per_m = robustNoise(as);
  result.threshold_nT_per_m =
      threshold_nT_per_m > 0 ? threshold_nT_per_m : noise_factor * result.noise_nT_per_m;
  if (!(result.threshold_nT_per_m > 0))
    throw Error("no analytic-signal threshold: the map's noise is " +
                std::to_string(result.noise_nT_per_m) +
                " nT/m; give threshold_nT_per_m (--threshold-nT-per-m)");
  std::vector<Pick> candidates;
  for (int r = 0; r < as.rows; ++r)
    for (int c = 0; c < as.cols; ++c) {
      const double v = as.at(c, r);
      if (std::isfinite(v) && v > result.threshold_nT_per_m && isLocalMaximum(as, c, r))
        candidates.push_back({c, r, as.centreEast(c), as.centreNorth(r), v});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Pick& a, const Pick& b) { return a.as_nT_per_m > b.as_nT_per_m; });
  const double sep2 = min_separation_m * min_separation_m;
  for (const Pick& p : candidates) {
    const bool free = std::none_of(result.picks.begin(), result.picks.end(), [&](const Pick& q) {
      const double de = p.east_m - q.east_m, dn = p.north_m - q.north_m;
      return de * de + dn * dn < sep2;
    });
    if (free) result.picks.push_back(p);
  }
  return result;
}

SampleIndex::SampleIndex(const std::vector<double>& east_m, const std::vector<double>& north_m,
                         const std::vector<std::uint8_t>& usable, double bucket_m)
    : east_m_(east_m), north_m_(north_m), bucket_m_(bucket_m) {
  const std::size_t n = east_m.size();
  auto ok = [&](std::size_t i) {
    return usable[i] && std::isfinite(east_m[i]) && std::isfinite(north_m[i]);
  };
  double east_max = -INFINITY, north_max = -INFINITY;
  west_m_ = south_m_ = INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    if (ok(i)) {
      west_m_ = std::min(west_m_, east_m[i]);
      south_m_ = std::min(south_m_, north_m[i]);
      east_max = std::max(east_max, east_m[i]);
      north_max = std::max(north_max, north_m[i]);
    }
  if (!std::isfinite(west_m_)) return;
  cols_ = static_cast<long>((east_max - west_m_) / bucket_m_) + 1;
  rows_ = static_cast<long>((north_max - south_m_) / bucket_m_) + 1;
  auto bucketOf = [&](std::size_t i) {
    const long c = static_cast<long>((east_m[i] - west_m_) / bucket_m_);
    const long r = static_cast<long>((north_m[i] - south_m_) / bucket_m_);
    return static_cast<std::size_t>(r * cols_ + c);
  };
  // A counting sort: samples stay in index order inside each bucket.
  start_.assign(static_cast<std::size_t>(cols_ * rows_) + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (ok(i)) ++start_[bucketOf(i) + 1];
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  order_.resize(start_.back());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (ok(i)) order_[fill[bucketOf(i)]++] = i;
}

std::vector<std::size_t> SampleIndex::within(double east_m, double north_m, double radius_m) const {
  std::vector<std::size_t> found;
  if (cols_ == 0) return found;
  const long c0 =
      std::max(0L, static_cast<long>(std::floor((east_m - radius_m - west_m_) / bucket_m_)));
  const long c1 =
      std::min(cols_ - 1, static_cast<long>(std::floor((east_m + radius_m - west_m_) / bucket_m_)));
  const long r0 =
      std::max(0L, static_cast<long>(std::floor((north_m - radius_m - south_m_) / bucket_m_)));
  const long r1 = std::min(
      rows_ - 1, static_cast<long>(std::floor((north_m + radius_m - south_m_) / bucket_m_)));
  const double r2 = radius_m * radius_m;
  for (long r = r0; r <= r1; ++r)
    for (long c = c0; c <= c1; ++c) {
      const std::size_t b = static_cast<std::size_t>(r * cols_ + c);
      for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
        const std::size_t i = order_[k];
        const double de = east_m_[i] - east_m, dn = north_m_[i] - north_m;
        if (de * de + dn * dn <= r2) found.push_back(i);
      }
    }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace auvmag::targets
