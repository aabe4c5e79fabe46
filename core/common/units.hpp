#pragma once
// π and the degree/radian conversions, the one definition every angle in the project goes
// through: a value converted here is the same double wherever it is converted (params.json, the
// CLI, the report and the views agree to the last bit).

namespace auvmag {

inline constexpr double kPi = 3.14159265358979323846;

constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

}  // namespace auvmag
