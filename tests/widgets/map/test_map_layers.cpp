// The map's layers, legends and colour scales under a real X server (xvfb-run): the 2–98 %
// default stretch and histogram equalisation against known values, legends with round ticks
// inside their column, one scale shared by a raw | calibrated pair, crossover markers of a
// constant size on screen, hidden layers not drawn, hill-shading, the values read under the
// cursor and the 3D view coloured as the 2D map.

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QTest>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "display/hill_shade.hpp"
#include "geodesy/local_projection.hpp"
#include "gridding/utm.hpp"
#include "map/ColourScale.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "map_testing.hpp"
#include "test_output.hpp"
#include "widgets/utm_test_grid.hpp"

using namespace auvmag::testing::map;
using auvmag::widgets::ColourScale;
using auvmag::widgets::ColourStretch;
using auvmag::widgets::MapLayer;
using auvmag::widgets::MapLegend;
using auvmag::widgets::Palette;
using auvmag::widgets::TrackMapView;
using auvmag::widgets::TrackView3D;

namespace {

QString screenshotPath(const char* name) {
  static const std::filesystem::path dir =
      auvmag::testing::freshOutputDir("screenshots/map_layers");
  return QString::fromStdString((dir / name).string());
}

std::vector<double> ramp(std::size_t n, double scale = 1, double offset = 0) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = offset + scale * static_cast<double>(i);
  return v;
}

// The NumPy-default percentile of `values`.
double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double rank = p / 100 * (values.size() - 1);
  const auto k = static_cast<std::size_t>(rank);
  return values[k] + (rank - k) * (values[std::min(k + 1, values.size() - 1)] - values[k]);
}

auvmag::crossovers::CrossoverResult crossings(const std::vector<std::array<double, 3>>& e_n_diff) {
  auvmag::crossovers::CrossoverResult result;
  result.field = "anomaly";
  result.line_names = {"L1", "L2"};
  for (const auto& [east_m, north_m, difference] : e_n_diff) {
    auvmag::crossovers::Crossing c;
    c.line_a = 0;
    c.line_b = 1;
    const auto ll = surveyFrame().toGeographic(east_m, north_m);
    c.lat_deg = ll.lat_deg;
    c.lon_deg = ll.lon_deg;
    c.value_a = 50 + difference;
    c.value_b = 50;
    result.crossings.push_back(c);
  }
  return result;
}

// The width of the run of pixels around `centre` on its row within `tolerance` of `colour`.
int runWidth(const QImage& image, QPoint centre, const std::array<double, 3>& colour) {
  int left = 0, right = 0;
  while (colourDistance(image.pixel(centre - QPoint(left + 1, 0)), colour) <= 12) ++left;
  while (colourDistance(image.pixel(centre + QPoint(right + 1, 0)), colour) <= 12) ++right;
  return left + right + 1;
}

// Steps of 1, 2, 2.5 or 5 × 10^k: the ladder of render/AxisTicks.
bool isRoundStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / decade;
  return std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 2.5) < 1e-6 ||
         std::abs(m - 5) < 1e-6;
}

}  // namespace

TEST_CASE("The default stretch is the 2nd to 98th percentile; equalisation centres the median") {
  // A skewed field: most values small, a long tail, as a magnetic anomaly over one target.
  std::vector<double> values;
  for (int i = 0; i < 1001; ++i) values.push_back(std::pow(i / 1000.0, 3) * 500 - 20);
  TrackMapView view;
  auto log = std::make_shared<auvmag::io::DiveLog>(*linesLog(2));
  log->time_s.resize(values.size());
  log->lat_deg.resize(values.size(), log->lat_deg.back());
  log->lon_deg.resize(values.size(), log->lon_deg.back());
  log->depth_m.resize(values.size(), 10.0);
  for (std::size_t i = 0; i < values.size(); ++i) log->time_s[i] = static_cast<double>(i);
  view.setLog(log);
  view.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"), values);
  REQUIRE(view.setColourChannel(QStringLiteral("anomaly")));
  CHECK(view.colourRange()[0] == Approx(percentile(values, 2)).epsilon(1e-12));
  CHECK(view.colourRange()[1] == Approx(percentile(values, 98)).epsilon(1e-12));
  CHECK(view.colourStretch() == ColourStretch::Linear);
  const double median = percentile(values, 50);
  // Linear: the median of a skewed field is far below the palette's middle.
  CHECK(view.trackScale().position(median) < 0.2);

  view.setColourStretch(ColourStretch::HistogramEqualised);
  CHECK(view.colourRange()[0] == Approx(percentile(values, 2)).epsilon(1e-12));
  CHECK(view.trackScale().position(median) == Approx(0.5).margin(1e-9));
  const auto middle = ColourScale::paletteColour(Palette::Viridis, 0.5);
  const auto at_median = view.trackColourOf(median);
  for (int k = 0; k < 3; ++k) CHECK(at_median[k] == Approx(middle[k]).margin(1e-9));
  // The quartiles fall at a quarter and three quarters of the palette (within one bin of 256).
  const double q1 = percentile(values, 25), q3 = percentile(values, 75);
  CHECK(view.trackScale().position(q1) == Approx(0.25).margin(1.0 / 256));
  CHECK(view.trackScale().position(q3) == Approx(0.75).margin(1.0 / 256));
  // Beyond the saturation, the ends.
  CHECK(view.trackScale().position(-1000) == 0.0);
  CHECK(view.trackScale().position(1000) == 1.0);
}

TEST_CASE("Each coloured layer has a legend beside the data, with round ticks, none clipped") {
  auto log = linesLog(2);
  TrackMapView view;
  view.setLog(log);
  view.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"),
                       ramp(log->size(), 0.37, -60));
  REQUIRE(view.setColourChannel(QStringLiteral("anomaly")));
  view.setCrossovers(crossings({{60, 20, -3.3}, {150, 60, 1.2}, {240, 100, 4.9}}));
  auto grid = auvmag::testing::utmGridFrom(kLat0_deg, kLon0_deg, 10, 30, 20);
  for (int r = 0; r < grid->rows; ++r)
    for (int c = 0; c < grid->cols; ++c) grid->values.push_back(3.1 * c - 2.3 * r + 0.01 * c * r);
  view.setGrid(grid, QStringLiteral("anomaly"), QStringLiteral("nT"));

  for (const auto& [w, h] : {std::pair{700, 460}, std::pair{560, 440}}) {
    show(view, w, h);
    const QImage image = frame(view);
    const MapLegend& legend = view.legend();
    REQUIRE(legend.isVisible());
    REQUIRE(legend.entries().size() == 3);
    CHECK(legend.entries()[0].title == QStringLiteral("Track: anomaly (nT)"));
    CHECK(legend.entries()[1].title == QStringLiteral("Grid: anomaly (nT)"));
    CHECK(legend.entries()[2].title == QStringLiteral("Crossovers: difference (nT)"));
    // The legend is a column at the right, and the data's viewport ends where it starts.
    CHECK(legend.geometry().right() == view.width() - 1);
    CHECK(legend.geometry().top() == 0);
    CHECK(legend.geometry().height() == view.height());
    CHECK(view.renderer()->GetSize()[0] ==
          Approx(image.width() - legend.width() * image.devicePixelRatio()).margin(1));
    for (const MapLegend::Text& t : legend.texts()) {
      INFO(t.text.toStdString() << " at " << t.rect.x() << "," << t.rect.y() << " "
                                << t.rect.width() << "×" << t.rect.height() << " in "
                                << legend.width() << "×" << legend.height());
      CHECK(legend.rect().contains(t.rect));
    }
    for (std::size_t k = 0; k < legend.entries().size(); ++k) {
      const std::vector<double> ticks = legend.tickValues(k);
      const auto range = legend.entries()[k].scale.range();
      INFO("legend " << k << " at " << w << "×" << h);
      CHECK(ticks.size() >= 4);
      for (std::size_t i = 1; i < ticks.size(); ++i) {
        CHECK(isRoundStep(ticks[i] - ticks[i - 1]));
        CHECK(ticks[i] - ticks[i - 1] == Approx(ticks[1] - ticks[0]));
      }
      for (double t : ticks) {
        CHECK(t >= range[0] - 1e-9);
        CHECK(t <= range[1] + 1e-9);
      }
    }
  }
  REQUIRE(frame(view).save(screenshotPath("legends.png")));

  // Hiding a layer removes its legend; no coloured layer, no legend and the full width.
  view.setLayerStyle(MapLayer::Grid, {false, 1.0, 1.0});
  CHECK(view.legend().entries().size() == 2);
  for (MapLayer layer : {MapLayer::Track, MapLayer::Crossovers})
    view.setLayerStyle(layer, {false, 1.0, 3.0});
  CHECK_FALSE(view.legend().isVisible());
  CHECK(view.renderer()->GetSize()[0] == Approx(view.width() * view.devicePixelRatioF()).margin(1));
}

TEST_CASE("A raw | calibrated pair shares one colour scale and shows one legend") {
  auto log = linesLog(2);
  const std::size_t n = log->size();
  TrackMapView raw, calibrated;
  raw.setLog(log);
  calibrated.setLog(log);
  raw.shareColourScales(&calibrated);
  raw.setLegendVisible(false);
  const std::vector<double> raw_values = ramp(n, 1.0, -300), cal_values = ramp(n, 0.1, 20);
  raw.setExtraChannel(QStringLiteral("anomaly_raw"), QStringLiteral("nT"), raw_values);
  REQUIRE(raw.setColourChannel(QStringLiteral("anomaly_raw")));
  calibrated.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"), cal_values);
  REQUIRE(calibrated.setColourChannel(QStringLiteral("anomaly")));
  raw.setCrossovers(crossings({{60, 20, -30}, {150, 60, 12}}));
  calibrated.setCrossovers(crossings({{60, 20, -1.5}, {150, 60, 0.5}}));

  std::vector<double> both = raw_values;
  both.insert(both.end(), cal_values.begin(), cal_values.end());
  for (const TrackMapView* v : {&raw, &calibrated}) {
    CHECK(v->colourRange()[0] == Approx(percentile(both, 2)).epsilon(1e-12));
    CHECK(v->colourRange()[1] == Approx(percentile(both, 98)).epsilon(1e-12));
    // ±max |2nd, 98th percentile| of all four differences.
    const double half = std::max(std::abs(percentile({-30, 12, -1.5, 0.5}, 2)),
                                 std::abs(percentile({-30, 12, -1.5, 0.5}, 98)));
    CHECK(v->crossoverColourRange()[1] == Approx(half));
  }
  for (double value : {-250.0, 30.0, 60.0}) {
    const auto a = raw.trackColourOf(value), b = calibrated.trackColourOf(value);
    for (int k = 0; k < 3; ++k) CHECK(a[k] == b[k]);
  }
  // A new saturation on one pane reaches both.
  calibrated.setSaturationPercentiles(10, 90);
  raw.setSaturationPercentiles(10, 90);
  CHECK(raw.colourRange()[0] == Approx(percentile(both, 10)).epsilon(1e-12));
  CHECK(calibrated.colourRange()[0] == Approx(percentile(both, 10)).epsilon(1e-12));

  show(raw, 400, 300);
  show(calibrated, 400, 300);
  QApplication::processEvents();
  CHECK_FALSE(raw.legend().isVisible());
  CHECK(calibrated.legend().isVisible());
}

TEST_CASE("Crossover markers keep their size on screen at any zoom; hidden layers are not drawn") {
  auto log = linesLog(2);
  TrackMapView view;
  view.setLog(log);
  view.setLayerStyle(MapLayer::Track, {false, 1.0, 3.0});
  view.setSaturationPercentiles(0, 100);
  // Between the lines, so nothing else is under the markers.
  view.setCrossovers(crossings({{100, 20, 4.0}, {200, 60, 4.0}}));
  view.setLayerStyle(MapLayer::Crossovers, {true, 1.0, 9.0});
  show(view, 700, 500);
  const auto red = view.crossoverColourOf(4.0);

  QImage image = frame(view);
  QPoint a = surveyPixel(view, 100, 20, image.height()),
         b = surveyPixel(view, 200, 60, image.height());
  const int width_far = runWidth(image, a, red);
  const double apart_far = std::hypot(b.x() - a.x(), b.y() - a.y());
  CHECK(width_far == Approx(9 * image.devicePixelRatio()).margin(1));

  vtkCamera* camera = view.renderer()->GetActiveCamera();
  camera->SetParallelScale(camera->GetParallelScale() / 3);
  const auto middle = surveyFrame().toGeographic(150, 40);
  view.centreOn(middle.lat_deg, middle.lon_deg);
  image = frame(view);
  a = surveyPixel(view, 100, 20, image.height());
  b = surveyPixel(view, 200, 60, image.height());
  REQUIRE(image.rect().contains(a));
  REQUIRE(image.rect().contains(b));
  // Three times closer: the markers three times further apart, the same size.
  CHECK(std::hypot(b.x() - a.x(), b.y() - a.y()) == Approx(3 * apart_far).epsilon(0.02));
  CHECK(runWidth(image, a, red) == width_far);
  CHECK(runWidth(image, b, red) == width_far);

  // Hidden: the background shows where the marker was.
  view.setLayerStyle(MapLayer::Crossovers, {false, 1.0, 9.0});
  image = frame(view);
  CHECK(colourDistance(image.pixel(a), TrackMapView::backgroundColour()) < 8);
}

TEST_CASE("Hill-shading lights the slopes facing the sun, and the cursor reads the grid") {
  // A ridge running north-south: the west flank faces the north-west sun, the east flank not.
  const int cols = 21, rows = 9;
  std::vector<double> ridge;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) ridge.push_back(10.0 - std::abs(c - 10.0));
  const std::vector<double> shade = auvmag::display::hillShade(ridge, cols, rows);
  CHECK(shade[4 * cols + 5] > 1.05);   // west flank, lit
  CHECK(shade[4 * cols + 15] < 0.95);  // east flank, in shadow
  // A flat grid keeps its colours; NaN cells get 1.
  std::vector<double> flat(cols * rows, 7.0);
  flat[3] = std::nan("");
  for (double s : auvmag::display::hillShade(flat, cols, rows)) CHECK(s == 1.0);

  auto grid = auvmag::testing::utmGridFrom(kLat0_deg, kLon0_deg, 20, cols, rows);
  const auto zone = auvmag::gridding::utmZoneAt(kLat0_deg, kLon0_deg);
  grid->values = ridge;
  TrackMapView view;
  view.setGrid(grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  show(view, 700, 400);
  view.setSaturationPercentiles(0, 100);
  const auto cell_pixel = [&](int c, int r, const QImage& image) {
    double lat, lon;
    auvmag::gridding::fromUtm(zone, grid->centreEast(c), grid->centreNorth(r), lat, lon);
    const auto en = view.projection().toLocal(lat, lon);
    vtkNew<vtkCoordinate> coordinate;
    coordinate->SetCoordinateSystemToWorld();
    coordinate->SetValue(en.east_m, en.north_m, 0);
    const double* d = coordinate->GetComputedDoubleDisplayValue(view.renderer());
    return QPoint(static_cast<int>(d[0]), static_cast<int>(image.height() - 1 - d[1]));
  };
  QImage image = frame(view);
  const QRgb west_plain = image.pixel(cell_pixel(5, 4, image));
  const QRgb east_plain = image.pixel(cell_pixel(15, 4, image));
  CHECK(west_plain == east_plain);  // the same value, the same colour
  view.setHillShading(true);
  image = frame(view);
  const QRgb west = image.pixel(cell_pixel(5, 4, image)),
             east = image.pixel(cell_pixel(15, 4, image));
  CHECK(qGray(west) > qGray(west_plain));
  CHECK(qGray(east) < qGray(east_plain));
  REQUIRE(image.save(screenshotPath("hill_shade.png")));
  // Half opaque: halfway between the cell's colour and the background.
  view.setHillShading(false);
  const QPoint p = cell_pixel(3, 4, image);
  const auto colour = view.gridColourOf(3.0), bg = TrackMapView::backgroundColour();
  CHECK(colourDistance(frame(view).pixel(p), colour) < 6);
  view.setLayerStyle(MapLayer::Grid, {true, 0.5, 1.0});
  const QRgb half = frame(view).pixel(p);
  INFO("half " << qRed(half) << "," << qGreen(half) << "," << qBlue(half));
  CHECK(colourDistance(
            half, {(colour[0] + bg[0]) / 2, (colour[1] + bg[1]) / 2, (colour[2] + bg[2]) / 2}) < 9);

  // The grid's value at a cell centre, and in the read-out.
  double lat, lon;
  auvmag::gridding::fromUtm(zone, grid->centreEast(7), grid->centreNorth(2), lat, lon);
  CHECK(view.gridValueAt(lat, lon) == 7.0);
  auvmag::gridding::fromUtm(zone, grid->west_m - 5, grid->north_m - 5, lat, lon);
  CHECK(std::isnan(view.gridValueAt(lat, lon)));
  auvmag::gridding::fromUtm(zone, grid->centreEast(7), grid->centreNorth(2), lat, lon);
  const auto en = view.projection().toLocal(lat, lon);
  CHECK(view.valueReadout(en.east_m, en.north_m) == QStringLiteral("grid 7.00 nT"));
}

TEST_CASE("The track's read-out names the nearest sample's value") {
  auto log = linesLog(2);
  TrackMapView view;
  view.setLog(log);
  view.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"), ramp(log->size(), 0.5));
  REQUIRE(view.setColourChannel(QStringLiteral("anomaly")));
  show(view, 700, 500);
  // Sample 151 + 40 is on the second line at east 80 m: 1 m off it still reads it (the
  // thinned track keeps a point every 2 m here).
  const auto en = view.projection().toLocal(log->lat_deg[191], log->lon_deg[191]);
  CHECK(view.valueReadout(en.east_m, en.north_m + 1) == QStringLiteral("track anomaly 95.50 nT"));
  // Half-way between two lines (20 m, many pixels away): nothing.
  CHECK(view.valueReadout(en.east_m, en.north_m + 20).isEmpty());
}

TEST_CASE("The 3D view is coloured by the 2D map's field, palette and range") {
  auto log = linesLog(2);
  TrackMapView map;
  map.setLog(log);
  const std::vector<double> anomaly = ramp(log->size(), 0.25, -40);
  map.setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"), anomaly);
  REQUIRE(map.setColourChannel(QStringLiteral("anomaly")));
  TrackView3D view;
  view.setLog(log);
  // By depth until told, as the map colours depth: viridis over the 2–98 %, shallow dark.
  map.setColourChannel(QStringLiteral("depth"));
  const auto shallow = view.colourOfSample(0), deep = view.colourOfSample(log->size() - 1);
  CHECK(deep[1] > shallow[1] + 0.3);
  for (std::size_t i : {std::size_t{0}, std::size_t{400}, log->size() - 1}) {
    const auto a = view.colourOfSample(i), b = map.trackColourOf(log->depth_m[i]);
    for (int k = 0; k < 3; ++k) CHECK(a[k] == b[k]);
  }
  map.setColourChannel(QStringLiteral("anomaly"));
  view.setColouring(map.colourValues(), map.trackScale(), map.trackLegendTitle());
  for (std::size_t i : {std::size_t{0}, std::size_t{200}, std::size_t{500}, log->size() - 1}) {
    const auto a = view.colourOfSample(i), b = map.trackColourOf(anomaly[i]);
    for (int k = 0; k < 3; ++k) CHECK(a[k] == b[k]);
  }
  show(view, 900, 600);
  QApplication::processEvents();
  const MapLegend& legend = view.legend();
  REQUIRE(legend.isVisible());
  CHECK(legend.entries().front().title == QStringLiteral("Track: anomaly (nT)"));
  CHECK(legend.entries().front().scale.range() == map.trackScale().range());
  // The legend has its own column: the scene (and its axis labels) ends where it starts.
  const QImage image = view.renderImage().convertToFormat(QImage::Format_RGB32);
  CHECK(view.renderer()->GetSize()[0] ==
        Approx(image.width() - legend.width() * image.devicePixelRatio()).margin(1));
  for (const MapLegend::Text& t : legend.texts()) CHECK(legend.rect().contains(t.rect));
  // The drawn track has the map's colours: sample 500's pixel within 2 px.
  const auto p = view.scenePoint(500);
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(p[0], p[1], p[2]);
  const double* d = c->GetComputedDoubleDisplayValue(view.renderer());
  const QPoint px(static_cast<int>(std::lround(d[0])),
                  static_cast<int>(std::lround(image.height() - 1 - d[1])));
  double best = 1e9;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      best = std::min(
          best, colourDistance(image.pixel(px + QPoint(dx, dy)), map.trackColourOf(anomaly[500])));
  CHECK(best < 20);
  REQUIRE(image.save(screenshotPath("view_3d.png")));
}
