#include "ScriptedRun.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QOpenGLWidget>
#include <QPainter>
#include <QPointer>
#include <QRegularExpression>
#include <QSaveFile>
#include <QWindow>
#include <cstdio>
#include <fstream>
#include <string>

#include "MainWindow.hpp"
#include "common/error.hpp"

namespace auvmag::workstation {
namespace {

double secondsOf(const QElapsedTimer& clock) { return clock.nsecsElapsed() * 1e-9; }

bool waitUntilExposed(QWidget& window) {
  QElapsedTimer clock;
  clock.start();
  while (!(window.windowHandle() && window.windowHandle()->isExposed())) {
    if (clock.elapsed() > 10000) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  return true;
}

bool isProject(const QStringList& inputs) {
  return inputs.size() == 1 &&
         inputs.front().endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
}

// A step that finds its input missing starts no job: what ran last, finished, is then still
// current (a job's end is posted to this thread, so a new one cannot have ended yet).
double timeStep(MainWindow& window, const QString& what, void (MainWindow::*step)()) {
  QElapsedTimer clock;
  clock.start();
  (window.*step)();
  if (!window.currentJob() || window.currentJob()->isFinished())
    throw Error(what.toStdString() + " did not start");
  waitForJob(window, what);
  return secondsOf(clock);
}

}  // namespace

double processMemoryMB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1024.0;
  }
  return 0;
}

QImage grabWindow(MainWindow& window) {
  QApplication::processEvents();  // the layout requests the window has posted
  QImage shot = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&shot);
  for (QOpenGLWidget* view : window.findChildren<QOpenGLWidget*>()) {
    if (!view->isVisible() || view->window() != &window) continue;
    painter.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()),
                      view->grabFramebuffer());
    // The framebuffer covers the view's own child widgets (the map's legend column).
    for (QWidget* child : view->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
      if (child->isVisible())
        painter.drawPixmap(child->mapTo(&window, QPoint(0, 0)), child->grab());
  }
  return shot;
}

void waitForJob(MainWindow& window, const QString& what) {
  QPointer<widgets::Job> job = window.currentJob();
  if (!job) throw Error(what.toStdString() + " did not start");
  QString failure;
  if (!job->isFinished()) {
    QEventLoop loop;
    QObject::connect(job, &widgets::Job::failed, &loop,
                     [&failure](const QString& message) { failure = message; });
    QObject::connect(job, &widgets::Job::cancelled, &loop,
                     [&failure] { failure = QObject::tr("cancelled"); });
    QObject::connect(job, &widgets::Job::finished, &loop, &QEventLoop::quit);
    QObject::connect(job, &QObject::destroyed, &loop, &QEventLoop::quit);
    loop.exec();
  }
  if (!job) throw Error(what.toStdString() + " was replaced by another job");
  if (!failure.isEmpty()) throw Error(what.toStdString() + " failed: " + failure.toStdString());
}

ScriptedRunTimings runScripted(MainWindow& window, const QStringList& inputs,
                               const QString& format) {
  ScriptedRunTimings t;
  QElapsedTimer clock;
  clock.start();
  if (isProject(inputs)) {
    if (!window.openProject(inputs.front()))
      throw Error("cannot open the project " + inputs.front().toStdString());
  } else {
    window.openFiles(inputs, format);
  }
  waitForJob(window, QStringLiteral("loading"));
  t.load_s = secondsOf(clock);
  grabWindow(window);
  t.first_draw_s = secondsOf(clock);
  if (isProject(inputs) && !window.document()->usedFoms().empty()) {
    t.fit_s = timeStep(window, QStringLiteral("the fit"), &MainWindow::fitCalibration);
    t.process_s = timeStep(window, QStringLiteral("processing"), &MainWindow::processSurvey);
    t.grid_s = timeStep(window, QStringLiteral("the grid"), &MainWindow::computeGrid);
  }
  t.chain_s = t.fit_s + t.process_s + t.grid_s;
  t.rss_MB = processMemoryMB("VmRSS");
  t.peak_rss_MB = processMemoryMB("VmHWM");
  return t;
}

QSize parseWindowSize(const QString& text) {
  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral("^(\\d{3,5})x(\\d{3,5})$")).match(text);
  if (!m.hasMatch())
    throw Error("--size must be WIDTHxHEIGHT in pixels, e.g. 1600x1000, not '" +
                text.toStdString() + "'");
  return QSize(m.captured(1).toInt(), m.captured(2).toInt());
}

int runScreenshot(const QString& png_path, const QStringList& inputs, const QString& format,
                  QSize size) {
  try {
    if (inputs.isEmpty()) throw Error("--screenshot needs a project (.json) or a dive log to open");
    MainWindow window;
    window.setInteractive(false);
    window.resize(size);
    window.show();
    if (!waitUntilExposed(window)) throw Error("the window was never shown");
    const ScriptedRunTimings t = runScripted(window, inputs, format);
    const QImage shot = grabWindow(window);
    if (shot.size() != size)
      std::fprintf(stderr,
                   "auvmag-workstation: warning: the window is %dx%d, not the %dx%d asked for "
                   "(its minimum size is %dx%d)\n",
                   shot.width(), shot.height(), size.width(), size.height(),
                   window.minimumSizeHint().width(), window.minimumSizeHint().height());
    QSaveFile file(png_path);
    if (!file.open(QIODevice::WriteOnly) || !shot.save(&file, "PNG") || !file.commit())
      throw Error("cannot write the screenshot " + png_path.toStdString() + ": " +
                  file.errorString().toStdString());
    std::printf(
        "load_s=%.3f\nfirst_draw_s=%.3f\nfit_s=%.3f\nprocess_s=%.3f\ngrid_s=%.3f\nchain_s=%.3f\n"
        "rss_MB=%.1f\npeak_rss_MB=%.1f\nwidth=%d\nheight=%d\n",
        t.load_s, t.first_draw_s, t.fit_s, t.process_s, t.grid_s, t.chain_s, t.rss_MB,
        t.peak_rss_MB, shot.width(), shot.height());
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvmag-workstation: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace auvmag::workstation
