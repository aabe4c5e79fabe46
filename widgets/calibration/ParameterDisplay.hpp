#pragma once
// The labels of the nine Olsen parameters in the views, translated; their values and decimals
// are calibration/olsen9_units.hpp's, the params.json units of docs/spec.md §3.

#include <QString>

namespace auvmag::widgets {

/// "" for S, "°" for u, "nT" for O.
QString parameterUnit(int k);
/// "S1", …, "u1 (°)", …, "O1 (nT)".
QString parameterLabel(int k);

}  // namespace auvmag::widgets
