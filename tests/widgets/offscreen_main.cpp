// main() of the widget tests that draw offscreen (no display needed): a QApplication on Qt's
// offscreen platform, numbers formatted the same whatever the machine's locale.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QLocale>
#include <catch2/catch.hpp>

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QLocale::setDefault(QLocale::c());
  return Catch::Session().run(argc, argv);
}
