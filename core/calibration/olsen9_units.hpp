#pragma once
// The nine Olsen parameters in the units of params.json (docs/spec.md §3), the units every reader
// sees: S unitless, u in degrees, O in nT, and a sigma alike. The CLI table, params.json,
// truth.json, the report and the workstation's tables all convert here, so a value read off any of
// them compares exactly with the file.

#include <Eigen/Core>
#include <utility>

#include "calibration/olsen9.hpp"
#include "common/json_text.hpp"

namespace auvmag::calibration {

/// Parameter k (Olsen9::kNames order, 0..8) of `p` in display units.
double displayValue(const Olsen9& p, int k);
/// The Olsen9 whose display values, in kNames order, are `values`.
Olsen9 fromDisplayValues(const Eigen::Matrix<double, 9, 1>& values);
/// "" for S, "deg" for u, "nT" for O: ASCII, as the CLI prints them.
const char* displayUnit(int k);
/// Decimals the tables and the report show: S 6, u 4, O 2.
int displayDecimals(int k);
/// The params.json key of parameter k's group of three: "S", "u_deg" or "O_nT".
const char* displayGroup(int k);

/// {"S": [...], "u_deg": [...], "O_nT": [...]} of `p`, NaN as null: params.json and truth.json.
template <class Json>
Json displayJson(const Olsen9& p) {
  Json j = Json::object();
  for (int group = 0; group < Olsen9::kSize; group += 3) {
    Json values = Json::array();
    for (int k = group; k < group + 3; ++k) values.push_back(jsonNumber<Json>(displayValue(p, k)));
    j[displayGroup(group)] = std::move(values);
  }
  return j;
}

}  // namespace auvmag::calibration
