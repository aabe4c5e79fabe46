#pragma once
// The workstation driven from a script (`auvmag-workstation --screenshot`) and from the
// benchmarks: open a project or a log, draw, run the steps the project has as `auvmag run`
// would (fit if it has FoMs, process with crossovers, grid), each in the window's own jobs, and
// time every stage. The numbers are what issue 13's speed targets are checked against.

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

namespace auvmag::workstation {

class MainWindow;

/// Seconds from the start of the open (load_s, first_draw_s) and of each step; memory in MB.
struct ScriptedRunTimings {
  double load_s = 0;        ///< until the log is loaded and shown in the views
  double first_draw_s = 0;  ///< until every view on screen has drawn it (includes load_s)
  double fit_s = 0;
  double process_s = 0;  ///< processing and crossovers (one job in the workstation)
  double grid_s = 0;
  double chain_s = 0;  ///< fit + process + grid, as the jobs ran them
  double rss_MB = 0;   ///< resident now
  double peak_rss_MB = 0;
};

/// The process's memory from /proc/self/status ("VmRSS" now, "VmHWM" peak), MB; 0 elsewhere.
double processMemoryMB(const char* key);

/// The window as the analyst sees it: the widgets, and every OpenGL view on screen from its
/// framebuffer (a plain grab leaves those blank or stale).
QImage grabWindow(MainWindow& window);

/// Waits for the current job of `window` to end; throws Error with its message unless it
/// succeeded.
void waitForJob(MainWindow& window, const QString& what);

/// Opens `inputs` (one project .json, or the CSV files of one log), draws, and runs the
/// project's steps, waiting for each. Throws Error (with the step and its message) on failure.
ScriptedRunTimings runScripted(MainWindow& window, const QStringList& inputs,
                               const QString& format);

/// "1600x1000" → QSize; throws Error on anything else.
QSize parseWindowSize(const QString& text);

/// `--screenshot FILE`: the run above in a window of `size`, then a PNG of the main window
/// written atomically to `png_path` and the timings on stdout, one `key=value` a line. Returns
/// the exit status (1 with a message on stderr on failure).
int runScreenshot(const QString& png_path, const QStringList& inputs, const QString& format,
                  QSize size);

}  // namespace auvmag::workstation
