// The map's level of detail on a day-long survey's scale, under a real X server (xvfb-run): a
// coarse track line at overview and the fine one zoomed in, both in the track's colours and
// reaching the lines' ends, and a grid of two million cells drawn as one texture whose cells
// keep their colours and whose NaN cells stay transparent.

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "geodesy/local_projection.hpp"
#include "gridding/utm.hpp"
#include "map/TrackMapView.hpp"
#include "map_testing.hpp"
#include "widgets/utm_test_grid.hpp"

using namespace auvmag::testing::map;
using auvmag::widgets::MapLayer;
using auvmag::widgets::TrackMapView;

namespace {

constexpr int kLines = 40;
constexpr double kLineLength_m = 1000, kLineSpacing_m = 25, kSampleStep_m = 0.25;

// kLines lines of kLineLength_m, alternately east and west, kLineSpacing_m apart, a sample
// every kSampleStep_m (160,040 samples), joined by legs north; "east" is the sample's east.
std::shared_ptr<auvmag::io::DiveLog> denseLawnmower(std::vector<double>& east_m) {
  auto log = std::make_shared<auvmag::io::DiveLog>();
  auto add = [&](double e, double n) {
    const auto ll = surveyFrame().toGeographic(e, n);
    log->time_s.push_back(1714554000.0 + 0.1 * static_cast<double>(log->time_s.size()));
    log->lat_deg.push_back(ll.lat_deg);
    log->lon_deg.push_back(ll.lon_deg);
    log->depth_m.push_back(20);
    east_m.push_back(e);
  };
  const int per_line = static_cast<int>(kLineLength_m / kSampleStep_m);
  for (int k = 0; k < kLines; ++k) {
    const bool eastward = k % 2 == 0;
    for (int i = 0; i <= per_line; ++i)
      add(eastward ? i * kSampleStep_m : kLineLength_m - i * kSampleStep_m, k * kLineSpacing_m);
  }
  return log;
}

// At the centre of each probed line, the pixel on the line has the track colour of its east.
int trueColouredLines(TrackMapView& view, double east_m) {
  const QImage image = view.renderImage().convertToFormat(QImage::Format_RGB32);
  int matched = 0;
  for (int k = 0; k < kLines; ++k) {
    const QPoint p = surveyPixel(view, east_m, k * kLineSpacing_m, image.height());
    if (!image.rect().contains(p)) continue;
    if (colourDistance(image.pixel(p), view.trackColourOf(east_m)) <= 12) ++matched;
  }
  return matched;
}

}  // namespace

TEST_CASE("Overview draws a coarse track, zoomed in the fine one, both in the track's colours") {
  std::vector<double> east_m;
  const auto log = denseLawnmower(east_m);
  TrackMapView view;
  view.setLog(log);
  view.setExtraChannel(QStringLiteral("east"), QStringLiteral("m"), east_m);
  REQUIRE(view.setColourChannel(QStringLiteral("east")));
  show(view, 1200, 900);

  // The coarse line: a point every 1/400 of the extent's diagonal, and the lines' ends.
  view.renderImage();
  const std::size_t coarse = view.drawnTrackPoints();
  const double diagonal_m = std::hypot(kLineLength_m, (kLines - 1) * kLineSpacing_m);
  const double track_m = kLines * kLineLength_m + (kLines - 1) * kLineSpacing_m;
  CHECK(coarse <= static_cast<std::size_t>(track_m / (diagonal_m / 400)) + 2 * kLines + 1);
  CHECK(coarse >= static_cast<std::size_t>(kLines * kLineLength_m / (diagonal_m / 400 + 2)));
  CHECK(trueColouredLines(view, 500.0) == kLines);
  // The coarse line reaches each line's ends and turns there, as the fine one does (but for
  // the dive's start and end, under their markers, both at east 0).
  const QImage overview = view.renderImage().convertToFormat(QImage::Format_RGB32);
  int ends = 0;
  for (int k = 0; k < kLines; ++k)
    for (double e : {3.0, kLineLength_m - 3.0})
      if ((k == 0 || k == kLines - 1) && e < 500)
        continue;
      else if (colourDistance(
                   overview.pixel(surveyPixel(view, e, k * kLineSpacing_m, overview.height())),
                   view.trackColourOf(e)) <= 30)
        ++ends;
  CHECK(ends == 2 * kLines - 2);

  // Zoomed 10 x on the centre: the fine line, a point every 1/2000 of the diagonal.
  view.renderer()->GetActiveCamera()->Zoom(10);
  view.renderImage();
  const std::size_t fine = view.drawnTrackPoints();
  CHECK(fine >= 4 * coarse);
  CHECK(fine >= static_cast<std::size_t>(kLines * kLineLength_m / (diagonal_m / 2000 + 1)));
  const double centre_e = kLineLength_m / 2;
  int shown = 0;
  const QImage zoomed = view.renderImage().convertToFormat(QImage::Format_RGB32);
  for (int k = 0; k < kLines; ++k) {
    const QPoint p = surveyPixel(view, centre_e + 3.3, k * kLineSpacing_m, zoomed.height());
    if (!zoomed.rect().contains(p)) continue;
    ++shown;
    CHECK(colourDistance(zoomed.pixel(p), view.trackColourOf(centre_e + 3.3)) <= 12);
  }
  CHECK(shown >= 2);
  view.resetCamera();
  view.renderImage();
  CHECK(view.drawnTrackPoints() == coarse);
}

TEST_CASE("A grid of two million cells is one texture: cell colours exact, NaN cells clear") {
  constexpr int kCols = 1600, kRows = 1250;
  auto grid = auvmag::testing::utmGridFrom(kLat0_deg, kLon0_deg, 1, kCols, kRows, true);
  const auto zone = auvmag::gridding::utmZoneAt(kLat0_deg, kLon0_deg);
  auto value = [](int c, int r) { return std::sin(0.37 * c) * 50 + std::cos(0.23 * r) * 30; };
  // A NaN block of 9 × 9 cells near the centre.
  auto isNaN = [](int c, int r) { return std::abs(c - 805) < 5 && std::abs(r - 625) < 5; };
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
      grid->values.push_back(isNaN(c, r) ? std::numeric_limits<double>::quiet_NaN() : value(c, r));
  TrackMapView view;
  view.setGrid(grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  show(view, 1200, 900);
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < 10; ++i) view.renderImage();
  WARN("full-view frame with a " << kCols << " x " << kRows
                                 << " grid: " << clock.nsecsElapsed() * 1e-7 << " ms");

  // 30 x on the NaN block: cells ~16 px wide; probe each one's centre.
  const auto local = [&](int c, int r) {
    double lat, lon;
    auvmag::gridding::fromUtm(zone, grid->centreEast(c), grid->centreNorth(r), lat, lon);
    return view.projection().toLocal(lat, lon);
  };
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  const auto centre = local(805, 625);
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  camera->SetFocalPoint(centre.east_m, centre.north_m, focal[2]);
  camera->SetPosition(centre.east_m, centre.north_m, position[2]);
  camera->Zoom(30);
  const QImage image = view.renderImage().convertToFormat(QImage::Format_RGB32);
  const std::array<double, 3> background = TrackMapView::backgroundColour();
  int probed = 0, matched = 0, nan_probed = 0, nan_clear = 0;
  for (int r = 595; r < 655; ++r)
    for (int c = 770; c < 840; ++c) {
      const auto en = local(c, r);
      const QPoint p = localPixel(view, en.east_m, en.north_m, image.height());
      if (!QRect(0, 0, image.width() * 8 / 10, image.height() - 60).contains(p)) continue;
      if (isNaN(c, r)) {
        ++nan_probed;
        if (colourDistance(image.pixel(p), background) <= 3) ++nan_clear;
        continue;
      }
      ++probed;
      if (colourDistance(image.pixel(p), view.gridColourOf(value(c, r))) <= 6) ++matched;
    }
  CHECK(probed > 200);
  CHECK(matched == probed);
  CHECK(nan_probed == 81);
  CHECK(nan_clear == nan_probed);
}
