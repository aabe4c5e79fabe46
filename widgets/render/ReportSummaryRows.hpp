#pragma once
// The rows the project report's summary (ReportTitleChapter.cpp) and the campaign report's
// (CampaignSummaryChapter.cpp) both hold, worded once so that the two summaries say the same
// thing the same way, in both languages.

#include <QString>
#include <QStringList>
#include <string>
#include <vector>

#include "gridding/grid.hpp"
#include "project/project.hpp"

namespace auvmag::widgets::report_pdf {

/// The first and last sample (Unix seconds) and the WGS84 box about the samples.
struct SummarySpan {
  double start_s = 0, end_s = 0;
  double lat_min_deg = 0, lat_max_deg = 0, lon_min_deg = 0, lon_max_deg = 0;
};

/// The span of a report's data: report::ReportData and report::CampaignReportData alike.
template <class Data>
SummarySpan summarySpan(const Data& data) {
  return {data.start_s,     data.end_s,       data.lat_min_deg,
          data.lat_max_deg, data.lon_min_deg, data.lon_max_deg};
}

/// Client, vehicle and magnetometer, `not_given` for each the file leaves out.
void appendSurveyRows(std::vector<QStringList>& rows, const project::SurveyInfo& survey,
                      const QString& not_given);
/// The survey dates with their length in hours, and the WGS84 area.
void appendSpanRows(std::vector<QStringList>& rows, const SummarySpan& span);
/// The UTM extent of `grid`, under `label` (which names the EPSG code as %1).
QStringList extentRow(const QString& label, const gridding::Grid& grid);
/// The last rows of a summary: the software's version and when the report was generated.
void appendProvenanceRows(std::vector<QStringList>& rows, const std::string& software_version);

}  // namespace auvmag::widgets::report_pdf
