auvmag_core_library(io
  SOURCES
  csv_tokenizer.cpp csv_tokenizer.hpp
  dive_log.cpp dive_log.hpp
  source_lines.cpp source_lines.hpp
  file_parser.cpp file_parser.hpp
  plausibility.cpp plausibility.hpp
  format_spec.cpp format_spec.hpp
  log_channels.cpp log_channels.hpp
  resample.cpp resample.hpp
  targets.cpp targets.hpp
  PUBLIC_LIBS auvmag_common
  PRIVATE_LIBS nlohmann_json::nlohmann_json FastFloat::fast_float)
