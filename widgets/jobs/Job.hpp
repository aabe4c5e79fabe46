#pragma once
// Runs one core function on a worker thread (in the manner of QGIS's QgsTask): the function
// gets an auvmag::Progress whose updates and whose outcome arrive on the thread that owns the
// Job (the GUI thread) as signals. cancel() raises the Progress cancel flag, which the core
// function turns into auvmag::Cancelled at its next update().

#include <QObject>
#include <QString>
#include <functional>
#include <memory>

namespace auvmag {
class Progress;
}

class QThread;

namespace auvmag::widgets {

class Job : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<void(const auvmag::Progress&)>;

  explicit Job(Work work, QObject* parent = nullptr);
  /// Cancels the work and waits for the worker thread to finish.
  ~Job() override;

  /// Starts the worker thread; call once. Signals are queued to this object's thread.
  void start();
  /// Raises the cancel flag; safe from any thread. cancelled() follows once the work stops.
  void cancel();
  bool isRunning() const;
  bool isFinished() const;

 signals:
  void progress(double fraction, const QString& stage);
  void succeeded();
  void failed(const QString& message);
  void cancelled();
  /// After any of succeeded(), failed() or cancelled().
  void finished();

 private:
  void run();
  void reportProgress(double fraction, const std::string& stage);

  Work work_;
  std::unique_ptr<auvmag::Progress> progress_;
  std::unique_ptr<QThread> thread_;
  bool finished_ = false;
  // Worker-side throttle: at most one progress event per interval, so that a core function
  // reporting every row cannot flood the GUI thread's event queue.
  qint64 last_report_ms_ = -1;
  std::string last_stage_;
};

}  // namespace auvmag::widgets
