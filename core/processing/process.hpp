#pragma once
// `auvmag process` (docs/spec.md §2, §4) as one core call: the calibration applied to every sample,
// the IGRF at every sample, the zero-phase low-pass, the profiles, an optional base-station
// correction and the per-profile levelling, giving the processed.csv table. The CLI, the
// workstation and `auvmag run` all go through processLog.

#include <string>
#include <utility>
#include <vector>

#include "calibration/params_json.hpp"
#include "cleaning/cleaning.hpp"
#include "common/progress.hpp"
#include "io/dive_log.hpp"
#include "processing/butterworth.hpp"
#include "processing/iaga2002.hpp"
#include "processing/processed_csv.hpp"
#include "processing/profiles.hpp"

namespace auvmag::processing {

struct ProcessOptions {
  FilterOptions filter;
  ProfileOptions profiles;
  /// Ignore the log's line column and find the profiles from the track.
  bool detect_profiles = false;
  /// Base-station records for the external-field correction; empty = none.
  const BaseStationSeries* base_station = nullptr;
  /// Spikes, masks and lag (project.json "cleaning"); empty = the record as read.
  cleaning::CleaningSettings cleaning;
};

struct ProcessReport {
  std::size_t samples = 0;
  std::size_t profiles = 0;
  std::size_t samples_on_profiles = 0;
  bool profiles_from_log = false;
  FilterReport filter;
  /// What cleaning flagged; its flag is also the survey's flag column.
  cleaning::CleaningReport cleaning;
  /// Wall time per stage, in order ("calibrate", "clean", "igrf", "filter", "profiles",
  /// "level").
  std::vector<std::pair<std::string, double>> stage_s;
  std::vector<std::string> warnings;
};

struct ProcessResult {
  ProcessedSurvey survey;
  ProcessReport report;
  /// tmi_cal after cleaning (spikes interpolated or NaN, left-out samples NaN), before the
  /// low-pass; empty when there is no cleaning (options.cleaning.empty()): tmi_cal is it.
  std::vector<double> cleaned_nT;
};

/// The log's channels processLog reads with these options: the navigation, the magnetometer,
/// the line column, the altitude (a field of the survey), the pitch (profile detection, also
/// for a log without a line column) and whatever the cleaning's despike and range masks name.
/// For ReadOptions::channels, so a read for `process` keeps nothing else.
io::ChannelSet processChannels(const ProcessOptions& options);

/// tmi_raw = |H_mes| and tmi_cal = |H_cal| per sample (NaN where a component is NaN).
void applyCalibration(const io::DiveLog& log, const calibration::Olsen9& params,
                      std::vector<double>& tmi_raw_nT, std::vector<double>& tmi_cal_nT);

/// IGRF-14 total intensity at each sample (lat, lon, height = −depth, time), within
/// geomag::kTrackFieldBound_nT of a synthesis per sample (geomag/track_field.hpp); NaN where
/// the position or depth is missing. Throws Error outside the model's years.
std::vector<double> igrfTotal(const io::DiveLog& log);

/// The profiles processLog uses: found from the track with options.detect_profiles, the
/// log's line column otherwise (profilesOf).
Profiles findProfiles(const io::DiveLog& log, const ProcessOptions& options);

/// anomaly = value − median over the sample's profile of value (NaN skipped); NaN off profile.
std::vector<double> levelByProfile(std::vector<double> value, const std::vector<std::int32_t>& line,
                                   std::size_t profiles);

/// The whole chain. Fields: tmi_raw, tmi_cal, tmi_filt, igrf_f, anomaly, and with a base
/// station also base_var (the subtracted external variation, nT); then
/// anomaly = tmi_filt − base_var − igrf_f − per-profile median of the same. The cleaning
/// (options.cleaning, processing/clean_step.hpp) comes after the calibration: positions are
/// the lagged ones, and tmi_filt and anomaly are NaN where a sample is left out. Throws Error when
/// the log lacks the magnetometer, position or depth channels the chain needs.
ProcessResult processLog(const io::DiveLog& log, const calibration::CalibrationParams& params,
                         const ProcessOptions& options = {}, const Progress* progress = nullptr);
/// The same, taking the log: its navigation columns become the survey's without a copy, its
/// magnetometer columns become tmi_raw and tmi_cal in place (unless the cleaning reads them),
/// and each channel is freed as soon as the chain no longer needs it. The log is left without
/// data.
ProcessResult processLog(io::DiveLog&& log, const calibration::CalibrationParams& params,
                         const ProcessOptions& options = {}, const Progress* progress = nullptr);

}  // namespace auvmag::processing
