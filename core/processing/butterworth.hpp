#pragma once
// Zero-phase digital Butterworth low-pass (docs/spec.md §4 `tmi_filt`): designed by the bilinear
// transform with the cutoff pre-warped, held as second-order sections (a cascade of biquads
// stays accurate where one high-order polynomial loses digits at low cutoffs), and run forward
// then backward as scipy.signal.sosfiltfilt(padtype='odd') does: odd reflection padding and
// each section started from its steady state, so a constant or a ramp is reproduced at the edges.
// The forward-backward pass squares the magnitude response, |H|² = 1/(1 + (tan(πf/fs) /
// tan(πfc/fs))^(2N)), doubles the effective order and has no phase shift.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace auvmag::processing {

/// One biquad, a0 = 1: y = b0 x + b1 x[-1] + b2 x[-2] − a1 y[-1] − a2 y[-2].
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// Order-N low-pass with cutoff cutoff_Hz (−3 dB of the single pass) at sample_rate_Hz, as
/// ceil(N/2) sections; an odd order's real pole is the first section (b2 = a2 = 0). Unit gain
/// at DC in every section. Throws Error unless 1 ≤ order ≤ 20 and 0 < cutoff < rate/2.
std::vector<Biquad> butterworthLowPass(int order, double cutoff_Hz, double sample_rate_Hz);

/// Magnitude of the single-pass digital response at frequency_Hz.
double butterworthGain(int order, double cutoff_Hz, double sample_rate_Hz, double frequency_Hz);

/// Samples of padding each side (scipy's default: 3 × (2·sections + 1 − first-order sections)).
std::size_t filtfiltPadding(const std::vector<Biquad>& sections);

/// Zero-phase filtering of one contiguous series. Returns false (x untouched) when x is not
/// longer than the padding.
bool filtfilt(const std::vector<Biquad>& sections, std::vector<double>& x);

/// filtfilt of `columns` series side by side: x holds `rows` rows `stride` values apart (row
/// major), the series being the first `columns` of each row. The dipole fit filters its model
/// and Jacobian columns together, several times faster than one by one. Returns false (x
/// untouched) when rows is not more than the padding.
bool filtfiltColumns(const std::vector<Biquad>& sections, double* x, std::size_t rows,
                     std::size_t columns, std::size_t stride);

struct FilterOptions {
  int order = 3;
  double lowpass_Hz = 0.3;
  /// Where lowpass_Hz was set, to start the message when it is above the log's Nyquist
  /// frequency: "--lowpass", "run.json:9:5: key \"processing.lowpass_Hz\""; empty = default.
  std::string lowpass_origin;
  /// A time step longer than this many median sample intervals splits the series.
  double max_gap_intervals = 2.5;
};

struct FilterReport {
  double sample_rate_Hz = 0;  ///< from the median sample interval
  std::size_t segments = 0;   ///< contiguous runs of finite samples
  std::size_t filtered_segments = 0;
  /// Segments too short for the padding, copied unfiltered: their samples.
  std::size_t unfiltered_samples = 0;
  std::vector<std::string> warnings;
};

/// The contiguous runs lowPassSegments filters one by one: [begin, end) of finite samples
/// (time and value), split where a time step exceeds max_gap_intervals × the median interval.
/// The dipole fit (core/targets) splits its modelled samples the same way.
struct SampleRuns {
  double sample_rate_Hz = 0;  ///< from the median sample interval
  std::vector<std::pair<std::size_t, std::size_t>> runs;
};

/// Throws Error when no time step is positive (and the series has two samples or more).
SampleRuns contiguousRuns(const std::vector<double>& time_s, const std::vector<double>& values,
                          double max_gap_intervals);

/// Low-pass of a time series with gaps: split at time steps > max_gap_intervals × the median
/// interval and at NaN, each segment filtered on its own; NaN stays NaN and a segment too
/// short to filter is kept as it is (and counted in the report). Throws Error for a bad
/// design or a cutoff at or above the Nyquist frequency of the data.
std::vector<double> lowPassSegments(const std::vector<double>& time_s,
                                    const std::vector<double>& values, const FilterOptions& options,
                                    FilterReport* report = nullptr);

}  // namespace auvmag::processing
