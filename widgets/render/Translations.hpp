#pragma once
// Where auvmag's .qm files are and how they are installed: one place for the workstation (its
// language setting) and the CLI's `auvmag report --lang`, so that both show the report's
// strings from the same file. Qt Core only, so the CLI links no Qt Widgets.

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace auvmag::widgets {

// Folders searched for auvmag_<lang>.qm, first match wins: the installed
// <prefix>/share/auvmag/translations next to the binary's <prefix>/bin, then the build tree.
QStringList translationDirectories();

// Installs auvmag's translator and Qt's own (qtbase_<lang>.qm, for the standard dialogs) for
// `locale` on the application, which owns them. Returns the language code whose auvmag
// strings are now shown: "en" when the locale's language is not translated.
QString installTranslators(QCoreApplication& app, const QLocale& locale);

}  // namespace auvmag::widgets
