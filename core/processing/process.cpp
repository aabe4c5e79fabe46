#include "processing/process.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>

#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"
#include "geomag/igrf.hpp"
#include "geomag/track_field.hpp"
#include "processing/clean_step.hpp"

namespace auvmag::processing {

void applyCalibration(const io::DiveLog& log, const calibration::Olsen9& params,
                      std::vector<double>& tmi_raw_nT, std::vector<double>& tmi_cal_nT) {
  const std::size_t n = log.size();
  if (log.mag_x_nT.size() != n || log.mag_y_nT.size() != n || log.mag_z_nT.size() != n) {
    throw Error("the log has no mag_x, mag_y, mag_z channels to calibrate");
  }
  tmi_raw_nT.resize(n);
  tmi_cal_nT.resize(n);
  // P⁻¹S⁻¹ once, instead of the per-call solve in Olsen9::calibratedTotal.
  const Eigen::Matrix3d inv = params.SP().inverse();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d h(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
    tmi_raw_nT[i] = h.norm();
    tmi_cal_nT[i] = (inv * (h - params.O_nT)).norm();
  }
}

std::vector<double> igrfTotal(const io::DiveLog& log) {
  const std::size_t n = log.size();
  if (!log.hasPosition() || log.depth_m.size() != n) {
    throw Error("the log has no lat/lon/depth: the IGRF reference and the anomaly need a position");
  }
  auto usable = [&](std::size_t i) {
    return std::isfinite(log.lat_deg[i]) && std::isfinite(log.lon_deg[i]) &&
           std::isfinite(log.depth_m[i]) && std::abs(log.lat_deg[i]) <= 90;
  };
  std::size_t first = 0, last = n;
  while (first < n && !usable(first)) ++first;
  if (first == n) return std::vector<double>(n, NAN);
  while (!usable(last - 1)) --last;
  const geomag::Igrf& igrf = geomag::Igrf::igrf14();
  // Times increase, so the first and last samples used bound them all.
  for (const std::size_t i : {first, last - 1}) {
    const std::string place = log.sourcePlace(i);
    igrf.requireValidTime(log.time_s[i], (place.empty() ? "" : place + ": ") + "the log's sample " +
                                             std::to_string(i + 1) + " of " + std::to_string(n) +
                                             " (IGRF reference)");
  }
  return geomag::totalFieldAlongTrack(igrf, log.time_s, log.lat_deg, log.lon_deg, log.depth_m);
}

Profiles findProfiles(const io::DiveLog& log, const ProcessOptions& options) {
  if (!options.detect_profiles) return profilesOf(log, options.profiles);
  if (!log.hasPosition()) throw Error("profile detection needs lat/lon");
  return detectProfiles(log.time_s, log.lat_deg, log.lon_deg, log.pitch_deg, options.profiles);
}

std::vector<double> levelByProfile(std::vector<double> value, const std::vector<std::int32_t>& line,
                                   std::size_t profiles) {
  const std::size_t n = value.size();
  // Counted first, so the profiles' copies take their size and not up to twice it.
  std::vector<std::size_t> count(profiles);
  for (std::size_t i = 0; i < n; ++i)
    if (line[i] >= 0 && std::isfinite(value[i])) ++count[static_cast<std::size_t>(line[i])];
  std::vector<std::vector<double>> per(profiles);
  for (std::size_t p = 0; p < profiles; ++p) per[p].reserve(count[p]);
  for (std::size_t i = 0; i < n; ++i) {
    if (line[i] >= 0 && std::isfinite(value[i]))
      per[static_cast<std::size_t>(line[i])].push_back(value[i]);
  }
  std::vector<double> level(profiles);
  for (std::size_t p = 0; p < profiles; ++p) level[p] = median(std::move(per[p]));
  // In place: a residual handed over is not copied once more.
  for (std::size_t i = 0; i < n; ++i)
    value[i] = line[i] >= 0 ? value[i] - level[static_cast<std::size_t>(line[i])] : NAN;
  return value;
}

namespace {

using Column = std::vector<double> io::DiveLog::*;

// A column of the survey from the log: moved when the log is the caller's to give away (or
// the cleaning's own lagged copy), copied otherwise.
std::vector<double> take(const io::DiveLog& log, io::DiveLog* owned, Column column) {
  if (owned) return std::move(owned->*column);
  return log.*column;
}

// Channels of a log given away that nothing later in the chain reads, freed before the
// IGRF, the filter and the levelling allocate theirs: the peak memory of `process` is there.
void release(io::DiveLog* log, std::initializer_list<Column> columns) {
  if (!log) return;
  for (const Column c : columns) std::vector<double>().swap(log->*c);
}

// What the cleaning (despike channels, lag estimate) reads and the rest of the chain does
// not; the pitch stays for the profile detection.
void releaseCleaningOnly(io::DiveLog* log) {
  release(log, {&io::DiveLog::heading_deg, &io::DiveLog::roll_deg, &io::DiveLog::mag_x_nT,
                &io::DiveLog::mag_y_nT, &io::DiveLog::mag_z_nT, &io::DiveLog::temp_degC,
                &io::DiveLog::f_ref_nT});
}

// `owned` is the log itself when the caller gave it away, else nullptr.
ProcessResult run(const io::DiveLog& log, io::DiveLog* owned,
                  const calibration::CalibrationParams& params, const ProcessOptions& options,
                  const Progress* progress) {
  using Clock = std::chrono::steady_clock;
  ProcessResult result;
  ProcessReport& rep = result.report;
  ProcessedSurvey& s = result.survey;
  const std::size_t n = log.size();
  rep.samples = n;
  if (n == 0) throw Error("the log has no samples");
  auto stage = [&](const char* name, double fraction, auto&& work) {
    if (progress) progress->update(fraction, name);
    const auto t0 = Clock::now();
    work();
    rep.stage_s.emplace_back(name, std::chrono::duration<double>(Clock::now() - t0).count());
  };

  std::vector<double> raw, cal, filt, igrf, base_var;
  stage("calibrate", 0.0, [&] { applyCalibration(log, params.params, raw, cal); });
  // Without despiking or a lag the cleaning reads no channel of the log, and with the log's
  // own profiles nothing reads the pitch either: freed before the cleaning's series.
  const cleaning::CleaningSettings& clean_settings = options.cleaning;
  if (clean_settings.despike.empty() && clean_settings.lag.mode == cleaning::LagMode::None)
    releaseCleaningOnly(owned);
  if (!options.detect_profiles && !log.line.empty()) release(owned, {&io::DiveLog::pitch_deg});
  CleanedRecord clean;
  stage("clean", 0.1, [&] { clean = cleanRecord(log, raw, cal, options, rep.cleaning); });
  rep.warnings.insert(rep.warnings.end(), rep.cleaning.warnings.begin(),
                      rep.cleaning.warnings.end());
  const bool lagged = clean.lagged.size() == n;
  const io::DiveLog& nav = lagged ? clean.lagged : log;
  io::DiveLog* nav_owned = lagged ? &clean.lagged : owned;
  releaseCleaningOnly(owned);
  releaseCleaningOnly(nav_owned);
  stage("igrf", 0.15, [&] { igrf = igrfTotal(nav); });
  stage("filter", 0.5, [&] {
    filt = lowPassSegments(log.time_s, clean.filter_input_nT, options.filter, &rep.filter);
    leaveOut(filt, clean.left_out);
    std::vector<double>().swap(clean.filter_input_nT);
  });
  rep.warnings.insert(rep.warnings.end(), rep.filter.warnings.begin(), rep.filter.warnings.end());
  Profiles prof;
  stage("profiles", 0.7, [&] { prof = findProfiles(nav, options); });
  rep.profiles = prof.names.size();
  rep.profiles_from_log = prof.from_log;
  for (std::int32_t l : prof.line) rep.samples_on_profiles += l >= 0 ? 1 : 0;
  if (rep.profiles == 0) rep.warnings.push_back("no profile found: the anomaly column is empty");
  release(owned, {&io::DiveLog::pitch_deg});
  release(nav_owned, {&io::DiveLog::pitch_deg});

  std::vector<double> anomaly;
  stage("level", 0.85, [&] {
    std::vector<double> residual(n);
    if (options.base_station) {
      ExternalCorrection c = externalCorrection(*options.base_station, log.time_s);
      rep.warnings.insert(rep.warnings.end(), c.warnings.begin(), c.warnings.end());
      base_var = std::move(c.variation_nT);
    }
    for (std::size_t i = 0; i < n; ++i) {
      residual[i] = filt[i] - igrf[i] - (base_var.empty() ? 0.0 : base_var[i]);
    }
    anomaly = levelByProfile(std::move(residual), prof.line, prof.names.size());
  });

  flagSkipped(anomaly, rep.cleaning.flag);
  s.flag = rep.cleaning.flag;
  result.cleaned_nT = std::move(clean.cleaned_nT);
  s.time_s = owned ? std::move(owned->time_s) : log.time_s;
  s.lat_deg = take(nav, nav_owned, &io::DiveLog::lat_deg);
  s.lon_deg = take(nav, nav_owned, &io::DiveLog::lon_deg);
  s.depth_m = take(nav, nav_owned, &io::DiveLog::depth_m);
  s.line = std::move(prof.line);
  s.line_names = std::move(prof.names);
  s.field_names = {"tmi_raw", "tmi_cal", "tmi_filt", "igrf_f", "anomaly"};
  // Moved one by one: assigning an initializer list would copy all five columns.
  for (std::vector<double>* f : {&raw, &cal, &filt, &igrf, &anomaly})
    s.fields.push_back(std::move(*f));
  if (!base_var.empty()) {
    s.field_names.push_back("base_var");
    s.fields.push_back(std::move(base_var));
  }
  // The vehicle's height above the seabed (m, not nT) rides along for the targets' burial.
  if (nav.altitude_m.size() == n) {
    s.field_names.push_back(kAltitudeField);
    s.fields.push_back(take(nav, nav_owned, &io::DiveLog::altitude_m));
  }
  if (progress) progress->update(1.0, "processed");
  return result;
}

}  // namespace

ProcessResult processLog(const io::DiveLog& log, const calibration::CalibrationParams& params,
                         const ProcessOptions& options, const Progress* progress) {
  return run(log, nullptr, params, options, progress);
}

ProcessResult processLog(io::DiveLog&& log, const calibration::CalibrationParams& params,
                         const ProcessOptions& options, const Progress* progress) {
  return run(log, &log, params, options, progress);
}

}  // namespace auvmag::processing
