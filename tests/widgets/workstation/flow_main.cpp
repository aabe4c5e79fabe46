// main() of the workstation's flow tests (test_workstation_flow.cpp,
// test_workstation_session.cpp): the QApplication as the workstation sets it up, with settings
// of their own (AUVMAG_TEST_SETTINGS, one name a program: ctest runs them side by side).

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <catch2/catch.hpp>

#include "workstation_testing.hpp"

int main(int argc, char** argv) {
  // Mesa's software OpenGL draws on the thread that asks, not on helper threads the GUI thread
  // would sleep on: the window's drawing is then its thread's own time, which the cancel test
  // tells from the time other programs hold the cores (runQueueWaitMs).
  qputenv("LP_NUM_THREADS", "0");
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings(AUVMAG_TEST_SETTINGS);
  return Catch::Session().run(argc, argv);
}
