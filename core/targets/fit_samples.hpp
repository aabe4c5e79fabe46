#pragma once
// The samples of one pick's dipole fit (docs/spec.md §17.2). processed.csv's anomaly went
// through the processing's low-pass (tmi_filt), so the fit's model goes through it too
// (DipoleSamples::lowpass), and the filter needs a run-in: beside the samples within the fit
// radius, each line's samples contiguous in time with them for kLowPassRunIn_periods periods
// of the cutoff either side, modelled but not fitted.

#include <cstddef>
#include <utility>
#include <vector>

#include "processing/butterworth.hpp"
#include "processing/processed_csv.hpp"
#include "targets/dipole_fit.hpp"

namespace auvmag::targets {

class FitSampler {
 public:
  /// east_m, north_m: the survey's positions (m; NaN = none); field: the anomaly fitted. The
  /// runs are the survey's time-contiguous stretches of positioned samples, split as
  /// processing::lowPassSegments splits the log. lowpass.lowpass_Hz 0 = no low-pass (no
  /// run-in). The vectors must outlive the sampler. Throws Error for a cutoff at or above the
  /// survey's Nyquist frequency.
  FitSampler(const processing::ProcessedSurvey& survey, const std::vector<double>& east_m,
             const std::vector<double>& north_m, const std::vector<double>& field,
             const processing::FilterOptions& lowpass);

  /// The samples `fitted` (ascending survey indices) and, with a low-pass, their run-in.
  DipoleSamples samples(const std::vector<std::size_t>& fitted) const;

 private:
  /// [begin, end) of survey samples within the run-in of sample i, in i's run.
  std::pair<std::size_t, std::size_t> runIn(std::size_t i) const;

  const processing::ProcessedSurvey& survey_;
  const std::vector<double>& east_m_;
  const std::vector<double>& north_m_;
  const std::vector<double>& field_;
  processing::FilterOptions lowpass_;
  double run_in_s_ = 0;
  std::vector<std::pair<std::size_t, std::size_t>> runs_;
};

}  // namespace auvmag::targets
