auvmag_core_library(pipeline
  SOURCES
    settings.hpp
    calibrate.cpp calibrate.hpp
    process.cpp process.hpp
    crossovers.cpp crossovers.hpp
    grid.cpp grid.hpp
    level.cpp level.hpp
    targets.cpp targets.hpp
    transforms.cpp transforms.hpp
  PUBLIC_LIBS auvmag_calibration auvmag_processing auvmag_crossovers auvmag_levelling auvmag_gridding
              auvmag_targets auvmag_transforms)
