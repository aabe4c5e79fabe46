target_sources(auvmag_core PRIVATE
  config.hpp
  field.cpp field.hpp
  presets.cpp presets.hpp
  simulator.cpp simulator.hpp
  track.cpp track.hpp
  write.cpp write.hpp)
