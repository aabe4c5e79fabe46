// The report's first pages: what was surveyed, with what, when and where, and the settings run.

#include <QFileInfo>

#include "render/ReportChapters.hpp"
#include "render/ReportSummaryRows.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class TitleChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  TitleChapter(ReportPage& page, const report::ReportData& data) : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Summary"));
    page_.heading(tr("Magnetic survey QA report"), 20);
    page_.heading(qs(d_.survey_name), 14);
    page_.table({tr("Item"), tr("Value")}, summaryRows(), {45, 135}, 8.5);

    page_.heading(tr("Files"), 12);
    page_.paragraph(tr("What the run read and wrote, as run.json in the output folder lists them: "
                       "a copy is the same file when its SHA-256 (sha256sum) is the one here."),
                    8);
    std::vector<QStringList> files;
    for (const auto* list : {&d_.inputs, &d_.products}) {
      for (const project::ManifestFile& f : *list) {
        files.push_back({qs(f.file), QString::number(f.size_bytes), qs(f.sha256)});
      }
    }
    page_.table({tr("File"), tr("Bytes"), tr("SHA-256")}, files, {45, 22, 113}, 7.5);

    page_.heading(tr("Settings used"), 12);
    page_.paragraph(
        tr("Every key of the project file as it was run (paths relative to the project file)."), 8);
    std::vector<QStringList> settings;
    for (const auto& [key, value] : d_.settings) settings.push_back({qs(key), qs(value)});
    page_.table({tr("Setting"), tr("Value")}, settings, {60, 120}, 8);
  }

 private:
  std::vector<QStringList> summaryRows() const {
    std::vector<QStringList> rows;
    appendSurveyRows(rows, d_.project.survey, tr("not given in the project"));
    rows.push_back({tr("Project file"), QFileInfo(qs(d_.project_path)).fileName()});
    appendSpanRows(rows, summarySpan(d_));
    rows.push_back(extentRow(tr("Map extent (UTM, EPSG:%1)"), d_.calibrated_map.grid));
    rows.push_back({tr("Samples"), QString::number(d_.samples)});
    QStringList files;
    for (const auto& f : d_.log_files) files << QFileInfo(qs(f)).fileName();
    rows.push_back({tr("Sensor and navigation logs"), files.join(QStringLiteral("\n"))});
    rows.push_back(
        {tr("Calibration model"), tr("Olsen 9-parameter scalar calibration (S, u, O) against %1")
                                      .arg(qs(d_.params.reference))});
    rows.push_back({tr("Calibration manoeuvres"), QString::number(d_.foms.size())});
    appendProvenanceRows(rows, d_.software_version);
    return rows;
  }

  ReportPage& page_;
  const report::ReportData& d_;
};

}  // namespace

void drawTitleChapter(ReportPage& page, const report::ReportData& data) {
  TitleChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
