#include <CLI/CLI.hpp>
#include <QByteArray>
#include <QGuiApplication>
#include <QString>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "project/project.hpp"
#include "render/ReportPdf.hpp"
#include "report/report.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {

Runner addReportVerb(CLI::App& app, const GlobalOptions& global) {
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app.add_option("PROJECT", *path, "Project file (JSON; see the README, \"Project files\")")
      ->required();
  app.add_option("--out", *out, "The PDF to write")->required();
  app.footer(
      "Runs the project's chain as `auvmag run` does (writing the same products) and writes the\n"
      "client QA report: settings, every calibration manoeuvre, parameters with uncertainties,\n"
      "stability and cross-validation, Tables 1 and 2, raw and calibrated anomaly maps, the\n"
      "processing chain and every warning.");
  return [path, out, &global] {
    // Refused before the chain runs, not after.
    const std::filesystem::path folder =
        std::filesystem::absolute(std::filesystem::path(*out)).parent_path();
    if (!std::filesystem::is_directory(folder)) {
      throw Error("cannot write " + *out + ": the folder " + folder.string() + " does not exist");
    }
    const project::Project p = project::readProject(*path);
    std::vector<NamedPath> outputs = project::projectOutputs(p);
    outputs.push_back({*out, "--out"});
    requireDistinctPaths(project::projectInputs(p), outputs);
    TerminalProgress bar(global.quiet);
    // The chain is most of the work; drawing the pages is the last few per cent.
    const Progress chain = stageProgress(&bar.progress(), 0, 0.95);
    const report::ReportData data = report::buildReport(p, &chain);
    bar.progress().update(0.95, "writing the report");
    // Only this verb needs Qt (fonts, QPainter); offscreen so it runs without a display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "auvmag";
    static char* argv[] = {name, nullptr};
    const QGuiApplication qt(argc, argv);
    widgets::renderReportPdf(data, QString::fromStdString(*out));
    // No progress check after the last file is written: a signal then has nothing to cancel.
    bar.finish();
    for (const auto& w : data.warnings) std::fprintf(stderr, "warning: %s\n", w.text.c_str());
    for (const auto& f : data.written) std::printf("wrote %s\n", f.c_str());
    std::printf("wrote %s\n", out->c_str());
  };
}

}  // namespace auvmag::cli
