#pragma once
// What the cleaning UI's GUI tests share: the simulated nemosens dive (and one with an injected
// spike), mouse drags and clicks as a user makes them, opening, calibrating and processing.
// CLEANING_UI_NAME (defined before the include) names the test's output and screenshot
// folders, so that each test binary owns its own.

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMouseEvent>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <filesystem>

#include "MainWindow.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

namespace auvmag::testing::cleaning_ui {

namespace fs = std::filesystem;
using auvmag::workstation::MainWindow;

struct Dive {
  fs::path dir, log;
  auvmag::calibration::TimeInterval manoeuvre;
};

inline const Dive& nemosens() {
  static const Dive dive = [] {
    Dive d;
    d.dir = auvmag::testing::freshOutputDir(CLEANING_UI_NAME "/nemosens");
    const auto sim = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
    auvmag::simulation::writeSimulation(sim, d.dir.string());
    d.log = d.dir / "log.csv";
    d.manoeuvre = {sim.truth.foms.front().start_s, sim.truth.foms.front().end_s};
    return d;
  }();
  return dive;
}

// The nemosens dive with one 300 nT spike: the field vector scaled at one sample on a
// survey line, as a glitch of the magnetometer would put it.
struct SpikedDive {
  fs::path log;
  auvmag::calibration::TimeInterval manoeuvre;
  std::size_t spike = 0;
};

inline const SpikedDive& spikedNemosens() {
  static const SpikedDive dive = [] {
    SpikedDive d;
    const fs::path dir = auvmag::testing::freshOutputDir(CLEANING_UI_NAME "/spiked");
    auto sim = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
    auto& l = sim.log;
    d.spike = l.size() * 3 / 4;
    while (l.line[d.spike] < 0) ++d.spike;
    const std::size_t i = d.spike;
    const double f = std::sqrt(l.mag_x_nT[i] * l.mag_x_nT[i] + l.mag_y_nT[i] * l.mag_y_nT[i] +
                               l.mag_z_nT[i] * l.mag_z_nT[i]);
    const double scale = (f + 300.0) / f;
    l.mag_x_nT[i] *= scale;
    l.mag_y_nT[i] *= scale;
    l.mag_z_nT[i] *= scale;
    auvmag::simulation::writeSimulation(sim, dir.string());
    d.log = dir / "log.csv";
    d.manoeuvre = {sim.truth.foms.front().start_s, sim.truth.foms.front().end_s};
    return d;
  }();
  return dive;
}

inline QString screenshotPath(const QString& name) {
  static const fs::path dir = auvmag::testing::freshOutputDir("screenshots/" CLEANING_UI_NAME);
  return QString::fromStdString(dir.string()) + QLatin1Char('/') + name;
}

inline void saveScreenshot(QWidget* widget, const QString& name) {
  QApplication::processEvents();
  REQUIRE(widget->grab().toImage().save(screenshotPath(name)));
}

inline void send(QWidget* widget, QEvent::Type type, const QPointF& p,
                 Qt::KeyboardModifiers modifiers) {
  QMouseEvent event(type, p, widget->mapToGlobal(p),
                    type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                    type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton, modifiers);
  QApplication::sendEvent(widget, &event);
}

inline void drag(QWidget* widget, const std::vector<QPointF>& path) {
  send(widget, QEvent::MouseButtonPress, path.front(), {});
  for (std::size_t i = 1; i < path.size(); ++i) send(widget, QEvent::MouseMove, path[i], {});
  send(widget, QEvent::MouseButtonRelease, path.back(), {});
  QApplication::processEvents();
}

inline void click(QWidget* widget, const QPointF& p, Qt::KeyboardModifiers modifiers = {}) {
  send(widget, QEvent::MouseButtonPress, p, modifiers);
  send(widget, QEvent::MouseButtonRelease, p, modifiers);
  QApplication::processEvents();
}

inline void openDive(MainWindow& window, const QSize& size = {1600, 1000},
                     const fs::path& log = nemosens().log) {
  window.setInteractive(false);
  window.resize(size);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy loaded(&window, &MainWindow::logLoaded);
  window.openFiles({QString::fromStdString(log.string())});
  REQUIRE(loaded.wait(60000));
  QApplication::processEvents();
}

/// Opens a saved project in `window` at 1600×1000 and waits up to wait_ms for `signal`
/// (logLoaded: the log is read; productsRestored: Open has reloaded the current products).
template <typename Signal>
void reopenProject(MainWindow& window, const fs::path& project, Signal signal, int wait_ms) {
  window.setInteractive(false);
  window.resize(1600, 1000);
  window.show();
  QSignalSpy spy(&window, signal);
  REQUIRE(window.openProject(QString::fromStdString(project.string())));
  REQUIRE(spy.wait(wait_ms));
  QApplication::processEvents();
}

inline void raiseDock(MainWindow& window, const char* name) {
  auto* dock = window.findChild<QDockWidget*>(QString::fromLatin1(name));
  REQUIRE(dock != nullptr);
  dock->raise();
  QApplication::processEvents();
}

inline void process(MainWindow& window) {
  QSignalSpy processed(&window, &MainWindow::processingFinished);
  window.processSurvey();
  REQUIRE(processed.wait(120000));
  QApplication::processEvents();
}

inline void calibrateAndProcess(
    MainWindow& window, const auvmag::calibration::TimeInterval& manoeuvre = nemosens().manoeuvre) {
  REQUIRE(window.document()->addFoms({manoeuvre}, auvmag::widgets::FomOrigin::Picked));
  QSignalSpy calibrated(&window, &MainWindow::calibrationFinished);
  window.fitCalibration();
  REQUIRE(calibrated.wait(120000));
  QSignalSpy processed(&window, &MainWindow::processingFinished);
  window.processSurvey();
  REQUIRE(processed.wait(120000));
  QApplication::processEvents();
}

// Every label, button and list under `root` shows its text whole and is itself wholly on
// screen (not cut by the dock or a scroll area).
inline void checkTexts(QWidget* root) {
  // The Processing dock scrolls on a small screen: the analyst scrolls to the group first.
  for (QWidget* w = root->parentWidget(); w; w = w->parentWidget()) {
    if (auto* scroll = qobject_cast<QScrollArea*>(w)) {
      scroll->ensureWidgetVisible(root, 0, 0);
      QApplication::processEvents();
    }
  }
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisible()) continue;
    QString text;
    bool fits = true;
    if (auto* label = qobject_cast<QLabel*>(w)) {
      text = label->text();
      if (text.isEmpty()) continue;
      fits = label->wordWrap() ? label->heightForWidth(label->width()) <= label->height()
                               : label->sizeHint().width() <= label->width();
    } else if (auto* button = qobject_cast<QAbstractButton*>(w)) {
      text = button->text();
      if (text.isEmpty()) continue;
      fits = button->sizeHint().width() <= button->width();
    } else if (auto* combo = qobject_cast<QComboBox*>(w)) {
      text = combo->currentText();
      fits = combo->sizeHint().width() <= combo->width();
    } else {
      continue;
    }
    INFO("\"" << text.toStdString() << "\" " << w->width() << "×" << w->height() << ", wants "
              << w->sizeHint().width());
    CHECK(fits);
    CHECK(w->visibleRegion().boundingRect() == w->rect());
  }
}

}  // namespace auvmag::testing::cleaning_ui
