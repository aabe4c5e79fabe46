// Issue 15's target review in the window (Xvfb): the simulated nemosens dive calibrated and
// processed, targets detected (gridding first), the wreck in the table within 0.5 m of the
// simulator's truth and matched to the known target placed there; the profile plot's modelled
// curve is the fit's model at the target's samples; accept and reject, undo and redo; the
// verdicts saved in the project and back after reopening and detecting again; and the dock's
// texts whole at 1280×800 in English and French. Screenshots: test-output/screenshots/targets_ui.

#define CATCH_CONFIG_RUNNER
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTranslator>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "Language.hpp"
#include "gridding/utm.hpp"
#include "map/TrackMapView.hpp"
#include "project/project.hpp"
#include "targets/TargetProfilePlot.hpp"
#include "targets/TargetReviewWidget.hpp"
#include "targets/TargetSettingsBox.hpp"
#include "targets/TargetTableModel.hpp"

#define CLEANING_UI_NAME "targets_ui"
#include "cleaning_ui_testing.hpp"

using auvmag::targets::Review;
using auvmag::targets::Target;
using auvmag::widgets::TargetTableModel;
using namespace auvmag::testing::cleaning_ui;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-targets-ui-test");
  return Catch::Session().run(argc, argv);
}

namespace {

// The simulator's wreck in the dive nemosens() wrote (same preset and seed).
auvmag::simulation::Dipole wreck() {
  const auto sim = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  for (const auto& d : sim.truth.dipoles)
    if (d.name == "wreck") return d;
  FAIL("the nemosens preset has no wreck");
  return {};
}

fs::path knownTargets(const auvmag::simulation::Dipole& w) {
  const fs::path path = nemosens().dir / "known.csv";
  std::ofstream out(path);
  out.precision(10);
  out << "name,lat,lon\nwreck," << w.lat_deg << ',' << w.lon_deg << '\n';
  return path;
}

void detect(MainWindow& window) {
  QSignalSpy detected(&window, &MainWindow::targetsDetected);
  window.detectTargets();
  REQUIRE(detected.wait(180000));
  QApplication::processEvents();
}

// The detected target nearest the truth, and its horizontal distance (m) from it.
std::pair<const Target*, double> nearest(MainWindow& window, const auvmag::simulation::Dipole& w) {
  const auto& grid = *window.document()->grid();
  const auvmag::gridding::UtmZone zone{grid.utm_zone, grid.northern};
  double e = 0, n = 0;
  auvmag::gridding::toUtm(zone, w.lat_deg, w.lon_deg, e, n);
  const Target* best = nullptr;
  double best_m = 1e9;
  for (const Target& t : window.document()->targets()) {
    const double d = std::hypot(t.easting_m - e, t.northing_m - n);
    if (d < best_m) best = &t, best_m = d;
  }
  return {best, best_m};
}

QString cell(MainWindow& window, int id, int column) {
  const auto& model = *window.targetWidget()->proxy()->sourceModel();
  const int row = static_cast<const TargetTableModel&>(model).rowOf(id);
  return model.index(row, column).data().toString();
}

}  // namespace

TEST_CASE("Targets: detect, the wreck within 0.5 m, review, undo, save and reopen") {
  const auto truth = wreck();
  const fs::path project = auvmag::testing::freshOutputDir("targets_ui/project") / "project.json";
  int wreck_id = 0, other_id = 0;
  {
    MainWindow window;
    openDive(window);
    REQUIRE(window.loadTargets(QString::fromStdString(knownTargets(truth).string())));
    calibrateAndProcess(window);
    REQUIRE(window.document()->grid() == nullptr);
    detect(window);
    REQUIRE(window.document()->grid() != nullptr);  // gridded first
    const auto [t, distance_m] = nearest(window, truth);
    REQUIRE(t != nullptr);
    INFO("wreck found " << distance_m << " m from the truth, depth " << t->depth_m << " m, truth "
                        << truth.position_ned_m.z() << " m");
    CHECK(distance_m < 0.5);
    wreck_id = t->id;
    CHECK(t->known_target == "wreck");
    CHECK(t->known_distance_m == Approx(distance_m).margin(0.05));
    CHECK(cell(window, wreck_id, TargetTableModel::Known) == "wreck");
    auto* view = window.targetWidget();
    CHECK(view->table()->model()->rowCount() ==
          static_cast<int>(window.document()->targets().size()));
    CHECK(window.trackView()->picks().size() == window.document()->targets().size());

    // Selecting the row selects it on the map and plots its profiles.
    view->selectTarget(wreck_id);
    CHECK(window.trackView()->selectedPick() == wreck_id);
    const auto& profiles = view->plot()->profiles();
    REQUIRE(!profiles.empty());
    CHECK(view->plot()->title().contains(QStringLiteral("fit RMS")));
    // The plotted model is the fit's, sample by sample (through the processing's low-pass).
    const auto& detection = window.document()->targetDetection()->detection;
    const auto wreck_at = static_cast<std::size_t>(t - window.document()->targets().data());
    REQUIRE(wreck_at < detection.modelled_nT.size());
    const auto& fitted = detection.samples[wreck_at];
    const auto& model = detection.modelled_nT[wreck_at];
    REQUIRE(model.size() == fitted.size());
    std::size_t plotted = 0;
    for (const auto& p : profiles) {
      REQUIRE(p.modelled_nT.size() == p.samples.size());
      for (std::size_t k = 0; k < p.samples.size(); ++k, ++plotted) {
        const auto at = std::lower_bound(fitted.begin(), fitted.end(), p.samples[k]);
        REQUIRE(at != fitted.end());
        CHECK(p.modelled_nT[k] == model[static_cast<std::size_t>(at - fitted.begin())]);
      }
    }
    CHECK(plotted >= 10);
    // Any other target, for a rejection.
    for (const Target& o : window.document()->targets())
      if (o.id != wreck_id) other_id = o.id;
    REQUIRE(other_id != 0);
    QApplication::processEvents();

    view->selectTarget(wreck_id);
    view->acceptAction()->trigger();
    CHECK(window.document()->target(wreck_id)->review == Review::Accepted);
    view->selectTarget(other_id);
    raiseDock(window, "targetsDock");
    window.activateWindow();
    REQUIRE(QTest::qWaitForWindowActive(&window));
    view->table()->setFocus();
    QTest::keyClick(view->table(), Qt::Key_R);
    CHECK(window.document()->target(other_id)->review == Review::Rejected);
    CHECK(cell(window, other_id, TargetTableModel::Verdict) == "rejected");
    window.document()->setTargetComment(wreck_id, QStringLiteral("steel hull, 12 m"));
    CHECK(cell(window, wreck_id, TargetTableModel::Comment) == "steel hull, 12 m");
    window.undoAction()->trigger();  // the comment
    window.undoAction()->trigger();  // the rejection
    CHECK(window.document()->target(other_id)->review == Review::Unreviewed);
    CHECK(window.document()->target(wreck_id)->review == Review::Accepted);
    CHECK(window.document()->target(wreck_id)->comment.empty());
    window.redoAction()->trigger();
    window.redoAction()->trigger();
    CHECK(window.document()->target(other_id)->review == Review::Rejected);
    CHECK(window.document()->target(wreck_id)->comment == "steel hull, 12 m");
    raiseDock(window, "targetsDock");
    view->selectTarget(wreck_id);
    // Centred and zoomed in to 120 m tall, so its lines and neighbours are told apart.
    CHECK(window.trackView()->renderer()->GetActiveCamera()->GetParallelScale() <= 60.0 + 1e-9);
    saveScreenshot(&window, QStringLiteral("targets_review.png"));
    REQUIRE(window.trackView()->renderImage().save(screenshotPath("targets_map.png")));
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
  }
  const auto saved = auvmag::project::readProject(project.string());
  CHECK(saved.target_detection.enabled);
  CHECK(saved.target_detection.reviews.size() == 2);
  // Save wrote out/targets.csv with the verdicts, as `auvmag run` would with these reviews.
  const auto listed = auvmag::targets::readTargetList(saved.outputs.targets);
  const auto wreck_row =
      std::find_if(listed.begin(), listed.end(), [&](const Target& t) { return t.id == wreck_id; });
  REQUIRE(wreck_row != listed.end());
  CHECK(wreck_row->review == Review::Accepted);
  CHECK(wreck_row->comment == "steel hull, 12 m");
  CHECK(wreck_row->known_target == "wreck");

  MainWindow window;
  reopenProject(window, project, &MainWindow::logLoaded, 60000);
  QSignalSpy calibrated(&window, &MainWindow::calibrationFinished);
  window.fitCalibration();
  REQUIRE(calibrated.wait(120000));
  process(window);
  detect(window);
  const Target* w = window.document()->target(wreck_id);
  REQUIRE(w != nullptr);
  CHECK(nearest(window, truth).first == w);
  CHECK(w->review == Review::Accepted);
  CHECK(w->comment == "steel hull, 12 m");
  REQUIRE(window.document()->target(other_id) != nullptr);
  CHECK(window.document()->target(other_id)->review == Review::Rejected);
  CHECK(window.document()->unmatchedReviews().empty());
  CHECK(window.targetWidget()->summaryText().contains(QStringLiteral("1 accepted")));
}

TEST_CASE("Map click on a target selects its row") {
  MainWindow window;
  openDive(window);
  calibrateAndProcess(window);
  detect(window);
  const auto [t, distance_m] = nearest(window, wreck());
  REQUIRE(t != nullptr);
  const int id = t->id;
  window.mapTabs()->setCurrentWidget(window.trackView());
  window.targetWidget()->selectTarget(id);  // centres the map on it
  window.targetWidget()->selectTarget(0);
  window.trackView()->renderImage();
  QApplication::processEvents();
  const QPointF at = window.trackView()->pickPosition(id);
  REQUIRE(std::isfinite(at.x()));
  REQUIRE(window.trackView()->pickAt(at) != 0);
  const int clicked = window.trackView()->pickAt(at);
  click(window.trackView(), at);
  CHECK(window.targetWidget()->currentTarget() == clicked);
  CHECK(window.trackView()->selectedPick() == clicked);
}

namespace {

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace

TEST_CASE("The Targets dock shows its texts whole at 1280×800, in English and French") {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
    INFO(language.toStdString());
    MainWindow window;
    openDive(window, {1280, 800});
    calibrateAndProcess(window);
    detect(window);
    raiseDock(window, "targetsDock");
    auto* view = window.targetWidget();
    view->selectTarget(window.document()->targets().front().id);
    QApplication::processEvents();
    // The dock shares the bottom area beside the left column: it must fit in what 1280 px
    // leave it (in French the crossover review alone already asks for more).
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("targetsDock"));
    int left_column = 0;
    for (const char* name : {"fomDock", "processingDock", "summaryDock", "cleaningDock"})
      left_column = std::max(
          left_column,
          window.findChild<QDockWidget*>(QString::fromLatin1(name))->minimumSizeHint().width());
    CHECK(dock->minimumSizeHint().width() + left_column <= 1280 - 12);
    if (language == QLatin1String("en")) CHECK(window.width() <= 1280);
    CHECK(window.height() <= 800);
    saveScreenshot(&window, QStringLiteral("targets_dock_%1_1280.png").arg(language));
    checkTexts(view);
    for (auto* box : view->settingsBox()->findChildren<QDoubleSpinBox*>()) {
      INFO(box->objectName().toStdString() << " shows \"" << box->text().toStdString() << "\"");
      CHECK(box->sizeHint().width() <= box->width());
    }
    CHECK(view->plot()->width() >= view->plot()->minimumSizeHint().width());
    CHECK(view->plot()->height() >= view->plot()->minimumSizeHint().height());
    CHECK(view->table()->viewport()->height() >=
          3 * view->table()->verticalHeader()->defaultSectionSize());
    removeTranslators();
  }
}
