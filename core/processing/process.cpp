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

namespace {

// P⁻¹S⁻¹ once, instead of the per-call solve in Olsen9::calibratedTotal.
struct Calibrator {
  Eigen::Matrix3d inverse;
  Eigen::Vector3d offset_nT;

  explicit Calibrator(const calibration::Olsen9& params)
      : inverse(params.SP().inverse()), offset_nT(params.O_nT) {}
  void operator()(double x, double y, double z, double& raw_nT, double& cal_nT) const {
    const Eigen::Vector3d h(x, y, z);
    raw_nT = h.norm();
    cal_nT = (inverse * (h - offset_nT)).norm();
  }
};

void requireMagnetometer(const io::DiveLog& log) {
  const std::size_t n = log.size();
  if (log.mag_x_nT.size() != n || log.mag_y_nT.size() != n || log.mag_z_nT.size() != n) {
    throw Error("the log has no mag_x, mag_y, mag_z channels to calibrate");
  }
}

// The log given away: mag_x and mag_y are overwritten by tmi_raw and tmi_cal and handed over,
// so the calibration allocates nothing while the whole log is still held.
void calibrateInPlace(io::DiveLog& log, const calibration::Olsen9& params,
                      std::vector<double>& tmi_raw_nT, std::vector<double>& tmi_cal_nT) {
  requireMagnetometer(log);
  const Calibrator calibrate(params);
  for (std::size_t i = 0; i < log.size(); ++i)
    calibrate(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i], log.mag_x_nT[i], log.mag_y_nT[i]);
  tmi_raw_nT = std::move(log.mag_x_nT);
  tmi_cal_nT = std::move(log.mag_y_nT);
  std::vector<double>().swap(log.mag_x_nT);
  std::vector<double>().swap(log.mag_y_nT);
  std::vector<double>().swap(log.mag_z_nT);
}

}  // namespace

void applyCalibration(const io::DiveLog& log, const calibration::Olsen9& params,
                      std::vector<double>& tmi_raw_nT, std::vector<double>& tmi_cal_nT) {
  requireMagnetometer(log);
  const std::size_t n = log.size();
  tmi_raw_nT.resize(n);
  tmi_cal_nT.resize(n);
  const Calibrator calibrate(params);
  for (std::size_t i = 0; i < n; ++i)
    calibrate(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i], tmi_raw_nT[i], tmi_cal_nT[i]);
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
  // A profile is flown as one or a few runs of consecutive samples: its values are gathered
  // from its runs one profile at a time, not every profile copied at once.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> runs(profiles);
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && line[end] == line[i]) ++end;
    if (line[i] >= 0) runs[static_cast<std::size_t>(line[i])].emplace_back(i, end);
    i = end;
  }
  std::vector<double> level(profiles);
  std::vector<double> values;
  for (std::size_t p = 0; p < profiles; ++p) {
    values.clear();
    for (const auto& [begin, end] : runs[p]) {
      for (std::size_t i = begin; i < end; ++i)
        if (std::isfinite(value[i])) values.push_back(value[i]);
    }
    level[p] = median(std::move(values));
  }
  // In place: a residual handed over is not copied once more.
  for (std::size_t i = 0; i < n; ++i)
    value[i] = line[i] >= 0 ? value[i] - level[static_cast<std::size_t>(line[i])] : NAN;
  return value;
}

io::ChannelSet processChannels(const ProcessOptions& options) {
  using io::Channel;
  return io::channelSet({Channel::time, Channel::lat, Channel::lon, Channel::depth,
                         Channel::altitude, Channel::pitch, Channel::mag_x, Channel::mag_y,
                         Channel::mag_z, Channel::line}) |
         cleaningChannels(options.cleaning);
}

namespace {

using Column = std::vector<double> io::DiveLog::*;
using io::Channel;

// A column of the survey from the log: moved when the log is the caller's to give away (or
// the cleaning's own lagged copy), copied otherwise.
std::vector<double> take(const io::DiveLog& log, io::DiveLog* owned, Column column) {
  if (owned) return std::move(owned->*column);
  return log.*column;
}

// The log's channels that do not become the survey's: each freed once the chain is done with
// it, so that the IGRF, the filter and the levelling allocate theirs in the room it leaves.
struct Freeable {
  Channel channel;
  Column member;
};
constexpr Freeable kFreeable[] = {
    {Channel::heading, &io::DiveLog::heading_deg}, {Channel::pitch, &io::DiveLog::pitch_deg},
    {Channel::roll, &io::DiveLog::roll_deg},       {Channel::mag_x, &io::DiveLog::mag_x_nT},
    {Channel::mag_y, &io::DiveLog::mag_y_nT},      {Channel::mag_z, &io::DiveLog::mag_z_nT},
    {Channel::temp, &io::DiveLog::temp_degC},      {Channel::f_ref, &io::DiveLog::f_ref_nT}};

// Frees the freeable channels outside `keep` of a log given away (nullptr: a log lent).
void releaseExcept(io::DiveLog* log, const io::ChannelSet& keep) {
  if (!log) return;
  for (const Freeable& f : kFreeable)
    if (!keep.test(static_cast<std::size_t>(f.channel))) std::vector<double>().swap(log->*f.member);
}

// What the chain still reads of the log at each point, and whether the magnetometer's columns
// can become tmi_raw and tmi_cal in place (the log given away, the cleaning not reading them).
struct Keep {
  io::ChannelSet calibration, cleaning, profiles;
  bool in_place = false;
};

Keep keepOf(const io::DiveLog& log, const io::DiveLog* owned, const ProcessOptions& options) {
  const io::ChannelSet magnetometer =
      io::channelSet({Channel::mag_x, Channel::mag_y, Channel::mag_z});
  const io::ChannelSet cleaning_reads = cleaningChannels(options.cleaning);
  Keep k;
  // Only the profile detection reads the pitch.
  if (options.detect_profiles || log.line.empty()) k.profiles = io::channelSet({Channel::pitch});
  k.cleaning = k.profiles | cleaning_reads;
  k.calibration = k.cleaning | magnetometer;
  k.in_place = owned && (cleaning_reads & magnetometer).none();
  return k;
}

void freeLine(io::DiveLog* log) {
  if (log) std::vector<std::int32_t>().swap(log->line);
}

// The chain's columns between its stages.
struct Chain {
  std::vector<double> raw, cal, filt, igrf, base_var, anomaly;
  CleanedRecord clean;
  Profiles prof;
};

// anomaly = tmi_filt − base_var − igrf_f, less its profile's median.
void level(const std::vector<double>& time_s, const ProcessOptions& options, Chain& c,
           ProcessReport& rep) {
  std::vector<double> residual(time_s.size());
  if (options.base_station) {
    ExternalCorrection e = externalCorrection(*options.base_station, time_s);
    rep.warnings.insert(rep.warnings.end(), e.warnings.begin(), e.warnings.end());
    c.base_var = std::move(e.variation_nT);
  }
  for (std::size_t i = 0; i < residual.size(); ++i) {
    residual[i] = c.filt[i] - c.igrf[i] - (c.base_var.empty() ? 0.0 : c.base_var[i]);
  }
  c.anomaly = levelByProfile(std::move(residual), c.prof.line, c.prof.names.size());
}

ProcessedSurvey surveyOf(const io::DiveLog& log, io::DiveLog* owned, const io::DiveLog& nav,
                         io::DiveLog* nav_owned, Chain& c, const ProcessReport& rep) {
  ProcessedSurvey s;
  const std::size_t n = log.size();
  // Copied: the cleaning's summaries (the CLI's, run.json's, the report's) count its flags.
  s.flag = rep.cleaning.flag;
  // Not a conditional expression: its const result would be copied, not moved.
  s.time_s = take(log, owned, &io::DiveLog::time_s);
  s.lat_deg = take(nav, nav_owned, &io::DiveLog::lat_deg);
  s.lon_deg = take(nav, nav_owned, &io::DiveLog::lon_deg);
  s.depth_m = take(nav, nav_owned, &io::DiveLog::depth_m);
  s.line = std::move(c.prof.line);
  s.line_names = std::move(c.prof.names);
  s.field_names = {"tmi_raw", "tmi_cal", "tmi_filt", "igrf_f", "anomaly"};
  // Moved one by one: assigning an initializer list would copy all five columns.
  for (std::vector<double>* f : {&c.raw, &c.cal, &c.filt, &c.igrf, &c.anomaly})
    s.fields.push_back(std::move(*f));
  if (!c.base_var.empty()) {
    s.field_names.push_back("base_var");
    s.fields.push_back(std::move(c.base_var));
  }
  // The vehicle's height above the seabed (m, not nT) rides along for the targets' burial.
  if (nav.altitude_m.size() == n) {
    s.field_names.push_back(kAltitudeField);
    s.fields.push_back(take(nav, nav_owned, &io::DiveLog::altitude_m));
  }
  return s;
}

// `owned` is the log itself when the caller gave it away, else nullptr.
ProcessResult run(const io::DiveLog& log, io::DiveLog* owned,
                  const calibration::CalibrationParams& params, const ProcessOptions& options,
                  const Progress* progress) {
  using Clock = std::chrono::steady_clock;
  ProcessResult result;
  ProcessReport& rep = result.report;
  const std::size_t n = log.size();
  rep.samples = n;
  if (n == 0) throw Error("the log has no samples");
  auto stage = [&](const char* name, double fraction, auto&& work) {
    if (progress) progress->update(fraction, name);
    const auto t0 = Clock::now();
    work();
    rep.stage_s.emplace_back(name, std::chrono::duration<double>(Clock::now() - t0).count());
  };

  const Keep keep = keepOf(log, owned, options);
  Chain c;
  releaseExcept(owned, keep.calibration);
  stage("calibrate", 0.0, [&] {
    if (keep.in_place) {
      calibrateInPlace(*owned, params.params, c.raw, c.cal);
    } else {
      applyCalibration(log, params.params, c.raw, c.cal);
    }
  });
  releaseExcept(owned, keep.cleaning);
  stage("clean", 0.1, [&] { c.clean = cleanRecord(log, c.raw, c.cal, options, rep.cleaning); });
  rep.warnings.insert(rep.warnings.end(), rep.cleaning.warnings.begin(),
                      rep.cleaning.warnings.end());
  const bool lagged = c.clean.lagged.size() == n;
  const io::DiveLog& nav = lagged ? c.clean.lagged : log;
  io::DiveLog* nav_owned = lagged ? &c.clean.lagged : owned;
  releaseExcept(owned, keep.profiles);
  releaseExcept(nav_owned, keep.profiles);
  stage("igrf", 0.15, [&] { c.igrf = igrfTotal(nav); });
  stage("filter", 0.5, [&] {
    const bool cleaned = !options.cleaning.empty();
    c.filt = lowPassSegments(log.time_s, cleaned ? c.clean.filter_input_nT : c.cal, options.filter,
                             &rep.filter);
    leaveOut(c.filt, c.clean.left_out);
    std::vector<double>().swap(c.clean.filter_input_nT);
  });
  rep.warnings.insert(rep.warnings.end(), rep.filter.warnings.begin(), rep.filter.warnings.end());
  stage("profiles", 0.7, [&] { c.prof = findProfiles(nav, options); });
  rep.profiles = c.prof.names.size();
  rep.profiles_from_log = c.prof.from_log;
  for (std::int32_t l : c.prof.line) rep.samples_on_profiles += l >= 0 ? 1 : 0;
  if (rep.profiles == 0) rep.warnings.push_back("no profile found: the anomaly column is empty");
  for (io::DiveLog* given : {owned, nav_owned}) {
    releaseExcept(given, {});
    freeLine(given);
  }
  stage("level", 0.85, [&] { level(log.time_s, options, c, rep); });

  flagSkipped(c.anomaly, rep.cleaning.flag);
  result.cleaned_nT = std::move(c.clean.cleaned_nT);
  result.survey = surveyOf(log, owned, nav, nav_owned, c, rep);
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
