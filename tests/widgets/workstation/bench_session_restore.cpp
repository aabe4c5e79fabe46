// A day's work reopened: the day-long dive (~770,000 samples) with the products `auvmag run`
// wrote in out/, opened as a project. Times the open until the current products are back in
// the window and drawn (the chain is not run again), the memory then, and a save that has to
// write every product (run.json removed) against one that finds them all current.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "MainWindow.hpp"
#include "ScriptedRun.hpp"
#include "calibration/fom_detect.hpp"
#include "io/dive_log.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "project/project.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

namespace {

// The project over the day-long dive, its first detected manoeuvre as the FoM, run once.
const fs::path& dayProject() {
  static const fs::path project = [] {
    const fs::path dir = fs::path(AUVMAG_BENCH_WORK_DIR) / "session_day";
    const fs::path log = fs::path(AUVMAG_BENCH_WORK_DIR) / "workstation_day" / "log.csv";
    auvmag::testing::writeDayLongDive(log);
    fs::create_directories(dir);
    const fs::path path = dir / "project.json";
    if (!fs::exists(dir / "out" / "run.json")) {
      auvmag::project::Project p;
      p.path = path.string();
      p.logs = {log.string()};
      p.outputs = auvmag::project::standardOutputs((dir / "out").string());
      const auto found = auvmag::calibration::detectFoms(auvmag::io::readDiveLog(p.logs, p.read));
      if (found.empty()) throw std::runtime_error("no manoeuvre in the day-long dive");
      p.calibration.foms = {found.front().interval};
      auvmag::project::writeProject(p, path.string());
      // In its own process, so that the window's memory is measured alone.
      QProcess run;
      run.start(QStringLiteral(AUVMAG_CLI), {QStringLiteral("-q"), QStringLiteral("run"),
                                             QString::fromStdString(path.string())});
      if (!run.waitForFinished(-1) || run.exitCode() != 0)
        throw std::runtime_error("auvmag run failed: " + run.readAllStandardError().toStdString());
    }
    return path;
  }();
  return project;
}

std::unique_ptr<MainWindow> reopen(double& seconds, double* load_s = nullptr) {
  auto window = std::make_unique<MainWindow>();
  window->setInteractive(false);
  window->resize(1600, 1000);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get()))
    throw std::runtime_error("the workstation window was never exposed: nothing to measure");
  QSignalSpy restored(window.get(), &MainWindow::productsRestored);
  QElapsedTimer clock;
  clock.start();
  QObject::connect(window.get(), &MainWindow::logLoaded, window.get(), [&clock, load_s] {
    if (load_s) *load_s = clock.nsecsElapsed() * 1e-9;
  });
  window->openProject(QString::fromStdString(dayProject().string()));
  if (!restored.wait(300000)) throw std::runtime_error("the products were never reloaded");
  window->timeSeries()->repaint();
  window->trackView()->renderImage();
  seconds = clock.nsecsElapsed() * 1e-9;
  if (!window->document()->grid()) throw std::runtime_error(window->productsNotice().toStdString());
  return window;
}

void BM_ReopenDayProject(benchmark::State& state) {
  dayProject();
  for (auto _ : state) {
    double seconds = 0, load_s = 0;
    auto window = reopen(seconds, &load_s);
    state.SetIterationTime(seconds);
    state.counters["log_loaded_s"] = load_s;
    state.counters["products_back_s"] = seconds - load_s;
    state.counters["rss_MB"] = auvmag::workstation::processMemoryMB("VmRSS");
    state.counters["peak_MB"] = auvmag::workstation::processMemoryMB("VmHWM");
    state.counters["samples"] = window->document()->processed()->processed.survey.size();
  }
}
BENCHMARK(BM_ReopenDayProject)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_SaveDayProject(benchmark::State& state) {
  double ignored = 0;
  auto window = reopen(ignored);
  const QString path = QString::fromStdString(dayProject().string());
  const fs::path manifest = dayProject().parent_path() / "out" / "run.json";
  for (auto _ : state) {
    // Without run.json nothing vouches for out/: every product is written again.
    if (state.range(0) == 1) fs::remove(manifest);
    QElapsedTimer clock;
    clock.start();
    if (!window->saveProject(path)) throw std::runtime_error("the save failed");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
  }
  state.SetLabel(state.range(0) == 1 ? "writes all products" : "all current, writes none");
}
BENCHMARK(BM_SaveDayProject)
    ->Arg(1)
    ->Arg(0)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-session-restore-bench");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
