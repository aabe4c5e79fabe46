#pragma once
// What the workstation's GUI tests and benchmarks share: the QApplication set up as the
// workstation's own main() sets it up, settings kept apart from the user's, and the day-long
// simulated dive (the `auvmag simulate --help` example, ~770,000 samples).

#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <filesystem>
#include <fstream>

#include "common/time.hpp"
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

inline simulation::SimulatedDive simulateDayLongDive() {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  config.survey.lines = 60;
  config.survey.line_length_m = 1700;
  config.survey.tie_lines = 6;
  return simulation::simulate(config, 7);
}

/// Writes the day-long nemosens dive's log.csv at `log_path` unless it is there already.
inline void writeDayLongDive(const std::filesystem::path& log_path) {
  if (std::filesystem::exists(log_path)) return;
  std::filesystem::create_directories(log_path.parent_path());
  std::ofstream out(log_path);
  simulation::writeLogCsv(simulateDayLongDive(), out);
}

/// The day-long dive as an `auvmag run` project in `dir` (log.csv, project.json with the
/// simulator's FoM, products in dir/out), unless it is there already; returns project.json.
inline std::filesystem::path writeDayLongProject(const std::filesystem::path& dir) {
  const std::filesystem::path log = dir / "log.csv", project = dir / "project.json";
  if (std::filesystem::exists(log) && std::filesystem::exists(project)) return project;
  std::filesystem::create_directories(dir);
  const auto dive = simulateDayLongDive();
  std::ofstream log_out(log);
  simulation::writeLogCsv(dive, log_out);
  const auto& fom = dive.truth.foms.front();
  std::ofstream(project) << R"({"logs": ["log.csv"], "calibration": {"foms": [")"
                         << formatIsoTime(fom.start_s) << '/' << formatIsoTime(fom.end_s)
                         << R"("]}, "outputs": {"dir": "out"}})";
  return project;
}

}  // namespace auvmag::testing
