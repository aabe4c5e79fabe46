// widgets/jobs/Job: outcomes and progress arrive on the owning (GUI) thread as signals; an
// exception becomes failed(), auvmag::Cancelled becomes cancelled(); the destructor cancels.

#define CATCH_CONFIG_RUNNER
#include <QCoreApplication>
#include <QSignalSpy>
#include <QThread>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "jobs/Job.hpp"

using auvmag::widgets::Job;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

TEST_CASE("a job's work runs off the GUI thread and succeeded() arrives on it") {
  QThread* gui_thread = QThread::currentThread();
  std::atomic<QThread*> worker_thread{nullptr};
  int result = 0;
  Job job([&](const auvmag::Progress&) {
    worker_thread = QThread::currentThread();
    result = 6 * 7;
  });
  QThread* delivered_on = nullptr;
  QObject::connect(&job, &Job::succeeded, [&] { delivered_on = QThread::currentThread(); });
  QSignalSpy succeeded(&job, &Job::succeeded);
  QSignalSpy finished(&job, &Job::finished);
  job.start();
  REQUIRE(succeeded.wait(5000));
  CHECK(result == 42);
  CHECK(worker_thread.load() != gui_thread);
  CHECK(delivered_on == gui_thread);
  CHECK(finished.count() == 1);
  CHECK(job.isFinished());
  CHECK_FALSE(job.isRunning());
}

TEST_CASE("progress reaches the GUI thread with fraction and stage") {
  Job job([](const auvmag::Progress& p) {
    p.update(0.25, "parsing");
    p.update(1.0, "resampling");
  });
  QSignalSpy progress(&job, &Job::progress);
  QSignalSpy succeeded(&job, &Job::succeeded);
  job.start();
  REQUIRE(succeeded.wait(5000));
  // The first update of a stage and the final one are never throttled away.
  REQUIRE(progress.count() == 2);
  CHECK(progress.at(0).at(0).toDouble() == 0.25);
  CHECK(progress.at(0).at(1).toString() == QStringLiteral("parsing"));
  CHECK(progress.at(1).at(0).toDouble() == 1.0);
  CHECK(progress.at(1).at(1).toString() == QStringLiteral("resampling"));
}

TEST_CASE("an exception in the work becomes failed(message)") {
  Job job([](const auvmag::Progress&) {
    throw auvmag::InputError("dive.csv", 17, 3, "not a number: 'abc'");
  });
  QSignalSpy failed(&job, &Job::failed);
  QSignalSpy succeeded(&job, &Job::succeeded);
  job.start();
  REQUIRE(failed.wait(5000));
  const QString message = failed.at(0).at(0).toString();
  CHECK(message.contains(QStringLiteral("dive.csv:17:3")));
  CHECK(message.contains(QStringLiteral("not a number")));
  CHECK(succeeded.count() == 0);
}

TEST_CASE("cancel() stops work that reports progress and gives cancelled()") {
  std::atomic<long> iterations{0};
  Job job([&](const auvmag::Progress& p) {
    for (long i = 0;; ++i) {
      iterations = i;
      p.update(0.5, "spinning");
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  });
  QSignalSpy cancelled(&job, &Job::cancelled);
  QSignalSpy failed(&job, &Job::failed);
  job.start();
  QSignalSpy progress(&job, &Job::progress);
  REQUIRE(progress.wait(5000));
  job.cancel();
  REQUIRE(cancelled.wait(5000));
  CHECK(failed.count() == 0);
  CHECK(iterations.load() > 0);
}

TEST_CASE("cancel() before start() gives cancelled() without running the work") {
  bool ran = false;
  Job job([&](const auvmag::Progress&) { ran = true; });
  QSignalSpy cancelled(&job, &Job::cancelled);
  job.cancel();
  job.start();
  REQUIRE(cancelled.wait(5000));
  CHECK_FALSE(ran);
}

TEST_CASE("destroying a running job cancels it and waits for the worker") {
  std::atomic<bool> worker_done{false};
  {
    Job job([&](const auvmag::Progress& p) {
      try {
        for (;;) {
          p.update(0.1, "spinning");
          std::this_thread::sleep_for(std::chrono::microseconds(100));
        }
      } catch (...) {
        worker_done = true;
        throw;
      }
    });
    job.start();
    QSignalSpy progress(&job, &Job::progress);
    REQUIRE(progress.wait(5000));
  }
  CHECK(worker_done.load());
}
