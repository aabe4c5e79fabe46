target_sources(auvmag_core PRIVATE
  olsen9.cpp olsen9.hpp)
