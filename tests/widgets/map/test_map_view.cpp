// The map views under a real X server (xvfb-run): a UTM grid drawn cell by cell where its
// coordinates say, saturated colour ranges, crossover and target symbols at their positions,
// the lasso, linked cameras, centring, the status-bar coordinates and the 3D view. Pixels are
// probed in the grabbed framebuffer at the positions the view's own camera projects to.

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "gridding/utm.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "test_output.hpp"

using auvmag::widgets::TrackMapView;
using auvmag::widgets::TrackView3D;
namespace gridding = auvmag::gridding;

namespace {

// The test cases run in one process: the folder is emptied once, at its first use.
QString screenshotPath(const char* name) {
  static const std::filesystem::path dir = auvmag::testing::freshOutputDir("screenshots/map_view");
  return QString::fromStdString((dir / name).string());
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A lawnmower survey: five 400 m lines running east and west at north = 0, 50 … 200 m from
// (kLat0, kLon0), 2 m between samples, joined by 50 m legs north; depth 20 m + 1 m per line,
// altitude 8 m. Positions from GeographicLib's exact local-Cartesian inverse.
constexpr double kLat0_deg = 43.05, kLon0_deg = 5.95;
constexpr int kLines = 5, kLineSamples = 201, kLegSamples = 24;

struct Sample {
  double east_m, north_m, lat_deg, lon_deg;
};

std::vector<Sample> lawnmower() {
  const GeographicLib::LocalCartesian frame(kLat0_deg, kLon0_deg, 0);
  std::vector<Sample> samples;
  auto add = [&](double east_m, double north_m) {
    double lat, lon, h;
    frame.Reverse(east_m, north_m, 0, lat, lon, h);
    samples.push_back({east_m, north_m, lat, lon});
  };
  for (int k = 0; k < kLines; ++k) {
    const bool eastward = k % 2 == 0;
    for (int i = 0; i < kLineSamples; ++i) add(eastward ? 2.0 * i : 400.0 - 2.0 * i, 50.0 * k);
    if (k + 1 < kLines)
      for (int j = 1; j <= kLegSamples; ++j) add(eastward ? 400.0 : 0.0, 50.0 * k + 2.0 * j);
  }
  return samples;
}

std::shared_ptr<auvmag::io::DiveLog> lawnmowerLog() {
  auto log = std::make_shared<auvmag::io::DiveLog>();
  const std::vector<Sample> samples = lawnmower();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    log->time_s.push_back(1714554000.0 + 0.5 * static_cast<double>(i));
    log->lat_deg.push_back(samples[i].lat_deg);
    log->lon_deg.push_back(samples[i].lon_deg);
    log->depth_m.push_back(20.0 + samples[i].north_m / 50.0);
    log->altitude_m.push_back(8.0);
  }
  return log;
}

// World (east, north) → pixel of the grabbed framebuffer (origin top left, device pixels).
QPointF toImage(vtkRenderer* renderer, double x, double y, double z, int image_height) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(x, y, z);
  const double* display = c->GetComputedDoubleDisplayValue(renderer);
  return {display[0], image_height - 1 - display[1]};
}

QPointF pixelOf(TrackMapView& view, double lat_deg, double lon_deg, const QImage& image) {
  const auto en = view.projection().toLocal(lat_deg, lon_deg);
  return toImage(view.renderer(), en.east_m, en.north_m, 0, image.height());
}

QPoint rounded(const QPointF& p) {
  return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
}

double colourDistance(QRgb a, const std::array<double, 3>& b) {
  return std::abs(qRed(a) - 255 * b[0]) + std::abs(qGreen(a) - 255 * b[1]) +
         std::abs(qBlue(a) - 255 * b[2]);
}

int nonBackground(const QImage& image, const std::array<double, 3>& background) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (colourDistance(image.pixel(x, y), background) > 60) ++count;
  return count;
}

QImage frame(TrackMapView& view) {
  return view.renderImage().convertToFormat(QImage::Format_RGB32);
}

// A grid in the survey's UTM zone around the lawnmower's centre, 20 m cells, 32 × 26 cells,
// holding the linear field 0.1 nT/m × (east − e0) + 0.1 nT/m × (north − n0) of the cell
// centre; the cells of the north-west 4 × 4 corner are NaN.
struct TestGrid {
  std::shared_ptr<gridding::Grid> grid;
  gridding::UtmZone zone;
  double e0_m, n0_m;

  double value(int col, int row) const {
    return 0.1 * (grid->centreEast(col) - e0_m) + 0.1 * (grid->centreNorth(row) - n0_m);
  }
  bool isNaN(int col, int row) const { return col < 4 && row < 4; }
};

TestGrid makeGrid() {
  TestGrid t;
  const GeographicLib::LocalCartesian frame(kLat0_deg, kLon0_deg, 0);
  double lat_c, lon_c, h;
  frame.Reverse(200, 100, 0, lat_c, lon_c, h);
  t.zone = gridding::utmZoneAt(lat_c, lon_c);
  gridding::toUtm(t.zone, lat_c, lon_c, t.e0_m, t.n0_m);
  t.grid = std::make_shared<gridding::Grid>();
  gridding::Grid& g = *t.grid;
  g.utm_zone = t.zone.zone;
  g.northern = t.zone.northern;
  g.cell_m = 20;
  g.cols = 32;
  g.rows = 26;
  g.west_m = std::round(t.e0_m) - 16 * g.cell_m;
  g.north_m = std::round(t.n0_m) + 13 * g.cell_m;
  g.values.resize(static_cast<std::size_t>(g.cols * g.rows));
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) g.at(c, r) = t.isNaN(c, r) ? kNaN : t.value(c, r);
  return t;
}

// A grid point (UTM, m) in the map's local coordinates, through GeographicLib's UTM inverse.
auvmag::geodesy::LocalProjection::EastNorth gridPointLocal(const TrackMapView& view,
                                                           const TestGrid& t, double east_m,
                                                           double north_m) {
  double lat, lon;
  GeographicLib::UTMUPS::Reverse(t.zone.zone, t.zone.northern, east_m, north_m, lat, lon);
  return view.projection().toLocal(lat, lon);
}

void show(QWidget& w, int width, int height) {
  w.resize(width, height);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
}

}  // namespace

TEST_CASE("A UTM grid is drawn cell by cell where its coordinates say, in its colour map") {
  const TestGrid t = makeGrid();
  TrackMapView view;
  view.setLog(lawnmowerLog());
  view.setGrid(t.grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  view.setLayerStyle(auvmag::widgets::MapLayer::Track, {false, 1.0, 3.0});
  view.setSaturationPercentiles(0, 100);
  show(view, 900, 700);
  const QImage image = frame(view);
  const gridding::Grid& g = *t.grid;

  // Saturation (0, 100): the grid's range is its finite min and max.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : g.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  CHECK(view.gridColourRange()[0] == Approx(lo).margin(1e-9));
  CHECK(view.gridColourRange()[1] == Approx(hi).margin(1e-9));

  // Every finite cell's centre pixel has the lookup-table colour of the cell's value; NaN cells
  // show the background.
  int probed = 0, matched = 0, nan_probed = 0, nan_background = 0;
  double worst = 0;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const auto en = gridPointLocal(view, t, g.centreEast(c), g.centreNorth(r));
      const QPoint p = rounded(toImage(view.renderer(), en.east_m, en.north_m, 0, image.height()));
      // Clear of the colour bar column and of the scale bar.
      if (p.x() > image.width() * 0.85 || p.y() > image.height() - 50) continue;
      if (t.isNaN(c, r)) {
        ++nan_probed;
        if (colourDistance(image.pixel(p), TrackMapView::backgroundColour()) < 6) ++nan_background;
        continue;
      }
      const double d = colourDistance(image.pixel(p), view.gridColourOf(t.value(c, r)));
      worst = std::max(worst, d);
      ++probed;
      if (d <= 6) ++matched;
    }
  INFO("worst colour distance " << worst);
  CHECK(probed > 500);
  CHECK(matched == probed);
  CHECK(nan_probed == 16);
  CHECK(nan_background == nan_probed);

  // Cell edges: along the pixel row through the centres of row 13, each colour change lies
  // within 2 px of the projected boundary between two columns.
  const int row = 13;
  double max_edge_error_px = 0;
  int edges = 0;
  for (int c = 5; c + 1 < g.cols - 3; ++c) {
    const double boundary_e = g.west_m + (c + 1) * g.cell_m;
    const auto en = gridPointLocal(view, t, boundary_e, g.centreNorth(row));
    const QPointF expected = toImage(view.renderer(), en.east_m, en.north_m, 0, image.height());
    const int y = static_cast<int>(std::lround(expected.y()));
    // The pixel where the colour switches from the left cell's to the right cell's.
    const auto left = view.gridColourOf(t.value(c, row));
    const auto right = view.gridColourOf(t.value(c + 1, row));
    int switch_x = -1;
    for (int x = static_cast<int>(expected.x()) - 6; x <= static_cast<int>(expected.x()) + 6; ++x)
      if (colourDistance(image.pixel(x, y), right) < colourDistance(image.pixel(x, y), left)) {
        switch_x = x;
        break;
      }
    REQUIRE(switch_x >= 0);
    // Pixel x covers [x, x + 1) in display coordinates: the drawn boundary is its left edge.
    max_edge_error_px = std::max(max_edge_error_px, std::abs(switch_x - expected.x()));
    ++edges;
  }
  INFO("max edge error " << max_edge_error_px << " px over " << edges << " edges");
  CHECK(edges == 23);
  CHECK(max_edge_error_px < 2.0);
  WARN("grid edge position error: max " << max_edge_error_px << " px over " << edges
                                        << " edges; worst cell colour distance " << worst);
}

TEST_CASE("Saturation percentiles clip the track's and the grid's colour ranges") {
  auto log = lawnmowerLog();
  const std::size_t n = log->size();
  TrackMapView view;
  view.setLog(log);
  std::vector<double> ramp(n);
  for (std::size_t i = 0; i < n; ++i) ramp[i] = static_cast<double>(i);
  view.setExtraChannel(QStringLiteral("tmi_cal"), QStringLiteral("nT"), ramp);
  CHECK(view.availableChannels().contains(QStringLiteral("tmi_cal")));
  CHECK(view.availableChannels().count(QStringLiteral("tmi_cal")) == 1);
  REQUIRE(view.setColourChannel(QStringLiteral("tmi_cal")));
  // By default the 2nd and 98th percentiles, as in the QA report.
  CHECK(view.saturationPercentiles() == std::array<double, 2>{2, 98});
  CHECK(view.colourRange()[0] == Approx(0.02 * (n - 1)).epsilon(1e-12));
  CHECK(view.colourRange()[1] == Approx(0.98 * (n - 1)).epsilon(1e-12));
  view.setSaturationPercentiles(0, 100);
  CHECK(view.colourRange()[0] == 0.0);
  CHECK(view.colourRange()[1] == Approx(n - 1.0));

  // The pth percentile of 0 … n−1 is p/100 × (n − 1).
  view.setSaturationPercentiles(5, 95);
  CHECK(view.colourRange()[0] == Approx(0.05 * (n - 1)).epsilon(1e-12));
  CHECK(view.colourRange()[1] == Approx(0.95 * (n - 1)).epsilon(1e-12));
  // Beyond the range the colour saturates at the end colours.
  const auto top = view.trackColourOf(view.colourRange()[1]);
  const auto beyond = view.trackColourOf(n - 1.0);
  for (int k = 0; k < 3; ++k) CHECK(beyond[k] == top[k]);

  // The grid's 2nd and 98th percentiles of its finite values, sorted here.
  const TestGrid t = makeGrid();
  view.setSaturationPercentiles(2, 98);
  view.setGrid(t.grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  std::vector<double> finite;
  for (double v : t.grid->values)
    if (std::isfinite(v)) finite.push_back(v);
  std::sort(finite.begin(), finite.end());
  auto percentile = [&](double p) {
    const double rank = p / 100 * (finite.size() - 1);
    const auto k = static_cast<std::size_t>(rank);
    return finite[k] + (rank - k) * (finite[std::min(k + 1, finite.size() - 1)] - finite[k]);
  };
  CHECK(view.gridColourRange()[0] == Approx(percentile(2)).epsilon(1e-12));
  CHECK(view.gridColourRange()[1] == Approx(percentile(98)).epsilon(1e-12));
  CHECK(view.colourRange()[0] == Approx(0.02 * (n - 1)).epsilon(1e-12));
  CHECK_THROWS_AS(view.setSaturationPercentiles(60, 40), std::invalid_argument);

  // A shared channel colours the track from the caller's values, not from a copy of them.
  const auto shared = std::make_shared<const std::vector<double>>(ramp);
  view.setExtraChannel(QStringLiteral("tmi_cal"), QStringLiteral("nT"), shared);
  CHECK(view.colourValues().data() == shared->data());
  CHECK(view.colourRange()[1] == Approx(0.98 * (n - 1)).epsilon(1e-12));

  // A wrong-length channel is refused; a new log removes the extra channels.
  CHECK_THROWS_AS(view.setExtraChannel(QStringLiteral("bad"), QStringLiteral("nT"), {1.0, 2.0}),
                  auvmag::Error);
  CHECK_THROWS_AS(view.setExtraChannel(QStringLiteral("bad"), QStringLiteral("nT"),
                                       std::shared_ptr<const std::vector<double>>()),
                  auvmag::Error);
  QSignalSpy changed(&view, &TrackMapView::colourChannelChanged);
  view.setLog(lawnmowerLog());
  CHECK_FALSE(view.availableChannels().contains(QStringLiteral("tmi_cal")));
  CHECK(view.colourChannel() == QStringLiteral("depth"));
  CHECK(changed.count() == 1);
}

TEST_CASE("Crossovers, targets and the marker are drawn at their positions in their colours") {
  auto log = lawnmowerLog();
  const std::vector<Sample> samples = lawnmower();
  TrackMapView view;
  view.setLog(log);
  // Crossings at three points between the lines, so the track is not under them.
  const GeographicLib::LocalCartesian local(kLat0_deg, kLon0_deg, 0);
  auto latLon = [&](double east_m, double north_m) {
    double lat, lon, h;
    local.Reverse(east_m, north_m, 0, lat, lon, h);
    return std::array<double, 2>{lat, lon};
  };
  auvmag::crossovers::CrossoverResult result;
  result.field = "anomaly";
  result.line_names = {"L1", "L2"};
  const double differences_nT[3] = {-4.0, 1.0, 6.0};
  const std::array<double, 2> crossing_en[3] = {{100, 25}, {200, 75}, {300, 125}};
  for (int k = 0; k < 3; ++k) {
    auvmag::crossovers::Crossing c;
    c.line_a = 0;
    c.line_b = 1;
    const auto ll = latLon(crossing_en[k][0], crossing_en[k][1]);
    c.lat_deg = ll[0];
    c.lon_deg = ll[1];
    c.value_a = 100.0 + differences_nT[k];
    c.value_b = 100.0;
    result.crossings.push_back(c);
  }
  view.setSaturationPercentiles(0, 100);
  view.setCrossovers(result);
  view.setLayerStyle(auvmag::widgets::MapLayer::Crossovers, {true, 1.0, 9.0});
  // Symmetric about 0: ±max |difference|.
  CHECK(view.crossoverColourRange()[0] == Approx(-6.0));
  CHECK(view.crossoverColourRange()[1] == Approx(6.0));

  const auto wreck = latLon(60, 175);
  const auto buoy = latLon(340, 175);
  view.setTargets({{"wreck", wreck[0], wreck[1]}, {"buoy", buoy[0], buoy[1]}});
  const auto marker = latLon(200, 175);
  view.setMarker(marker[0], marker[1]);
  show(view, 900, 650);
  QImage image = frame(view);

  for (int k = 0; k < 3; ++k) {
    const auto ll = latLon(crossing_en[k][0], crossing_en[k][1]);
    const QPoint p = rounded(pixelOf(view, ll[0], ll[1], image));
    const QRgb rgb = image.pixel(p);
    INFO("crossing " << k << " at " << p.x() << "," << p.y() << ": " << qRed(rgb) << ","
                     << qGreen(rgb) << "," << qBlue(rgb));
    CHECK(colourDistance(rgb, view.crossoverColourOf(differences_nT[k])) <= 6);
    // The 9 px square is there 3 px off centre too, and its 2 px dark outline 5 px off.
    CHECK(colourDistance(image.pixel(p + QPoint(3, -3)),
                         view.crossoverColourOf(differences_nT[k])) <= 6);
    CHECK(colourDistance(image.pixel(p + QPoint(5, 0)), {0.05, 0.05, 0.07}) <= 12);
  }
  // The colours differ: negative is blue, positive red.
  const QRgb negative =
      image.pixel(rounded(pixelOf(view, latLon(100, 25)[0], latLon(100, 25)[1], image)));
  const QRgb positive =
      image.pixel(rounded(pixelOf(view, latLon(300, 125)[0], latLon(300, 125)[1], image)));
  CHECK(qBlue(negative) > qRed(negative) + 40);
  CHECK(qRed(positive) > qBlue(positive) + 40);

  for (const auto& target : {wreck, buoy}) {
    const QPoint p = rounded(pixelOf(view, target[0], target[1], image));
    CHECK(colourDistance(image.pixel(p), TrackMapView::targetColour()) <= 6);
    // The name is written to the right of the symbol: light text pixels there.
    int text = 0;
    for (int dx = 12; dx < 50; ++dx)
      for (int dy = -6; dy <= 6; ++dy)
        if (qGreen(image.pixel(p + QPoint(dx, dy))) > 200) ++text;
    CHECK(text > 10);
  }

  // The marker's arms (4 … 13 px from its centre) in the marker colour, its centre open.
  const QPoint m = rounded(pixelOf(view, marker[0], marker[1], image));
  for (const QPoint arm : {QPoint(8, 0), QPoint(-8, 0), QPoint(0, 8), QPoint(0, -8)})
    CHECK(colourDistance(image.pixel(m + arm), TrackMapView::markerColour()) <= 6);
  CHECK(colourDistance(image.pixel(m), TrackMapView::backgroundColour()) < 6);
  view.setMarker(kNaN, kNaN);
  image = frame(view);
  CHECK(colourDistance(image.pixel(m + QPoint(8, 0)), TrackMapView::backgroundColour()) < 6);

  // The north arrow, top right of the data (left of the legend): in the foreground colour.
  int arrow = 0;
  const int data_width = view.renderer()->GetSize()[0];
  CHECK(data_width == image.width() - view.legend().width());
  for (int y = 30; y < 62; ++y)
    for (int x = data_width - 46; x < data_width - 26; ++x)
      if (qRed(image.pixel(x, y)) > 200 && qBlue(image.pixel(x, y)) > 200) ++arrow;
  CHECK(arrow > 80);

  view.clearCrossovers();
  image = frame(view);
  const QPoint gone = rounded(pixelOf(view, latLon(200, 75)[0], latLon(200, 75)[1], image));
  CHECK(colourDistance(image.pixel(gone), TrackMapView::backgroundColour()) < 6);
}

TEST_CASE("Screenshot: a field-coloured track over a grid, with targets and crossovers") {
  auto log = lawnmowerLog();
  const std::vector<Sample> samples = lawnmower();
  const TestGrid t = makeGrid();
  TrackMapView view;
  view.setLog(log);
  std::vector<double> anomaly(log->size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    anomaly[i] =
        30 *
        std::exp(-(std::pow(samples[i].east_m - 220, 2) + std::pow(samples[i].north_m - 110, 2)) /
                 8000.0);
  view.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"), anomaly);
  REQUIRE(view.setColourChannel(QStringLiteral("anomaly")));
  view.setSaturationPercentiles(1, 99);
  view.setGrid(t.grid, QStringLiteral("grid anomaly"), QStringLiteral("nT"));
  const GeographicLib::LocalCartesian local(kLat0_deg, kLon0_deg, 0);
  double lat, lon, h;
  local.Reverse(220, 110, 0, lat, lon, h);
  view.setTargets({{"wreck", lat, lon}});
  auvmag::crossovers::CrossoverResult result;
  result.field = "anomaly";
  for (int k = 0; k < 4; ++k) {
    auvmag::crossovers::Crossing c;
    local.Reverse(80.0 + 80 * k, 50.0 * k, 0, c.lat_deg, c.lon_deg, h);
    c.value_a = 1.5 * k - 2;
    result.crossings.push_back(c);
  }
  view.setCrossovers(result);
  view.setMarker(samples[300].lat_deg, samples[300].lon_deg);
  show(view, 1000, 720);
  const QImage image = view.renderImage();
  CHECK(image.size() == view.size() * view.devicePixelRatio());
  CHECK(nonBackground(image.convertToFormat(QImage::Format_RGB32),
                      TrackMapView::backgroundColour()) > 100000);
  REQUIRE(image.save(screenshotPath("map_grid.png")));
}

TEST_CASE("The lasso selects exactly the samples inside the drawn polygon, in order") {
  auto log = lawnmowerLog();
  const std::vector<Sample> samples = lawnmower();
  TrackMapView view;
  view.setLog(log);
  show(view, 900, 650);
  QImage image = frame(view);
  CHECK_FALSE(view.lassoMode());
  view.setLassoMode(true);

  // The rectangle 101 … 299 m east, 25 … 125 m north holds lines 2 and 3 from 102 to 298 m:
  // every edge is at least 1 m (> 1 px) from a sample.
  const GeographicLib::LocalCartesian local(kLat0_deg, kLon0_deg, 0);
  auto corner = [&](double east_m, double north_m) {
    double lat, lon, h;
    local.Reverse(east_m, north_m, 0, lat, lon, h);
    return rounded(pixelOf(view, lat, lon, image) / view.devicePixelRatioF());
  };
  const QPoint c1 = corner(101, 25), c2 = corner(299, 25), c3 = corner(299, 125),
               c4 = corner(101, 125);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples[i].east_m > 101 && samples[i].east_m < 299 && samples[i].north_m > 25 &&
        samples[i].north_m < 125)
      expected.push_back(i);
  REQUIRE(expected.size() == 2 * 99);

  vtkCamera* camera = view.renderer()->GetActiveCamera();
  double focal_before[3];
  camera->GetFocalPoint(focal_before);
  std::vector<std::vector<std::size_t>> selections;
  QObject::connect(&view, &TrackMapView::lassoSelected,
                   [&](std::vector<std::size_t> indices) { selections.push_back(indices); });
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, c1);
  QTest::mouseMove(&view, c2);
  QTest::mouseMove(&view, c3);
  QTest::mouseMove(&view, c4);
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, c4);
  REQUIRE(selections.size() == 1);
  CHECK(selections[0] == expected);
  // The drag drew the polygon instead of panning.
  double focal_after[3];
  camera->GetFocalPoint(focal_after);
  CHECK(focal_after[0] == focal_before[0]);
  CHECK(focal_after[1] == focal_before[1]);
  image = frame(view);
  const QPoint mid = (c1 + c2) / 2 * view.devicePixelRatioF();
  CHECK(qRed(image.pixel(mid)) > 200);  // the yellow outline
  CHECK(qBlue(image.pixel(mid)) < 120);

  // Lasso off: the same drag pans again.
  view.setLassoMode(false);
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, c1);
  QTest::mouseMove(&view, c2);
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, c2);
  camera->GetFocalPoint(focal_after);
  CHECK(focal_after[0] != focal_before[0]);
  CHECK(selections.size() == 1);
}

TEST_CASE("Linked cameras: panning one view moves and repaints the other; centreOn centres") {
  auto log = lawnmowerLog();
  TrackMapView raw, calibrated;
  raw.setLog(log);
  calibrated.setLog(log);
  show(raw, 700, 500);
  show(calibrated, 700, 500);
  raw.linkCamera(&calibrated);
  CHECK(calibrated.renderer()->GetActiveCamera() == raw.renderer()->GetActiveCamera());
  raw.renderImage();
  calibrated.renderImage();

  vtkCamera* shared = raw.renderer()->GetActiveCamera();
  double before[3];
  shared->GetFocalPoint(before);
  const double m_per_px = 2 * shared->GetParallelScale() / (raw.height() * raw.devicePixelRatioF());
  QSignalSpy raw_swapped(&raw, &QOpenGLWidget::frameSwapped);
  QTest::mousePress(&calibrated, Qt::LeftButton, Qt::NoModifier, QPoint(300, 250));
  QTest::mouseMove(&calibrated, QPoint(350, 250));
  QTest::mouseMove(&calibrated, QPoint(400, 250));
  QTest::mouseRelease(&calibrated, Qt::LeftButton, Qt::NoModifier, QPoint(400, 250));
  double after[3];
  raw.renderer()->GetActiveCamera()->GetFocalPoint(after);
  CHECK(after[0] - before[0] == Approx(-100 * m_per_px).epsilon(0.02));
  CHECK(after[1] == Approx(before[1]).margin(1e-9));
  // The other view repaints by itself.
  CHECK((raw_swapped.count() > 0 || raw_swapped.wait(2000)));
  // ... and then both stay idle: a shared camera must not make them repaint each other forever.
  QTest::qWait(100);
  QSignalSpy raw_idle(&raw, &QOpenGLWidget::frameSwapped);
  QSignalSpy calibrated_idle(&calibrated, &QOpenGLWidget::frameSwapped);
  QTest::qWait(300);
  CHECK(raw_idle.count() == 0);
  CHECK(calibrated_idle.count() == 0);

  // A wheel notch in the raw view zooms the calibrated one.
  const double scale = shared->GetParallelScale();
  QWheelEvent wheel(QPointF(350, 250), raw.mapToGlobal(QPointF(350, 250)), QPoint(), QPoint(0, 120),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&raw, &wheel);
  CHECK(calibrated.renderer()->GetActiveCamera()->GetParallelScale() == Approx(scale / 1.2));

  // Unlinked, the calibrated view keeps the camera it had and no longer follows.
  calibrated.unlinkCamera();
  CHECK(calibrated.renderer()->GetActiveCamera() != raw.renderer()->GetActiveCamera());
  CHECK(calibrated.renderer()->GetActiveCamera()->GetParallelScale() == Approx(scale / 1.2));
  QApplication::sendEvent(&raw, &wheel);
  CHECK(calibrated.renderer()->GetActiveCamera()->GetParallelScale() == Approx(scale / 1.2));

  // centreOn puts sample 700 at the view's centre and keeps the zoom.
  const std::vector<Sample> samples = lawnmower();
  const double zoom = calibrated.renderer()->GetActiveCamera()->GetParallelScale();
  calibrated.centreOn(samples[700].lat_deg, samples[700].lon_deg);
  const QImage image = frame(calibrated);
  const QPointF p = pixelOf(calibrated, samples[700].lat_deg, samples[700].lon_deg, image);
  // The centre of the data, beside the legend column.
  CHECK(p.x() == Approx(calibrated.renderer()->GetSize()[0] / 2.0).margin(1.0));
  CHECK(p.y() == Approx(image.height() / 2.0).margin(1.0));
  CHECK(calibrated.renderer()->GetActiveCamera()->GetParallelScale() == zoom);
  CHECK(colourDistance(image.pixel(rounded(p)), TrackMapView::backgroundColour()) > 60);
}

TEST_CASE("renderImage has the view's size and shows the track") {
  TrackMapView view;
  view.setLog(lawnmowerLog());
  show(view, 640, 480);
  const QImage image = view.renderImage();
  CHECK(image.width() == static_cast<int>(std::lround(640 * view.devicePixelRatioF())));
  CHECK(image.height() == static_cast<int>(std::lround(480 * view.devicePixelRatioF())));
  // Five 400 m lines and their legs, 3 px wide plus the halo: thousands of pixels.
  CHECK(nonBackground(image.convertToFormat(QImage::Format_RGB32),
                      TrackMapView::backgroundColour()) > 5000);
}

TEST_CASE("Without a log the projection centres on the grid; coordinates read in UTM") {
  const TestGrid t = makeGrid();
  TrackMapView view;
  view.setGrid(t.grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  double lat, lon;
  GeographicLib::UTMUPS::Reverse(t.zone.zone, t.zone.northern, t.grid->west_m + 16 * t.grid->cell_m,
                                 t.grid->north_m - 13 * t.grid->cell_m, lat, lon);
  CHECK(view.projection().lat0_deg() == Approx(lat).margin(1e-9));
  CHECK(view.projection().lon0_deg() == Approx(lon).margin(1e-9));
  show(view, 700, 500);
  const QImage image = frame(view);
  // The grid fills the fitted view: its centre, the corner shared by cells 15–16 × 12–13 (where
  // the pixel's colour is any of the four's), is the map's centre, and the centre of cell
  // (16, 13) is within a cell of it in that cell's colour.
  const QPointF centre = toImage(view.renderer(), 0, 0, 0, image.height());
  const auto cell = gridPointLocal(view, t, t.grid->centreEast(16), t.grid->centreNorth(13));
  const QPointF cell_centre =
      toImage(view.renderer(), cell.east_m, cell.north_m, 0, image.height());
  const QPointF cell_east = toImage(view.renderer(), t.grid->cell_m, 0, 0, image.height());
  CHECK(std::hypot(cell_centre.x() - centre.x(), cell_centre.y() - centre.y()) <
        cell_east.x() - centre.x());
  CHECK(colourDistance(image.pixel(rounded(cell_centre)), view.gridColourOf(t.value(16, 13))) <= 6);
  view.setGrid(nullptr, {}, {});
  CHECK(std::isnan(view.gridColourRange()[0]));
  const QImage cleared = frame(view);
  CHECK(colourDistance(cleared.pixel(rounded(centre)), TrackMapView::backgroundColour()) < 6);

  // The status-bar text: GeographicLib's UTM coordinates of the same point, to 0.1 m.
  int zone;
  bool northp;
  double x, y;
  GeographicLib::UTMUPS::Forward(kLat0_deg, kLon0_deg, zone, northp, x, y);
  CHECK(TrackMapView::coordinateText(kLat0_deg, kLon0_deg) ==
        QStringLiteral("43.050000, 5.950000  |  UTM 31N %1 E %2 N")
            .arg(x, 0, 'f', 1)
            .arg(y, 0, 'f', 1));
  GeographicLib::UTMUPS::Forward(-33.9, 18.4, zone, northp, x, y);
  CHECK(TrackMapView::coordinateText(-33.9, 18.4) ==
        QStringLiteral("-33.900000, 18.400000  |  UTM 34S %1 E %2 N")
            .arg(x, 0, 'f', 1)
            .arg(y, 0, 'f', 1));
  CHECK(TrackMapView::coordinateText(86.0, 10.0) == QStringLiteral("86.000000, 10.000000"));
  CHECK(TrackMapView::coordinateText(kNaN, 10.0).isEmpty());
}

TEST_CASE("The 3D view puts the track at −depth × exaggeration and the seabed under it") {
  auto log = lawnmowerLog();
  const std::vector<Sample> samples = lawnmower();
  TrackView3D view;
  view.setLog(log);
  CHECK(view.verticalExaggeration() == 5.0);
  CHECK(view.depthRange()[0] == Approx(20.0));
  CHECK(view.depthRange()[1] == Approx(24.0));
  const auto p0 = view.scenePoint(0);
  const auto en0 = view.projection().toLocal(samples[0].lat_deg, samples[0].lon_deg);
  CHECK(p0[0] == Approx(en0.east_m));
  CHECK(p0[1] == Approx(en0.north_m));
  CHECK(p0[2] == Approx(-20.0 * 5));
  view.setVerticalExaggeration(10);
  CHECK(view.scenePoint(0)[2] == Approx(-200.0));
  CHECK(view.scenePoint(log->size() - 1)[2] == Approx(-240.0));
  CHECK_THROWS_AS(view.setVerticalExaggeration(0), std::invalid_argument);
  view.setVerticalExaggeration(5);

  show(view, 1000, 720);
  const QImage image = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  // Every 50th sample's projected pixel has the track drawn within 2 px.
  int checked = 0, drawn = 0;
  for (std::size_t i = 0; i < log->size(); i += 50) {
    const auto p = view.scenePoint(i);
    const QPoint px = rounded(toImage(view.renderer(), p[0], p[1], p[2], image.height()));
    ++checked;
    bool near = false;
    for (int dy = -2; dy <= 2 && !near; ++dy)
      for (int dx = -2; dx <= 2 && !near; ++dx)
        near =
            image.rect().contains(px + QPoint(dx, dy)) &&
            colourDistance(image.pixel(px + QPoint(dx, dy)), TrackView3D::backgroundColour()) > 60;
    if (near) ++drawn;
  }
  CHECK(checked == 23);
  CHECK(drawn == checked);
  // The seabed line (8 m under the vehicle = 40 m exaggerated) is drawn in its brown.
  const auto p = view.scenePoint(100);
  const QPoint seabed = rounded(toImage(view.renderer(), p[0], p[1], p[2] - 40, image.height()));
  bool brown = false;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const QRgb c = image.pixel(seabed + QPoint(dx, dy));
      brown = brown || (qRed(c) > 150 && qRed(c) > qBlue(c) + 50);
    }
  CHECK(brown);
  REQUIRE(image.save(screenshotPath("map_3d.png")));

  view.setLog(nullptr);
  CHECK(std::isnan(view.depthRange()[0]));
}
