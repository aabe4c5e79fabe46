// The workstation on a day-long dive (770,316 samples, 95 MB of CSV), against issue 13's
// targets: opening it and drawing every view on screen (< 3 s), a pan or zoom frame of the time
// series and of the map (< 16 ms), the grid in the window's job within 1.2 x `auvmag grid` on the
// same processed data, and < 500 MB resident after the whole chain (fit, process, crossovers,
// grid). The peers, timed in the same run on the same files: `auvmag info` (reads and
// summarises the log, draws nothing) and `auvmag grid`.

#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTest>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "MainWindow.hpp"
#include "ScriptedRun.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

namespace {

using auvmag::workstation::processMemoryMB;

const fs::path& dayProject() {
  static const fs::path path =
      auvmag::testing::writeDayLongProject(fs::path(AUVMAG_BENCH_WORK_DIR) / "workstation_day");
  return path;
}

const std::string& dayLog() {
  static const std::string path = (dayProject().parent_path() / "log.csv").string();
  return path;
}

// Seconds `auvmag ARGS` takes, or -1 when it fails.
double cliSeconds(const QStringList& arguments) {
  QElapsedTimer clock;
  clock.start();
  QProcess cli;
  cli.start(QStringLiteral(AUVMAG_CLI), arguments);
  cli.waitForFinished(600000);
  const double seconds = clock.nsecsElapsed() * 1e-9;
  return cli.exitStatus() == QProcess::NormalExit && cli.exitCode() == 0 ? seconds : -1;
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
  if (empty_MB) *empty_MB = processMemoryMB("VmRSS");
  QSignalSpy loaded(window.get(), &MainWindow::logLoaded);
  QElapsedTimer clock;
  clock.start();
  window->openFiles({QString::fromStdString(dayLog())});
  loaded.wait(120000);
  drawAll(*window);
  if (seconds) *seconds = clock.nsecsElapsed() * 1e-9;
  return window;
}

// The whole chain as `--screenshot` runs it (open, draw, fit, process with crossovers, grid, in
// the window's jobs), then `auvmag grid` on the processed.csv the window exports, with the
// same cell and method. The peak is reset first (/proc/self/clear_refs), so it is the chain's.
void BM_ChainAndGrid(benchmark::State& state) {
  const fs::path dir = dayProject().parent_path();
  for (auto _ : state) {
    std::ofstream("/proc/self/clear_refs") << "5";
    MainWindow window;
    window.setInteractive(false);
    window.resize(1600, 1000);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) state.SkipWithError("no window");
    const auto t = auvmag::workstation::runScripted(
        window, {QString::fromStdString(dayProject().string())}, QString());
    state.SetIterationTime(t.load_s + t.chain_s);
    state.counters["load_s"] = t.load_s;
    state.counters["first_draw_s"] = t.first_draw_s;
    state.counters["fit_s"] = t.fit_s;
    state.counters["process_s"] = t.process_s;
    state.counters["grid_s"] = t.grid_s;
    state.counters["rss_MB"] = t.rss_MB;
    state.counters["peak_MB"] = t.peak_rss_MB;

    const QString processed = QString::fromStdString((dir / "bench_processed.csv").string());
    if (!window.exportProcessedCsv(processed)) state.SkipWithError("export failed");
    const auto& grid = window.document()->settings().grid;
    const double cli_s = cliSeconds(
        {QStringLiteral("-q"), QStringLiteral("grid"), processed, QStringLiteral("--field"),
         QString::fromStdString(grid.field), QStringLiteral("--cell"),
         QString::number(grid.options.cell_m, 'g', 17), QStringLiteral("--method"),
         QString::fromStdString(auvmag::gridding::methodName(grid.options.method)),
         QStringLiteral("--out"), QString::fromStdString((dir / "bench_grid.tif").string())});
    if (cli_s < 0) state.SkipWithError("auvmag grid failed");
    state.counters["cli_grid_s"] = cli_s;
    state.counters["x_cli_grid"] = t.grid_s / cli_s;
  }
}
BENCHMARK(BM_ChainAndGrid)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_OpenAndDraw(benchmark::State& state) {
  dayLog();
  state.counters["base_MB"] = processMemoryMB("VmRSS");
  double samples = 0, total_s = 0;
  bool first = true;
  for (auto _ : state) {
    double seconds = 0, empty_MB = 0;
    auto window = openWindow(&seconds, &empty_MB);
    state.SetIterationTime(seconds);
    total_s += seconds;
    samples = static_cast<double>(window->log()->size());
    if (first) {  // the process has held one dive only: what a user's session costs
      state.counters["empty_window_MB"] = empty_MB;
      state.counters["rss_MB"] = processMemoryMB("VmRSS");
      state.counters["dive_MB"] = processMemoryMB("VmRSS") - empty_MB;
      state.counters["peak_MB"] = processMemoryMB("VmHWM");
      first = false;
    }
  }
  state.counters["samples"] = samples;
  state.counters["file_MB"] = fs::file_size(dayLog()) / 1048576.0;
  // The peer in the same run, so that a busy machine slows both.
  const double cli_s = cliSeconds({QStringLiteral("info"), QString::fromStdString(dayLog())});
  state.counters["cli_info_s"] = cli_s;
  state.counters["x_cli_info"] = total_s / static_cast<double>(state.iterations()) / cli_s;
}
BENCHMARK(BM_OpenAndDraw)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Peer_CliInfo(benchmark::State& state) {
  for (auto _ : state) {
    const double seconds = cliSeconds({QStringLiteral("info"), QString::fromStdString(dayLog())});
    if (seconds < 0) state.SkipWithError("auvmag info failed");
    state.SetIterationTime(std::max(seconds, 0.0));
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

// One map frame after a pan of 2 % of the view, at the whole track (arg 1), 10 x (10) and
// 100 x (100) zoom, drawn and read back (renderImage(): what a frame costs at most).
void mapFrames(benchmark::State& state, MainWindow& window) {
  auvmag::widgets::TrackMapView* map = window.trackView();
  if (!map->isVisible()) state.SkipWithError("the map is not on screen");
  map->resetCamera();
  vtkCamera* camera = map->renderer()->GetActiveCamera();
  camera->Zoom(static_cast<double>(state.range(0)));
  double step = 0.02 * camera->GetParallelScale();
  int frames = 0;
  for (auto _ : state) {
    if (++frames % 50 == 0) step = -step;  // back and forth over the track
    double focal[3], position[3];
    camera->GetFocalPoint(focal);
    camera->GetPosition(position);
    camera->SetFocalPoint(focal[0] + step, focal[1], focal[2]);
    camera->SetPosition(position[0] + step, position[1], position[2]);
    benchmark::DoNotOptimize(map->renderImage());
  }
  map->resetCamera();
  state.counters["samples"] = static_cast<double>(window.log()->size());
}

void BM_MapFrame(benchmark::State& state) {
  if (!frame_window) frame_window = openWindow();
  mapFrames(state, *frame_window);
}
BENCHMARK(BM_MapFrame)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// The same frames over the whole chain's map: the grid under the track, crossovers over it.
std::unique_ptr<MainWindow> chain_window;

void BM_MapFrameWithGrid(benchmark::State& state) {
  if (!chain_window) {
    chain_window = std::make_unique<MainWindow>();
    chain_window->setInteractive(false);
    chain_window->resize(1600, 1000);
    chain_window->show();
    if (!QTest::qWaitForWindowExposed(chain_window.get())) state.SkipWithError("no window");
    auvmag::workstation::runScripted(*chain_window, {QString::fromStdString(dayProject().string())},
                                     QString());
  }
  if (!chain_window->trackView()->grid()) state.SkipWithError("the chain made no grid");
  mapFrames(state, *chain_window);
  // What the frames drew, to look at: the whole dive (arg 1) or a zoom into it.
  auvmag::widgets::TrackMapView* map = chain_window->trackView();
  map->renderer()->GetActiveCamera()->Zoom(static_cast<double>(state.range(0)));
  map->renderImage().save(QString::fromStdString(
      (dayProject().parent_path() / ("map_frame_x" + std::to_string(state.range(0)) + ".png"))
          .string()));
  map->resetCamera();
  state.counters["rss_MB"] = processMemoryMB("VmRSS");
}
BENCHMARK(BM_MapFrameWithGrid)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-bench");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  frame_window.reset();  // before the QApplication goes
  chain_window.reset();
  benchmark::Shutdown();
  return 0;
}
