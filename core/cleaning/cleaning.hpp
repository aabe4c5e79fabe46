#pragma once
// Cleaning the record before it is filtered, levelled and gridded (project.json "cleaning",
// docs/spec.md §4.3): spikes found by a non-linear filter, masks drawn by the analyst, and the
// time lag between the magnetometer and the navigation. Nothing is ever deleted: every sample
// stays in processed.csv and its `flag` column says why it was left out or replaced, so the
// analyst can see and undo each decision and `auvmag run` replays them exactly.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/dive_log.hpp"

namespace auvmag::cleaning {

/// processed.csv `flag` bits (docs/spec.md §4): 0 = clean sample.
enum SampleFlag : std::uint8_t {
  kFlagSpike = 1,    ///< the spike filter (or the analyst) marked it
  kFlagMasked = 2,   ///< inside one of the masks
  kFlagLagEdge = 4,  ///< the lag shifts its time outside the navigation record
  kFlagSkipped = 8,  ///< no anomaly for another reason (off profile, a channel missing)
};

/// What happens to a flagged sample's field: left out (NaN in tmi_filt, anomaly) or replaced
/// by linear interpolation between the clean samples either side.
enum class FlagAction { Exclude, Interpolate };

/// One channel's spike filter. The threshold is on the non-linear residual of the channel
/// (its departure from a running median-based estimate, Naudy & Dreyer 1968), in nT.
struct DespikeSettings {
  /// A magnetometer channel of the log or the chain (tmi_cal, tmi_raw, mag_x, mag_y, mag_z,
  /// f_ref), all in nT.
  std::string channel = "tmi_cal";
  double threshold_nT = 5.0;
  /// Longest run of samples that counts as one spike; longer excursions are signal.
  int width_samples = 5;
  FlagAction action = FlagAction::Interpolate;
};

/// The chain's own channels by name (tmi_raw, tmi_cal), beside the log's, for the spike filter
/// and Range masks.
using ChainFields = std::vector<std::pair<std::string, const std::vector<double>*>>;

/// The channel `name`: one of `chain_fields`, else the log's (io::channelValues, kept in
/// `own`). Its size is not log.size() when neither has it; the caller names the error.
const std::vector<double>& chainOrLogChannel(const std::string& name, const io::DiveLog& log,
                                             const ChainFields& chain_fields,
                                             std::vector<double>& own);

enum class MaskKind {
  Time,     ///< start_s ≤ time ≤ end_s
  Polygon,  ///< inside the closed polygon (WGS84), drawn on the map
  Range,    ///< min ≤ channel value ≤ max (depth, altitude, heading, any log channel, tmi_*)
};

/// One mask, always with the analyst's reason ("descent", "ship's wake", …).
struct Mask {
  MaskKind kind = MaskKind::Time;
  std::string reason;
  double start_s = 0, end_s = 0;                          ///< Time: Unix seconds, UTC
  std::vector<std::pair<double, double>> polygon_deg;     ///< Polygon: (lat, lon) vertices
  std::string channel;                                    ///< Range: docs/spec.md §1 name
  double min = -std::numeric_limits<double>::infinity();  ///< Range: in the channel's unit
  double max = std::numeric_limits<double>::infinity();
};

enum class LagMode {
  None,      ///< no shift
  Fixed,     ///< lag_s as given
  Estimate,  ///< estimated from opposite-direction adjacent profiles (estimateLag)
};

/// lag_s > 0: the magnetometer's time stamps are late, the sample stamped t was measured
/// where the vehicle was at t − lag_s, so lat, lon, depth and altitude are taken there.
struct LagSettings {
  LagMode mode = LagMode::None;
  double lag_s = 0;
  /// Estimate: the lags tried span ±search_s.
  double search_s = 2.0;
};

struct CleaningSettings {
  std::vector<DespikeSettings> despike;  ///< empty = no spike filter
  std::vector<Mask> masks;
  LagSettings lag;
  /// The analyst's decisions on single samples (sample times, Unix seconds): spikes the filter
  /// found but the analyst kept, and samples the analyst marked as spikes. A time matches the
  /// sample nearest to it within half a sample interval.
  std::vector<double> kept_spikes_s, added_spikes_s;
  /// What happens to the samples of added_spikes_s (a detected spike follows its channel's
  /// DespikeSettings::action); masked samples are always left out.
  FlagAction added_spikes_action = FlagAction::Interpolate;

  bool empty() const {
    return despike.empty() && masks.empty() && lag.mode == LagMode::None && added_spikes_s.empty();
  }
};

struct LagEstimate {
  double lag_s = 0;
  double sigma_s = 0;     ///< 1σ from the spread of the pairs' estimates
  std::size_t pairs = 0;  ///< profile pairs that gave an estimate
};

struct CleaningReport {
  std::vector<std::uint8_t> flag;  ///< per sample, SampleFlag bits
  /// Per DespikeSettings entry, the spikes found (samples), before the analyst's decisions.
  std::vector<std::size_t> spikes_found;
  std::size_t spikes_kept = 0, spikes_added = 0;
  std::vector<std::size_t> masked_samples;  ///< per mask, samples inside it
  /// Per mask, the runs of consecutive samples inside it (first, last index): the masked
  /// stretches of track the GeoPackage draws.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> mask_runs;
  double lag_s = 0;          ///< the lag applied
  LagEstimate lag_estimate;  ///< with LagMode::Estimate
  std::vector<std::string> warnings;
};

/// Indices of the samples of `value_nT` the non-linear filter marks as spikes: runs of at most
/// width_samples samples departing by more than threshold_nT from the running median-based
/// estimate of the signal around them. NaN samples are never spikes and do not count as
/// neighbours. Linear in the number of samples.
std::vector<std::size_t> findSpikes(const std::vector<double>& value_nT,
                                    const DespikeSettings& settings);

/// Which samples of the log the mask covers (true = masked). `chain_fields` gives the chain's
/// own channels by name (tmi_raw, tmi_cal) for Range masks on them. Throws Error naming the
/// mask for a Range channel the log does not have, or a polygon of fewer than 3 vertices.
std::vector<bool> maskSamples(const Mask& mask, const io::DiveLog& log,
                              const ChainFields& chain_fields);

/// Each mask's samples on `nav` (the navigation as processing used it, lag applied): their
/// count (report.masked_samples), their runs of consecutive samples (report.mask_runs) and
/// kFlagMasked in report.flag (sized to the log). What processing does, and what a product
/// written later from a processed.csv's positions needs to draw the masks again.
void recordMasks(const std::vector<Mask>& masks, const io::DiveLog& nav,
                 const ChainFields& chain_fields, CleaningReport& report);

/// The lag that best aligns the field along pairs of adjacent profiles flown in opposite
/// directions over the same ground (positions shifted by each trial lag, profiles compared
/// along track). `field_nT` is the filtered field minus the reference, per sample; `line` the
/// profile of each sample (−1 = none), as processing::Profiles::line.
LagEstimate estimateLag(const io::DiveLog& log, const std::vector<double>& field_nT,
                        const std::vector<std::int32_t>& line, const LagSettings& settings);

/// The log's navigation (lat, lon, depth, altitude) interpolated at time − lag_s; samples whose
/// shifted time falls outside the navigation record get NaN there and kFlagLagEdge in `flag`.
void applyLag(io::DiveLog& log, double lag_s, std::vector<std::uint8_t>& flag);

}  // namespace auvmag::cleaning
