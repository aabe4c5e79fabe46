// The analyst's path through the workstation, driven as a user would (mouse drags on the
// time axis and the map, the toolbar's steps) on simulated dives whose truth is known: the FoM
// picked by a drag fits to exactly what `auvmag calibrate` gives on the same interval;
// processing finds the preset's 30 crossings; the grid exports to a GeoTIFF that reads back; a
// lasso on the map and the detector find the manoeuvre of each kind. Saving, reopening and
// cancelling are test_workstation_session.cpp's. Screenshots of every main view go to
// test-output/screenshots.

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "MainWindow.hpp"
#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "crossovers/CrossoverReviewWidget.hpp"
#include "export/geotiff.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "processing/butterworth.hpp"
#include "processing/processed_csv.hpp"
#include "test_output.hpp"
#include "workstation_flow_testing.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using namespace auvmag::testing;
using auvmag::workstation::MainWindow;
using nlohmann::json;

namespace {

// The test cases run in one process: the folder is emptied once, at its first use.
QString screenshotPath(const QString& name) {
  static const fs::path dir = auvmag::testing::freshOutputDir("screenshots/workstation_flow");
  return QString::fromStdString(dir.string()) + QLatin1Char('/') + name;
}

const SimulatedFiles& nemosens() {
  static const SimulatedFiles files = simulateNemosens("workstation_flow/nemosens");
  return files;
}

void saveScreenshot(QWidget* widget, const QString& name) {
  QApplication::processEvents();
  const QImage image = widget->grab().toImage();
  REQUIRE(image.save(screenshotPath(name)));
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

}  // namespace

TEST_CASE("From a raw dive to a calibrated anomaly map and a GeoTIFF, without the command line") {
  const SimulatedFiles& sim = nemosens();
  MainWindow window;
  showAndWait(window);
  openAndWait(window, sim.log);
  auvmag::workstation::SurveyDocument& doc = *window.document();
  REQUIRE(window.timeSeries()->panelCount() >= 5);
  saveScreenshot(&window, QStringLiteral("workstation_loaded.png"));

  // Pick the manoeuvre with a drag on the time axis.
  pickByDrag(window, sim.fom);
  REQUIRE(doc.foms().size() == 1);
  const auto picked = doc.foms().front().interval;
  const double px_s =
      1.0 / (window.timeSeries()->xForTime(1.0) - window.timeSeries()->xForTime(0.0));
  CHECK(std::abs(picked.start_s - sim.fom.start_s) <= 1.5 * px_s);
  CHECK(std::abs(picked.end_s - sim.fom.end_s) <= 1.5 * px_s);
  CHECK(doc.foms().front().has_quality);
  CHECK(doc.foms().front().quality.heading_coverage_deg >= 350);
  CHECK(window.timeSeries()->intervals().size() == 1);

  // Every edit undoes and redoes.
  window.undoAction()->trigger();
  CHECK(doc.foms().empty());
  window.redoAction()->trigger();
  REQUIRE(doc.foms().size() == 1);
  CHECK(doc.foms().front().interval.start_s == picked.start_s);
  window.fomList()->setCurrentFom(0);
  saveScreenshot(&window, QStringLiteral("workstation_fom.png"));

  // Fit in the workstation and with the CLI on the same interval.
  QSignalSpy calibrated(&window, &MainWindow::calibrationFinished);
  window.fitCalibration();
  REQUIRE(calibrated.wait(60000));
  REQUIRE(doc.calibration() != nullptr);

  const fs::path cli_params = sim.dir / "cli_params.json";
  QProcess cli;
  cli.start(
      QStringLiteral(AUVMAG_CLI),
      {QStringLiteral("-q"), QStringLiteral("calibrate"), QString::fromStdString(sim.log.string()),
       QStringLiteral("--fom"), QString::fromStdString(auvmag::calibration::formatInterval(picked)),
       QStringLiteral("--out"), QString::fromStdString(cli_params.string())});
  REQUIRE(cli.waitForFinished(120000));
  REQUIRE(cli.exitCode() == 0);
  const json expected = readJson(cli_params);

  QTableWidget* table = window.calibrationWidget()->parametersTable();
  REQUIRE(table->rowCount() == 9);
  const char* keys[] = {"S", "u_deg", "O_nT"};
  for (int row = 0; row < 9; ++row) {
    const double value = expected[keys[row / 3]][row % 3].get<double>();
    const double sigma = expected["sigma"][keys[row / 3]][row % 3].get<double>();
    INFO("parameter row " << row);
    CHECK(table->item(row, 0)->data(Qt::UserRole).toDouble() ==
          Approx(value).epsilon(1e-12).margin(1e-12));
    CHECK(table->item(row, 0)->data(Qt::UserRole + 1).toDouble() ==
          Approx(sigma).epsilon(1e-9).margin(1e-12));
    const int decimals = row < 3 ? 6 : row < 6 ? 4 : 2;
    CHECK(table->item(row, 0)->text().startsWith(QString::number(value, 'f', decimals)));
  }
  // The exported params.json carries the same numbers as the CLI's.
  const fs::path gui_params = sim.dir / "gui_params.json";
  REQUIRE(window.exportParams(QString::fromStdString(gui_params.string())));
  const json exported = readJson(gui_params);
  for (const char* key : keys) {
    CHECK(exported[key] == expected[key]);
    CHECK(exported["sigma"][key] == expected["sigma"][key]);
  }
  CHECK(exported["foms"][0]["std_cal_nT"] == expected["foms"][0]["std_cal_nT"]);
  CHECK(expected["foms"][0]["std_cal_nT"].get<double>() < 2.0);  // the paper's 40 → 2 nT
  window.calibrationWidget()->tabs()->setCurrentIndex(0);
  saveScreenshot(&window, QStringLiteral("workstation_calibrated.png"));

  // Live preview: the filtered residual over the visible range follows the filter settings and
  // matches the filter run over the whole dive (the preview pads its range against the
  // filter's start-up), here 5 minutes into the survey lines.
  const auto& log_time = doc.log()->time_s;
  const double mid_s = sim.fom.end_s + 0.5 * (log_time.back() - sim.fom.end_s);
  REQUIRE(window.previewSeries() >= 0);
  window.timeSeries()->setTimeRange(mid_s - 150, mid_s + 150);
  window.processOptions()->cutoffBox()->setValue(0.25);
  // The preview is recomputed once the settings rest, into a new array.
  const auto stale_preview = window.timeSeries()->seriesValues(window.previewSeries());
  REQUIRE(QTest::qWaitFor(
      [&] { return window.timeSeries()->seriesValues(window.previewSeries()) != stale_preview; },
      60000));
  CHECK(window.timeSeries()->isSeriesVisible(window.previewSeries()));
  const auto preview = window.timeSeries()->seriesValues(window.previewSeries());
  auvmag::processing::FilterOptions filter;
  filter.lowpass_Hz = 0.25;
  const std::vector<double> whole =
      auvmag::processing::lowPassSegments(log_time, *doc.calibration()->tmi_cal_nT, filter);
  const auto& reference = *doc.dive()->reference_nT;
  std::size_t compared = 0;
  double worst_nT = 0;
  for (std::size_t i = 0; i < log_time.size(); ++i) {
    if (log_time[i] < mid_s - 150 || log_time[i] > mid_s + 150) continue;
    REQUIRE(std::isfinite((*preview)[i]));
    worst_nT = std::max(worst_nT, std::abs((*preview)[i] - (whole[i] - reference[i])));
    ++compared;
  }
  CHECK(compared > 2500);
  CHECK(worst_nT < 0.01);
  // Outside the padded range the preview draws nothing.
  CHECK(std::isnan((*preview)[0]));
  saveScreenshot(window.calibrationWidget(), QStringLiteral("workstation_calibration_dock.png"));

  // Process: the preset's 10 lines and 3 tie lines cross 30 times.
  QSignalSpy processed(&window, &MainWindow::processingFinished);
  window.processSurvey();
  REQUIRE(processed.wait(120000));
  REQUIRE(doc.processed() != nullptr);
  const auto* anomaly_table = doc.processed()->crossovers.find("anomaly");
  REQUIRE(anomaly_table != nullptr);
  const auvmag::crossovers::CrossoverResult* anomaly = &anomaly_table->result;
  CHECK(anomaly->crossings.size() == 30);

  // A click on the largest crossover centres the plots and the map on it.
  auvmag::widgets::CrossoverReviewWidget* review = window.crossoverWidget();
  review->setCurrentField(QStringLiteral("anomaly"));
  QTableView* xo_table = review->table();
  REQUIRE(xo_table->model()->rowCount() == 30);
  const auto largest = *std::max_element(
      anomaly->crossings.begin(), anomaly->crossings.end(), [](const auto& a, const auto& b) {
        return std::abs(a.difference()) < std::abs(b.difference());
      });
  QSignalSpy activated(review, &auvmag::widgets::CrossoverReviewWidget::crossoverActivated);
  const QRect cell = xo_table->visualRect(xo_table->model()->index(0, 1));
  QTest::mouseClick(xo_table->viewport(), Qt::LeftButton, {}, cell.center());
  REQUIRE(activated.count() >= 1);
  const auto [t0, t1] = window.timeSeries()->timeRange();
  CHECK(0.5 * (t0 + t1) == Approx(largest.time_a_s).margin(0.01));
  CHECK(window.timeSeries()->cursorTime() == Approx(largest.time_a_s).margin(1e-6));
  CHECK(window.mapTabs()->currentWidget() == window.trackView());
  saveScreenshot(&window, QStringLiteral("workstation_crossovers.png"));

  // Grid and export.
  QSignalSpy gridded(&window, &MainWindow::gridFinished);
  window.computeGrid();
  REQUIRE(gridded.wait(120000));
  REQUIRE(doc.grid() != nullptr);
  const auvmag::gridding::Grid& grid = *doc.grid();
  CHECK(grid.epsg() == 32631);
  CHECK(grid.cell_m == 1.5);
  window.trackView()->resetCamera();
  saveScreenshot(&window, QStringLiteral("workstation_grid.png"));

  const fs::path tif = sim.dir / "anomaly.tif";
  REQUIRE(window.exportGeoTiff(QString::fromStdString(tif.string())));
  const auvmag::gridding::Grid back = auvmag::exporting::readGeoTiff(tif.string());
  CHECK(back.cols == grid.cols);
  CHECK(back.rows == grid.rows);
  CHECK(back.epsg() == grid.epsg());
  CHECK(back.west_m == grid.west_m);
  std::size_t finite = 0, same = 0;
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    if (!std::isfinite(grid.values[i])) continue;
    ++finite;
    if (std::abs(back.values[i] - grid.values[i]) < 1e-3) ++same;
  }
  CHECK(finite > 10000);
  CHECK(same == finite);

  const fs::path csv = sim.dir / "processed.csv";
  REQUIRE(window.exportProcessedCsv(QString::fromStdString(csv.string())));
  CHECK(auvmag::processing::readProcessedCsv(csv.string()).size() == doc.log()->size());
  REQUIRE(window.exportGeoPackage(QString::fromStdString((sim.dir / "survey.gpkg").string())));
  CHECK(fs::file_size(sim.dir / "survey.gpkg") > 10000);

  // The raw and calibrated maps side by side, linked, and the 3D view.
  window.mapTabs()->setCurrentIndex(1);
  QApplication::processEvents();
  saveScreenshot(&window, QStringLiteral("workstation_compare.png"));
  CHECK(window.rawMap()->renderer()->GetActiveCamera() ==
        window.calibratedMap()->renderer()->GetActiveCamera());
  // The whole track inside both panes' data areas, left of the calibrated pane's legend, also
  // after the window is resized (which refits the shared camera).
  window.resize(window.width() - 160, window.height());
  QApplication::processEvents();
  for (const auvmag::widgets::TrackMapView* pane : {window.rawMap(), window.calibratedMap()}) {
    INFO(pane->objectName().toStdString());
    const auto& log = *doc.log();
    double west = HUGE_VAL, east = -HUGE_VAL, south = HUGE_VAL, north = -HUGE_VAL;
    for (std::size_t i = 0; i < log.size(); ++i) {
      const auto p = pane->projection().toLocal(log.lat_deg[i], log.lon_deg[i]);
      west = std::min(west, p.east_m);
      east = std::max(east, p.east_m);
      south = std::min(south, p.north_m);
      north = std::max(north, p.north_m);
    }
    const double right_px =
        pane->legend().isVisible() ? pane->legend().geometry().left() : pane->width();
    const auto top_left = pane->mapPointAt(QPointF(0, 0));
    const auto bottom_right = pane->mapPointAt(QPointF(right_px, pane->height()));
    CHECK(top_left.east_m < west);
    CHECK(bottom_right.east_m > east);
    CHECK(bottom_right.north_m < south);
    CHECK(top_left.north_m > north);
  }
  window.mapTabs()->setCurrentIndex(2);
  saveScreenshot(&window, QStringLiteral("workstation_3d.png"));
  const fs::path png = sim.dir / "view.png";
  REQUIRE(window.exportViewImage(window.trackView(), QString::fromStdString(png.string())));
  CHECK(QImage(QString::fromStdString(png.string())).width() > 100);
}

TEST_CASE("A lasso round the manoeuvre on the map adds it; the detector proposes it too") {
  const SimulatedFiles& sim = nemosens();
  MainWindow window;
  showAndWait(window);
  openAndWait(window, sim.log);
  auto log = window.log();
  auvmag::widgets::TrackMapView* map = window.trackView();
  window.mapTabs()->setCurrentWidget(map);
  map->resetCamera();
  QApplication::processEvents();

  // The manoeuvre's bounding box, in widget pixels through the map's camera.
  const auto& t = log->time_s;
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  const double ratio = map->devicePixelRatioF();
  const auto pixel = [&](std::size_t i) {
    const auto en = map->projection().toLocal(log->lat_deg[i], log->lon_deg[i]);
    coordinate->SetValue(en.east_m, en.north_m, 0);
    const double* d = coordinate->GetComputedDoubleDisplayValue(map->renderer());
    return QPointF(d[0] / ratio, (map->height() * ratio - d[1]) / ratio);
  };
  const std::size_t first = std::lower_bound(t.begin(), t.end(), sim.fom.start_s) - t.begin();
  const std::size_t last = std::upper_bound(t.begin(), t.end(), sim.fom.end_s) - t.begin() - 1;
  double left = 1e9, right = -1e9, top = 1e9, bottom = -1e9;
  for (std::size_t i = first; i <= last; ++i) {
    const QPointF p = pixel(i);
    left = std::min(left, p.x()), right = std::max(right, p.x());
    top = std::min(top, p.y()), bottom = std::max(bottom, p.y());
  }
  QRectF box(QPointF(left, top), QPointF(right, bottom));
  REQUIRE(box.width() > 5);
  box.adjust(-4, -4, 4, 4);
  map->setLassoMode(true);
  QSignalSpy lassoed(map, &auvmag::widgets::TrackMapView::lassoSelected);
  drag(map, {box.topLeft(), box.topRight(), box.bottomRight(), box.bottomLeft(), box.topLeft()});
  REQUIRE(lassoed.count() == 1);
  REQUIRE(window.document()->foms().size() == 1);
  const auto lasso = window.document()->foms().front();
  CHECK(lasso.origin == auvmag::widgets::FomOrigin::Lasso);
  // The FoM is the longest run of the lassoed samples without a break of more than 2 s: the
  // manoeuvre with the approach that lies inside the box too.
  const auto inside = lassoed.front().front().value<std::vector<std::size_t>>();
  REQUIRE(inside.size() > last - first);
  std::size_t run_start = 0, best_start = 0, best_end = 0;
  for (std::size_t k = 1; k <= inside.size(); ++k) {
    if (k < inside.size() && t[inside[k]] - t[inside[k - 1]] <= 2.0) continue;
    if (t[inside[k - 1]] - t[inside[run_start]] > t[inside[best_end]] - t[inside[best_start]]) {
      best_start = run_start;
      best_end = k - 1;
    }
    run_start = k;
  }
  CHECK(lasso.interval.start_s == Approx(t[inside[best_start]]).margin(1e-3));
  CHECK(lasso.interval.end_s == Approx(t[inside[best_end]]).margin(1e-3));
  CHECK(lasso.interval.start_s <= sim.fom.start_s + 0.1);
  CHECK(lasso.interval.end_s >= sim.fom.end_s - 0.1);
  CHECK(lasso.interval.end_s - lasso.interval.start_s < 2 * (sim.fom.end_s - sim.fom.start_s));

  window.undoAction()->trigger();
  REQUIRE(window.document()->foms().empty());
  QSignalSpy detected(&window, &MainWindow::fomsDetected);
  window.detectFoms();
  REQUIRE(detected.wait(60000));
  REQUIRE(detected.front().front().toInt() >= 1);
  const auto& found = window.document()->foms().front();
  CHECK(found.origin == auvmag::widgets::FomOrigin::Detected);
  const double overlap = std::min(found.interval.end_s, sim.fom.end_s) -
                         std::max(found.interval.start_s, sim.fom.start_s);
  CHECK(overlap > 0.8 * (sim.fom.end_s - sim.fom.start_s));
}

// One preset per kind of manoeuvre (Oehler et al. 2024): the detector finds it, the FoM list
// names its kind, and the fit's verdict is the CLI's. The screenshots are the README's
// pictures of a good FoM of each kind.
TEST_CASE("Each kind of manoeuvre is detected, named and judged in the workstation") {
  struct Case {
    const char* preset;
    const char* kind;
    auvmag::calibration::Verdict verdict;
  };
  for (const Case c : {Case{"nemosens", "figure-8", auvmag::calibration::Verdict::Good},
                       Case{"sentry", "spins", auvmag::calibration::Verdict::Poor},
                       Case{"hugin", "squares", auvmag::calibration::Verdict::Good}}) {
    DYNAMIC_SECTION(c.preset) {
      const fs::path dir =
          auvmag::testing::freshOutputDir(std::string("workstation_kinds/") + c.preset);
      const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset(c.preset), 11);
      auvmag::simulation::writeSimulation(dive, dir.string());
      const auto& truth = dive.truth.foms.front();
      MainWindow window;
      showAndWait(window);
      openAndWait(window, dir / "log.csv");
      QSignalSpy detected(&window, &MainWindow::fomsDetected);
      window.detectFoms();
      REQUIRE(detected.wait(60000));
      REQUIRE(window.document()->foms().size() == 1);
      const auto& found = window.document()->foms().front();
      const double overlap = std::min(found.interval.end_s, truth.end_s) -
                             std::max(found.interval.start_s, truth.start_s);
      CHECK(overlap >= 0.8 * (truth.end_s - truth.start_s));
      const auto* table = window.findChild<QTableWidget*>(QStringLiteral("fomTable"));
      REQUIRE(table != nullptr);
      int kind_column = -1;
      for (int col = 0; col < table->columnCount(); ++col)
        if (table->horizontalHeaderItem(col)->text() == QStringLiteral("Kind")) kind_column = col;
      REQUIRE(kind_column >= 0);
      CHECK(table->item(0, kind_column)->text() == QString::fromLatin1(c.kind));

      QSignalSpy calibrated(&window, &MainWindow::calibrationFinished);
      window.fitCalibration();
      REQUIRE(calibrated.wait(60000));
      const auto& quality = window.document()->calibration()->result.final_fit.quality;
      CHECK(quality.verdict == c.verdict);
      const QString verdict = window.calibrationWidget()->verdictLabel()->text();
      CHECK(
          verdict.startsWith(QStringLiteral("Quality: ") +
                             QString::fromStdString(auvmag::calibration::verdictName(c.verdict))));
      window.fomList()->setCurrentFom(0);
      window.timeSeries()->setTimeRange(found.interval.start_s - 20, found.interval.end_s + 20);
      saveScreenshot(&window,
                     QStringLiteral("workstation_kind_%1.png").arg(QString::fromLatin1(c.kind)));
    }
  }
}
