#include "calibration/ParameterDisplay.hpp"

#include <QCoreApplication>

namespace auvmag::widgets {

double parameterDisplayValue(const calibration::Olsen9& p, int k) {
  if (k < 3) return p.S[k];
  if (k < 6) return p.u_rad[k - 3] * kRadToDeg;
  return p.O_nT[k - 6];
}

int parameterDecimals(int k) { return k < 3 ? 6 : (k < 6 ? 4 : 2); }

QString parameterUnit(int k) {
  if (k < 3) return {};
  return k < 6 ? QCoreApplication::translate("ParameterDisplay", "°")
               : QCoreApplication::translate("ParameterDisplay", "nT");
}

QString parameterLabel(int k) {
  const QString name = QString::fromLatin1(calibration::Olsen9::kNames[k]);
  const QString unit = parameterUnit(k);
  return unit.isEmpty() ? name
                        : QCoreApplication::translate("ParameterDisplay", "%1 (%2)").arg(name, unit);
}

}  // namespace auvmag::widgets
