// auvmag-workstation: the GUI over auvmag::core.
//   auvmag-workstation [--format FILE] [LOG...]   opens a dive log
//   auvmag-workstation PROJECT.json               opens a project (what `auvmag run` reads)

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <cstring>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace {

void describe(QCommandLineParser& parser, const QCommandLineOption& format_option) {
  parser.setApplicationDescription(
      QObject::tr("Calibrate AUV magnetometer dive logs and map their magnetic anomalies."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption(format_option);
  parser.addPositionalArgument(QStringLiteral("logs"),
                               QObject::tr("CSV files of one dive log, or a project file (.json)."),
                               QObject::tr("[LOG...|PROJECT]"));
}

// Built after the translators are installed, so that its description is translated.
QCommandLineOption formatOption() {
  return QCommandLineOption(QStringLiteral("format"),
                            QObject::tr("Format file describing the CSV layout."),
                            QObject::tr("FILE"));
}

bool onlyAsksForInformation(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* flag : {"-h", "--help", "--help-all", "-v", "--version"})
      if (std::strcmp(argv[i], flag) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // --help and --version must work without a display, so they get no GUI application.
  if (onlyAsksForInformation(argc, argv)) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("auvmag"));
    QCoreApplication::setApplicationName(QStringLiteral("auvmag-workstation"));
    QCoreApplication::setApplicationVersion(QStringLiteral(AUVMAG_VERSION));
    auvmag::workstation::installTranslators(app, auvmag::workstation::languageSetting());
    QCommandLineParser parser;
    describe(parser, formatOption());
    parser.process(app);  // prints and exits
    return 0;
  }

  // VTK needs its context format before any widget (and the application) exists.
  QSurfaceFormat::setDefaultFormat(auvmag::widgets::VtkOpenGLWidget::vtkSurfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("auvmag"));
  QApplication::setApplicationName(QStringLiteral("auvmag-workstation"));
  QApplication::setApplicationVersion(QStringLiteral(AUVMAG_VERSION));
  // The settings (organization and application names) hold the language chosen in View ▸ Language.
  auvmag::workstation::installTranslators(app, auvmag::workstation::languageSetting());
  QApplication::setApplicationDisplayName(QObject::tr("auvmag workstation"));

  const QCommandLineOption format_option = formatOption();
  QCommandLineParser parser;
  describe(parser, format_option);
  parser.process(app);

  auvmag::workstation::MainWindow window;
  window.show();
  const QStringList arguments = parser.positionalArguments();
  if (window.hasRecoverableAutosave()) {
    // The last session ended without closing the window (a crash or a kill): offer its work.
    const auto answer = QMessageBox::question(
        &window, QObject::tr("Recover Unsaved Work"),
        QObject::tr("The last session ended unexpectedly. Recover its unsaved project?"),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
      window.recoverAutosave();
      return app.exec();
    }
    QFile::remove(window.autosavePath());
  }
  if (arguments.size() == 1 &&
      arguments.front().endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    window.openProject(arguments.front());
  else if (!arguments.isEmpty())
    window.openFiles(arguments, parser.value(format_option));
  return app.exec();
}
