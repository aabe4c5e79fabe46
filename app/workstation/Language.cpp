#include "Language.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>

#include "render/Translations.hpp"

namespace auvmag::workstation {

QString languageSetting() {
  const QString value = QSettings().value(QLatin1String(kLanguageKey)).toString();
  if (value == QLatin1String("en") || value == QLatin1String("fr")) return value;
  return QStringLiteral("system");
}

void setLanguageSetting(const QString& language) {
  QSettings().setValue(QLatin1String(kLanguageKey), language);
}

QString installTranslators(QCoreApplication& app, const QString& language_setting) {
  if (language_setting == QLatin1String("en")) return QStringLiteral("en");
  return widgets::installTranslators(
      app, language_setting == QLatin1String("fr") ? QLocale(QLocale::French) : QLocale::system());
}

}  // namespace auvmag::workstation
