#pragma once
// What the workstation's GUI tests and benchmarks share: the QApplication set up as the
// workstation's own main() sets it up, settings kept apart from the user's, and the day-long
// simulated dive (the `auvmag simulate --help` example, ~770,000 samples).

#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <filesystem>
#include <fstream>

#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::testing {

/// Before the QApplication exists: VTK needs its context format and shared contexts.
inline void prepareVtkApplication() {
  QSurfaceFormat::setDefaultFormat(widgets::VtkOpenGLWidget::vtkSurfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

/// After: recent files, layout and autosave go to test locations, not the user's.
inline void useTestSettings(const char* application_name) {
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QStringLiteral("auvmag"));
  QApplication::setApplicationName(QString::fromLatin1(application_name));
}

/// Writes the day-long nemosens dive's log.csv at `log_path` unless it is there already.
inline void writeDayLongDive(const std::filesystem::path& log_path) {
  if (std::filesystem::exists(log_path)) return;
  std::filesystem::create_directories(log_path.parent_path());
  simulation::SimulationConfig config = simulation::preset("nemosens");
  config.survey.lines = 60;
  config.survey.line_length_m = 1700;
  config.survey.tie_lines = 6;
  const auto dive = simulation::simulate(config, 7);
  std::ofstream out(log_path);
  simulation::writeLogCsv(dive, out);
}

}  // namespace auvmag::testing
