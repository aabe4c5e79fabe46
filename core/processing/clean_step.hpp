#pragma once
// The cleaning step of processLog (docs/spec.md §4.3): spikes found and decided, the lag
// estimated or given and applied to the navigation, the masks, and the series the low-pass is
// fed. Masked and excluded samples are bridged for the filter when the gap is short (so the
// Butterworth does not ring at every little hole) but are NaN in tmi_filt and anomaly; a long
// mask (a descent) is left as a gap, which splits the filter's segments.

#include <vector>

#include "cleaning/cleaning.hpp"
#include "io/dive_log.hpp"
#include "processing/process.hpp"

namespace auvmag::processing {

/// Gaps of left-out samples up to this long are bridged (linearly) for the low-pass.
constexpr double kMaxBridge_s = 5.0;

/// An estimated lag is applied only when it is at least this many σ from zero.
constexpr double kSignificantLagSigmas = 2.0;

struct CleanedRecord {
  /// The log with its navigation moved by the lag; empty when no lag is applied, so the chain
  /// goes on with the log as read.
  io::DiveLog lagged;
  /// tmi_cal with interpolated spikes replaced and every left-out sample NaN.
  std::vector<double> cleaned_nT;
  /// cleaned_nT with the short runs of left-out samples bridged.
  std::vector<double> filter_input_nT;
  /// Samples whose tmi_filt and anomaly are NaN: masked, excluded spikes, lag edge.
  std::vector<bool> left_out;
};

/// Runs the cleaning of options.cleaning on the calibrated fields, filling report (flag,
/// counts, lag). Without cleaning (options.cleaning.empty()) only the flags are set, all 0,
/// and the record is left empty: tmi_cal goes to the low-pass as it is, without a copy. Throws
/// Error for a bad setting or a channel the log does not have.
CleanedRecord cleanRecord(const io::DiveLog& log, const std::vector<double>& tmi_raw_nT,
                          const std::vector<double>& tmi_cal_nT, const ProcessOptions& options,
                          cleaning::CleaningReport& report);

/// The log's channels the cleaning reads beyond the chain's own fields: those its despike
/// entries and range masks name (mag_total is the three components; tmi_* are the chain's).
io::ChannelSet cleaningChannels(const cleaning::CleaningSettings& settings);

/// NaN in `values` wherever left_out is set (left_out empty = nothing).
void leaveOut(std::vector<double>& values, const std::vector<bool>& left_out);

/// kFlagSkipped on every sample without an anomaly and without another flag.
void flagSkipped(const std::vector<double>& anomaly_nT, std::vector<std::uint8_t>& flag);

}  // namespace auvmag::processing
