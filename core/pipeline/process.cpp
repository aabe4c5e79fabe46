#include "pipeline/process.hpp"

#include "common/progress.hpp"

namespace auvmag::pipeline {

ProcessOutcome process(const io::DiveLog& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress) {
  ProcessOutcome out;
  processing::ProcessOptions options = settings.options;
  options.base_station = nullptr;
  if (!settings.base_station.empty()) {
    out.base_station = processing::readIaga2002(settings.base_station);
    options.base_station = &out.base_station;
  }
  out.processed = processing::processLog(log, params, options, progress);
  const processing::ProcessedSurvey& survey = out.processed.survey;
  const std::vector<double>& raw = survey.field("tmi_raw");
  const std::vector<double>& igrf = survey.field("igrf_f");
  std::vector<double> residual(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) residual[i] = raw[i] - igrf[i];
  out.anomaly_raw_nT = processing::levelByProfile(residual, survey.line, survey.line_names.size());
  return out;
}

}  // namespace auvmag::pipeline
