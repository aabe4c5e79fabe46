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
#include <stdexcept>

#include "MainWindow.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

namespace {

const std::string& dayLog() {
  static const std::string path = [] {
    const fs::path log = fs::path(AUVMAG_BENCH_WORK_DIR) / "workstation_day" / "log.csv";
    auvmag::testing::writeDayLongDive(log);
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

std::unique_ptr<MainWindow> openWindow(double* seconds = nullptr, double* empty_MB = nullptr) {
  auto window = std::make_unique<MainWindow>();
  window->setInteractive(false);
  window->resize(1600, 1000);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) {
    throw std::runtime_error("the workstation window was never exposed: nothing to measure");
  }
  drawAll(*window);
  if (empty_MB) *empty_MB = statusMB("VmRSS");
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
    double seconds = 0, empty_MB = 0;
    auto window = openWindow(&seconds, &empty_MB);
    state.SetIterationTime(seconds);
    samples = static_cast<double>(window->log()->size());
    if (first) {  // the process has held one dive only: what a user's session costs
      state.counters["empty_window_MB"] = empty_MB;
      state.counters["rss_MB"] = statusMB("VmRSS");
      state.counters["dive_MB"] = statusMB("VmRSS") - empty_MB;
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
    cli.start(QStringLiteral(AUVMAG_CLI),
              {QStringLiteral("info"), QString::fromStdString(dayLog())});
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
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-bench");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  frame_window.reset();  // before the QApplication goes
  benchmark::Shutdown();
  return 0;
}
