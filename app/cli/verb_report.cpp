#include <CLI/CLI.hpp>
#include <QByteArray>
#include <QGuiApplication>
#include <QLocale>
#include <QString>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <system_error>

#include "common/error.hpp"
#include "project/campaign.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"
#include "render/ReportPdf.hpp"
#include "render/Translations.hpp"
#include "report/campaign_report.hpp"
#include "report/report.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

enum class ReportLanguage { English, French };

// POSIX precedence: LC_ALL, then LC_MESSAGES, then LANG; a translated language or English.
ReportLanguage systemLanguage() {
  for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
    const char* value = std::getenv(name);
    if (value == nullptr || *value == '\0') continue;
    return std::string(value).rfind("fr", 0) == 0 ? ReportLanguage::French
                                                  : ReportLanguage::English;
  }
  return ReportLanguage::English;
}

// The translator the workstation uses for the same strings (widgets/render/Translations).
void installLanguage(QGuiApplication& qt, ReportLanguage language) {
  if (language == ReportLanguage::English) return;
  if (widgets::installTranslators(qt, QLocale(QLocale::French)) != QLatin1String("fr")) {
    throw Error("no French translation (auvmag_fr.qm) in " +
                widgets::translationDirectories().join(QStringLiteral(", ")).toStdString() +
                "; reinstall auvmag or use --lang en");
  }
}

// Only this verb needs Qt (fonts, QPainter, the translator); offscreen, without a display.
std::unique_ptr<QGuiApplication> startQt(ReportLanguage language) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "auvmag";
  static char* argv[] = {name, nullptr};
  auto qt = std::make_unique<QGuiApplication>(argc, argv);
  installLanguage(*qt, language);
  return qt;
}

// Before the chain runs, so that a folder that cannot be made stops it at once.
void createParentFolder(const std::string& out) {
  const std::filesystem::path folder =
      std::filesystem::absolute(std::filesystem::path(out)).parent_path();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error("cannot create the folder " + folder.string() + ": " + ec.message());
}

// Every dive and the merge, as `auvmag run campaign.json` does, then the campaign's report.
void reportCampaign(const std::string& path, const std::string& out, ReportLanguage language,
                    unsigned threads, bool quiet) {
  const project::Campaign campaign = project::readCampaign(path);
  createParentFolder(out);
  const auto qt = startQt(language);
  TerminalProgress bar(quiet);
  const Progress chain = stageProgress(&bar.progress(), 0, 0.95);
  const project::CampaignReport run = project::runCampaign(campaign, threads, &chain);
  const report::CampaignReportData data = report::campaignReport(campaign, run);
  bar.progress().update(0.95, "writing the report");
  widgets::renderCampaignReportPdf(data, QString::fromStdString(out));
  bar.finish();
  for (const auto& dive : data.dives) {
    for (const auto& w : dive.warnings)
      std::fprintf(stderr, "warning: %s: %s\n", dive.name.c_str(), w.text.c_str());
  }
  for (const auto& w : data.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const auto& f : data.written) std::printf("wrote %s\n", f.c_str());
  std::printf("wrote %s\n", out.c_str());
}

}  // namespace

Runner addReportVerb(CLI::App& app, const GlobalOptions& global) {
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto language = std::make_shared<ReportLanguage>(systemLanguage());
  auto threads = std::make_shared<unsigned>(0);
  app.add_option("PROJECT", *path,
                 "Project or campaign file (JSON; see the README, \"Project files\", and "
                 "docs/campaign.md)")
      ->required();
  app.add_option("--out", *out, "The PDF to write (its folder is created)")->required();
  app.add_option("--lang", *language,
                 "The report's language: en or fr (default: the system locale, LC_ALL, "
                 "LC_MESSAGES or LANG; English when not French)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, ReportLanguage>{
          {"en", ReportLanguage::English}, {"fr", ReportLanguage::French}}));
  app.add_option("--threads", *threads, "Campaign: dives run at once (default 0: as many as cores)")
      ->check(CLI::Range(0u, 1024u));
  app.footer(
      "Runs the project's chain as `auvmag run` does (writing the same products) and writes the\n"
      "client QA report: settings, every calibration manoeuvre, parameters with uncertainties,\n"
      "stability and cross-validation, Tables 1 and 2, raw and calibrated anomaly maps, the\n"
      "processing chain and every warning. Prints every file it wrote. A campaign (a file\n"
      "with \"dives\") runs as `auvmag run campaign.json` does and its report has the dives,\n"
      "each dive's Table 1, Table 2 split into intra- and inter-dive crossings, the mosaic\n"
      "with the dives' tracks, the levelling corrections by dive and every warning.");
  return [path, out, language, threads, &global] {
    if (project::isCampaignFile(*path)) {
      reportCampaign(*path, *out, *language, *threads, global.quiet);
      return;
    }
    if (*threads != 0) {
      throw UsageError("--threads is for a campaign file (one with \"dives\"), and " + *path +
                       " is a project");
    }
    const project::Project p = project::readProject(*path);
    std::vector<NamedPath> outputs = project::projectOutputs(p);
    outputs.push_back({*out, "--out"});
    requireDistinctPaths(project::projectInputs(p), outputs);
    createParentFolder(*out);
    const auto qt = startQt(*language);
    TerminalProgress bar(global.quiet);
    // The chain is most of the work; drawing the pages is the last few per cent.
    const Progress chain = stageProgress(&bar.progress(), 0, 0.95);
    const report::ReportData data = report::buildReport(p, &chain);
    bar.progress().update(0.95, "writing the report");
    widgets::renderReportPdf(data, QString::fromStdString(*out));
    // No progress check after the last file is written: a signal then has nothing to cancel.
    bar.finish();
    for (const auto& w : data.warnings) std::fprintf(stderr, "warning: %s\n", w.text.c_str());
    for (const auto& f : data.written) std::printf("wrote %s\n", f.c_str());
    std::printf("wrote %s\n", project::manifestPath(p).c_str());
    std::printf("wrote %s\n", out->c_str());
  };
}

}  // namespace auvmag::cli
