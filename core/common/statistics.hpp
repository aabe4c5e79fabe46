#pragma once
// Summary statistics of a series (nT in practice) as the QA tables report them. NaN when the
// series is too short for the statistic.

#include <vector>

namespace auvmag {

/// Sample standard deviation (n − 1 in the denominator); NaN for fewer than 2 values.
double sampleStd(const std::vector<double>& values);
/// max − min; NaN when empty.
double peakToPeak(const std::vector<double>& values);

}  // namespace auvmag
