target_sources(auvmag_core PRIVATE
  csv_tokenizer.cpp csv_tokenizer.hpp
  dive_log.cpp dive_log.hpp
  file_parser.cpp file_parser.hpp
  format_spec.cpp format_spec.hpp
  resample.cpp resample.hpp)
