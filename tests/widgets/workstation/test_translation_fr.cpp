// The French translation as the workstation loads it (app/workstation/Language): the real
// MainWindow's menus in French, both plural forms of a %n message, the View ▸ Language menu
// storing its choice, and English again once the translators are gone. MainWindow builds VTK
// views, hence xvfb-run.

#define CATCH_CONFIG_RUNNER
#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTranslator>
#include <catch2/catch.hpp>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "workstation_testing.hpp"

using auvmag::workstation::installTranslators;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-translation-test");
  return Catch::Session().run(argc, argv);
}

namespace {

QStringList menuTitles(const MainWindow& window) {
  QStringList titles;
  for (const QAction* a : window.menuBar()->actions()) titles << a->text();
  return titles;
}

void removeTranslators() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

QAction* languageChoice(const QMenu& menu, const QString& code) {
  for (QAction* a : menu.actions())
    if (a->data().toString() == code) return a;
  return nullptr;
}

}  // namespace

TEST_CASE("The French translation turns the workstation's menus French") {
  auvmag::workstation::setLanguageSetting(QStringLiteral("fr"));
  REQUIRE(installTranslators(*qApp, auvmag::workstation::languageSetting()) ==
          QStringLiteral("fr"));
  {
    MainWindow window;
    const QStringList titles = menuTitles(window);
    for (const char* french : {"&Fichier", "&Édition", "&Levé", "&Affichage", "&Aide"})
      CHECK(titles.contains(QString::fromUtf8(french)));
    for (const char* english : {"&File", "&Edit", "&Survey", "&View", "&Help"})
      CHECK_FALSE(titles.contains(QString::fromUtf8(english)));

    const auto* language_menu = window.findChild<QMenu*>(QStringLiteral("languageMenu"));
    REQUIRE(language_menu != nullptr);
    CHECK(language_menu->title() == QStringLiteral("&Langue"));
    QAction* french = languageChoice(*language_menu, QStringLiteral("fr"));
    QAction* english = languageChoice(*language_menu, QStringLiteral("en"));
    REQUIRE(french != nullptr);
    REQUIRE(english != nullptr);
    CHECK(french->isChecked());
    english->trigger();
    CHECK(auvmag::workstation::languageSetting() == QStringLiteral("en"));
    CHECK(english->isChecked());
    CHECK(window.statusBar()->currentMessage() ==
          QString::fromUtf8("La langue change au prochain démarrage de la station de travail"));
  }
  // French has one form for 0 and 1, another from 2 on.
  const auto candidates = [](int n) {
    return QCoreApplication::translate("auvmag::workstation::MainWindow",
                                       "%n FoM candidate(s) found", nullptr, n);
  };
  CHECK(candidates(1) == QString::fromUtf8("1 FoM candidate trouvée"));
  CHECK(candidates(3) == QString::fromUtf8("3 FoM candidates trouvées"));
  CHECK(QCoreApplication::translate("auvmag::widgets::HeadingRoseWidget", "W") ==
        QStringLiteral("O"));
  removeTranslators();
}

TEST_CASE("English needs no translator and keeps the source strings") {
  REQUIRE(installTranslators(*qApp, QStringLiteral("en")) == QStringLiteral("en"));
  CHECK(qApp->findChildren<QTranslator*>().isEmpty());
  MainWindow window;
  const QStringList titles = menuTitles(window);
  for (const char* english : {"&File", "&Edit", "&Survey", "&View", "&Help"})
    CHECK(titles.contains(QString::fromUtf8(english)));
  QSettings().remove(QLatin1String(auvmag::workstation::kLanguageKey));
  CHECK(auvmag::workstation::languageSetting() == QStringLiteral("system"));
}
