// The workstation on a day-long dive (~750,000 samples, 95 MB of CSV): opening it and drawing
// every view on screen (target < 3 s), a pan or zoom frame of the time series (target < 16 ms)
// and the process's memory once it is shown (target < 400 MB). The peer, timed in the same run
// on the same file: `auvmag info`, which reads and summarises the log and draws nothing.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTest>
#include <filesystem>
#include <fstream>
#include <memory>
#include <malloc.h>

#include "MainWindow.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

namespace {

const std::string& dayLog() {
  static const std::string path = [] {
    const fs::path dir = fs::path(AUVMAG_BENCH_WORK_DIR) / "workstation_day";
    const fs::path log = dir / "log.csv";
    if (!fs::exists(log)) {
      fs::create_directories(dir);
      auvmag::simulation::SimulationConfig config = auvmag::simulation::preset("nemosens");
      config.survey.lines = 60;
      config.survey.line_length_m = 1700;
      config.survey.tie_lines = 6;
      const auto dive = auvmag::simulation::simulate(config, 7);
      std::ofstream out(log);
      auvmag::simulation::writeLogCsv(dive, out);
    }
    return log.string();
  }();
  return path;
}

// kB → MB from /proc/self/status ("VmRSS", "VmHWM").
double statusMB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1024.0;
  }
  return 0;
}

// Draws what is on screen now: the time series' paint and the map's VTK render.
void drawAll(MainWindow& window) {
  window.timeSeries()->repaint();
  window.trackView()->renderImage();
}

std::unique_ptr<MainWindow> openWindow(double* seconds = nullptr) {
  auto window = std::make_unique<MainWindow>();
  window->setInteractive(false);
  window->resize(1600, 1000);
  window->show();
  QTest::qWaitForWindowExposed(window.get());
  QSignalSpy loaded(window.get(), &MainWindow::logLoaded);
  QElapsedTimer clock;
  clock.start();
  window->openFiles({QString::fromStdString(dayLog())});
  loaded.wait(120000);
  drawAll(*window);
  if (seconds) *seconds = clock.nsecsElapsed() * 1e-9;
  return window;
}

void BM_OpenAndDraw(benchmark::State& state) {
  dayLog();
  state.counters["base_MB"] = statusMB("VmRSS");
  double samples = 0;
  bool first = true;
  for (auto _ : state) {
    double seconds = 0;
    auto window = openWindow(&seconds);
    state.SetIterationTime(seconds);
    samples = static_cast<double>(window->log()->size());
    if (first) {  // the process has held one dive only: what a user's session costs
      state.counters["rss_MB"] = statusMB("VmRSS");
      malloc_trim(0);
      state.counters["trim_MB"] = statusMB("VmRSS");
      state.counters["peak_MB"] = statusMB("VmHWM");
      first = false;
    }
  }
  state.counters["samples"] = samples;
  state.counters["file_MB"] = fs::file_size(dayLog()) / 1048576.0;
}
BENCHMARK(BM_OpenAndDraw)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Peer_CliInfo(benchmark::State& state) {
  for (auto _ : state) {
    QElapsedTimer clock;
    clock.start();
    QProcess cli;
    cli.start(QStringLiteral(AUVMAG_CLI), {QStringLiteral("info"), QString::fromStdString(dayLog())});
    cli.waitForFinished(120000);
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
    if (cli.exitCode() != 0) state.SkipWithError("auvmag info failed");
  }
}
BENCHMARK(BM_Peer_CliInfo)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// One frame after a pan of 2 % of the span, at the whole dive (arg 1000), 10 % (100) and 1 % (10).
std::unique_ptr<MainWindow> frame_window;  // opened once for the frame benchmarks

void BM_TimeSeriesFrame(benchmark::State& state) {
  if (!frame_window) frame_window = openWindow();
  MainWindow* window = frame_window.get();
  auvmag::widgets::TimeSeriesView* ts = window->timeSeries();
  if (!ts->isVisible()) state.SkipWithError("the time series is not on screen");
  const auto [t0, t1] = ts->dataTimeRange();
  const double span = (t1 - t0) * state.range(0) / 1000.0;
  double start = t0;
  QImage frame(ts->size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    start += 0.02 * span;
    if (start + span > t1) start = t0;
    ts->setTimeRange(start, start + span);
    ts->render(&frame);
  }
  state.counters["visible_samples"] = window->log()->size() * state.range(0) / 1000.0;
}
BENCHMARK(BM_TimeSeriesFrame)->Arg(1000)->Arg(100)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(auvmag::widgets::VtkOpenGLWidget::vtkSurfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QStringLiteral("auvmag"));
  QApplication::setApplicationName(QStringLiteral("auvmag-workstation-bench"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  frame_window.reset();  // before the QApplication goes
  benchmark::Shutdown();
  return 0;
}
