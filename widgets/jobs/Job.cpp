#include "jobs/Job.hpp"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QThread>
#include <exception>
#ifdef __linux__
#include <malloc.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "common/error.hpp"
#include "common/progress.hpp"

namespace auvmag::widgets {
namespace {

constexpr qint64 kProgressInterval_ms = 40;

qint64 monotonicMs() {
  static QElapsedTimer clock = [] {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  return clock.elapsed();
}

}  // namespace

Job::Job(Work work, QObject* parent) : QObject(parent), work_(std::move(work)) {
  progress_ = std::make_unique<auvmag::Progress>(
      [this](double fraction, const std::string& stage) { reportProgress(fraction, stage); });
}

Job::~Job() {
  cancel();
  if (thread_) thread_->wait();
}

void Job::start() {
  if (thread_) return;
  thread_.reset(QThread::create([this] { run(); }));
  thread_->setObjectName(QStringLiteral("auvmag-job"));
  thread_->start();
}

void Job::cancel() { progress_->cancel(); }

bool Job::isRunning() const { return thread_ && !finished_; }

bool Job::isFinished() const { return finished_; }

void Job::reportProgress(double fraction, const std::string& stage) {
  const qint64 now_ms = monotonicMs();
  if (stage == last_stage_ && last_report_ms_ >= 0 &&
      now_ms - last_report_ms_ < kProgressInterval_ms && fraction < 1.0)
    return;
  last_report_ms_ = now_ms;
  last_stage_ = stage;
  const QString text = QString::fromStdString(stage);
  QMetaObject::invokeMethod(
      this, [this, fraction, text] { emit progress(fraction, text); }, Qt::QueuedConnection);
}

// Runs on the worker thread. Every outcome is posted to this object's thread; an exception
// never escapes into QThread (that would terminate the process).
void Job::run() {
#ifdef __linux__
  // Linux ignores QThread priorities: a nice value on this thread alone (and the threads it
  // starts) makes the scheduler prefer the GUI thread when both want the CPU (weight 1024
  // against 820), so the window keeps answering on 2 cores. Only 1: at nice 4 (weight 423) a
  // grid took 32 s against 24 s at nice 0 beside other programs (`auvmag grid`: 21 s).
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 1);
#endif
  enum class Outcome { Succeeded, Failed, Cancelled } outcome = Outcome::Succeeded;
  QString message;
  try {
    progress_->checkCancelled();
    work_(*progress_);
  } catch (const auvmag::Cancelled&) {
    outcome = Outcome::Cancelled;
  } catch (const std::exception& e) {
    outcome = Outcome::Failed;
    message = QString::fromUtf8(e.what());
  } catch (...) {
    outcome = Outcome::Failed;
    message = tr("unknown error");
  }
#ifdef __GLIBC__
  // A step's temporaries (a grid's triangulation alone is hundreds of MB on a day-long dive)
  // stay in malloc's arenas once freed, resident until a later job happens to reuse them:
  // hand them back to the system.
  malloc_trim(0);
#endif
  QMetaObject::invokeMethod(
      this,
      [this, outcome, message] {
        finished_ = true;
        switch (outcome) {
          case Outcome::Succeeded:
            emit succeeded();
            break;
          case Outcome::Failed:
            emit failed(message);
            break;
          case Outcome::Cancelled:
            emit cancelled();
            break;
        }
        emit finished();
      },
      Qt::QueuedConnection);
}

}  // namespace auvmag::widgets
