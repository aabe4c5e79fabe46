// FoM integrity in the real workstation (issue 13): every FoM keeps the number it was given
// through delete, undo, redo and a saved and reopened project; the detail panel shows the
// selected FoM, never a deleted one; a FoM overlapping another is refused with a message
// naming it; and at 1600×1000 (and 1280×800) in English and French the docks show the nine
// parameters and the heading rose without scrolling, the FoM table without a horizontal scroll
// bar, and the toolbar every control without its overflow button. Screenshots go to
// test-output/screenshots/fom_integrity.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QHeaderView>
#include <QMouseEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "calibration/FomQualityWidget.hpp"
#include "calibration/HeadingRoseWidget.hpp"
#include "common/time.hpp"
#include "plots/TimeSeriesView.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::calibration::TimeInterval;
using auvmag::widgets::FomOrigin;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-fom-integrity-test");
  return Catch::Session().run(argc, argv);
}

namespace {

struct Dive {
  fs::path dir, log;
  TimeInterval manoeuvre;  ///< the figure-8 the simulator flew
};

const Dive& nemosens() {
  static const Dive dive = [] {
    Dive d;
    d.dir = auvmag::testing::freshOutputDir("fom_integrity/nemosens");
    const auto sim = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
    auvmag::simulation::writeSimulation(sim, d.dir.string());
    d.log = d.dir / "log.csv";
    d.manoeuvre = {sim.truth.foms.front().start_s, sim.truth.foms.front().end_s};
    return d;
  }();
  return dive;
}

// The manoeuvre and two minutes after it: three FoMs, disjoint, each holding samples.
std::vector<TimeInterval> threeFoms() {
  const TimeInterval m = nemosens().manoeuvre;
  return {m, {m.end_s + 60, m.end_s + 120}, {m.end_s + 200, m.end_s + 260}};
}

QString screenshotPath(const QString& name) {
  static const fs::path dir = auvmag::testing::freshOutputDir("screenshots/fom_integrity");
  return QString::fromStdString((dir / name.toStdString()).string());
}

void showAndOpen(MainWindow& window, QSize size = {1600, 1000}) {
  window.setInteractive(false);
  window.resize(size);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy loaded(&window, &MainWindow::logLoaded);
  window.openFiles({QString::fromStdString(nemosens().log.string())});
  REQUIRE(loaded.wait(60000));
}

std::vector<int> ids(const MainWindow& window) {
  std::vector<int> out;
  for (const auto& f : window.document()->foms()) out.push_back(f.id);
  return out;
}

std::string iso(double t_s) { return auvmag::formatIsoTime(t_s, 3); }

// A press, moves and release on the time axis, as a mouse drag delivers them.
void dragOnTimeAxis(MainWindow& window, double start_s, double end_s) {
  auvmag::widgets::TimeSeriesView* ts = window.timeSeries();
  const double y = ts->timeAxisRect().center().y();
  const QPointF a(std::round(ts->xForTime(start_s)), y), b(std::round(ts->xForTime(end_s)), y);
  const auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
    QMouseEvent event(type, p, ts->mapToGlobal(p),
                      type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, {});
    QApplication::sendEvent(ts, &event);
  };
  send(QEvent::MouseButtonPress, a, Qt::LeftButton);
  send(QEvent::MouseMove, (a + b) / 2, Qt::LeftButton);
  send(QEvent::MouseMove, b, Qt::LeftButton);
  send(QEvent::MouseButtonRelease, b, Qt::NoButton);
  QApplication::processEvents();
}

}  // namespace

TEST_CASE("FoM delete, undo and redo keep every FoM's number; the detail follows the selection") {
  MainWindow window;
  showAndOpen(window);
  const auto intervals = threeFoms();
  for (const TimeInterval& iv : intervals)
    REQUIRE(window.document()->addFoms({iv}, FomOrigin::Picked));
  REQUIRE(ids(window) == std::vector<int>{1, 2, 3});

  // Select FoM 2 in the list: the detail panel shows it.
  QTableWidget* table = window.fomList()->table();
  window.fomList()->setCurrentFom(1);
  QApplication::processEvents();
  CHECK(window.fomQuality()->valueText(QStringLiteral("start")).toStdString() ==
        iso(intervals[1].start_s));
  CHECK(table->item(1, 0)->text() == QStringLiteral("FoM 2"));

  // Delete, as the analyst presses it in the table.
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  table->setFocus();
  QTest::keyClick(table, Qt::Key_Delete);
  QApplication::processEvents();
  REQUIRE(ids(window) == std::vector<int>{1, 3});
  CHECK(window.undoAction()->text().contains(QStringLiteral("Remove FoM 2")));
  // The selection moved to FoM 3, and the detail with it: never the deleted FoM 2.
  CHECK(window.fomList()->currentFomId() == 3);
  CHECK(window.fomQuality()->valueText(QStringLiteral("start")).toStdString() ==
        iso(intervals[2].start_s));
  CHECK(table->item(1, 0)->text() == QStringLiteral("FoM 3"));
  const auto labels = window.timeSeries()->intervals();
  REQUIRE(labels.size() == 2);
  CHECK(labels[1].label == QStringLiteral("FoM 3"));

  window.undoAction()->trigger();
  REQUIRE(ids(window) == std::vector<int>{1, 2, 3});
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    CHECK(window.document()->foms()[i].interval.start_s ==
          Approx(intervals[i].start_s).margin(5e-4));
    CHECK(window.document()->foms()[i].interval.end_s == Approx(intervals[i].end_s).margin(5e-4));
  }
  window.redoAction()->trigger();
  REQUIRE(ids(window) == std::vector<int>{1, 3});

  // A new FoM takes a new number, wherever it lies in time.
  const TimeInterval between{intervals[0].end_s + 140, intervals[0].end_s + 180};
  REQUIRE(window.document()->addFoms({between}, FomOrigin::Picked));
  CHECK(ids(window) == std::vector<int>{1, 4, 3});
  // Undoing it and adding again does not give 4 twice.
  window.undoAction()->trigger();
  REQUIRE(window.document()->addFoms({between}, FomOrigin::Picked));
  CHECK(ids(window) == std::vector<int>{1, 5, 3});

  // Deleting every FoM clears the detail.
  while (!window.document()->foms().empty()) window.document()->removeFom(0);
  CHECK(window.fomList()->currentFom() == -1);
  CHECK(window.fomQuality()->valueText(QStringLiteral("start")) == QStringLiteral("—"));
}

TEST_CASE("A FoM overlapping another is refused with a message naming it") {
  MainWindow window;
  showAndOpen(window);
  const auto intervals = threeFoms();
  REQUIRE(window.document()->addFoms({intervals[0]}, FomOrigin::Picked));
  const int steps = window.document()->undoStack()->count();

  // A drag over the second half of FoM 1 and beyond it.
  const TimeInterval& m = intervals[0];
  window.timeSeries()->setTimeRange(m.start_s - 60, m.end_s + 120);
  dragOnTimeAxis(window, 0.5 * (m.start_s + m.end_s), m.end_s + 60);
  CHECK(window.document()->foms().size() == 1);
  CHECK(window.document()->undoStack()->count() == steps);
  const QString message = window.statusBar()->currentMessage();
  CHECK(message.contains(QStringLiteral("overlaps FoM 1")));
  CHECK(message.contains(QStringLiteral("not added")));

  // Two new intervals overlapping each other: neither is added.
  QString refusal;
  CHECK_FALSE(
      window.document()->addFoms({{m.end_s + 10, m.end_s + 70}, {m.end_s + 50, m.end_s + 100}},
                                 FomOrigin::Picked, true, &refusal));
  CHECK(refusal.contains(QStringLiteral("overlap")));
  CHECK(window.document()->foms().size() == 1);
  // Touching is not overlapping.
  CHECK(window.document()->addFoms({{m.end_s, m.end_s + 30}}, FomOrigin::Picked));
  CHECK(ids(window) == std::vector<int>{1, 2});

  // The detector leaves out its candidates that overlap a listed FoM, and says so.
  QSignalSpy detected(&window, &MainWindow::fomsDetected);
  window.detectFoms();
  REQUIRE(detected.wait(60000));
  CHECK(window.statusBar()->currentMessage().contains(
      QStringLiteral("overlapping a listed FoM left out")));
  const auto& foms = window.document()->foms();
  for (std::size_t i = 0; i < foms.size(); ++i)
    for (std::size_t j = i + 1; j < foms.size(); ++j)
      CHECK(auvmag::calibration::sharedSeconds(foms[i].interval, foms[j].interval) == 0);
}

TEST_CASE("A saved project reopens with the same FoM numbers") {
  const fs::path project = nemosens().dir / "numbers" / "survey.json";
  fs::create_directories(project.parent_path());
  const auto intervals = threeFoms();
  {
    MainWindow window;
    showAndOpen(window);
    for (const TimeInterval& iv : intervals)
      REQUIRE(window.document()->addFoms({iv}, FomOrigin::Picked));
    window.document()->setFomUsed(2, false);
    window.document()->removeFom(1);
    REQUIRE(ids(window) == std::vector<int>{1, 3});
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
  }
  MainWindow window;
  window.setInteractive(false);
  window.resize(1600, 1000);
  window.show();
  QSignalSpy loaded(&window, &MainWindow::logLoaded);
  REQUIRE(window.openProject(QString::fromStdString(project.string())));
  REQUIRE(loaded.wait(60000));
  REQUIRE(ids(window) == std::vector<int>{1, 3});
  CHECK(window.document()->foms()[0].used);
  CHECK_FALSE(window.document()->foms()[1].used);
  CHECK(window.document()->foms()[1].interval.start_s == Approx(intervals[2].start_s).margin(5e-4));
  CHECK(window.fomList()->table()->item(1, 0)->text() == QStringLiteral("FoM 3"));
  REQUIRE(window.document()->addFoms({intervals[1]}, FomOrigin::Picked));
  CHECK(ids(window) == std::vector<int>{1, 4, 3});
}

namespace {

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

// The toolbar's controls all lie inside it, none behind the overflow ("»") button.
void checkToolBar(const MainWindow& window) {
  const auto* tools = window.findChild<QToolBar*>(QStringLiteral("mainToolBar"));
  REQUIRE(tools != nullptr);
  const auto* overflow = tools->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
  CHECK((overflow == nullptr || !overflow->isVisible()));
  for (QAction* a : tools->actions()) {
    if (a->isSeparator()) continue;
    const QWidget* w = tools->widgetForAction(a);
    REQUIRE(w != nullptr);
    INFO("toolbar item " << a->text().toStdString() << " " << a->iconText().toStdString());
    CHECK(w->isVisible());
    CHECK(tools->rect().contains(w->geometry()));
  }
}

// Every one of the nine rows inside the parameter table's viewport, no vertical scroll bar.
void checkParameters(const MainWindow& window) {
  const QTableWidget* params = window.calibrationWidget()->parametersTable();
  REQUIRE(params->rowCount() == 9);
  CHECK_FALSE(params->verticalScrollBar()->isVisible());
  const QRect viewport = params->viewport()->rect();
  for (int row = 0; row < 9; ++row) {
    INFO("parameter row " << row);
    CHECK(viewport.contains(params->visualRect(params->model()->index(row, 0))));
  }
}

}  // namespace

TEST_CASE(
    "The docks show the nine parameters, the rose and the FoM table whole, in both languages") {
  for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
    REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
    for (const QSize size : {QSize(1600, 1000), QSize(1280, 800)}) {
      INFO(language.toStdString() << " at " << size.width() << "×" << size.height());
      MainWindow window;
      showAndOpen(window, size);
      const auto intervals = threeFoms();
      REQUIRE(window.document()->addFoms(intervals, FomOrigin::Detected));
      window.fomList()->setCurrentFom(0);
      QSignalSpy calibrated(&window, &MainWindow::calibrationFinished);
      window.fitCalibration();
      REQUIRE(calibrated.wait(60000));
      QApplication::processEvents();
      window.grab().save(
          screenshotPath(QStringLiteral("foms_%1_%2.png").arg(language).arg(size.width())));

      checkToolBar(window);
      checkParameters(window);
      const QTableWidget* foms = window.fomList()->table();
      CHECK_FALSE(foms->horizontalScrollBar()->isVisible());
      CHECK(foms->horizontalHeader()->length() <= foms->viewport()->width());
      if (size.width() < 1600) continue;
      // At 1600×1000 the quality sheet and the rose show without scrolling.
      const auto* sheet = window.findChild<QScrollArea*>(QStringLiteral("fomQualityScroll"));
      REQUIRE(sheet != nullptr);
      CHECK_FALSE(sheet->verticalScrollBar()->isVisible());
      const auto* rose = window.fomQuality()->headingRose();
      CHECK(rose->discDiameter() >= auvmag::widgets::HeadingRoseWidget::kMinimumDiscPx);
      CHECK(rose->visibleRegion().boundingRect() == rose->rect());
      CHECK(rose->histogram() != std::array<std::size_t, 36>{});
    }
    removeTranslators();
  }
}
