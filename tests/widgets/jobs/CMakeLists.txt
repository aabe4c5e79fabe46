# widgets/jobs: Job needs only QCoreApplication, no display.
auvmag_add_test(widgets/job OWN_MAIN
  SOURCES test_job.cpp
  LIBS auvmag::widgets_jobs Qt6::Test)
