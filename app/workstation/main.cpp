// auvmag-workstation: the GUI over auvmag::core.
//   auvmag-workstation [--format FILE] [LOG...]   opens a dive log
//   auvmag-workstation PROJECT.json               opens a project (what `auvmag run` reads)
//   auvmag-workstation CAMPAIGN.json              opens a campaign (its dives, all their tracks)
//   auvmag-workstation --screenshot FILE [--size WxH] PROJECT_OR_LOG
//                                                 runs it, saves a PNG, prints timings, exits

#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <cstring>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "ScriptedRun.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace {

// A start-up check for tests and packaging: the window is built and shown, then the
// application quits with status 0, leaving no dialog open.
QCommandLineOption quitAfterStartOption() {
  return QCommandLineOption(QStringLiteral("quit-after-start"),
                            QObject::tr("Quit as soon as the window is shown (a start-up check)."));
}

QCommandLineOption screenshotOption() {
  return QCommandLineOption(
      QStringLiteral("screenshot"),
      QObject::tr("Open the project or log, run its steps, save a PNG of the window to FILE, "
                  "print the timings and memory on stdout and exit."),
      QObject::tr("FILE"));
}

QCommandLineOption sizeOption() {
  return QCommandLineOption(QStringLiteral("size"),
                            QObject::tr("Window size for --screenshot (default 1600x1000)."),
                            QObject::tr("WxH"), QStringLiteral("1600x1000"));
}

void describe(QCommandLineParser& parser, const QCommandLineOption& format_option) {
  parser.setApplicationDescription(
      QObject::tr("Calibrate AUV magnetometer dive logs and map their magnetic anomalies."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption(format_option);
  parser.addOption(quitAfterStartOption());
  parser.addOption(screenshotOption());
  parser.addOption(sizeOption());
  parser.addPositionalArgument(
      QStringLiteral("logs"),
      QObject::tr("CSV files of one dive log, or a project or campaign file (.json)."),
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

  const QString gl_problem = auvmag::widgets::VtkOpenGLWidget::openGlProblem();
  if (!gl_problem.isEmpty()) {
    // Offscreen or without a GPU driver a message box cannot be shown either: stderr it is.
    std::fprintf(stderr, "auvmag-workstation: error: %s\n",
                 qPrintable(QObject::tr("the 3-D and map views need OpenGL 3.2: %1; start it on "
                                        "a desktop with OpenGL (Mesa's llvmpipe will do), or use "
                                        "the auvmag command line")
                                .arg(gl_problem)));
    return 1;
  }

  if (parser.isSet(screenshotOption())) {
    // A script's run: no recovery question, no window left open.
    try {
      return auvmag::workstation::runScreenshot(
          parser.value(screenshotOption()), parser.positionalArguments(),
          parser.value(format_option),
          auvmag::workstation::parseWindowSize(parser.value(sizeOption())));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "auvmag-workstation: error: %s\n", e.what());
      return 1;
    }
  }

  auvmag::workstation::MainWindow window;
  window.show();
  if (parser.isSet(quitAfterStartOption())) {
    QTimer::singleShot(0, &app, &QCoreApplication::quit);
    return app.exec();
  }
  const QStringList arguments = parser.positionalArguments();
  if (window.hasRecoverableAutosave()) {
    // The last session ended without closing the window (a crash or a kill): offer its work.
    auto* box =
        new QMessageBox(QMessageBox::Question, QObject::tr("Recover Unsaved Work"),
                        window.recoveryQuestion(), QMessageBox::Yes | QMessageBox::No, &window);
    box->setDefaultButton(QMessageBox::Yes);
    const auto answered = [&window, box] {
      if (box->standardButton(box->clickedButton()) == QMessageBox::Yes)
        window.recoverAutosave();
      else
        QFile::remove(window.autosavePath());
    };
    if (arguments.isEmpty()) {
      box->exec();
      answered();
      delete box;
      return app.exec();
    }
    // The file asked for opens now; the question waits beside it, the autosave kept till then.
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::NonModal);
    QObject::connect(box, &QMessageBox::finished, &window, answered);
    box->show();
  }
  if (arguments.size() == 1 &&
      arguments.front().endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
    window.openProject(arguments.front());
  else if (!arguments.isEmpty())
    window.openFiles(arguments, parser.value(format_option));
  return app.exec();
}
