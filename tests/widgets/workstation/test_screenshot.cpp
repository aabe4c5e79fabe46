// `auvmag-workstation --screenshot FILE [--size WxH] PROJECT_OR_LOG`, run as a script runs it:
// a small simulated project goes through load, fit, process and grid, the PNG has the window's
// size and the timings on stdout are numbers that add up; a wrong input exits 1, writing nothing.

#define CATCH_CONFIG_RUNNER
#include <QCoreApplication>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/time.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

namespace {

struct Run {
  int exit_code = -1;
  QString out, err;
};

// The user's settings, recent files and autosave stay out of it: XDG folders in `dir`.
Run runWorkstation(const fs::path& dir, const QStringList& arguments) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* key : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
    env.insert(QString::fromLatin1(key), QString::fromStdString((dir / "xdg").string()));
  env.insert(QStringLiteral("LANG"), QStringLiteral("C.UTF-8"));
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(AUVMAG_WORKSTATION), arguments);
  REQUIRE(p.waitForFinished(240000));
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

// `key=value` lines → numbers; a value that is not one fails the test.
std::map<std::string, double> timings(const QString& out) {
  std::map<std::string, double> values;
  for (const QString& line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^([a-z_A-Z]+)=(.*)$")).match(line);
    INFO(line.toStdString());
    REQUIRE(m.hasMatch());
    bool ok = false;
    values[m.captured(1).toStdString()] = m.captured(2).toDouble(&ok);
    REQUIRE(ok);
  }
  return values;
}

struct Project {
  fs::path dir, json;
};

const Project& nemosensProject() {
  static const Project project = [] {
    Project p;
    p.dir = auvmag::testing::freshOutputDir("workstation_screenshot/project");
    const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 5);
    auvmag::simulation::writeSimulation(dive, p.dir.string());
    const auto& fom = dive.truth.foms.front();
    p.json = p.dir / "project.json";
    std::ofstream(p.json) << R"({"logs": ["log.csv"], "calibration": {"foms": [")"
                          << auvmag::formatIsoTime(fom.start_s) << '/'
                          << auvmag::formatIsoTime(fom.end_s) << R"("]}})";
    return p;
  }();
  return project;
}

}  // namespace

TEST_CASE("--screenshot runs a project's chain and saves the window at the size asked") {
  const Project& project = nemosensProject();
  const fs::path png = project.dir / "window.png";
  const Run run = runWorkstation(
      project.dir, {QStringLiteral("--screenshot"), QString::fromStdString(png.string()),
                    QStringLiteral("--size"), QStringLiteral("1400x1000"),
                    QString::fromStdString(project.json.string())});
  INFO(run.err.toStdString());
  REQUIRE(run.exit_code == 0);
  const QImage image(QString::fromStdString(png.string()));
  REQUIRE(!image.isNull());
  CHECK(image.width() == 1400);
  CHECK(image.height() == 1000);
  CHECK(!fs::exists(png.string() + ".tmp"));

  const auto t = timings(run.out);
  for (const char* key : {"load_s", "first_draw_s", "fit_s", "process_s", "grid_s", "chain_s",
                          "rss_MB", "peak_rss_MB", "width", "height"}) {
    INFO(key);
    REQUIRE(t.count(key) == 1);
  }
  CHECK(t.at("width") == 1400);
  CHECK(t.at("height") == 1000);
  CHECK(t.at("load_s") > 0);
  CHECK(t.at("first_draw_s") >= t.at("load_s"));
  // The project has a FoM: every step ran, and the chain is their sum (3 decimals each).
  CHECK(t.at("fit_s") > 0);
  CHECK(t.at("process_s") > 0);
  CHECK(t.at("grid_s") > 0);
  CHECK(std::abs(t.at("chain_s") - (t.at("fit_s") + t.at("process_s") + t.at("grid_s"))) < 0.003);
  // An empty window alone is ~200 MB; a machine's memory is the most it can be.
  CHECK(t.at("rss_MB") > 50);
  CHECK(t.at("peak_rss_MB") >= t.at("rss_MB"));
  CHECK(t.at("peak_rss_MB") < 16384);
}

TEST_CASE("--screenshot of a log that is not there exits 1 with a message and writes no PNG") {
  const fs::path dir = auvmag::testing::freshOutputDir("workstation_screenshot/missing");
  const fs::path png = dir / "window.png";
  const Run run =
      runWorkstation(dir, {QStringLiteral("--screenshot"), QString::fromStdString(png.string()),
                           QString::fromStdString((dir / "absent.csv").string())});
  CHECK(run.exit_code == 1);
  CHECK(run.err.contains(QStringLiteral("absent.csv")));
  CHECK(run.out.isEmpty());
  CHECK(!fs::exists(png));
}

TEST_CASE("--screenshot refuses a --size that is not WIDTHxHEIGHT") {
  const fs::path dir = auvmag::testing::freshOutputDir("workstation_screenshot/size");
  const Run run = runWorkstation(
      dir, {QStringLiteral("--screenshot"), QString::fromStdString((dir / "w.png").string()),
            QStringLiteral("--size"), QStringLiteral("large"),
            QString::fromStdString(nemosensProject().json.string())});
  CHECK(run.exit_code == 1);
  CHECK(run.err.contains(QStringLiteral("WIDTHxHEIGHT")));
  CHECK(!fs::exists(dir / "w.png"));
}
