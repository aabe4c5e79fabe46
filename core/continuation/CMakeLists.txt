auvmag_core_library(continuation
  SOURCES
    upward.cpp upward.hpp
  PUBLIC_LIBS auvmag_common
  PRIVATE_LIBS PkgConfig::FFTW3)
