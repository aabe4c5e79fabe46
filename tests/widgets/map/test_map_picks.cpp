// The map's detected targets under a real X server (xvfb-run): discs in their verdict's colour
// where the targets are, the selected one ringed in white, a linear feature's trace, a click on
// a disc or a trace naming its target (a drag pans and names none), a hidden layer not drawn.

#include <QApplication>
#include <QSignalSpy>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "geodesy/local_projection.hpp"
#include "map/TrackMapView.hpp"
#include "map_testing.hpp"
#include "test_output.hpp"

using namespace auvmag::testing::map;
using auvmag::widgets::MapLayer;
using auvmag::widgets::MapPick;
using auvmag::widgets::TrackMapView;

namespace {

MapPick pick(int id, double east_m, double north_m, std::array<double, 3> colour) {
  const auto ll = surveyFrame().toGeographic(east_m, north_m);
  return {id, ll.lat_deg, ll.lon_deg, {}, colour};
}

bool near(QRgb pixel, const std::array<double, 3>& colour) {
  return std::abs(qRed(pixel) - 255 * colour[0]) < 12 &&
         std::abs(qGreen(pixel) - 255 * colour[1]) < 12 &&
         std::abs(qBlue(pixel) - 255 * colour[2]) < 12;
}

}  // namespace

TEST_CASE("Detected targets: coloured discs, selection ring, trace, clicks") {
  TrackMapView view;
  view.setLog(linesLog(0));
  view.resize(800, 500);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  const std::array<double, 3> amber{0.94, 0.77, 0.10}, green{0.12, 0.65, 0.45};
  MapPick cable = pick(3, 150, 180, {0.60, 0.60, 0.60});
  for (double e : {60.0, 150.0, 240.0}) {
    const auto ll = surveyFrame().toGeographic(e, 180);
    cable.trace_deg.emplace_back(ll.lat_deg, ll.lon_deg);
  }
  view.setPicks({pick(1, 100, 60, amber), pick(2, 200, 100, green), cable});
  REQUIRE(view.picks().size() == 3);
  QImage image = frame(view);
  const double dpr = view.devicePixelRatioF();
  const QPointF p1 = view.pickPosition(1), p2 = view.pickPosition(2);
  REQUIRE(std::isfinite(p1.x()));
  CHECK(near(image.pixel((p1 * dpr).toPoint()), amber));
  CHECK(near(image.pixel((p2 * dpr).toPoint()), green));
  // The disc's radius is the layer's size (8 px), the ring's 4 px more: 10 px out.
  const QPoint ring = ((p2 + QPointF(10, 0)) * dpr).toPoint();
  CHECK_FALSE(near(image.pixel(ring), {1, 1, 1}));

  view.setSelectedPick(2);
  image = frame(view);
  CHECK(view.selectedPick() == 2);
  CHECK(near(image.pixel(ring), {1, 1, 1}));  // the white ring round the selected disc
  CHECK(near(image.pixel((p2 * dpr).toPoint()), green));
  image.save(QString::fromStdString(
      (auvmag::testing::freshOutputDir("screenshots/map_picks") / "picks.png").string()));

  // Halfway along the trace's first leg (60 → 150 m east at 180 m north), 45 m west of the
  // cable's centre: the scale from the two discs 100 m apart east.
  const double px_per_m = (p2.x() - p1.x()) / 100;
  const QPointF p3 = view.pickPosition(3);
  const QPointF on_trace(p3.x() - 45 * px_per_m, p3.y());

  QSignalSpy clicked(&view, &TrackMapView::pickClicked);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, p1.toPoint());
  REQUIRE(clicked.count() == 1);
  CHECK(clicked.back().front().toInt() == 1);
  CHECK(view.pickAt(on_trace) == 3);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, on_trace.toPoint());
  REQUIRE(clicked.count() == 2);
  CHECK(clicked.back().front().toInt() == 3);
  CHECK(near(image.pixel((on_trace * dpr).toPoint()), {0.6, 0.6, 0.6}));
  // Far from every target: nothing; a drag starting on a disc pans, it is no click.
  CHECK(view.pickAt(QPointF(5, 5)) == 0);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, p2.toPoint());
  QTest::mouseMove(&view, (p2 + QPointF(40, 20)).toPoint());
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, (p2 + QPointF(40, 20)).toPoint());
  CHECK(clicked.count() == 2);

  auto hidden = TrackMapView::defaultLayerStyle(MapLayer::Targets);
  hidden.visible = false;
  view.setLayerStyle(MapLayer::Targets, hidden);
  image = frame(view);
  CHECK_FALSE(near(image.pixel((view.pickPosition(1) * dpr).toPoint()), amber));
}
