#include "render/ReportPdf.hpp"

#include <QCoreApplication>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>

#include "common/error.hpp"
#include "render/CampaignChapters.hpp"
#include "render/ReportChapters.hpp"
#include "render/ReportPage.hpp"

namespace auvmag::widgets {
namespace report_pdf {
namespace {

void drawReport(const report::ReportData& data, QPdfWriter& writer) {
  ReportPage page(writer, qs(data.survey_name), qs(data.software_version));
  drawTitleChapter(page, data);
  for (std::size_t i = 0; i < data.foms.size(); ++i) drawFomChapter(page, data, i);
  drawParametersChapter(page, data);
  drawStabilityChapter(page, data);
  drawTablesChapter(page, data);
  drawMapChapters(page, data);
  drawTargetChapter(page, data);
  drawChainChapter(page, data);
}

}  // namespace
}  // namespace report_pdf

namespace {

// Atomically: a temporary file renamed once every page is drawn.
template <typename Draw>
void writePdf(const QString& path, const QString& title, Draw draw) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throw Error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  }
  {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
    writer.setResolution(static_cast<int>(report_pdf::kDpi));
    writer.setTitle(title);
    writer.setCreator(QStringLiteral("auvmag " AUVMAG_VERSION));
    draw(writer);
  }
  if (!file.commit()) {
    throw Error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  }
}

}  // namespace

void renderReportPdf(const report::ReportData& data, const QString& path) {
  writePdf(path,
           QCoreApplication::translate("Report", "Magnetic survey QA report — %1")
               .arg(QString::fromStdString(data.survey_name)),
           [&](QPdfWriter& writer) { report_pdf::drawReport(data, writer); });
}

void renderCampaignReportPdf(const report::CampaignReportData& data, const QString& path) {
  writePdf(path,
           QCoreApplication::translate("Report", "Magnetic campaign QA report — %1")
               .arg(QString::fromStdString(data.survey_name)),
           [&](QPdfWriter& writer) {
             using namespace report_pdf;
             ReportPage page(writer, qs(data.survey_name), qs(data.software_version));
             drawCampaignSummary(page, data);
             drawCampaignTables(page, data);
             drawCampaignMosaic(page, data);
             drawCampaignLevellingAndWarnings(page, data);
           });
}

}  // namespace auvmag::widgets
