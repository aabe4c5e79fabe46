auvmag_widgets_library(jobs SOURCES Job.cpp Job.hpp)
