#include "pipeline/process.hpp"

#include <cmath>
#include <utility>

#include "cleaning/cleaning.hpp"
#include "common/progress.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::pipeline {
namespace {

// Left out where the cleaning left the anomaly out (masks, excluded spikes, lag edge), so the
// raw and calibrated maps compare the same samples.
std::vector<double> levelledRawAnomaly(const processing::ProcessedSurvey& survey) {
  const std::vector<double>& raw = survey.field("tmi_raw");
  const std::vector<double>& igrf = survey.field("igrf_f");
  const std::vector<double>& anomaly = survey.field("anomaly");
  std::vector<double> residual(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const bool left_out = i < survey.flag.size() &&
                          (survey.flag[i] & ~cleaning::kFlagSkipped) != 0 &&
                          !std::isfinite(anomaly[i]);
    residual[i] = left_out ? NAN : raw[i] - igrf[i];
  }
  return processing::levelByProfile(std::move(residual), survey.line, survey.line_names.size());
}

// `log` is a const io::DiveLog& or an io::DiveLog&& given away.
template <typename Log>
ProcessOutcome processAny(Log&& log, const calibration::CalibrationParams& params,
                          const ProcessSettings& settings, const Progress* progress,
                          ProcessViews views) {
  ProcessOutcome out;
  processing::ProcessOptions options = settings.options;
  options.base_station = nullptr;
  if (!settings.base_station.empty()) {
    out.base_station = processing::readIaga2002(settings.base_station);
    options.base_station = &out.base_station;
  }
  out.processed = processing::processLog(std::forward<Log>(log), params, options, progress);
  if (views == ProcessViews::Skipped) {
    std::vector<double>().swap(out.processed.cleaned_nT);
    return out;
  }
  out.cleaned_nT = std::move(out.processed.cleaned_nT);
  out.anomaly_raw_nT = levelledRawAnomaly(out.processed.survey);
  return out;
}

}  // namespace

ProcessOutcome process(const io::DiveLog& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress) {
  return processAny(log, params, settings, progress, ProcessViews::Made);
}

ProcessOutcome process(io::DiveLog&& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress,
                       ProcessViews views) {
  return processAny(std::move(log), params, settings, progress, views);
}

ProcessOutcome reloadProcessed(const std::string& processed_csv, const ProcessSettings& settings) {
  ProcessOutcome out;
  if (!settings.base_station.empty())
    out.base_station = processing::readIaga2002(settings.base_station);
  out.processed.survey = processing::readProcessedCsv(processed_csv);
  const processing::ProcessedSurvey& survey = out.processed.survey;
  processing::ProcessReport& report = out.processed.report;
  report.samples = survey.size();
  report.cleaning.flag = survey.flag;
  report.profiles = survey.line_names.size();
  for (const std::int32_t line : survey.line) report.samples_on_profiles += line >= 0 ? 1 : 0;
  out.anomaly_raw_nT = levelledRawAnomaly(survey);
  return out;
}

}  // namespace auvmag::pipeline
