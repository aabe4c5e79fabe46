// A day's work survives a restart: a project whose chain ran in the workstation is saved,
// closed and reopened, and shows the same calibration, processed samples, crossovers and grid
// without running anything; a changed setting makes Open name the stale step and what to run.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "MainWindow.hpp"
#include "ProjectSession.hpp"
#include "common/time.hpp"
#include "crossovers/CrossoverReviewWidget.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "project/staleness.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-session-restore-test");
  return Catch::Session().run(argc, argv);
}

namespace {

struct Products {
  Eigen::Matrix<double, 9, 1> params;
  std::size_t samples = 0, crossings = 0;
  int cols = 0, rows = 0;
  std::vector<double> grid_values;
};

Products productsOf(const MainWindow& window) {
  const auto& doc = *window.document();
  Products p;
  REQUIRE(doc.calibration());
  REQUIRE(doc.processed());
  REQUIRE(doc.grid());
  p.params = doc.calibration()->params.params.vector();
  p.samples = doc.processed()->processed.survey.size();
  const auto* table = doc.processed()->crossovers.find("anomaly");
  REQUIRE(table);
  p.crossings = table->result.crossings.size();
  p.cols = doc.grid()->cols;
  p.rows = doc.grid()->rows;
  p.grid_values = doc.grid()->values;
  return p;
}

void showAndWait(MainWindow& window) {
  window.setInteractive(false);
  window.resize(1600, 1000);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
}

template <typename Signal>
void runAndWait(MainWindow& window, Signal signal, const std::function<void()>& start) {
  QSignalSpy spy(&window, signal);
  start();
  REQUIRE(spy.wait(120000));
}

// Opens the project and waits until Open has reloaded what is current.
void reopen(MainWindow& window, const fs::path& project) {
  showAndWait(window);
  runAndWait(window, &MainWindow::productsRestored,
             [&] { REQUIRE(window.openProject(QString::fromStdString(project.string()))); });
}

void editProject(const fs::path& project,
                 const std::function<void(auvmag::project::Project&)>& edit) {
  auvmag::project::Project p = auvmag::project::readProject(project.string());
  edit(p);
  auvmag::project::writeProject(p, project.string());
}

}  // namespace

TEST_CASE("A reopened project shows the same products as before closing, without running them") {
  const fs::path dir = auvmag::testing::freshOutputDir("session_restore");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const fs::path project = dir / "survey.json";
  Products before;
  fs::file_time_type processed_written;
  {
    MainWindow window;
    showAndWait(window);
    runAndWait(window, &MainWindow::logLoaded, [&] {
      window.openFiles({QString::fromStdString((dir / "dive" / "log.csv").string())});
    });
    const auto& fom = dive.truth.foms.front();
    REQUIRE(
        window.document()->addFoms({{fom.start_s, fom.end_s}}, auvmag::widgets::FomOrigin::Picked));
    // The export dialogs propose out/ beside the log, under `auvmag run`'s names.
    const auto* session = window.findChild<auvmag::workstation::ProjectSession*>();
    REQUIRE(session);
    CHECK(session->outputs().grid == (dir / "dive" / "out" / "anomaly.tif").string());
    CHECK(session->outputs().processed == (dir / "dive" / "out" / "processed.csv").string());
    // The recovery question names whose work the autosave holds.
    window.autosaveNow();
    CHECK(window.recoveryQuestion().contains(QStringLiteral("the unsaved dive log.csv")));
    runAndWait(window, &MainWindow::calibrationFinished, [&] { window.fitCalibration(); });
    runAndWait(window, &MainWindow::processingFinished, [&] { window.processSurvey(); });
    runAndWait(window, &MainWindow::gridFinished, [&] { window.computeGrid(); });
    before = productsOf(window);
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
    CHECK_FALSE(window.hasRecoverableAutosave());
    for (const char* f : {"params.json", "processed.csv", "crossovers.csv",
                          "crossovers_summary.json", "anomaly.tif", "survey.gpkg", "run.json"})
      CHECK(fs::exists(dir / "out" / f));
    // Once saved, beside the project.
    CHECK(session->outputs().params == (dir / "out" / "params.json").string());
    processed_written = fs::last_write_time(dir / "out" / "processed.csv");
    // A second save finds the same products there and rewrites none of them.
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
    CHECK(fs::last_write_time(dir / "out" / "processed.csv") == processed_written);
  }
  CHECK(before.samples == dive.log.size());
  CHECK(before.crossings == 30);  // the preset's 10 tie-line × 3 line crossings

  {
    MainWindow window;
    reopen(window, project);
    const Products after = productsOf(window);
    for (int i = 0; i < 9; ++i) CHECK(after.params[i] == before.params[i]);
    CHECK(after.samples == before.samples);
    CHECK(after.crossings == before.crossings);
    REQUIRE(after.cols == before.cols);
    REQUIRE(after.rows == before.rows);
    std::size_t finite = 0;
    for (std::size_t i = 0; i < after.grid_values.size(); ++i) {
      const double a = after.grid_values[i], b = before.grid_values[i];
      CHECK(std::isnan(a) == std::isnan(b));
      if (std::isfinite(b)) {
        ++finite;
        CHECK(a == Approx(b).margin(1e-3));  // the GeoTIFF holds float32
      }
    }
    CHECK(finite > 1000);
    CHECK(window.productsNotice() ==
          QStringLiteral("Reloaded from out/: calibration, processing, grid"));
    CHECK_FALSE(window.document()->isModified());
    QApplication::processEvents();
    REQUIRE(window.grab().save(QString::fromStdString((dir / "reopened.png").string())));
  }

  // A coarser grid: the calibration and processing still reload, the grid is named stale.
  editProject(project, [](auvmag::project::Project& p) { p.grid.options.cell_m = 4.0; });
  {
    MainWindow window;
    reopen(window, project);
    CHECK(window.document()->calibration());
    CHECK(window.document()->processed());
    CHECK_FALSE(window.document()->grid());
    CHECK(window.productsNotice() ==
          QStringLiteral("Reloaded from out/: calibration, processing; grid settings changed "
                         "since anomaly.tif: grid again"));
  }

  // A calibration setting: nothing reloads, the calibration is named and what follows it.
  editProject(project, [](auvmag::project::Project& p) { p.calibration.fit.huber_nT = 2.5; });
  {
    MainWindow window;
    reopen(window, project);
    CHECK_FALSE(window.document()->calibration());
    CHECK_FALSE(window.document()->processed());
    CHECK(window.productsNotice().startsWith(
        QStringLiteral("Nothing reloaded from out/; calibration settings changed since "
                       "params.json: fit again; processed.csv was made from a stale "
                       "calibration: process again")));
  }
}

TEST_CASE("A levelled project reopens with anomaly_lev and names the median that bands the map") {
  // Issue 14's Sentry-like dive: 60 m over a 1,600 nT wreck, 120 × 80 m of lines.
  const fs::path dir = auvmag::testing::freshOutputDir("session_restore_levelling");
  auvmag::simulation::SimulationConfig config = auvmag::simulation::preset("sentry");
  config.survey.lines = 9;
  config.survey.line_length_m = 120;
  config.survey.line_spacing_m = 10;
  auvmag::simulation::setSurveyAltitude(config, 60);
  auvmag::simulation::scaleWreckPeak(config, 1600);
  const auto dive = auvmag::simulation::simulate(config, 1);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  const fs::path project = dir / "survey.json";
  std::ofstream(project) << R"({"logs": ["dive/log.csv"], "calibration": {"foms": [")"
                         << auvmag::formatIsoTime(fom.start_s, 3) << '/'
                         << auvmag::formatIsoTime(fom.end_s, 3)
                         << R"("], "accept_failed": true}, "levelling": {"model": "constant"},
    "outputs": {"dir": "out"}})";
  const auto run = auvmag::project::runProject(auvmag::project::readProject(project.string()));
  REQUIRE(run.levelling_warnings.size() == 1);

  MainWindow window;
  reopen(window, project);
  const auto processed = window.document()->processed();
  REQUIRE(processed);
  REQUIRE(processed->levelling.has_value());
  auto* review = window.crossoverWidget();
  // The same warning as `auvmag run`'s, above the crossings.
  CHECK(review->warningsText() ==
        QStringLiteral("Warning: ") + QString::fromStdString(run.levelling_warnings.front()));
  CHECK(review->warningsText().contains(QStringLiteral("grid anomaly_lev")));
  review->setCurrentField(QStringLiteral("anomaly_lev"));
  REQUIRE(review->currentField() == QStringLiteral("anomaly_lev"));
  CHECK(review->currentSummary().std_nT < 1.0);
  const fs::path shots = auvmag::testing::freshOutputDir("screenshots/session_restore_levelling");
  review->parentWidget()->raise();
  QApplication::processEvents();
  REQUIRE(window.grab().toImage().save(QString::fromStdString((shots / "levelling.png").string())));

  // Processing again in the window gives the same tables and warning, and a save writes the
  // corrections again.
  runAndWait(window, &MainWindow::processingFinished, [&] { window.processSurvey(); });
  CHECK(window.crossoverWidget()->warningsText() == review->warningsText());
  fs::remove(dir / "out" / "corrections.csv");
  REQUIRE(window.saveProject(QString::fromStdString(project.string())));
  CHECK(fs::exists(dir / "out" / "corrections.csv"));
}
