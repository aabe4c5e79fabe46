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
#include "project/project.hpp"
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
