#include "render/ReportSummaryRows.hpp"

#include <QCoreApplication>
#include <QDateTime>

#include "render/ReportPage.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class SummaryRows {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  static void survey(std::vector<QStringList>& rows, const project::SurveyInfo& survey,
                     const QString& not_given) {
    const auto given = [&](const std::string& s) { return s.empty() ? not_given : qs(s); };
    rows.push_back({tr("Client"), given(survey.client)});
    rows.push_back({tr("Vehicle"), given(survey.vehicle)});
    rows.push_back({tr("Magnetometer"), given(survey.sensor)});
  }

  static void span(std::vector<QStringList>& rows, const SummarySpan& s) {
    const double hours = (s.end_s - s.start_s) / 3600.0;
    rows.push_back({tr("Survey dates (UTC)"),
                    tr("%1 to %2 (%3 h)").arg(iso(s.start_s), iso(s.end_s), num(hours, 2))});
    rows.push_back({tr("Area (WGS84)"), tr("latitude %1° to %2°, longitude %3° to %4°")
                                            .arg(num(s.lat_min_deg, 6), num(s.lat_max_deg, 6),
                                                 num(s.lon_min_deg, 6), num(s.lon_max_deg, 6))});
  }

  static QStringList extent(const QString& label, const gridding::Grid& g) {
    return {label.arg(g.epsg()),
            tr("easting %1 to %2 m, northing %3 to %4 m")
                .arg(num(g.west_m, 1), num(g.west_m + g.cols * g.cell_m, 1),
                     num(g.north_m - g.rows * g.cell_m, 1), num(g.north_m, 1))};
  }

  static void provenance(std::vector<QStringList>& rows, const std::string& software_version) {
    rows.push_back({tr("Software"), tr("auvmag %1").arg(qs(software_version))});
    rows.push_back(
        {tr("Report generated (UTC)"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)});
  }
};

}  // namespace

void appendSurveyRows(std::vector<QStringList>& rows, const project::SurveyInfo& survey,
                      const QString& not_given) {
  SummaryRows::survey(rows, survey, not_given);
}

void appendSpanRows(std::vector<QStringList>& rows, const SummarySpan& span) {
  SummaryRows::span(rows, span);
}

QStringList extentRow(const QString& label, const gridding::Grid& grid) {
  return SummaryRows::extent(label, grid);
}

void appendProvenanceRows(std::vector<QStringList>& rows, const std::string& software_version) {
  SummaryRows::provenance(rows, software_version);
}

}  // namespace auvmag::widgets::report_pdf
