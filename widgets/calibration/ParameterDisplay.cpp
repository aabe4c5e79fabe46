#include "calibration/ParameterDisplay.hpp"

#include <QCoreApplication>

#include "calibration/olsen9.hpp"

namespace auvmag::widgets {

QString parameterUnit(int k) {
  if (k < 3) return {};
  return k < 6 ? QCoreApplication::translate("ParameterDisplay", "°")
               : QCoreApplication::translate("ParameterDisplay", "nT");
}

QString parameterLabel(int k) {
  const QString name = QString::fromLatin1(calibration::Olsen9::kNames[k]);
  const QString unit = parameterUnit(k);
  return unit.isEmpty()
             ? name
             : QCoreApplication::translate("ParameterDisplay", "%1 (%2)").arg(name, unit);
}

}  // namespace auvmag::widgets
