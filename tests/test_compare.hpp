#pragma once
// Comparisons of columns for the tests that pin a change as "the same numbers".

#include <cmath>
#include <vector>

namespace auvmag::testing {

/// Element by element, NaN equal to NaN: the same numbers bit for bit where they are numbers.
inline bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

}  // namespace auvmag::testing
