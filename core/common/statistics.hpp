#pragma once
// Summary statistics of a series (nT in practice) as the QA tables report them, and the order
// statistics the chain uses for robust levels and scales. NaN when the series is too short for
// the statistic. The order statistics take their values by copy (move a vector in when it is no
// longer needed) and expect no NaN among them.

#include <vector>

namespace auvmag {

/// Sample standard deviation (n − 1 in the denominator); NaN for fewer than 2 values.
double sampleStd(const std::vector<double>& values);
/// max − min; NaN when empty.
double peakToPeak(const std::vector<double>& values);

/// The middle value, or the mean of the two middle values for an even count; NaN when empty.
double median(std::vector<double> values);
/// The upper of the two middle values for an even count (element n/2 in ascending order), so
/// always one of the values: a typical sample interval or run length that actually occurs.
/// NaN when empty.
double upperMedian(std::vector<double> values);
/// median(|v − median(v)|), unscaled (× 1.4826 estimates σ of Gaussian noise); NaN when empty.
double medianAbsoluteDeviation(std::vector<double> values);
/// The q-quantile (q clamped to [0, 1]), linear between order statistics (NumPy's default): at
/// rank q·(n − 1), v[⌊rank⌋] + frac(rank)·(v[⌊rank⌋ + 1] − v[⌊rank⌋]). NaN when empty.
double quantile(std::vector<double> values, double q);

}  // namespace auvmag
