// auvmag-workstation: the GUI over auvmag::core. `auvmag-workstation [--format FILE] [LOG...]`

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <cstring>

#include "MainWindow.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace {

void describe(QCommandLineParser& parser, const QCommandLineOption& format_option) {
  parser.setApplicationDescription(QObject::tr("View AUV magnetometer dive logs."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption(format_option);
  parser.addPositionalArgument(QStringLiteral("logs"), QObject::tr("CSV files of one dive log."),
                               QObject::tr("[LOG...]"));
}

bool onlyAsksForInformation(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* flag : {"-h", "--help", "--help-all", "-v", "--version"})
      if (std::strcmp(argv[i], flag) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  QCommandLineOption format_option(QStringLiteral("format"),
                                   QObject::tr("Format file describing the CSV layout."),
                                   QObject::tr("FILE"));
  // --help and --version must work without a display, so they get no GUI application.
  if (onlyAsksForInformation(argc, argv)) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("auvmag-workstation"));
    QCoreApplication::setApplicationVersion(QStringLiteral(AUVMAG_VERSION));
    QCommandLineParser parser;
    describe(parser, format_option);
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
  QApplication::setApplicationDisplayName(QObject::tr("auvmag workstation"));

  QCommandLineParser parser;
  describe(parser, format_option);
  parser.process(app);

  auvmag::workstation::MainWindow window;
  window.show();
  if (!parser.positionalArguments().isEmpty())
    window.openFiles(parser.positionalArguments(), parser.value(format_option));
  return app.exec();
}
