// The campaign report's first pages: what was surveyed, in which dives, calibrated how.

#include <QFileInfo>

#include "render/CampaignChapters.hpp"
#include "render/FitWords.hpp"
#include "render/ReportSummaryRows.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class CampaignSummary {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  CampaignSummary(ReportPage& page, const report::CampaignReportData& data)
      : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Summary"));
    page_.heading(tr("Magnetic campaign QA report"), 20);
    page_.heading(qs(d_.survey_name), 14);
    page_.table({tr("Item"), tr("Value")}, summaryRows(), {45, 135}, 8.5);
    page_.heading(tr("Dives"), 12);
    page_.paragraph(tr("Each dive is run as a project of its own into its folder; the campaign's "
                       "crossovers, levelling and mosaic are computed on their products."),
                    8);
    std::vector<QStringList> rows;
    for (const report::DiveReport& dive : d_.dives) {
      QStringList files;
      for (const auto& f : dive.log_files) files << QFileInfo(qs(f)).fileName();
      rows.push_back({qs(dive.name), files.join(QStringLiteral("\n")),
                      QString::number(dive.samples), iso(dive.start_s),
                      num((dive.end_s - dive.start_s) / 3600.0, 2), calibration(dive),
                      dive.has_verdict ? verdictWord(dive.verdict) : QStringLiteral("—")});
    }
    page_.table({tr("Dive"), tr("Logs"), tr("Samples"), tr("Start (UTC)"), tr("Duration (h)"),
                 tr("Calibration"), tr("Verdict")},
                rows, {16, 36, 22, 36, 16, 38, 16}, 7.5);
  }

  static QString calibration(const report::DiveReport& dive) {
    switch (dive.calibration_source) {
      case project::CalibrationSource::Own:
        return tr("own FoMs (%1)").arg(dive.foms.size());
      case project::CalibrationSource::FromDive:
        return tr("from dive %1").arg(qs(dive.calibration_from));
      case project::CalibrationSource::Params:
        return tr("params file %1").arg(QFileInfo(qs(dive.calibration_from)).fileName());
    }
    return QString();
  }

 private:
  std::vector<QStringList> summaryRows() const {
    std::vector<QStringList> rows;
    appendSurveyRows(rows, d_.survey, tr("not given in the campaign"));
    rows.push_back({tr("Campaign file"), QFileInfo(qs(d_.campaign_path)).fileName()});
    rows.push_back({tr("Dives"), QString::number(d_.dives.size())});
    appendSpanRows(rows, summarySpan(d_));
    rows.push_back(extentRow(tr("Mosaic extent (UTM, EPSG:%1)"), d_.mosaic.grid));
    rows.push_back({tr("Samples"), QString::number(d_.samples)});
    appendProvenanceRows(rows, d_.software_version);
    return rows;
  }

  ReportPage& page_;
  const report::CampaignReportData& d_;
};

}  // namespace

void drawCampaignSummary(ReportPage& page, const report::CampaignReportData& data) {
  CampaignSummary(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
