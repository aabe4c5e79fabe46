#pragma once
// Numbers as the text outputs print them (processed.csv, the crossover CSVs, the CLI tables, the
// report): fixed decimals exactly as "%.Nf" in the C locale, whatever the user's locale, and a
// placeholder of the caller's choosing where a value is NaN (the project's "no value").

#include <string>
#include <string_view>

namespace auvmag {

/// `v` with `decimals` (0 to 17) fixed decimals, or `missing` when v is NaN or infinite.
std::string formatFixed(double v, int decimals, std::string_view missing = {});

/// formatFixed appended to `out`, for writers that assemble millions of cells in one buffer.
void appendFixed(std::string& out, double v, int decimals, std::string_view missing = {});

}  // namespace auvmag
