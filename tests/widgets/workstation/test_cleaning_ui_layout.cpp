// The cleaning UI on screen (issue 14): in English and French, at 1600×1000 and 1280×800,
// the Cleaning dock's, the cleaning settings' and the levelling settings' texts lie whole inside
// their widgets, and (not run by default) how long a mask keeps the window busy on the day-long
// dive. Screenshots go to test-output/screenshots/cleaning_ui_layout.

#define CATCH_CONFIG_RUNNER
#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QTableWidget>
#include <QTranslator>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "Language.hpp"
#include "map/TrackMapView.hpp"
#include "processing/CleaningSettingsBox.hpp"
#include "processing/LevellingSettingsBox.hpp"
#include "processing/MaskListWidget.hpp"
#include "processing/ProcessOptionsWidget.hpp"

#define CLEANING_UI_NAME "cleaning_ui_layout"
#include "cleaning_ui_testing.hpp"

using auvmag::cleaning::MaskKind;
using auvmag::workstation::MainWindow;
using namespace auvmag::testing::cleaning_ui;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-cleaning-ui-layout-test");
  return Catch::Session().run(argc, argv);
}

// Not run by default (`test_widgets_cleaning_ui_layout "[bench]"`): how long a mask drawn on the
// day-long dive (770,316 samples) keeps the window busy, the map's grey stretches included.
TEST_CASE("Masks on the day-long dive: time to draw and undo", "[.][bench]") {
  const fs::path log = fs::path(AUVMAG_TEST_OUTPUT_DIR) / "workstation_flow" / "day" / "log.csv";
  auvmag::testing::writeDayLongDive(log);
  MainWindow window;
  openDive(window, {1600, 1000}, log);
  const auto& l = *window.log();
  REQUIRE(l.size() > 700000);
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
  for (std::size_t i = 0; i < l.size(); ++i) {
    lat0 = std::min(lat0, l.lat_deg[i]), lat1 = std::max(lat1, l.lat_deg[i]);
    lon0 = std::min(lon0, l.lon_deg[i]), lon1 = std::max(lon1, l.lon_deg[i]);
  }
  // A lasso of 200 vertices round the western half of the survey.
  auvmag::cleaning::Mask area;
  area.kind = MaskKind::Polygon;
  const double mid = 0.5 * (lon0 + lon1);
  for (int k = 0; k < 200; ++k) {
    const double a = 2 * M_PI * k / 200;
    area.polygon_deg.emplace_back(0.5 * (lat0 + lat1) + 0.6 * (lat1 - lat0) * std::sin(a),
                                  lon0 + (mid - lon0) * (0.5 + 0.6 * std::cos(a)));
  }
  const auto time_ms = [&](const std::function<void()>& edit) {
    QElapsedTimer clock;
    clock.start();
    edit();
    QApplication::processEvents();
    return clock.elapsed();
  };
  const qint64 add_ms = time_ms([&] { window.document()->addMask(area); });
  const std::size_t grey = window.trackView()->maskedTrackPoints();
  auvmag::cleaning::Mask descent;
  descent.start_s = l.time_s.front();
  descent.end_s = l.time_s.front() + 600;
  const qint64 time_mask_ms = time_ms([&] { window.document()->addMask(descent); });
  const qint64 undo_ms = time_ms([&] { window.undoAction()->trigger(); });
  const qint64 spike_ms = time_ms([&] { window.document()->markSpike(l.time_s[l.size() / 2]); });
  WARN("area mask of 200 vertices: " << add_ms << " ms (" << grey << " grey track points); time "
                                     << "mask: " << time_mask_ms << " ms; undo: " << undo_ms
                                     << " ms; a spike decision: " << spike_ms << " ms");
  CHECK(grey > 0);
}

namespace {

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace

TEST_CASE("The cleaning dock and settings show their texts whole, in English and French") {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
    for (const QSize size : {QSize(1600, 1000), QSize(1280, 800)}) {
      INFO(language.toStdString() << " at " << size.width() << "×" << size.height());
      MainWindow window;
      openDive(window, size);
      const auto& t = window.log()->time_s;
      auvmag::cleaning::Mask time_mask;
      time_mask.start_s = t.front() + 100;
      time_mask.end_s = t.front() + 400;
      window.document()->addMask(time_mask);
      auvmag::cleaning::Mask range;
      range.kind = MaskKind::Range;
      range.channel = "depth";
      range.max = 5;
      range.reason = "descent";
      window.document()->addMask(range);
      raiseDock(window, "cleaningDock");
      saveScreenshot(&window,
                     QStringLiteral("cleaning_dock_%1_%2.png").arg(language).arg(size.width()));
      checkTexts(window.maskList());
      const QTableWidget* table = window.maskList()->table();
      CHECK(table->rowCount() == 2);
      CHECK(table->horizontalHeader()->length() <= table->viewport()->width());

      auto* box = window.processOptions()->cleaningBox();
      box->despikeBox()->setChecked(true);
      box->lagModeBox()->setCurrentIndex(2);
      const auvmag::cleaning::LagEstimate estimate{0.412, 0.021, 14};
      box->setLagEstimate(&estimate);
      raiseDock(window, "processingDock");
      saveScreenshot(&window,
                     QStringLiteral("cleaning_settings_%1_%2.png").arg(language).arg(size.width()));
      CHECK(box->lagEstimateText().contains(QStringLiteral("0.412")));
      checkTexts(box);
    }
    removeTranslators();
  }
}

TEST_CASE("The levelling settings show their texts whole inside the dock, in English and French") {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
    for (const QSize size : {QSize(1600, 1000), QSize(1280, 800)}) {
      INFO(language.toStdString() << " at " << size.width() << "×" << size.height());
      MainWindow window;
      openDive(window, size);
      auto* box = window.processOptions()->levellingBox();
      box->modelBox()->setCurrentIndex(2);
      box->setProfiles({"L01", "L02", "T01"});
      box->holdBox()->setCurrentIndex(0);
      box->microBox()->setChecked(true);
      raiseDock(window, "processingDock");
      // The window keeps the size asked for: the dock scrolls rather than stretch it.
      CHECK(window.height() <= size.height());
      CHECK(box->holdBox()->count() == 4);
      CHECK(box->acrossBox()->isEnabled());
      checkTexts(window.processOptions()->cleaningBox());
      checkTexts(box);
      saveScreenshot(
          &window, QStringLiteral("levelling_settings_%1_%2.png").arg(language).arg(size.width()));
    }
    removeTranslators();
  }
}
