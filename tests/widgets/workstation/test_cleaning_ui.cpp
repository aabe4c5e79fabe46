// The cleaning in the real workstation (issue 14), driven as the analyst drives it: a drag with
// the mask tool masks the dragged interval (to a sample), undone and redone; a lasso with the
// area tool gives a polygon mask whose corners are the dragged screen points (to a pixel);
// after processing, the flagged spike is ringed on the Cleaning panel, a click keeps it and
// undo flags it again, Ctrl+click marks another sample; a project saved and reopened keeps
// it all. Screenshots go to test-output/screenshots/cleaning_ui; the texts' layout in English
// and French is test_cleaning_ui_layout.cpp.

#define CATCH_CONFIG_RUNNER
#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "MainWindow.hpp"
#include "SurveyProducts.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/CleaningSettingsBox.hpp"
#include "processing/MaskListWidget.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "processing/RangeMaskDialog.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

#define CLEANING_UI_NAME "cleaning_ui"
#include "cleaning_ui_testing.hpp"

namespace fs = std::filesystem;
using auvmag::cleaning::MaskKind;
using auvmag::workstation::MainWindow;
using namespace auvmag::testing::cleaning_ui;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-cleaning-ui-test");
  return Catch::Session().run(argc, argv);
}

TEST_CASE("A drag with the mask tool masks the interval to a sample; undo and redo") {
  MainWindow window;
  openDive(window);
  const auto log = window.log();
  const auto& t = log->time_s;
  const double dt_s = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  auvmag::widgets::TimeSeriesView* ts = window.timeSeries();
  raiseDock(window, "cleaningDock");
  window.maskList()->timeToolButton()->click();
  REQUIRE(ts->dragSelects());

  // Sixty seconds of the descent, dragged in the top panel (no Shift: the tool selects).
  const double start_s = t.front() + 120, end_s = start_s + 60;
  ts->setTimeRange(start_s - 20, end_s + 20);
  const double y = ts->panelRect(ts->firstVisiblePanel()).center().y();
  const double x1 = ts->xForTime(start_s), x2 = ts->xForTime(end_s);
  drag(ts, {{x1, y}, {0.5 * (x1 + x2), y}, {x2, y}});

  const auto& masks = window.document()->cleaning().masks;
  REQUIRE(masks.size() == 1);
  CHECK(masks[0].kind == MaskKind::Time);
  CHECK(std::abs(masks[0].start_s - start_s) <= dt_s);
  CHECK(std::abs(masks[0].end_s - end_s) <= dt_s);
  CHECK(masks[0].reason == "masked by the analyst");
  // A hatched band with the reason on the time series, a row in the list.
  const auto& bands = ts->intervals();
  REQUIRE(bands.size() == 1);
  CHECK(bands[0].hatched);
  CHECK(bands[0].label == QStringLiteral("masked by the analyst"));
  CHECK(window.maskList()->table()->rowCount() == 1);
  CHECK(window.document()->isModified());
  saveScreenshot(&window, QStringLiteral("time_mask.png"));

  // The reason typed in the list replaces the default, one more undo step.
  QTableWidgetItem* reason = window.maskList()->table()->item(0, 2);
  REQUIRE(reason != nullptr);
  reason->setText(QStringLiteral("descent"));
  QApplication::processEvents();
  REQUIRE(window.document()->cleaning().masks.size() == 1);
  CHECK(window.document()->cleaning().masks[0].reason == "descent");
  CHECK(ts->intervals()[0].label == QStringLiteral("descent"));

  window.undoAction()->trigger();
  CHECK(window.document()->cleaning().masks.at(0).reason == "masked by the analyst");
  window.undoAction()->trigger();
  CHECK(window.document()->cleaning().masks.empty());
  CHECK(ts->intervals().empty());
  CHECK(window.maskList()->table()->rowCount() == 0);
  window.redoAction()->trigger();
  REQUIRE(window.document()->cleaning().masks.size() == 1);
  CHECK(std::abs(window.document()->cleaning().masks[0].start_s - start_s) <= dt_s);
  CHECK(ts->intervals().size() == 1);

  // Without the tool a drag pans again, and a Shift+drag picks a FoM, not a mask.
  window.maskList()->timeToolButton()->click();
  CHECK_FALSE(ts->dragSelects());
  window.maskList()->setCurrentMask(0);
  window.maskList()->removeButton()->click();
  CHECK(window.document()->cleaning().masks.empty());
}

TEST_CASE("Mask range… gives a value-range mask with the reason typed in its dialog") {
  MainWindow window;
  openDive(window);
  raiseDock(window, "cleaningDock");
  window.maskList()->rangeButton()->click();
  QApplication::processEvents();
  auto* dialog =
      window.findChild<auvmag::widgets::RangeMaskDialog*>(QStringLiteral("rangeMaskDialog"));
  REQUIRE(dialog != nullptr);
  CHECK(dialog->channelBox()->currentText() == QStringLiteral("depth"));
  CHECK(dialog->channelBox()->findText(QStringLiteral("tmi_cal")) >= 0);
  dialog->maxBox()->setValue(45);
  dialog->reasonEdit()->setText(QStringLiteral("descent"));
  saveScreenshot(dialog, QStringLiteral("range_dialog.png"));
  dialog->accept();
  QApplication::processEvents();
  const auto& masks = window.document()->cleaning().masks;
  REQUIRE(masks.size() == 1);
  CHECK(masks[0].kind == MaskKind::Range);
  CHECK(masks[0].channel == "depth");
  CHECK(masks[0].min == -std::numeric_limits<double>::infinity());
  CHECK(masks[0].max == 45);
  CHECK(masks[0].reason == "descent");
  CHECK(window.maskList()->table()->item(0, 1)->text() == QStringLiteral("depth −∞ … 45"));
  // The samples shallower than 45 m (the manoeuvre) are greyed on the map: the log's count.
  const auto& depth = window.log()->depth_m;
  const auto shallow = static_cast<std::size_t>(
      std::count_if(depth.begin(), depth.end(), [](double d) { return d <= 45; }));
  REQUIRE(shallow > 0);
  CHECK(window.trackView()->maskedTrackPoints() == shallow);
  window.undoAction()->trigger();
  CHECK(window.document()->cleaning().masks.empty());
}

TEST_CASE("A lasso with the area tool gives a polygon mask at the dragged points") {
  MainWindow window;
  openDive(window);
  const auto log = window.log();
  auvmag::widgets::TrackMapView* map = window.trackView();
  raiseDock(window, "cleaningDock");
  window.maskList()->lassoToolButton()->click();
  REQUIRE(window.mapTabs()->currentWidget() == map);
  REQUIRE(map->lassoMode());
  map->resetCamera();
  QApplication::processEvents();

  // A box round the middle third of the map, in widget pixels.
  const QRectF box(map->width() / 3.0, map->height() / 3.0, map->width() / 4.0,
                   map->height() / 4.0);
  const std::vector<QPointF> corners{box.topLeft(), box.topRight(), box.bottomRight(),
                                     box.bottomLeft()};
  std::vector<QPointF> path = corners;
  path.push_back(box.topLeft());
  drag(map, path);

  const auto& masks = window.document()->cleaning().masks;
  REQUIRE(masks.size() == 1);
  CHECK(masks[0].kind == MaskKind::Polygon);
  REQUIRE(masks[0].polygon_deg.size() == corners.size());
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  const double ratio = map->devicePixelRatioF();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const auto [lat, lon] = masks[0].polygon_deg[k];
    const auto en = map->projection().toLocal(lat, lon);
    coordinate->SetValue(en.east_m, en.north_m, 0);
    const double* d = coordinate->GetComputedDoubleDisplayValue(map->renderer());
    const QPointF pixel(d[0] / ratio, (map->height() * ratio - d[1]) / ratio);
    INFO("corner " << k << " at " << corners[k].x() << ", " << corners[k].y() << " back at "
                   << pixel.x() << ", " << pixel.y());
    CHECK(std::abs(pixel.x() - corners[k].x()) <= 1.0);
    CHECK(std::abs(pixel.y() - corners[k].y()) <= 1.0);
  }
  CHECK(map->cleaningPolygonCount() == 1);
  // The track inside the box is greyed at once, before any processing: every sample more
  // than a pixel and a half inside it, none more than that outside.
  std::size_t inner = 0, outer = 0;
  const QRectF inner_box = box.adjusted(1.5, 1.5, -1.5, -1.5);
  const QRectF outer_box = box.adjusted(-1.5, -1.5, 1.5, 1.5);
  for (std::size_t i = 0; i < log->size(); ++i) {
    const auto en = map->projection().toLocal(log->lat_deg[i], log->lon_deg[i]);
    coordinate->SetValue(en.east_m, en.north_m, 0);
    const double* d = coordinate->GetComputedDoubleDisplayValue(map->renderer());
    const QPointF p(d[0] / ratio, (map->height() * ratio - d[1]) / ratio);
    inner += inner_box.contains(p);
    outer += outer_box.contains(p);
  }
  REQUIRE(inner > 100);
  CHECK(map->maskedTrackPoints() >= inner);
  CHECK(map->maskedTrackPoints() <= outer);
  // The lasso made a mask, not a FoM, and the tool is off again.
  CHECK(window.document()->foms().empty());
  CHECK_FALSE(window.maskList()->lassoToolButton()->isChecked());
  CHECK_FALSE(map->lassoMode());
  saveScreenshot(&window, QStringLiteral("area_mask.png"));

  window.undoAction()->trigger();
  CHECK(window.document()->cleaning().masks.empty());
  CHECK(map->cleaningPolygonCount() == 0);
  CHECK(map->maskedTrackPoints() == 0);
  window.redoAction()->trigger();
  CHECK(map->cleaningPolygonCount() == 1);
}

TEST_CASE("The flagged spike is ringed on the Cleaning panel; a click keeps it, undo flags it") {
  MainWindow window;
  openDive(window);
  calibrateAndProcess(window);
  const auto log = window.log();
  const auto& t = log->time_s;
  auvmag::widgets::TimeSeriesView* ts = window.timeSeries();
  REQUIRE(window.cleaningPanel() >= 0);

  // The processing's flag column with one spike, on a sample with a calibrated value.
  auto outcome =
      std::make_shared<auvmag::workstation::ProcessOutcome>(*window.document()->processed());
  const auto& tmi_cal = outcome->processed.survey.field("tmi_cal");
  std::size_t k = log->size() / 2;
  while (!std::isfinite(tmi_cal[k])) ++k;
  outcome->processed.survey.flag.assign(log->size(), 0);
  outcome->processed.survey.flag[k] = auvmag::cleaning::kFlagSpike;
  window.document()->setProcessed(outcome);
  // The TMI panel and the Cleaning panel alone, so that the latter is in view.
  for (int p = 1; p < ts->panelCount(); ++p) ts->setPanelVisible(p, p == window.cleaningPanel());
  ts->setTimeRange(t[k] - 10, t[k] + 10);
  QApplication::processEvents();

  REQUIRE(ts->markers().size() == 1);
  CHECK(ts->markerPanel() == window.cleaningPanel());
  CHECK(ts->markers()[0].time_s == t[k]);
  CHECK(ts->markers()[0].value == tmi_cal[k]);
  CHECK(ts->markers()[0].filled);
  REQUIRE(window.spikeSamples() == std::vector<std::size_t>{k});
  const QPointF ring = ts->markerPosition(0);
  REQUIRE_FALSE(ring.isNull());
  saveScreenshot(&window, QStringLiteral("spike_flagged.png"));

  click(ts, ring);
  const auto& cleaning = window.document()->cleaning();
  REQUIRE(cleaning.kept_spikes_s == std::vector<double>{t[k]});
  REQUIRE(ts->markers().size() == 1);
  CHECK_FALSE(ts->markers()[0].filled);
  saveScreenshot(&window, QStringLiteral("spike_kept.png"));
  window.undoAction()->trigger();
  CHECK(cleaning.kept_spikes_s.empty());
  CHECK(ts->markers().at(0).filled);
  window.redoAction()->trigger();
  CHECK(cleaning.kept_spikes_s == std::vector<double>{t[k]});
  click(ts, ts->markerPosition(0));  // flagged again
  CHECK(cleaning.kept_spikes_s.empty());

  // Ctrl+click on the trace marks a sample the filter left; a click on its ring unmarks it.
  const std::size_t j = k + 40;
  REQUIRE(std::isfinite(tmi_cal[j]));
  click(ts, QPointF(ts->xForTime(t[j]), ts->yForValue(window.cleaningPanel(), tmi_cal[j]) + 20),
        Qt::ControlModifier);
  REQUIRE(cleaning.added_spikes_s == std::vector<double>{t[j]});
  REQUIRE(ts->markers().size() == 2);
  CHECK(ts->markers()[1].time_s == t[j]);
  click(ts, ts->markerPosition(1));
  CHECK(cleaning.added_spikes_s.empty());
  window.undoAction()->trigger();
  CHECK(cleaning.added_spikes_s == std::vector<double>{t[j]});
}

TEST_CASE(
    "With the spike filter on, the injected spike is ringed, kept by a click, and the "
    "next processing keeps it") {
  const SpikedDive& dive = spikedNemosens();
  MainWindow window;
  openDive(window, {1600, 1000}, dive.log);
  auto* box = window.processOptions()->cleaningBox();
  box->despikeBox()->setChecked(true);
  box->thresholdBox()->setValue(20);
  REQUIRE(window.document()->cleaning().despike.size() == 1);
  CHECK(window.document()->cleaning().despike[0].threshold_nT == 20);
  calibrateAndProcess(window, dive.manoeuvre);
  const auto log = window.log();
  const auto& t = log->time_s;
  const std::size_t k = dive.spike;
  const auto processed = window.document()->processed();
  REQUIRE(processed->processed.survey.flag.size() == log->size());
  CHECK((processed->processed.survey.flag[k] & auvmag::cleaning::kFlagSpike) != 0);
  // cleaned_nT (the after) interpolates across the spike: within a few nT of its neighbours.
  const auto& cleaned = processed->cleaned_nT;
  const auto& before = processed->processed.survey.field("tmi_cal");
  CHECK(before[k] - 0.5 * (before[k - 1] + before[k + 1]) > 250);
  CHECK(std::abs(cleaned[k] - 0.5 * (cleaned[k - 1] + cleaned[k + 1])) < 5);

  const auto& spikes = window.spikeSamples();
  const auto at = std::find(spikes.begin(), spikes.end(), k);
  REQUIRE(at != spikes.end());
  const int marker = static_cast<int>(at - spikes.begin());
  auvmag::widgets::TimeSeriesView* ts = window.timeSeries();
  for (int p = 1; p < ts->panelCount(); ++p) ts->setPanelVisible(p, p == window.cleaningPanel());
  ts->setTimeRange(t[k] - 15, t[k] + 15);
  QApplication::processEvents();
  CHECK(ts->markers()[static_cast<std::size_t>(marker)].filled);
  saveScreenshot(&window, QStringLiteral("spike_injected.png"));
  click(ts, ts->markerPosition(marker));
  REQUIRE(window.document()->cleaning().kept_spikes_s == std::vector<double>{t[k]});
  CHECK_FALSE(ts->markers()[static_cast<std::size_t>(marker)].filled);
  window.undoAction()->trigger();
  CHECK(window.document()->cleaning().kept_spikes_s.empty());
  window.redoAction()->trigger();

  // The processing is stale now (its stamp holds the cleaning), and the next one keeps the
  // spike in the record.
  const auto steps = window.document()->currentSteps();
  CHECK(std::find(steps.begin(), steps.end(), auvmag::project::Step::Calibration) != steps.end());
  CHECK(std::find(steps.begin(), steps.end(), auvmag::project::Step::Processing) == steps.end());
  process(window);
  const auto again = window.document()->processed();
  CHECK((again->processed.survey.flag[k] & auvmag::cleaning::kFlagSpike) == 0);
  CHECK(again->processed.report.cleaning.spikes_kept == 1);
  CHECK(again->cleaned_nT[k] == again->processed.survey.field("tmi_cal")[k]);
}

TEST_CASE("Masks, spike decisions and the spike filter come back with the saved project") {
  const fs::path project = auvmag::testing::freshOutputDir("cleaning_ui/project") / "project.json";
  auvmag::cleaning::CleaningSettings saved;
  {
    MainWindow window;
    openDive(window);
    const auto& t = window.log()->time_s;
    auto* box = window.processOptions()->cleaningBox();
    box->despikeBox()->setChecked(true);
    box->thresholdBox()->setValue(12.5);
    box->lagModeBox()->setCurrentIndex(1);
    box->lagBox()->setValue(0.4);
    auvmag::cleaning::Mask time_mask;
    time_mask.start_s = t[100];
    time_mask.end_s = t[900];
    time_mask.reason = "descent";
    window.document()->addMask(time_mask);
    auvmag::cleaning::Mask area;
    area.kind = MaskKind::Polygon;
    const double lat = window.log()->lat_deg[5000], lon = window.log()->lon_deg[5000];
    area.polygon_deg = {{lat, lon}, {lat + 1e-4, lon}, {lat + 1e-4, lon + 1e-4}};
    area.reason = "ship's wake";
    window.document()->addMask(area);
    auvmag::cleaning::Mask range;
    range.kind = MaskKind::Range;
    range.channel = "altitude";
    range.max = 2;
    window.document()->addMask(range);
    window.document()->toggleSpike(t[2000]);
    window.document()->markSpike(t[3000]);
    saved = window.document()->cleaning();
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
    CHECK_FALSE(window.document()->isModified());
  }
  MainWindow window;
  reopenProject(window, project, &MainWindow::logLoaded, 60000);
  const auto& c = window.document()->cleaning();
  REQUIRE(c.masks.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("mask " << k);
    CHECK(c.masks[k].kind == saved.masks[k].kind);
    CHECK(c.masks[k].reason == saved.masks[k].reason);
    CHECK(c.masks[k].start_s == Approx(saved.masks[k].start_s).margin(1e-3));
    CHECK(c.masks[k].end_s == Approx(saved.masks[k].end_s).margin(1e-3));
    CHECK(c.masks[k].channel == saved.masks[k].channel);
    CHECK(c.masks[k].max == saved.masks[k].max);
    REQUIRE(c.masks[k].polygon_deg.size() == saved.masks[k].polygon_deg.size());
    for (std::size_t v = 0; v < c.masks[k].polygon_deg.size(); ++v) {
      CHECK(c.masks[k].polygon_deg[v].first == Approx(saved.masks[k].polygon_deg[v].first));
      CHECK(c.masks[k].polygon_deg[v].second == Approx(saved.masks[k].polygon_deg[v].second));
    }
  }
  CHECK(c.masks[2].reason == "masked by the analyst");
  REQUIRE(c.kept_spikes_s.size() == 1);
  CHECK(c.kept_spikes_s[0] == Approx(saved.kept_spikes_s[0]).margin(1e-3));
  REQUIRE(c.added_spikes_s.size() == 1);
  CHECK(c.added_spikes_s[0] == Approx(saved.added_spikes_s[0]).margin(1e-3));
  REQUIRE(c.despike.size() == 1);
  CHECK(c.despike[0].threshold_nT == 12.5);
  CHECK(c.lag.mode == auvmag::cleaning::LagMode::Fixed);
  CHECK(c.lag.lag_s == 0.4);
  // And the views show them: the list, the time mask's band, the widget's settings.
  CHECK(window.maskList()->table()->rowCount() == 3);
  CHECK(window.timeSeries()->intervals().size() == 1);
  CHECK(window.processOptions()->cleaningBox()->despikeBox()->isChecked());
  CHECK(window.processOptions()->cleaningBox()->thresholdBox()->value() == 12.5);
  CHECK_FALSE(window.document()->isModified());
}

namespace {

struct MasksLayer {
  std::size_t features = 0;
  std::vector<std::int64_t> samples;
  std::vector<int> points;  ///< per feature, the points of its geometry
};

MasksLayer readMasksLayer(const fs::path& gpkg) {
  GDALAllRegister();
  GDALDataset* ds = static_cast<GDALDataset*>(
      GDALOpenEx(gpkg.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  REQUIRE(ds != nullptr);
  MasksLayer out;
  OGRLayer* layer = ds->GetLayerByName("masks");
  REQUIRE(layer != nullptr);
  out.features = static_cast<std::size_t>(layer->GetFeatureCount());
  layer->ResetReading();
  while (OGRFeature* f = layer->GetNextFeature()) {
    out.samples.push_back(f->GetFieldAsInteger64("samples"));
    const OGRGeometry* g = f->GetGeometryRef();
    int points = 0;
    if (g && wkbFlatten(g->getGeometryType()) == wkbMultiLineString) {
      for (const OGRLineString* line : *g->toMultiLineString()) points += line->getNumPoints();
    }
    out.points.push_back(points);
    OGRFeature::DestroyFeature(f);
  }
  GDALClose(ds);
  return out;
}

}  // namespace

TEST_CASE("The GeoPackage holds the masks processing used, after processing and after reopening") {
  const fs::path dir = auvmag::testing::freshOutputDir("cleaning_ui/gpkg");
  const fs::path project = dir / "project.json";
  std::size_t inside = 0;
  {
    MainWindow window;
    openDive(window);
    const auto& t = window.log()->time_s;
    auvmag::cleaning::Mask mask;
    mask.start_s = t[20000];
    mask.end_s = t[20999];
    mask.reason = "ship's wake";
    window.document()->addMask(mask);
    calibrateAndProcess(window);
    // A mask drawn after processing is not the processed.csv's: the layer leaves it out.
    auvmag::cleaning::Mask later = mask;
    later.start_s = t[30000];
    later.end_s = t[30500];
    window.document()->addMask(later);
    auvmag::workstation::products::writeGeoPackage(*window.document(),
                                                   (dir / "processed.gpkg").string());
    const MasksLayer fresh = readMasksLayer(dir / "processed.gpkg");
    REQUIRE(fresh.features == 1);
    CHECK(fresh.samples[0] == 1000);
    CHECK(fresh.points[0] == 1000);
    inside = static_cast<std::size_t>(fresh.samples[0]);
    window.undoAction()->trigger();
    REQUIRE(window.document()->cleaning().masks.size() == 1);
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
  }
  MainWindow window;
  reopenProject(window, project, &MainWindow::productsRestored, 120000);
  REQUIRE(window.document()->processed());
  // Reopened from processed.csv (flags only): the stretches drawn again on its positions.
  CHECK(window.document()->processed()->processed.report.cleaning.mask_runs.empty());
  auvmag::workstation::products::writeGeoPackage(*window.document(),
                                                 (dir / "reopened.gpkg").string());
  const MasksLayer reopened = readMasksLayer(dir / "reopened.gpkg");
  REQUIRE(reopened.features == 1);
  CHECK(static_cast<std::size_t>(reopened.samples[0]) == inside);
  CHECK(reopened.points[0] == 1000);
}
