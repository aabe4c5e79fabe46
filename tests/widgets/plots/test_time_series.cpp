// widgets/plots: TimeSeriesView maps time/pixels, pans, zooms, selects and draws the series where
// the numbers say it should be (its decimation is tested in tests/core/display).

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "common/units.hpp"
#include "plots/TimeSeriesView.hpp"
#include "render/SeriesPalette.hpp"
#include "test_output.hpp"
#include "test_series.hpp"

using auvmag::testing::sine;
using auvmag::testing::times;
using auvmag::widgets::seriesColour;
using auvmag::widgets::SeriesRole;
using auvmag::widgets::TimeSeriesView;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kT0 = auvmag::testing::kSeriesT0_s;

bool isColour(QRgb pixel, const QColor& c) {
  return qRed(pixel) == c.red() && qGreen(pixel) == c.green() && qBlue(pixel) == c.blue();
}

QImage render(TimeSeriesView& view) {
  QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  view.render(&image);
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

TEST_CASE("TimeSeriesView time/pixel mapping, ranges and autoscale") {
  TimeSeriesView view;
  view.resize(1000, 600);
  const int p0 = view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  const int p1 = view.addPanel(QStringLiteral("Depth"), QStringLiteral("m"));
  CHECK(view.panelCount() == 2);
  const auto t = times(6000, 10.0);  // 600 s
  const auto v = sine(*t, 100.0, 50.0, 48000.0);
  const int s0 = view.addSeries(p0, QStringLiteral("F"), t, v, QColor(200, 0, 0));
  view.addSeries(p1, QStringLiteral("depth"), t, sine(*t, 600.0, 10.0, 100.0), QColor(0, 0, 200));
  CHECK(view.seriesCount() == 2);
  CHECK(s0 == 0);
  // The first series shows the whole data range.
  CHECK(view.timeRange().first == kT0);
  CHECK(view.timeRange().second == t->back());
  CHECK(view.dataTimeRange().second == t->back());

  view.setTimeRange(kT0 + 100, kT0 + 160);
  for (double x : {view.panelRect(0).left(), 333.3, view.panelRect(0).right()})
    CHECK(view.xForTime(view.timeAtX(x)) == Approx(x).margin(1e-6));
  CHECK(view.timeAtX(view.panelRect(0).left()) == Approx(kT0 + 100).margin(1e-6));
  CHECK(view.timeAtX(view.panelRect(0).right()) == Approx(kT0 + 160).margin(1e-6));
  CHECK(view.timeAxisRect().left() == view.panelRect(1).left());
  CHECK(view.timeAxisRect().top() >= view.panelRect(1).bottom());
  CHECK(view.panelRect(0).bottom() < view.panelRect(1).top());

  view.centreOn(kT0 + 300);
  CHECK(view.timeRange().first == Approx(kT0 + 270));
  CHECK(view.timeRange().second == Approx(kT0 + 330));

  view.setTimeRange(kT0 + 10, kT0 + 10.1);  // below the 0.5 s minimum: widened about the middle
  CHECK(view.timeRange().second - view.timeRange().first == Approx(0.5));
  CHECK(0.5 * (view.timeRange().first + view.timeRange().second) == Approx(kT0 + 10.05));

  // Autoscale over the visible samples, 5 % margin: one full period in view spans ±50 nT.
  view.setTimeRange(kT0, kT0 + 100);
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t->size(); ++i)
    if ((*t)[i] <= kT0 + 100) lo = std::min(lo, (*v)[i]), hi = std::max(hi, (*v)[i]);
  const auto [y0, y1] = view.valueRange(p0);
  CHECK(y0 == Approx(lo - 0.05 * (hi - lo)));
  CHECK(y1 == Approx(hi + 0.05 * (hi - lo)));
  view.setValueRange(p0, 47000, 49000);
  CHECK(view.valueRange(p0).first == 47000);
  view.resetView();
  CHECK(view.valueRange(p0).first == Approx(lo - 0.05 * (hi - lo)));
  CHECK(view.timeRange().first == kT0);
  CHECK(view.timeRange().second == t->back());

  // A live preview replaces the values (NaN outside its range); hidden series do not autoscale.
  auto preview = std::make_shared<std::vector<double>>(t->size(), kNaN);
  for (std::size_t i = 0; i < 1000; ++i) (*preview)[i] = 47000.0 + static_cast<double>(i % 7);
  view.setSeriesValues(s0, preview);
  CHECK(view.valueRange(p0).first == Approx(47000 - 0.05 * 6));
  CHECK(view.valueRange(p0).second == Approx(47006 + 0.05 * 6));
  view.setSeriesVisible(s0, false);
  CHECK(view.valueRange(p0) == std::make_pair(0.0, 1.0));  // nothing visible in the panel
  view.setSeriesVisible(s0, true);

  CHECK_THROWS_AS(view.addSeries(5, QStringLiteral("x"), t, v, Qt::red), std::invalid_argument);
  CHECK_THROWS_AS(view.setSeriesValues(0, std::make_shared<std::vector<double>>(3, 1.0)),
                  std::invalid_argument);
  auto backwards = std::make_shared<std::vector<double>>(std::vector<double>{3, 2, 1});
  CHECK_THROWS_AS(view.addSeries(0, QStringLiteral("x"), backwards,
                                 std::make_shared<std::vector<double>>(3, 1.0), Qt::red),
                  std::invalid_argument);
  view.clear();
  CHECK(view.panelCount() == 0);
  CHECK(view.seriesCount() == 0);
  CHECK(std::isnan(view.dataTimeRange().first));
}

TEST_CASE("TimeSeriesView mouse: select on the ruler, pan, wheel zoom, interval click") {
  TimeSeriesView view;
  view.resize(1000, 500);
  view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  const auto t = times(6000, 10.0);
  view.addSeries(0, QStringLiteral("F"), t, sine(*t, 100.0), QColor(200, 0, 0));
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  view.setTimeRange(kT0 + 100, kT0 + 300);
  const double seconds_per_px = 200.0 / view.panelRect(0).width();

  SECTION("a drag on the time axis ruler selects that time range") {
    QSignalSpy selected(&view, &TimeSeriesView::rangeSelected);
    const int y = static_cast<int>(view.timeAxisRect().center().y());
    const int x1 = 300, x2 = 620;
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(x1, y));
    QTest::mouseMove(&view, QPoint(450, y));
    QTest::mouseMove(&view, QPoint(x2, y));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(x2, y));
    REQUIRE(selected.count() == 1);
    CHECK(selected.at(0).at(0).toDouble() == Approx(view.timeAtX(x1)).margin(seconds_per_px));
    CHECK(selected.at(0).at(1).toDouble() == Approx(view.timeAtX(x2)).margin(seconds_per_px));
    CHECK(view.timeRange().first == kT0 + 100);  // selecting does not pan

    // Right to left gives the same ordered range; a 2 px drag selects nothing.
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(x2, y));
    QTest::mouseMove(&view, QPoint(x1, y));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(x1, y));
    REQUIRE(selected.count() == 2);
    CHECK(selected.at(1).at(0).toDouble() == Approx(view.timeAtX(x1)).margin(seconds_per_px));
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(500, y));
    QTest::mouseMove(&view, QPoint(502, y));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(502, y));
    CHECK(selected.count() == 2);
  }

  SECTION("Shift+drag in a panel selects") {
    QSignalSpy selected(&view, &TimeSeriesView::rangeSelected);
    const int y = static_cast<int>(view.panelRect(0).center().y());
    QTest::mousePress(&view, Qt::LeftButton, Qt::ShiftModifier, QPoint(200, y));
    QTest::mouseMove(&view, QPoint(400, y));
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::ShiftModifier, QPoint(400, y));
    REQUIRE(selected.count() == 1);
    CHECK(selected.at(0).at(0).toDouble() == Approx(view.timeAtX(200)).margin(seconds_per_px));
    CHECK(selected.at(0).at(1).toDouble() == Approx(view.timeAtX(400)).margin(seconds_per_px));
    CHECK(view.timeRange().first == kT0 + 100);
  }

  SECTION("a drag in a panel pans by the dragged distance") {
    QSignalSpy changed(&view, &TimeSeriesView::timeRangeChanged);
    const int y = static_cast<int>(view.panelRect(0).center().y());
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(600, y));
    QTest::mouseMove(&view, QPoint(500, y));
    QTest::mouseMove(&view, QPoint(450, y));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(450, y));
    // Dragging 150 px left moves the view 150 px of time later.
    CHECK(view.timeRange().first == Approx(kT0 + 100 + 150 * seconds_per_px));
    CHECK(view.timeRange().second == Approx(kT0 + 300 + 150 * seconds_per_px));
    CHECK(changed.count() >= 1);
  }

  SECTION("the wheel zooms time about the cursor") {
    const QPointF at(700, view.panelRect(0).center().y());
    const double before = view.timeAtX(at.x());
    QWheelEvent wheel(at, view.mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    CHECK(view.timeRange().second - view.timeRange().first == Approx(200 * 0.8 * 0.8));
    CHECK(view.timeAtX(at.x()) == Approx(before).margin(1e-6));

    // Ctrl+wheel zooms the panel's values, keeping the value under the cursor; double-click resets.
    const auto auto_range = view.valueRange(0);
    QWheelEvent ctrl_wheel(at, view.mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                           Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &ctrl_wheel);
    const auto zoomed = view.valueRange(0);
    CHECK(zoomed.second - zoomed.first == Approx(0.8 * (auto_range.second - auto_range.first)));
    QTest::mouseDClick(&view, Qt::LeftButton, {}, at.toPoint());
    CHECK(view.valueRange(0).first == Approx(auto_range.first));
  }

  SECTION("hovering reports the time under the pointer") {
    QSignalSpy moved(&view, &TimeSeriesView::cursorMoved);
    QTest::mouseMove(&view, QPoint(480, static_cast<int>(view.panelRect(0).center().y())));
    REQUIRE(moved.count() >= 1);
    CHECK(moved.last().at(0).toDouble() == Approx(view.timeAtX(480)).margin(1e-6));
    CHECK(view.timeRange().first == kT0 + 100);
  }

  SECTION("a click inside a shaded interval reports it; a click outside does not") {
    view.setIntervals({{kT0 + 120, kT0 + 150, QColor(0, 0, 255), QStringLiteral("FoM 1"), false},
                       {kT0 + 200, kT0 + 260, QColor(0, 160, 0), QStringLiteral("FoM 2"), true}});
    QSignalSpy clicked(&view, &TimeSeriesView::intervalClicked);
    const int y = static_cast<int>(view.panelRect(0).center().y());
    QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(qRound(view.xForTime(kT0 + 230)), y));
    REQUIRE(clicked.count() == 1);
    CHECK(clicked.at(0).at(0).toInt() == 1);
    QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(qRound(view.xForTime(kT0 + 180)), y));
    CHECK(clicked.count() == 1);
    QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(qRound(view.xForTime(kT0 + 130)), y));
    REQUIRE(clicked.count() == 2);
    CHECK(clicked.at(1).at(0).toInt() == 0);
  }
}

TEST_CASE("TimeSeriesView draws each column's min/max at the right rows") {
  TimeSeriesView view;
  view.resize(900, 400);
  view.addPanel(QStringLiteral("Signal"), QString());
  const QColor red(220, 0, 0);
  const auto t = times(30000, 10.0);  // 3000 s, ~4 samples a pixel column
  const auto v = sine(*t, 400.0);
  view.addSeries(0, QStringLiteral("sine"), t, v, red);
  view.setValueRange(0, -1.25, 1.25);
  const QRectF r = view.panelRect(0);
  const QImage image = render(view);
  const auto [t0, t1] = view.timeRange();
  const double seconds_per_column = (t1 - t0) / std::ceil(r.width());

  int checked = 0;
  // Columns where the sine is steep and where it turns.
  for (int c : {5, 60, 150, 222, 333, 400, 500}) {
    const int x = static_cast<int>(r.left()) + c;
    const double a = t0 + c * seconds_per_column;
    const double b = a + seconds_per_column;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < t->size(); ++i)
      if ((*t)[i] >= a && (*t)[i] < b) lo = std::min(lo, (*v)[i]), hi = std::max(hi, (*v)[i]);
    int top = -1, bottom = -1;
    for (int y = static_cast<int>(r.top()); y < static_cast<int>(r.bottom()); ++y)
      if (isColour(image.pixel(x, y), red)) {
        if (top < 0) top = y;
        bottom = y;
      }
    INFO("column " << c << " expected rows " << view.yForValue(0, hi) << " … "
                   << view.yForValue(0, lo) << ", drawn " << top << " … " << bottom);
    REQUIRE(top >= 0);
    // The joins to the neighbouring columns may extend a column by up to half their step.
    const double step_px = std::abs(view.yForValue(0, hi) - view.yForValue(0, lo)) + 2.5;
    CHECK(top >= view.yForValue(0, hi) - step_px);
    CHECK(top <= view.yForValue(0, hi) + 1.5);
    CHECK(bottom >= view.yForValue(0, lo) - 1.5);
    CHECK(bottom <= view.yForValue(0, lo) + step_px);
    ++checked;
  }
  CHECK(checked == 7);
  // A repaint for the cursor reuses the columns: hiding the cursor again gives the same image.
  view.setCursorTime(t0 + 1000);
  CHECK(render(view) != image);
  view.setCursorTime(kNaN);
  CHECK(render(view) == image);

  // Nothing of the series colour far from the curve in a steep column.
  const int x = static_cast<int>(r.left()) + 60;
  const double tc = t0 + 60.5 * seconds_per_column;
  const double y_expected = view.yForValue(0, std::sin(2 * auvmag::kPi * (tc - kT0) / 400.0));
  int stray = 0;
  for (int y = static_cast<int>(r.top()); y < static_cast<int>(r.bottom()); ++y)
    if (isColour(image.pixel(x, y), red) && std::abs(y - y_expected) > 8) ++stray;
  CHECK(stray == 0);
}

TEST_CASE("TimeSeriesView shades intervals across every panel and draws sparse data as points") {
  TimeSeriesView view;
  view.resize(800, 500);
  view.addPanel(QStringLiteral("A"), QString());
  view.addPanel(QStringLiteral("B"), QString());
  const auto t = times(40, 0.1);  // 40 samples, 10 s apart: sparse at this width
  const QColor green(0, 150, 0);
  view.addSeries(0, QStringLiteral("flat"), t, std::make_shared<std::vector<double>>(40, 2.0),
                 green);
  view.addSeries(1, QStringLiteral("flat"), t, std::make_shared<std::vector<double>>(40, 5.0),
                 green);
  view.setIntervals({{kT0 + 100, kT0 + 150, QColor(0, 0, 255), QStringLiteral("FoM"), false}});
  const QImage image = render(view);
  for (int p = 0; p < 2; ++p) {
    const QRectF r = view.panelRect(p);
    const int y = static_cast<int>(r.top() + 0.75 * r.height());  // below the flat line
    const QRgb inside = image.pixel(qRound(view.xForTime(kT0 + 125)), y);
    const QRgb outside = image.pixel(qRound(view.xForTime(kT0 + 200)), y);
    CHECK(qBlue(inside) > qRed(inside) + 40);
    CHECK(qBlue(outside) == qRed(outside));
    // The constant series sits in the middle of its autoscaled range, with a dot per sample.
    const int y_line = qRound(view.yForValue(p, p == 0 ? 2.0 : 5.0));
    CHECK(std::abs(y_line - r.center().y()) <= 1);
    const QRgb dot = image.pixel(qRound(view.xForTime(kT0 + 50)), y_line);
    CHECK(qGreen(dot) > 100);
    CHECK(qRed(dot) < 60);
  }
}

TEST_CASE("TimeSeriesView screenshot of a dive") {
  TimeSeriesView view;
  view.resize(1400, 950);
  const auto t = times(36000, 10.0);  // one hour at 10 Hz
  const std::size_t n = t->size();
  auto raw = std::make_shared<std::vector<double>>(n);
  auto cal = std::make_shared<std::vector<double>>(n);
  auto igrf = std::make_shared<std::vector<double>>(n);
  auto residual = std::make_shared<std::vector<double>>(n);
  auto heading = std::make_shared<std::vector<double>>(n);
  auto pitch = std::make_shared<std::vector<double>>(n);
  auto roll = std::make_shared<std::vector<double>>(n);
  auto depth = std::make_shared<std::vector<double>>(n);
  auto altitude = std::make_shared<std::vector<double>>(n);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = (*t)[i] - kT0;
    const double line_heading = std::fmod(std::floor(s / 600.0), 2.0) == 0 ? 45.0 : 225.0;
    (*heading)[i] = line_heading + 3 * std::sin(s / 30.0);
    const double anomaly = 40 * std::exp(-std::pow((std::fmod(s, 600.0) - 300) / 60.0, 2));
    (*igrf)[i] = 48120 + 0.004 * s;
    (*cal)[i] = (*igrf)[i] + anomaly + 0.8 * noise(rng);
    (*raw)[i] = (*cal)[i] + 35 * std::cos(auvmag::degToRad((*heading)[i])) + 120;
    (*residual)[i] = (*cal)[i] - (*igrf)[i];
    (*pitch)[i] = 2 * std::sin(s / 17.0) + 0.3 * noise(rng);
    (*roll)[i] = 1.5 * std::sin(s / 11.0) + 0.3 * noise(rng);
    (*depth)[i] = std::min(s / 2.0, 80.0) + 0.5 * std::sin(s / 90.0);
    (*altitude)[i] = std::max(5.0, 120 - (*depth)[i]) + noise(rng) * 0.2;
  }
  for (std::size_t i = 15000; i < 15600; ++i) (*altitude)[i] = kNaN;  // DVL lost bottom lock
  int p = view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  view.addSeries(p, QStringLiteral("raw"), t, raw, seriesColour(SeriesRole::Raw));
  view.addSeries(p, QStringLiteral("calibrated"), t, cal, seriesColour(SeriesRole::Calibrated));
  view.addSeries(p, QStringLiteral("IGRF"), t, igrf, seriesColour(SeriesRole::Reference));
  p = view.addPanel(QStringLiteral("F − IGRF"), QStringLiteral("nT"));
  view.addSeries(p, QStringLiteral("residual"), t, residual, seriesColour(SeriesRole::Calibrated));
  p = view.addPanel(QStringLiteral("Heading"), QStringLiteral("°"));
  view.addSeries(p, QStringLiteral("heading"), t, heading, seriesColour(SeriesRole::Heading));
  p = view.addPanel(QStringLiteral("Attitude"), QStringLiteral("°"));
  view.addSeries(p, QStringLiteral("pitch"), t, pitch, seriesColour(SeriesRole::Pitch));
  view.addSeries(p, QStringLiteral("roll"), t, roll, seriesColour(SeriesRole::Roll));
  p = view.addPanel(QStringLiteral("Depth"), QStringLiteral("m"));
  view.setPanelInverted(p, true);
  view.addSeries(p, QStringLiteral("depth"), t, depth, seriesColour(SeriesRole::Depth));
  view.addSeries(p, QStringLiteral("altitude"), t, altitude, seriesColour(SeriesRole::Seabed));
  view.setIntervals({{kT0 + 400, kT0 + 700, QColor(31, 119, 180), QStringLiteral("FoM 1"), false},
                     {kT0 + 2400, kT0 + 2900, QColor(44, 160, 44), QStringLiteral("FoM 2"), true}});
  view.setCursorTime(kT0 + 1800);
  REQUIRE(view.panelCount() == 5);
  REQUIRE(view.seriesCount() == 9);
  const QImage image = render(view);
  const auto shots = auvmag::testing::freshOutputDir("screenshots/time_series");
  REQUIRE(image.save(QString::fromStdString((shots / "time_series.png").string())));
  // The altitude gap is not bridged: the altitude colour is absent from its columns.
  const QRectF r = view.panelRect(p);
  const int x_gap = qRound(view.xForTime(kT0 + 1530));
  int altitude_pixels = 0;
  for (int y = static_cast<int>(r.top()); y < static_cast<int>(r.bottom()); ++y)
    if (isColour(image.pixel(x_gap, y), seriesColour(SeriesRole::Seabed))) ++altitude_pixels;
  CHECK(altitude_pixels == 0);
  const int x_data = qRound(view.xForTime(kT0 + 1400));
  for (int y = static_cast<int>(r.top()); y < static_cast<int>(r.bottom()); ++y)
    if (isColour(image.pixel(x_data, y), seriesColour(SeriesRole::Seabed))) ++altitude_pixels;
  CHECK(altitude_pixels > 0);
}

TEST_CASE("TimeSeriesView stacks the labels of close intervals instead of overprinting them") {
  TimeSeriesView view;
  view.resize(900, 400);
  view.addPanel(QStringLiteral("Signal"), QString());
  view.addPanel(QStringLiteral("Other"), QString());
  const auto t = times(30000, 10.0);  // 3000 s
  view.addSeries(0, QStringLiteral("sine"), t, sine(*t, 400.0), QColor(220, 0, 0));
  view.setTimeRange(kT0, kT0 + 3000);
  // Four FoMs seconds apart (a few pixels at this zoom), one far from them.
  std::vector<TimeSeriesView::Interval> intervals;
  for (int k = 0; k < 4; ++k) {
    intervals.push_back({kT0 + 1000 + 8.0 * k, kT0 + 1006 + 8.0 * k, QColor(0, 160, 0),
                         QStringLiteral("FoM %1").arg(k + 1), false});
  }
  intervals.push_back({kT0 + 2000, kT0 + 2100, QColor(0, 160, 0), QStringLiteral("FoM 9"), false});
  view.setIntervals(intervals);
  const std::vector<QRectF> labels = view.intervalLabelRects();
  REQUIRE(labels.size() == 5);
  const QRectF panel = view.panelRect(0);
  // Three rows take the first three; the fourth has no room and is left out; the far one
  // sits in the first row at its interval.
  for (int k : {0, 1, 2, 4}) {
    INFO("label " << k);
    REQUIRE_FALSE(labels[k].isNull());
    CHECK(panel.contains(labels[k]));
    CHECK(labels[k].left() >= view.xForTime(intervals[k].start_s));
  }
  CHECK(labels[3].isNull());
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) CHECK_FALSE(labels[a].intersects(labels[b]));
  CHECK(labels[1].top() > labels[0].top());
  CHECK(labels[2].top() > labels[1].top());
  CHECK(labels[4].top() == labels[0].top());
  // Zoomed in, the same four FoMs are wide apart: one row, all labelled.
  view.setTimeRange(kT0 + 995, kT0 + 1040);
  const std::vector<QRectF> zoomed = view.intervalLabelRects();
  for (int k = 0; k < 4; ++k) {
    REQUIRE_FALSE(zoomed[k].isNull());
    CHECK(zoomed[k].top() == zoomed[0].top());
  }
  CHECK(zoomed[4].isNull());  // off screen
}
