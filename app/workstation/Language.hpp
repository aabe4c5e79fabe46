#pragma once
// The workstation's user-interface language: the setting (QSettings key "language": "system",
// "en" or "fr"), where the .qm files are, and the translators it installs at start-up. Qt
// cannot retranslate a built window, so a changed setting applies at the next start.

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace auvmag::workstation {

inline constexpr const char* kLanguageKey = "language";

// "system" (follow the desktop's locale), "en" or "fr"; anything else reads as "system".
QString languageSetting();
void setLanguageSetting(const QString& language);

// Installs auvmag's translator and Qt's own (qtbase_<lang>.qm, for the standard dialogs) on
// the application for the language setting. Returns the language code whose auvmag strings
// are now shown ("en" when the setting or the system asks for a language not translated).
QString installTranslators(QCoreApplication& app, const QString& language_setting);

}  // namespace auvmag::workstation
