#include "calibration/olsen9_units.hpp"

#include "common/units.hpp"

namespace auvmag::calibration {

double displayValue(const Olsen9& p, int k) {
  if (k < 3) return p.S[k];
  if (k < 6) return radToDeg(p.u_rad[k - 3]);
  return p.O_nT[k - 6];
}

Olsen9 fromDisplayValues(const Eigen::Matrix<double, 9, 1>& values) {
  Olsen9 p;
  for (int i = 0; i < 3; ++i) {
    p.S[i] = values[i];
    p.u_rad[i] = degToRad(values[3 + i]);
    p.O_nT[i] = values[6 + i];
  }
  return p;
}

const char* displayUnit(int k) { return k < 3 ? "" : (k < 6 ? "deg" : "nT"); }

int displayDecimals(int k) { return k < 3 ? 6 : (k < 6 ? 4 : 2); }

const char* displayGroup(int k) { return k < 3 ? "S" : (k < 6 ? "u_deg" : "O_nT"); }

}  // namespace auvmag::calibration
