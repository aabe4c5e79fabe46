// widgets/render: the campaign report's PDF on a hand-made campaign
// (tests/campaign_report_fixture.hpp), read back with poppler's pdftotext: the pages, the
// dive list, each dive's Table 1 and the split Table 2 with their numbers, in English and in
// French.

#define CATCH_CONFIG_RUNNER
#include <QFile>
#include <QGuiApplication>
#include <QLocale>
#include <QProcess>
#include <QRegularExpression>
#include <QTranslator>
#include <catch2/catch.hpp>
#include <filesystem>

#include "campaign_report_fixture.hpp"
#include "render/ReportPdf.hpp"
#include "render/Translations.hpp"
#include "report/campaign_report.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

namespace {

// The page count from pdfinfo and the text of every page, its lines' spaces squeezed.
std::pair<int, QString> pdfText(const QString& path) {
  QProcess info;
  info.start(QStringLiteral("pdfinfo"), {path});
  REQUIRE(info.waitForFinished());
  const QRegularExpressionMatch pages =
      QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info.readAllStandardOutput());
  REQUIRE(pages.hasMatch());
  QProcess text;
  text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), path, QStringLiteral("-")});
  REQUIRE(text.waitForFinished());
  QString all = QString::fromUtf8(text.readAllStandardOutput());
  all.replace(QRegularExpression(QStringLiteral("[ \\t]+")), QStringLiteral(" "));
  return {pages.captured(1).toInt(), all};
}

auvmag::report::CampaignReportData handMadeData() {
  const auto [campaign, run] = auvmag::testing::handMadeCampaign();
  auvmag::report::CampaignReportData d = auvmag::report::campaignReport(campaign, run);
  d.software_version = "9.9.9";
  return d;
}

}  // namespace

TEST_CASE("renderCampaignReportPdf: dives, Tables 1 and 2, mosaic, levelling, warnings") {
  const fs::path dir = auvmag::testing::freshOutputDir("widgets_campaign_report");
  const QString path = QString::fromStdString((dir / "campaign.pdf").string());
  auvmag::widgets::renderCampaignReportPdf(handMadeData(), path);
  const auto [pages, text] = pdfText(path);
  // Summary and dives, tables, mosaic, tracks, levelling with the warnings.
  REQUIRE(pages == 5);
  REQUIRE(text.contains(QStringLiteral("Magnetic campaign QA report")));
  REQUIRE(text.contains(QStringLiteral("Golfe 2026")));
  REQUIRE(text.contains(QStringLiteral("own FoMs (1)")));
  REQUIRE(text.contains(QStringLiteral("from dive D01")));
  REQUIRE(text.contains(QStringLiteral("params file spring.json")));
  // D01's and D02's runs each fitted a FoM, but only D01's Table 1 shows it.
  REQUIRE(text.count(QStringLiteral("41.25 → 1.25")) == 1);
  REQUIRE(text.contains(QStringLiteral("82.50 → 2.50")));
  REQUIRE(text.contains(QStringLiteral("Calibrated with the parameters of dive D01")));
  // Table 2: all, intra-dive, inter-dive of anomaly.
  REQUIRE(text.contains(QStringLiteral("anomaly all 12 2.50 6.25 0.50")));
  REQUIRE(text.contains(QStringLiteral("intra-dive 7 1.75 4.50 0.25")));
  REQUIRE(text.contains(QStringLiteral("inter-dive 5 3.25 6.25 0.88")));
  REQUIRE(text.contains(QStringLiteral("Mosaic: anomaly_lev")));
  REQUIRE(text.contains(QStringLiteral("Dive tracks")));
  REQUIRE(text.contains(QStringLiteral("4.75 nT before, 0.62 nT after")));
  // A constant model: no drift column.
  REQUIRE(text.contains(QStringLiteral("D01 2 2 -0.75 3.00\n")));
  REQUIRE_FALSE(text.contains(QStringLiteral("|drift|")));
  REQUIRE(text.contains(QStringLiteral("D02: a gap of 12 s")));
  REQUIRE(text.contains(QStringLiteral("Campaign Merge D02/L1 crosses no other profile")));
  // Nothing but the report is left in the folder (no temporary file).
  REQUIRE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("renderCampaignReportPdf in French: the same numbers under French headings") {
  const fs::path dir = auvmag::testing::freshOutputDir("widgets_campaign_report_fr");
  const QString path = QString::fromStdString((dir / "campagne.pdf").string());
  REQUIRE(auvmag::widgets::installTranslators(*qApp, QLocale(QLocale::French)) ==
          QStringLiteral("fr"));
  auvmag::widgets::renderCampaignReportPdf(handMadeData(), path);
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) QCoreApplication::removeTranslator(t);
  const auto [pages, text] = pdfText(path);
  REQUIRE(pages == 5);
  REQUIRE(text.contains(QStringLiteral("Rapport qualité de la campagne magnétique")));
  REQUIRE(text.contains(QStringLiteral("Plongée D01")));
  REQUIRE(text.contains(QStringLiteral("anomaly tous 12 2.50 6.25 0.50")));
  REQUIRE(text.contains(QStringLiteral("intra-plongée 7 1.75 4.50 0.25")));
  REQUIRE(text.contains(QStringLiteral("inter-plongées 5 3.25 6.25 0.88")));
  REQUIRE_FALSE(text.contains(QStringLiteral("Magnetic campaign QA report")));
}
