#pragma once
// The nine Olsen parameters as the views show them: the params.json units of SPEC §3
// (S unitless, u in degrees, O in nT), the same conversion as params.json so a value read
// off a table compares exactly with the file.

#include <QString>

#include "calibration/olsen9.hpp"

namespace auvmag::widgets {

/// params.json's radians → degrees factor (calibration/params_json.cpp).
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Parameter k (Olsen9::kNames order, 0..8) of `p` in display units.
double parameterDisplayValue(const calibration::Olsen9& p, int k);
/// Decimals shown: S 6, u 4 (degrees), O 2 (nT).
int parameterDecimals(int k);
/// "" for S, "°" for u, "nT" for O.
QString parameterUnit(int k);
/// "S1", …, "u1 (°)", …, "O1 (nT)".
QString parameterLabel(int k);

}  // namespace auvmag::widgets
