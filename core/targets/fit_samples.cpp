#include "targets/fit_samples.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/format.hpp"

namespace auvmag::targets {

FitSampler::FitSampler(const processing::ProcessedSurvey& survey, const std::vector<double>& east_m,
                       const std::vector<double>& north_m, const std::vector<double>& field,
                       const processing::FilterOptions& lowpass)
    : survey_(survey), east_m_(east_m), north_m_(north_m), field_(field), lowpass_(lowpass) {
  if (!(lowpass.lowpass_Hz > 0)) return;
  run_in_s_ = kLowPassRunIn_periods / lowpass.lowpass_Hz;
  // NaN where the model cannot be evaluated, so that the runs stop there.
  std::vector<double> positioned(survey.size());
  for (std::size_t i = 0; i < survey.size(); ++i) {
    positioned[i] =
        std::isfinite(east_m[i]) && std::isfinite(north_m[i]) && std::isfinite(survey.depth_m[i])
            ? 0.0
            : NAN;
  }
  processing::SampleRuns runs =
      processing::contiguousRuns(survey.time_s, positioned, lowpass.max_gap_intervals);
  if (!(lowpass.lowpass_Hz < 0.5 * runs.sample_rate_Hz)) {
    throw Error("target detection: the low-pass " + formatFixed(lowpass.lowpass_Hz, 3) +
                " Hz is not below the survey's Nyquist frequency " +
                formatFixed(0.5 * runs.sample_rate_Hz, 3) +
                " Hz: give the low-pass processed.csv was made with (lowpass_Hz, 0 = none)");
  }
  runs_ = std::move(runs.runs);
}

std::pair<std::size_t, std::size_t> FitSampler::runIn(std::size_t i) const {
  const auto run = std::upper_bound(runs_.begin(), runs_.end(), i,
                                    [](std::size_t k, const auto& r) { return k < r.second; });
  if (run_in_s_ == 0) return {i, i + 1};
  if (run == runs_.end() || i < run->first) return {i, i};  // no time: cannot be filtered
  const std::vector<double>& t = survey_.time_s;
  std::size_t begin = i, end = i + 1;
  while (begin > run->first && t[i] - t[begin - 1] <= run_in_s_) --begin;
  while (end < run->second && t[end] - t[i] <= run_in_s_) ++end;
  return {begin, end};
}

DipoleSamples FitSampler::samples(const std::vector<std::size_t>& fitted) const {
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  for (std::size_t i : fitted) {
    const auto [begin, end] = runIn(i);
    if (begin == end) continue;
    if (!ranges.empty() && begin <= ranges.back().second) {
      ranges.back().second = std::max(ranges.back().second, end);
    } else {
      ranges.emplace_back(begin, end);
    }
  }
  DipoleSamples s;
  s.lowpass = lowpass_;
  if (!(lowpass_.lowpass_Hz > 0)) s.lowpass.lowpass_Hz = 0;
  auto next = fitted.begin();
  for (const auto& [begin, end] : ranges) {
    for (std::size_t i = begin; i < end; ++i) {
      while (next != fitted.end() && *next < i) ++next;  // a fitted sample with no time
      const bool is_fitted = next != fitted.end() && *next == i;
      s.east_m.push_back(east_m_[i]);
      s.north_m.push_back(north_m_[i]);
      s.depth_m.push_back(survey_.depth_m[i]);
      s.time_s.push_back(survey_.time_s[i]);
      s.anomaly_nT.push_back(field_[i]);
      s.fitted.push_back(is_fitted ? 1 : 0);
    }
  }
  return s;
}

}  // namespace auvmag::targets
