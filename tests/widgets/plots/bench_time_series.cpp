// TimeSeriesView at dive scale: 750,000 samples at 10 Hz (~21 h), 10 series in 7 panels, widget
// 1600×900. Measures building the decimators, one pan/zoom frame at full, 10 % and 1 % views,
// and the naive peer (QPainter::drawPolyline of every visible point) with their ratio.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPolygonF>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "display/min_max_decimator.hpp"
#include "plots/TimeSeriesView.hpp"
#include "render/SeriesPalette.hpp"

namespace {

using auvmag::display::MinMaxDecimator;
using auvmag::widgets::TimeSeriesView;

constexpr std::size_t kSamples = 750000;
constexpr int kSeries = 10;
constexpr int kPanels = 7;
constexpr double kT0 = 1781000000.0;

struct Data {
  std::shared_ptr<std::vector<double>> time_s;
  std::vector<std::shared_ptr<std::vector<double>>> values;
  std::vector<int> panel_of;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    out.time_s = std::make_shared<std::vector<double>>(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i)
      (*out.time_s)[i] = kT0 + 0.1 * static_cast<double>(i);
    std::mt19937_64 rng(42);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int s = 0; s < kSeries; ++s) {
      auto v = std::make_shared<std::vector<double>>(kSamples);
      double walk = 0;
      for (std::size_t i = 0; i < kSamples; ++i) {
        walk += 0.05 * noise(rng);
        (*v)[i] =
            100 * s + 20 * std::sin(static_cast<double>(i) / (500.0 + 37 * s)) + walk + noise(rng);
      }
      const std::size_t gap_start = 200000 + 1000 * static_cast<std::size_t>(s);
      for (std::size_t i = gap_start; i < gap_start + 3000; ++i)
        (*v)[i] = std::numeric_limits<double>::quiet_NaN();
      out.values.push_back(v);
      // Panels 0, 2 and 5 hold two series each, like TMI, attitude and depth/altitude.
      static constexpr int kPanelOf[kSeries] = {0, 0, 0, 1, 2, 3, 3, 4, 5, 6};
      out.panel_of.push_back(kPanelOf[s]);
    }
    return out;
  }();
  return d;
}

// Never deleted: a widget must not outlive the QApplication, which main() destroys first.
TimeSeriesView& view() {
  static TimeSeriesView* v = [] {
    auto* w = new TimeSeriesView;
    w->resize(1600, 900);
    for (int p = 0; p < kPanels; ++p)
      w->addPanel(QStringLiteral("Panel %1").arg(p), QStringLiteral("u"));
    const Data& d = data();
    for (int s = 0; s < kSeries; ++s)
      w->addSeries(d.panel_of[static_cast<std::size_t>(s)], QStringLiteral("series %1").arg(s),
                   d.time_s, d.values[static_cast<std::size_t>(s)], auvmag::widgets::okabeIto(s));
    return w;
  }();
  return *v;
}

QImage& frame() {
  static QImage image(1600, 900, QImage::Format_ARGB32_Premultiplied);
  return image;
}

/// Shows `fraction` of the data, panned differently each call so every frame is a real pan.
void renderFrame(double fraction, int step) {
  TimeSeriesView& w = view();
  const auto [d0, d1] = w.dataTimeRange();
  const double span_s = (d1 - d0) * fraction;
  // Centred, then panned by a different 0.5 % … 5 % of the span each frame (never a repeat of
  // the previous frame, so nothing is reused).
  const double pan_s = span_s * 0.005 * (step % 20 - 10 + (step % 20 >= 10 ? 1 : 0));
  const double start_s = d0 + 0.5 * (d1 - d0 - span_s) + pan_s;
  w.setTimeRange(start_s, start_s + span_s);
  w.render(&frame());
}

void BM_BuildDecimators(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    // All alive at once, as in the view.
    std::vector<MinMaxDecimator> decimators;
    decimators.reserve(d.values.size());
    for (const auto& v : d.values) decimators.emplace_back(*v);
    benchmark::DoNotOptimize(decimators.data());
  }
  state.counters["series"] = kSeries;
  state.counters["samples"] = kSamples;
}
BENCHMARK(BM_BuildDecimators)->Unit(benchmark::kMillisecond);

// addSeries as the workstation calls it: validates the times, takes the median interval of the
// shared time vector once and builds the decimator.
void BM_AddAllSeries(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    TimeSeriesView w;
    for (int p = 0; p < kPanels; ++p) w.addPanel(QStringLiteral("P"), QString());
    for (int s = 0; s < kSeries; ++s)
      w.addSeries(d.panel_of[static_cast<std::size_t>(s)], QStringLiteral("s"), d.time_s,
                  d.values[static_cast<std::size_t>(s)], Qt::black);
    benchmark::DoNotOptimize(w.seriesCount());
  }
}
BENCHMARK(BM_AddAllSeries)->Unit(benchmark::kMillisecond);

void BM_Frame(benchmark::State& state) {
  const double fraction = static_cast<double>(state.range(0)) / 1000.0;
  view();
  int step = 0;
  for (auto _ : state) renderFrame(fraction, step++);
  const auto [t0, t1] = view().timeRange();
  state.counters["view_percent"] = fraction * 100;
  state.counters["visible_samples_per_series"] = (t1 - t0) * 10.0;
}
BENCHMARK(BM_Frame)->Arg(1000)->Arg(100)->Arg(10)->Unit(benchmark::kMillisecond);

// A zoom step about the middle (0.8× then back), so every frame decimates afresh.
void BM_ZoomFrame(benchmark::State& state) {
  TimeSeriesView& w = view();
  w.resetView();
  const auto [d0, d1] = w.dataTimeRange();
  const double mid_s = 0.5 * (d0 + d1);
  const double full_s = d1 - d0;
  int step = 0;
  for (auto _ : state) {
    const double span_s = full_s * (step++ % 2 == 0 ? 0.8 : 1.0);
    w.setTimeRange(mid_s - span_s / 2, mid_s + span_s / 2);
    w.render(&frame());
  }
}
BENCHMARK(BM_ZoomFrame)->Unit(benchmark::kMillisecond);

// A repaint with an unchanged view (the cursor moved on the map): the columns are reused.
void BM_CursorRepaint(benchmark::State& state) {
  TimeSeriesView& w = view();
  w.resetView();
  const auto [d0, d1] = w.dataTimeRange();
  int step = 0;
  for (auto _ : state) {
    w.setCursorTime(d0 + (d1 - d0) * (step++ % 100) / 100.0);
    w.render(&frame());
  }
  w.setCursorTime(std::numeric_limits<double>::quiet_NaN());
}
BENCHMARK(BM_CursorRepaint)->Unit(benchmark::kMillisecond);

// The peer: every visible point of every series through QPainter::drawPolyline, at full view,
// in the same panels. The decimated full-view frame is timed in the same run for the ratio.
void BM_NaivePolylineFullView(benchmark::State& state) {
  TimeSeriesView& w = view();
  const Data& d = data();
  w.resetView();
  const auto [t0, t1] = w.timeRange();

  using clock = std::chrono::steady_clock;
  constexpr int kDecimatedFrames = 30;
  const auto begin = clock::now();
  for (int i = 0; i < kDecimatedFrames; ++i) renderFrame(1.0, i);
  const double decimated_ms =
      std::chrono::duration<double, std::milli>(clock::now() - begin).count() / kDecimatedFrames;
  w.setTimeRange(t0, t1);

  QImage& image = frame();
  double naive_total_ms = 0;
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto start = clock::now();
    image.fill(Qt::white);
    QPainter painter(&image);
    for (int s = 0; s < kSeries; ++s) {
      const int panel = d.panel_of[static_cast<std::size_t>(s)];
      const QRectF r = w.panelRect(panel);
      const auto [lo, hi] = w.valueRange(panel);
      const double x_scale = r.width() / (t1 - t0);
      const double y_scale = r.height() / (hi - lo);
      const std::vector<double>& t = *d.time_s;
      const std::vector<double>& v = *d.values[static_cast<std::size_t>(s)];
      painter.setClipRect(r);
      painter.setPen(QPen(auvmag::widgets::okabeIto(s), 1));
      QPolygonF line;
      line.reserve(static_cast<qsizetype>(t.size()));
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(v[i])) {
          if (line.size() > 1) painter.drawPolyline(line);
          line.clear();
          continue;
        }
        line.append(QPointF(r.left() + (t[i] - t0) * x_scale, r.bottom() - (v[i] - lo) * y_scale));
      }
      if (line.size() > 1) painter.drawPolyline(line);
    }
    painter.end();
    naive_total_ms += std::chrono::duration<double, std::milli>(clock::now() - start).count();
    ++frames;
  }
  const double naive_ms = naive_total_ms / static_cast<double>(frames);
  state.counters["naive_ms"] = naive_ms;
  state.counters["decimated_ms"] = decimated_ms;
  state.counters["naive_over_decimated"] = naive_ms / decimated_ms;
}
BENCHMARK(BM_NaivePolylineFullView)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
