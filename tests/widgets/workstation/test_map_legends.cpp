// The map legends in the real MainWindow, in English and in French, at 1600 × 1000 and
// 1280 × 800: every title and tick label lies inside its legend and every legend inside its
// view (nothing clipped), each legend has at least four round 1-2-5 ticks, the titles are in
// the window's language, and the 3D view's legend matches the 2D map's. MainWindow builds VTK
// views, hence xvfb-run.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QDockWidget>
#include <QTabWidget>
#include <QTest>
#include <QTranslator>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <memory>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "geodesy/local_projection.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "test_output.hpp"
#include "widgets/utm_test_grid.hpp"
#include "workstation_testing.hpp"

using auvmag::widgets::MapLegend;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-legend-test");
  return Catch::Session().run(argc, argv);
}

namespace {

constexpr double kLat0_deg = 47.2, kLon0_deg = -3.1;

QString screenshotPath(const QString& name) {
  static const std::filesystem::path dir =
      auvmag::testing::freshOutputDir("screenshots/map_legends");
  return QString::fromStdString((dir / name.toStdString()).string());
}

// Twelve 600 m lines 50 m apart; "anomaly" over a thousand nT, as a day's raw field swings.
std::shared_ptr<auvmag::io::DiveLog> survey() {
  const auvmag::geodesy::LocalProjection frame(kLat0_deg, kLon0_deg);
  auto log = std::make_shared<auvmag::io::DiveLog>();
  for (int line = 0; line < 12; ++line)
    for (int i = 0; i <= 300; ++i) {
      const auto ll = frame.toGeographic(2.0 * i, 50.0 * line);
      log->time_s.push_back(1714554000.0 + static_cast<double>(log->time_s.size()));
      log->lat_deg.push_back(ll.lat_deg);
      log->lon_deg.push_back(ll.lon_deg);
      log->depth_m.push_back(30.0 + line);
    }
  return log;
}

std::shared_ptr<auvmag::gridding::Grid> grid() {
  auto g = auvmag::testing::utmGridFrom(kLat0_deg, kLon0_deg, 10, 60, 56);
  for (int r = 0; r < g->rows; ++r)
    for (int c = 0; c < g->cols; ++c) g->values.push_back(-117 + 6.06 * c + 40 * std::sin(r / 7.0));
  return g;
}

auvmag::crossovers::CrossoverResult crossings() {
  const auvmag::geodesy::LocalProjection frame(kLat0_deg, kLon0_deg);
  auvmag::crossovers::CrossoverResult result;
  result.field = "anomaly";
  result.line_names = {"L1", "T1"};
  for (int k = 0; k < 11; ++k) {
    auvmag::crossovers::Crossing c;
    const auto ll = frame.toGeographic(300, 50.0 * k + 25);
    c.lat_deg = ll.lat_deg;
    c.lon_deg = ll.lon_deg;
    c.value_a = 100 + 0.7 * (k - 5);
    c.value_b = 100;
    result.crossings.push_back(c);
  }
  return result;
}

// Steps of 1, 2, 2.5 or 5 × 10^k: the ladder of render/AxisTicks.
bool isRoundStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / decade;
  return std::abs(m - 1) < 1e-6 || std::abs(m - 2) < 1e-6 || std::abs(m - 2.5) < 1e-6 ||
         std::abs(m - 5) < 1e-6;
}

// Every text of the legend inside it, the legend inside its view and the window, and at
// least four round ticks on each of its bars.
void checkLegend(const MapLegend& legend, const QWidget& view, const QWidget& window,
                 std::size_t entries) {
  INFO("the legend of " << view.objectName().toStdString());
  REQUIRE(legend.isVisible());
  REQUIRE(legend.entries().size() == entries);
  CHECK(view.rect().contains(legend.geometry()));
  const QRect in_window(legend.mapTo(&window, QPoint(0, 0)), legend.size());
  CHECK(window.rect().contains(in_window));
  for (const MapLegend::Text& t : legend.texts()) {
    INFO('"' << t.text.toStdString() << "\" at " << t.rect.x() << "," << t.rect.y() << " "
             << t.rect.width() << "x" << t.rect.height() << " in " << legend.width() << "x"
             << legend.height());
    CHECK(legend.rect().contains(t.rect));
  }
  for (std::size_t k = 0; k < entries; ++k) {
    const std::vector<double> ticks = legend.tickValues(k);
    INFO("legend entry " << k << ": " << legend.entries()[k].title.toStdString());
    CHECK(ticks.size() >= 4);
    for (std::size_t i = 1; i < ticks.size(); ++i) CHECK(isRoundStep(ticks[i] - ticks[i - 1]));
  }
}

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace

TEST_CASE("Map, raw | calibrated and 3D legends fit their views in English and French") {
  const auto log = survey();
  std::vector<double> anomaly(log->size());
  for (std::size_t i = 0; i < anomaly.size(); ++i)
    anomaly[i] = -117 + 606.0 * static_cast<double>(i % 301) / 300;
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    removeTranslators();
    REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
    for (const auto& [w, h] : {std::pair{1600, 1000}, std::pair{1280, 800}}) {
      INFO(language.toStdString() << " at " << w << "x" << h);
      MainWindow window;
      window.resize(w, h);
      window.show();
      REQUIRE(QTest::qWaitForWindowExposed(&window));
      auvmag::widgets::TrackMapView& map = *window.trackView();
      map.setLog(log);
      map.setExtraChannel(QStringLiteral("anomaly"), QObject::tr("nT"), anomaly);
      REQUIRE(map.setColourChannel(QStringLiteral("anomaly")));
      map.setGrid(grid(), QStringLiteral("anomaly"), QStringLiteral("nT"));
      map.setCrossovers(crossings());
      window.mapTabs()->setCurrentWidget(&map);
      QApplication::processEvents();
      checkLegend(map.legend(), map, window, 3);
      const QString title = map.legend().entries().front().title;
      if (language == QStringLiteral("fr")) {
        CHECK(title.startsWith(QStringLiteral("Trace")));
        CHECK(title.contains(QStringLiteral("anomalie")));
      } else {
        CHECK(title == QStringLiteral("Track: anomaly (nT)"));
      }
      REQUIRE(
          window.grab().save(screenshotPath(QStringLiteral("map_%1_%2.png").arg(language).arg(w))));

      // The layer panel, raised in its dock: every control whole and inside the panel.
      auto* layer_dock = window.findChild<QDockWidget*>(QStringLiteral("mapLayerDock"));
      REQUIRE(layer_dock);
      layer_dock->raise();
      QApplication::processEvents();
      const auto* panel = window.findChild<QWidget*>(QStringLiteral("mapLayerPanel"));
      REQUIRE(panel);
      CHECK(panel->isVisible());
      for (const QWidget* control : panel->findChildren<QWidget*>()) {
        INFO(control->metaObject()->className() << " " << control->objectName().toStdString());
        CHECK(panel->rect().contains(control->geometry()));
        CHECK(control->width() >= control->minimumSizeHint().width());
      }
      REQUIRE(window.grab().save(
          screenshotPath(QStringLiteral("layers_%1_%2.png").arg(language).arg(w))));

      // Raw | calibrated: the calibrated pane's legend is the pair's.
      window.mapTabs()->setCurrentIndex(1);
      window.rawMap()->setLog(log);
      window.calibratedMap()->setLog(log);
      window.rawMap()->setExtraChannel(QStringLiteral("anomaly_raw"), QStringLiteral("nT"),
                                       anomaly);
      REQUIRE(window.rawMap()->setColourChannel(QStringLiteral("anomaly_raw")));
      window.calibratedMap()->setExtraChannel(QStringLiteral("anomaly"), QStringLiteral("nT"),
                                              anomaly);
      REQUIRE(window.calibratedMap()->setColourChannel(QStringLiteral("anomaly")));
      QApplication::processEvents();
      CHECK_FALSE(window.rawMap()->legend().isVisible());
      checkLegend(window.calibratedMap()->legend(), *window.calibratedMap(), window, 1);
      CHECK(window.rawMap()->colourRange() == window.calibratedMap()->colourRange());

      window.mapTabs()->setCurrentWidget(window.view3D());
      QApplication::processEvents();
      window.view3D()->setLog(log);
      window.view3D()->setColouring(map.colourValues(), map.trackScale(), map.trackLegendTitle());
      QApplication::processEvents();
      checkLegend(window.view3D()->legend(), *window.view3D(), window, 1);
      CHECK(window.view3D()->legend().entries().front().title == title);
      REQUIRE(
          window.grab().save(screenshotPath(QStringLiteral("3d_%1_%2.png").arg(language).arg(w))));
    }
  }
  removeTranslators();
}
