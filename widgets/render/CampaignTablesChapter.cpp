// The campaign's tables: each dive's Table 1 as the project report prints it, then Table 2
// with every field's crossings split by whether the two profiles are of the same dive.

#include <QFileInfo>

#include "render/CampaignChapters.hpp"
#include "render/ReportChapters.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class CampaignTables {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  CampaignTables(ReportPage& page, const report::CampaignReportData& data)
      : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Tables"));
    page_.heading(tr("Table 1: calibration manoeuvres of each dive"));
    page_.paragraph(tr("F − F_ref on each FoM before and after the dive's calibration, as in "
                       "each dive's params.json."),
                    8);
    for (const report::DiveReport& dive : d_.dives) diveTable(dive);
    crossoverTable();
  }

 private:
  void diveTable(const report::DiveReport& dive) {
    page_.heading(tr("Dive %1").arg(qs(dive.name)), 10.5);
    switch (dive.calibration_source) {
      case project::CalibrationSource::Own:
        if (dive.foms.empty()) {
          page_.paragraph(tr("No manoeuvre was fitted."), 8);
          return;
        }
        drawManoeuvreTable(page_, dive.foms);
        return;
      case project::CalibrationSource::FromDive:
        page_.paragraph(tr("Calibrated with the parameters of dive %1 (its Table 1).")
                            .arg(qs(dive.calibration_from)),
                        8);
        return;
      case project::CalibrationSource::Params:
        page_.paragraph(
            tr("Calibrated with the parameters of %1, applied as they are: no manoeuvre fitted.")
                .arg(QFileInfo(qs(dive.calibration_from)).fileName()),
            8);
        return;
    }
  }

  void crossoverTable() {
    page_.heading(tr("Table 2: crossover differences across the campaign"));
    page_.paragraph(tr("Intra-dive: both profiles of the same dive; inter-dive: of two dives. "
                       "The two add up to all crossings."),
                    8);
    std::vector<QStringList> rows;
    for (const project::CampaignCrossoverTable& x : d_.crossovers) {
      rows.push_back(QStringList{qs(x.field), tr("all")} + crossoverCells(x.all));
      rows.push_back(QStringList{QString(), tr("intra-dive")} + crossoverCells(x.intra_dive));
      rows.push_back(QStringList{QString(), tr("inter-dive")} + crossoverCells(x.inter_dive));
    }
    page_.table(QStringList{tr("Field"), tr("Crossings of")} + crossoverHeader(), rows,
                {36, 26, 22, 28, 40, 28}, 8.5);
  }

  ReportPage& page_;
  const report::CampaignReportData& d_;
};

}  // namespace

void drawCampaignTables(ReportPage& page, const report::CampaignReportData& data) {
  CampaignTables(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
