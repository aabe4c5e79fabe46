// findSpikes: a running median over 2·width + 1 finite samples. A run of at most width
// samples is always a minority of such a window, so the median follows the signal underneath
// it and the spike stands out in the residual; a wider excursion is the majority of the
// windows centred on it and leaves no residual (it is signal, not a spike). On a steep
// gradient a spike moves the median by one rank, one sample's step of the gradient, which can
// exceed the threshold at the spike's clean neighbours too: so each run of departing samples
// is judged again against the straight line joining the clean samples either side of it (the
// line of Naudy & Dreyer's filter), which follows the gradient.
#include <algorithm>
#include <cmath>

#include "cleaning/cleaning.hpp"
#include "common/error.hpp"

namespace auvmag::cleaning {
namespace {

/// The median of every window of `length` consecutive values, the window kept inside the
/// series (so the first and last windows are shared by the edge samples). A sorted copy of the
/// window is updated by one removal and one insertion per step: O(length) a sample, with no
/// allocation, which is what makes the filter linear in the series for a fixed width.
std::vector<double> runningMedian(const std::vector<double>& x, std::size_t length) {
  const std::size_t m = x.size();
  length = std::min(length, m);
  std::vector<double> out(m);
  if (m == 0) return out;
  std::vector<double> window(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(length));
  std::sort(window.begin(), window.end());
  const std::size_t half = length / 2;
  auto mid = [&] { return length % 2 ? window[half] : 0.5 * (window[half - 1] + window[half]); };
  const std::size_t first_centre = half, last_start = m - length;
  for (std::size_t i = 0; i <= std::min(first_centre, m - 1); ++i) out[i] = mid();
  for (std::size_t start = 1; start <= last_start; ++start) {
    const double leaving = x[start - 1], entering = x[start + length - 1];
    window.erase(std::lower_bound(window.begin(), window.end(), leaving));
    window.insert(std::upper_bound(window.begin(), window.end(), entering), entering);
    out[start + half] = mid();
  }
  for (std::size_t i = last_start + half + 1; i < m; ++i) out[i] = mid();
  return out;
}

}  // namespace

std::vector<std::size_t> findSpikes(const std::vector<double>& value_nT,
                                    const DespikeSettings& settings) {
  if (!(settings.threshold_nT > 0)) {
    throw Error("despike " + settings.channel + ": threshold_nT must be > 0, not " +
                std::to_string(settings.threshold_nT));
  }
  if (settings.width_samples < 1) {
    throw Error("despike " + settings.channel + ": width_samples must be ≥ 1, not " +
                std::to_string(settings.width_samples));
  }
  std::vector<std::size_t> where;
  std::vector<double> x;
  where.reserve(value_nT.size());
  x.reserve(value_nT.size());
  for (std::size_t i = 0; i < value_nT.size(); ++i) {
    if (std::isfinite(value_nT[i])) where.push_back(i), x.push_back(value_nT[i]);
  }
  const auto width = static_cast<std::size_t>(settings.width_samples);
  const std::vector<double> med = runningMedian(x, 2 * width + 1);
  auto departs = [&](std::size_t k) { return std::abs(x[k] - med[k]) > settings.threshold_nT; };
  std::vector<std::size_t> spikes;
  std::vector<double> residual;
  for (std::size_t k = 0; k < x.size();) {
    if (!departs(k)) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < x.size() && departs(end)) ++end;
    residual.clear();
    for (std::size_t j = k; j < end; ++j) {
      const bool chord = k > 0 && end < x.size();
      const double w = static_cast<double>(j - k + 1) / static_cast<double>(end - k + 1);
      residual.push_back(x[j] - (chord ? x[k - 1] + w * (x[end] - x[k - 1]) : med[j]));
    }
    for (std::size_t a = 0; a < residual.size();) {
      if (!(std::abs(residual[a]) > settings.threshold_nT)) {
        ++a;
        continue;
      }
      std::size_t b = a;
      while (b < residual.size() && std::abs(residual[b]) > settings.threshold_nT) ++b;
      if (b - a <= width) {
        for (std::size_t j = a; j < b; ++j) spikes.push_back(where[k + j]);
      }
      a = b;
    }
    k = end;
  }
  return spikes;
}

}  // namespace auvmag::cleaning
