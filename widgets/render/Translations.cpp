#include "render/Translations.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QTranslator>

namespace auvmag::widgets {

QStringList translationDirectories() {
  // Installed: beside the workstation in <prefix>/bin, or beside auvmag-report in the
  // verb programs' folder (app/cli/CMakeLists.txt).
  const QString own = QCoreApplication::applicationDirPath();
  QStringList dirs{
      QDir::cleanPath(own + QStringLiteral("/../" AUVMAG_INSTALL_DATADIR "/translations")),
      QDir::cleanPath(own + QStringLiteral("/" AUVMAG_PREFIX_FROM_VERB_DIR
                                           "/" AUVMAG_INSTALL_DATADIR "/translations"))};
  // The build tree's lrelease output, so that the programs and the tests run uninstalled.
  dirs << QStringLiteral(AUVMAG_BUILD_TRANSLATIONS_DIR);
  return dirs;
}

QString installTranslators(QCoreApplication& app, const QLocale& locale) {
  // The application owns the translators: they must live as long as any window.
  auto* own = new QTranslator(&app);
  QString shown = QStringLiteral("en");
  for (const QString& dir : translationDirectories()) {
    if (own->load(locale, QStringLiteral("auvmag"), QStringLiteral("_"), dir)) {
      QCoreApplication::installTranslator(own);
      const QString file_language = own->language();
      shown =
          (file_language.isEmpty() ? locale.name() : file_language).section(QLatin1Char('_'), 0, 0);
      break;
    }
  }
  if (shown == QLatin1String("en")) {
    delete own;
    return shown;
  }
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt);
  else
    delete qt;
  return shown;
}

}  // namespace auvmag::widgets
