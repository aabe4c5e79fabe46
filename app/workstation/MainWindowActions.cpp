#include "MainWindowActions.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <filesystem>
#include <utility>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "ProjectSession.hpp"
#include "campaign/DiveListWidget.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"

namespace auvmag::workstation {
namespace {

const QString kRecentKey = QStringLiteral("recentLogs");

}  // namespace

void WindowActions::update(bool idle, const SurveyDocument& document) const {
  const auto enable = [idle](const QList<QAction*>& actions, bool has_input) {
    for (QAction* a : actions) a->setEnabled(idle && has_input);
  };
  enable(needs_dive, document.dive() != nullptr);
  enable(needs_calibration, document.calibration() != nullptr);
  enable(needs_processed, document.processed() != nullptr);
  enable(needs_grid, document.grid() != nullptr);
  fit->setEnabled(idle && document.dive() && !document.usedFoms().empty());
}

void MainWindow::updateActions() {
  const bool idle = !(job_ && job_->isRunning());
  actions_.update(idle, *document_);
  if (dive_list_) dive_list_->setIdle(idle);
}

void MainWindow::createActions() {
  createFileMenu();
  createEditMenu();
  createSurveyMenu();
  createViewMenu();
  createHelpMenu();
  createToolBar();
}

void MainWindow::createFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  actions_.open = file->addAction(tr("&Open Dive Log…"), this, [this] { openDialog(false); });
  actions_.open->setShortcut(QKeySequence::Open);
  actions_.open->setStatusTip(tr("Open one or more CSV files of a dive log"));
  file->addAction(tr("Open with &Format File…"), this, [this] { openDialog(true); })
      ->setStatusTip(tr("Open CSV files in another layout, described by a format file"));
  QAction* open_project = file->addAction(tr("Open &Project…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"),
                                                      QSettings().value(kLastDirKey).toString(),
                                                      tr("Projects (*.json);;All files (*)"));
    if (!path.isEmpty()) openProject(path);
  });
  open_project->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  file->addAction(tr("Open &Campaign…"), this, &MainWindow::openCampaignDialog)
      ->setStatusTip(tr("Open a campaign.json: its dives, their calibration and all their tracks"));
  actions_.recent = file->addMenu(tr("Open &Recent"));
  file->addSeparator();
  actions_.save = file->addAction(tr("&Save Project"), this, [this] {
    QString path = document_->projectPath();
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, tr("Save Project"),
                                          QSettings().value(kLastDirKey).toString(),
                                          tr("Projects (*.json)"));
    if (!path.isEmpty()) saveProject(path);
  });
  actions_.save->setShortcut(QKeySequence::Save);
  QAction* save_as = file->addAction(tr("Save Project &As…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save Project"), document_->projectPath(), tr("Projects (*.json)"));
    if (!path.isEmpty()) saveProject(path);
  });
  save_as->setShortcut(QKeySequence::SaveAs);
  actions_.needs_dive << actions_.save << save_as;
  QAction* targets = file->addAction(tr("Load &Targets…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Known Targets (name, lat, lon)"),
                                                      QSettings().value(kLastDirKey).toString(),
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (!path.isEmpty()) loadTargets(path);
  });
  actions_.needs_dive << targets;
  createExportMenu(file);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::createExportMenu(QMenu* file) {
  QMenu* exports = file->addMenu(tr("&Export"));
  // Each dialog proposes the product's file in out/, named as `auvmag run` names it.
  using Product = std::string project::Project::Outputs::*;
  const auto export_action = [this, exports](const QString& text, const QString& filter,
                                             const QString& suffix, Product product, auto write) {
    return exports->addAction(text, this, [this, text, filter, suffix, product, write] {
      const QString proposed = proposedProductPath(session_->outputs().*product);
      QString path = QFileDialog::getSaveFileName(this, text, proposed, filter);
      if (path.isEmpty()) return;
      if (QFileInfo(path).suffix().isEmpty()) path += suffix;
      (this->*write)(path);
    });
  };
  using Outputs = project::Project::Outputs;
  QAction* tif = export_action(tr("Grid as &GeoTIFF…"), tr("GeoTIFF (*.tif)"),
                               QStringLiteral(".tif"), &Outputs::grid, &MainWindow::exportGeoTiff);
  QAction* gpkg =
      export_action(tr("Survey as Geo&Package…"), tr("GeoPackage (*.gpkg)"),
                    QStringLiteral(".gpkg"), &Outputs::geopackage, &MainWindow::exportGeoPackage);
  QAction* csv = export_action(tr("&Processed CSV…"), tr("CSV (*.csv)"), QStringLiteral(".csv"),
                               &Outputs::processed, &MainWindow::exportProcessedCsv);
  QAction* params =
      export_action(tr("Calibration &params.json…"), tr("JSON (*.json)"), QStringLiteral(".json"),
                    &Outputs::params, &MainWindow::exportParams);
  QAction* report = exports->addAction(tr("Client QA &Report (PDF)…"), this, [this] {
    const QString proposed = proposedProductPath(
        (std::filesystem::path(session_->outputs().dir) / "report.pdf").string());
    QString path =
        QFileDialog::getSaveFileName(this, tr("Client QA Report"), proposed, tr("PDF (*.pdf)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
    writeReport(path);
  });
  report->setStatusTip(
      tr("Runs the saved project's whole chain, as auvmag report does, and writes the PDF"));
  actions_.needs_dive << report;
  actions_.needs_grid << tif;
  actions_.needs_processed << gpkg << csv;
  actions_.needs_calibration << params;
  QAction* png = exports->addAction(tr("&Image of the View…"), this, [this] {
    QWidget* view = map_tabs_->currentWidget();
    if (QApplication::focusWidget() == series_) view = series_;
    QString path =
        QFileDialog::getSaveFileName(this, tr("Image of the View"), QString(), tr("PNG (*.png)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".png");
    exportViewImage(view, path);
  });
  actions_.needs_dive << png;
}

void MainWindow::createEditMenu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  actions_.undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  actions_.undo->setShortcut(QKeySequence::Undo);
  actions_.redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  actions_.redo->setShortcut(QKeySequence::Redo);
  edit->addAction(actions_.undo);
  edit->addAction(actions_.redo);
}

void MainWindow::createSurveyMenu() {
  QMenu* survey = menuBar()->addMenu(tr("&Survey"));
  actions_.detect = survey->addAction(tr("&Detect FoMs"), this, &MainWindow::detectFoms);
  actions_.detect->setStatusTip(tr("Find the calibration manoeuvres in the dive"));
  actions_.lasso = survey->addAction(tr("&Lasso FoM on the Map"));
  actions_.lasso->setCheckable(true);
  actions_.lasso->setStatusTip(tr("Draw round a manoeuvre on the map to add it as a FoM"));
  connect(actions_.lasso, &QAction::toggled, map_, &widgets::TrackMapView::setLassoMode);
  survey->addSeparator();
  actions_.fit = survey->addAction(tr("&Fit Calibration"), this, &MainWindow::fitCalibration);
  actions_.fit->setShortcut(Qt::Key_F5);
  actions_.process = survey->addAction(tr("&Process Survey"), this, &MainWindow::processSurvey);
  actions_.process->setShortcut(Qt::Key_F6);
  actions_.grid = survey->addAction(tr("&Grid"), this, &MainWindow::computeGrid);
  actions_.grid->setShortcut(Qt::Key_F7);
  actions_.targets = survey->addAction(tr("Detect &Targets"), this, &MainWindow::detectTargets);
  actions_.targets->setShortcut(Qt::Key_F8);
  actions_.targets->setStatusTip(
      tr("Pick the targets on the grid's analytic signal and fit a dipole to each"));
  actions_.needs_dive << actions_.detect << actions_.lasso;
  actions_.needs_calibration << actions_.process;
  actions_.needs_processed << actions_.grid << actions_.targets;
}

void MainWindow::createViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* fit_views = view->addAction(tr("&Fit All Views"), this, [this] {
    map_->resetCamera();
    cal_map_->resetCamera();
    series_->resetView();
  });
  fit_views->setShortcut(Qt::Key_Home);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  // Qt cannot retranslate a window already built: a new language applies at the next start.
  QMenu* language_menu = view->addMenu(tr("&Language"));
  language_menu->setObjectName(QStringLiteral("languageMenu"));
  auto* languages = new QActionGroup(language_menu);
  // Each language is named in itself, so that anyone can find theirs.
  const std::pair<QString, QString> language_choices[] = {
      {QStringLiteral("system"), tr("&System Language")},
      {QStringLiteral("en"), QStringLiteral("&English")},
      {QStringLiteral("fr"), QStringLiteral("&Français")}};
  for (const auto& [code, label] : language_choices) {
    QAction* choice = language_menu->addAction(label);
    choice->setCheckable(true);
    choice->setChecked(code == languageSetting());
    choice->setData(code);
    choice->setStatusTip(tr("The language changes at the next start of the workstation"));
    languages->addAction(choice);
    connect(choice, &QAction::triggered, this, [this, code = code] {
      setLanguageSetting(code);
      statusBar()->showMessage(tr("The language changes at the next start of the workstation"),
                               8000);
    });
  }
  language_menu->addSeparator();
  language_menu->addAction(tr("Applies at the next start"))->setEnabled(false);
}

void MainWindow::createHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About auvmag workstation"), this, [this] {
    QMessageBox::about(this, tr("About auvmag workstation"),
                       tr("<b>auvmag workstation</b> %1<br>AUV magnetometer calibration and "
                          "magnetic anomaly mapping.<br><br>Time series: drag pans, the wheel "
                          "zooms, drag on the time axis adds a FoM. Map: drag pans, the wheel "
                          "zooms, 'r' or Home fits.")
                           .arg(QStringLiteral(AUVMAG_VERSION)));
  });
}

void MainWindow::createToolBar() {
  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("mainToolBar"));
  tools->setMovable(false);
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  // Short words on the buttons, the full names in the menus and tooltips: one row holds every
  // control at 1600 px in French too, with room to spare.
  const std::pair<QAction*, QString> buttons[] = {
      {actions_.open, tr("Open")}, {actions_.save, tr("Save")},       {actions_.undo, tr("Undo")},
      {actions_.redo, tr("Redo")}, {actions_.detect, tr("Detect")},   {actions_.lasso, tr("Lasso")},
      {actions_.fit, tr("Fit")},   {actions_.process, tr("Process")}, {actions_.grid, tr("Grid")}};
  for (const auto& [action, word] : buttons) action->setIconText(word);
  for (QAction* a : {actions_.open, actions_.save}) tools->addAction(a);
  tools->addSeparator();
  for (QAction* a : {actions_.undo, actions_.redo}) tools->addAction(a);
  tools->addSeparator();
  for (QAction* a :
       {actions_.detect, actions_.lasso, actions_.fit, actions_.process, actions_.grid})
    tools->addAction(a);
  tools->addSeparator();
  tools->addWidget(new QLabel(tr(" Colour by: "), tools));
  colour_combo_ = new QComboBox(tools);
  colour_combo_->setObjectName(QStringLiteral("colourCombo"));
  colour_combo_->setMinimumContentsLength(14);
  colour_combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  colour_combo_->setToolTip(tr("Channel that colours the track"));
  colour_combo_->setEnabled(false);
  tools->addWidget(colour_combo_);
  connect(colour_combo_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) map_->setColourChannel(colour_combo_->itemData(index).toString());
  });
  tools->addWidget(new QLabel(tr(" Saturate: "), tools));
  saturation_ = new QDoubleSpinBox(tools);
  saturation_->setObjectName(QStringLiteral("saturationBox"));
  saturation_->setRange(0, 25);
  saturation_->setSingleStep(0.5);
  saturation_->setDecimals(1);
  saturation_->setSuffix(tr(" % each end"));
  saturation_->setValue(2.0);  // the QA report's stretch too
  saturation_->setToolTip(tr("Share of the values clipped at each end of the colour scales"));
  tools->addWidget(saturation_);
  connect(saturation_, &QDoubleSpinBox::valueChanged, this, [this](double pct) {
    for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_})
      m->setSaturationPercentiles(pct, 100 - pct);
    colour3D();
  });
  auto* stretch = new QComboBox(tools);
  stretch->setObjectName(QStringLiteral("stretchCombo"));
  stretch->addItem(tr("linear"), static_cast<int>(widgets::ColourStretch::Linear));
  stretch->addItem(tr("equalised"), static_cast<int>(widgets::ColourStretch::HistogramEqualised));
  stretch->setToolTip(
      tr("Linear colour scale, or histogram-equalised: each colour covers as many values"));
  tools->addWidget(stretch);
  connect(stretch, &QComboBox::currentIndexChanged, this, [this, stretch](int index) {
    const auto mode = static_cast<widgets::ColourStretch>(stretch->itemData(index).toInt());
    for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) m->setColourStretch(mode);
    colour3D();
  });
}

void MainWindow::refillColourCombo() {
  const QString current = map_->colourChannel();
  const QSignalBlocker block(colour_combo_);
  colour_combo_->clear();
  for (const QString& name : map_->availableChannels())
    colour_combo_->addItem(widgets::channelDisplayName(name), name);
  colour_combo_->setCurrentIndex(colour_combo_->findData(current));
  colour_combo_->setEnabled(colour_combo_->count() > 0);
}

void MainWindow::rememberRecent(const QStringList& paths, const QString& format) {
  QStringList entry;
  for (const QString& p : paths) entry << QFileInfo(p).absoluteFilePath();
  if (!format.isEmpty())
    entry << QStringLiteral("--format=") + QFileInfo(format).absoluteFilePath();
  QSettings settings;
  QVariantList recent = settings.value(kRecentKey).toList();
  recent.removeAll(QVariant(entry));
  recent.prepend(QVariant(entry));
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  actions_.recent->clear();
  const QVariantList recent = QSettings().value(kRecentKey).toList();
  for (const QVariant& v : recent) {
    QStringList paths = v.toStringList();
    QString format;
    for (auto it = paths.begin(); it != paths.end();) {
      if (it->startsWith(QStringLiteral("--format="))) {
        format = it->mid(9);
        it = paths.erase(it);
      } else {
        ++it;
      }
    }
    if (paths.isEmpty()) continue;
    QAction* action = actions_.recent->addAction(
        displayNames(paths), this, [this, paths, format] { openFiles(paths, format); });
    action->setToolTip(paths.join(QLatin1Char('\n')));
  }
  if (actions_.recent->isEmpty()) {
    actions_.recent->addAction(tr("(none)"))->setEnabled(false);
  } else {
    actions_.recent->addSeparator();
    actions_.recent->addAction(tr("Clear List"), this, [this] {
      QSettings().remove(kRecentKey);
      rebuildRecentMenu();
    });
  }
}

}  // namespace auvmag::workstation
