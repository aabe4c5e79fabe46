#pragma once
// What the workstation's flow tests (test_workstation_flow.cpp, test_workstation_session.cpp)
// share: a simulated nemosens dive with its known manoeuvre, the window shown and a log opened
// as a user would, and mouse drags delivered as the mouse delivers them.

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "MainWindow.hpp"
#include "common/time.hpp"
#include "plots/TimeSeriesView.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace auvmag::testing {

struct SimulatedFiles {
  std::filesystem::path dir, log;
  TimeInterval fom;  ///< the manoeuvre the simulator flew
};

/// The nemosens preset (seed 11) written into test-output/`folder`, emptied first: each test
/// program names its own, since ctest runs them side by side.
inline SimulatedFiles simulateNemosens(const std::string& folder) {
  SimulatedFiles f;
  f.dir = freshOutputDir(folder);
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 11);
  simulation::writeSimulation(dive, f.dir.string());
  f.log = f.dir / "log.csv";
  f.fom = {dive.truth.foms.front().start_s, dive.truth.foms.front().end_s};
  return f;
}

// A press, moves and release with the button held, as a mouse drag delivers them.
inline void drag(QWidget* widget, const std::vector<QPointF>& path,
                 Qt::KeyboardModifiers modifiers = {}) {
  const auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
    QMouseEvent event(type, p, widget->mapToGlobal(p),
                      type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                      modifiers);
    QApplication::sendEvent(widget, &event);
  };
  send(QEvent::MouseButtonPress, path.front(), Qt::LeftButton);
  for (std::size_t i = 1; i < path.size(); ++i) send(QEvent::MouseMove, path[i], Qt::LeftButton);
  send(QEvent::MouseButtonRelease, path.back(), Qt::NoButton);
  QApplication::processEvents();
}

inline void showAndWait(workstation::MainWindow& window) {
  window.setInteractive(false);
  window.resize(1600, 1000);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
}

inline void openAndWait(workstation::MainWindow& window, const std::filesystem::path& log) {
  QSignalSpy loaded(&window, &workstation::MainWindow::logLoaded);
  window.openFiles({QString::fromStdString(log.string())});
  REQUIRE(loaded.wait(60000));
}

// The FoM picked by dragging over the manoeuvre on the time-axis ruler.
inline void pickByDrag(workstation::MainWindow& window, const TimeInterval& fom) {
  widgets::TimeSeriesView* ts = window.timeSeries();
  ts->setTimeRange(fom.start_s - 30, fom.end_s + 30);
  const QRectF axis = ts->timeAxisRect();
  const double y = axis.center().y();
  const double x1 = std::round(ts->xForTime(fom.start_s)), x2 = std::round(ts->xForTime(fom.end_s));
  drag(ts, {{x1, y}, {0.5 * (x1 + x2), y}, {x2, y}});
}

}  // namespace auvmag::testing
