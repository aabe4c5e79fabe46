#include "MainWindow.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QOpenGLWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <utility>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "Language.hpp"
#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "calibration/FomQualityWidget.hpp"
#include "calibration/fom_detect.hpp"
#include "calibration/params_json.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "crossovers/CrossoverReviewWidget.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "gridding/interpolate.hpp"
#include "io/targets.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "report/ReportPdf.hpp"
#include "report/report.hpp"
#include "summary/LogSummaryWidget.hpp"

namespace auvmag::workstation {
namespace {

const QString kRecentKey = QStringLiteral("recentLogs");
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kLastDirKey = QStringLiteral("lastDirectory");
const QString kAutosaveProjectKey = QStringLiteral("autosave/projectPath");
const QString kSplitterKey = QStringLiteral("mainWindow/centre");
// Bumped whenever the docks move, so an older saved layout is not forced on the new one.
constexpr int kLayoutVersion = 2;

using Series = std::shared_ptr<const std::vector<double>>;

QString displayNames(const QStringList& paths) {
  QStringList names;
  for (const QString& p : paths) names << QFileInfo(p).fileName();
  return names.join(QStringLiteral(", "));
}

QStringList toQStringList(const std::vector<std::string>& v) {
  QStringList out;
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

/// A channel of the dive sharing the dive's lifetime (no copy); null when absent.
Series channel(const std::shared_ptr<const LoadedDive>& dive, const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return Series(dive, &v);
}

Series difference(const std::vector<double>& a, const std::vector<double>& b) {
  auto out = std::make_shared<std::vector<double>>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) (*out)[i] = a[i] - b[i];
  return out;
}


}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("auvmag workstation[*]"));
  setAcceptDrops(true);
  document_ = new SurveyDocument(this);
  preview_timer_ = new QTimer(this);
  preview_timer_->setSingleShot(true);
  preview_timer_->setInterval(120);
  connect(preview_timer_, &QTimer::timeout, this, &MainWindow::updatePreview);

  createViews();
  createDocks();
  createActions();

  status_samples_ = new QLabel(this);
  status_cursor_ = new QLabel(this);
  status_stage_ = new QLabel(this);
  progress_bar_ = new QProgressBar(this);
  progress_bar_->setRange(0, 1000);
  progress_bar_->setMaximumWidth(220);
  progress_bar_->setTextVisible(true);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setObjectName(QStringLiteral("cancelJobButton"));
  cancel_button_->setToolTip(tr("Stop the running job"));
  connect(cancel_button_, &QPushButton::clicked, this, [this] {
    if (job_) job_->cancel();
    status_stage_->setText(tr("Cancelling…"));
  });
  statusBar()->addWidget(status_stage_, 1);
  statusBar()->addPermanentWidget(progress_bar_);
  statusBar()->addPermanentWidget(cancel_button_);
  statusBar()->addPermanentWidget(status_cursor_);
  statusBar()->addPermanentWidget(status_samples_);
  connectViews();
  setBusy(false);
  statusBar()->showMessage(tr("Ready: open a dive log (File ▸ Open) or a project"), 5000);

  autosave_timer_ = new QTimer(this);
  autosave_timer_->setInterval(kAutosaveInterval_ms);
  connect(autosave_timer_, &QTimer::timeout, this, [this] {
    if (document_->isModified()) autosaveNow();
  });
  autosave_timer_->start();

  QSettings settings;
  const QRect available = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(QSize(1500, 940).boundedTo(available.size() * 0.95));
  restoreGeometry(settings.value(kGeometryKey).toByteArray());
  restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion);
  centre_sizes_ = settings.value(kSplitterKey).toByteArray();
  rebuildRecentMenu();
  updateActions();
}

MainWindow::~MainWindow() {
  // The job's signals must not reach a half-destroyed window.
  if (job_) disconnect(job_.get(), nullptr, this, nullptr);
  job_.reset();
}

void MainWindow::createViews() {
  series_ = new widgets::TimeSeriesView(this);
  series_->setObjectName(QStringLiteral("timeSeries"));
  map_ = new widgets::TrackMapView(this);
  map_->setObjectName(QStringLiteral("trackMap"));
  raw_map_ = new widgets::TrackMapView(this);
  raw_map_->setObjectName(QStringLiteral("rawMap"));
  cal_map_ = new widgets::TrackMapView(this);
  cal_map_->setObjectName(QStringLiteral("calibratedMap"));
  raw_map_->linkCamera(cal_map_);
  view_3d_ = new widgets::TrackView3D(this);
  view_3d_->setObjectName(QStringLiteral("view3D"));

  auto* compare = new QWidget(this);
  auto* compare_layout = new QVBoxLayout(compare);
  compare_layout->setContentsMargins(0, 0, 0, 0);
  auto* captions = new QHBoxLayout;
  captions->addWidget(new QLabel(tr("Raw (|H| before calibration)")), 1, Qt::AlignCenter);
  captions->addWidget(new QLabel(tr("Calibrated")), 1, Qt::AlignCenter);
  compare_layout->addLayout(captions);
  auto* pair = new QSplitter(Qt::Horizontal, compare);
  pair->addWidget(raw_map_);
  pair->addWidget(cal_map_);
  compare_layout->addWidget(pair, 1);

  map_tabs_ = new QTabWidget(this);
  map_tabs_->setObjectName(QStringLiteral("mapTabs"));
  map_tabs_->addTab(map_, tr("Map"));
  map_tabs_->addTab(compare, tr("Raw | Calibrated"));
  map_tabs_->addTab(view_3d_, tr("3D"));
  connect(map_tabs_, &QTabWidget::currentChanged, this, &MainWindow::refreshSideViews);

  centre_ = new QSplitter(Qt::Horizontal, this);
  centre_->setObjectName(QStringLiteral("centreSplitter"));
  centre_->addWidget(series_);
  centre_->addWidget(map_tabs_);
  centre_->setStretchFactor(0, 3);
  centre_->setStretchFactor(1, 2);
  setCentralWidget(centre_);
}

void MainWindow::createDocks() {
  const auto dock = [this](QWidget* content, const QString& title, const QString& name,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };

  // FoMs: the list, the quality of the selected one, and the fit controls.
  auto* foms = new QWidget(this);
  auto* foms_layout = new QVBoxLayout(foms);
  fom_list_ = new widgets::FomListWidget(foms);
  fom_quality_ = new widgets::FomQualityWidget(foms);
  auto* hint = new QLabel(tr("Drag on the time axis, lasso on the map, or detect, to add a FoM."), foms);
  hint->setWordWrap(true);
  auto* fit_row = new QHBoxLayout;
  strategy_combo_ = new QComboBox(foms);
  strategy_combo_->setObjectName(QStringLiteral("strategyCombo"));
  strategy_combo_->addItem(tr("Joint fit of the FoMs used"), QStringLiteral("joint"));
  strategy_combo_->addItem(tr("Best single FoM"), QStringLiteral("best"));
  fit_row->addWidget(new QLabel(tr("Solution:"), foms));
  fit_row->addWidget(strategy_combo_, 1);
  foms_layout->addWidget(hint);
  foms_layout->addWidget(fom_list_, 2);
  foms_layout->addLayout(fit_row);
  // The quality sheet scrolls rather than widening the dock (the time series needs the room).
  auto* quality_scroll = new QScrollArea(foms);
  quality_scroll->setWidget(fom_quality_);
  quality_scroll->setWidgetResizable(true);
  quality_scroll->setFrameShape(QFrame::NoFrame);
  foms_layout->addWidget(quality_scroll, 3);
  QDockWidget* fom_dock = dock(foms, tr("Calibration manoeuvres"), QStringLiteral("fomDock"),
                               Qt::LeftDockWidgetArea);

  calibration_view_ = new widgets::CalibrationResultWidget(this);
  QDockWidget* cal_dock = dock(calibration_view_, tr("Calibration"), QStringLiteral("calibrationDock"),
                               Qt::BottomDockWidgetArea);

  process_options_ = new widgets::ProcessOptionsWidget(this);
  QDockWidget* process_dock = dock(process_options_, tr("Processing"), QStringLiteral("processingDock"),
                                   Qt::LeftDockWidgetArea);

  crossover_view_ = new widgets::CrossoverReviewWidget(this);
  QDockWidget* xo_dock = dock(crossover_view_, tr("Crossovers"), QStringLiteral("crossoverDock"),
                              Qt::BottomDockWidgetArea);

  summary_ = new widgets::LogSummaryWidget(this);
  QDockWidget* summary_dock = dock(summary_, tr("Summary"), QStringLiteral("summaryDock"),
                                   Qt::LeftDockWidgetArea);
  // One column of tabs on the left (manoeuvres, processing, summary) and the result tables
  // below, so the time series and the map share the full width.
  tabifyDockWidget(fom_dock, process_dock);
  tabifyDockWidget(fom_dock, summary_dock);
  tabifyDockWidget(cal_dock, xo_dock);
  fom_dock->raise();
  cal_dock->raise();
  resizeDocks({fom_dock}, {340}, Qt::Horizontal);
  resizeDocks({cal_dock}, {240}, Qt::Vertical);
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open Dive Log…"), this, [this] { openDialog(false); });
  open->setShortcut(QKeySequence::Open);
  open->setStatusTip(tr("Open one or more CSV files of a dive log"));
  file->addAction(tr("Open with &Format File…"), this, [this] { openDialog(true); })
      ->setStatusTip(tr("Open CSV files in another layout, described by a format file"));
  QAction* open_project = file->addAction(tr("Open &Project…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"),
                                                      QSettings().value(kLastDirKey).toString(),
                                                      tr("Projects (*.json);;All files (*)"));
    if (!path.isEmpty()) openProject(path);
  });
  open_project->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  file->addSeparator();
  QAction* save = file->addAction(tr("&Save Project"), this, [this] {
    QString path = document_->projectPath();
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, tr("Save Project"), QSettings().value(kLastDirKey).toString(),
                                          tr("Projects (*.json)"));
    if (!path.isEmpty()) saveProject(path);
  });
  save->setShortcut(QKeySequence::Save);
  QAction* save_as = file->addAction(tr("Save Project &As…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), document_->projectPath(),
                                                      tr("Projects (*.json)"));
    if (!path.isEmpty()) saveProject(path);
  });
  save_as->setShortcut(QKeySequence::SaveAs);
  needs_dive_ << save << save_as;
  QAction* targets = file->addAction(tr("Load &Targets…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Known Targets (name, lat, lon)"),
                                                      QSettings().value(kLastDirKey).toString(),
                                                      tr("CSV files (*.csv);;All files (*)"));
    if (!path.isEmpty()) loadTargets(path);
  });
  needs_dive_ << targets;

  QMenu* exports = file->addMenu(tr("&Export"));
  const auto export_action = [this, exports](const QString& text, const QString& filter,
                                             const QString& suffix, auto write) {
    return exports->addAction(text, this, [this, text, filter, suffix, write] {
      const QString base = QFileInfo(document_->projectPath()).absolutePath();
      QString path = QFileDialog::getSaveFileName(this, text, base, filter);
      if (path.isEmpty()) return;
      if (QFileInfo(path).suffix().isEmpty()) path += suffix;
      (this->*write)(path);
    });
  };
  QAction* tif = export_action(tr("Grid as &GeoTIFF…"), tr("GeoTIFF (*.tif)"), QStringLiteral(".tif"),
                               &MainWindow::exportGeoTiff);
  QAction* gpkg = export_action(tr("Survey as Geo&Package…"), tr("GeoPackage (*.gpkg)"),
                                QStringLiteral(".gpkg"), &MainWindow::exportGeoPackage);
  QAction* csv = export_action(tr("&Processed CSV…"), tr("CSV (*.csv)"), QStringLiteral(".csv"),
                               &MainWindow::exportProcessedCsv);
  QAction* params = export_action(tr("Calibration &params.json…"), tr("JSON (*.json)"),
                                  QStringLiteral(".json"), &MainWindow::exportParams);
  QAction* report = exports->addAction(tr("Client QA &Report (PDF)…"), this, [this] {
    const QString base = QFileInfo(document_->projectPath()).absolutePath();
    QString path = QFileDialog::getSaveFileName(this, tr("Client QA Report"), base, tr("PDF (*.pdf)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
    writeReport(path);
  });
  report->setStatusTip(tr("Runs the saved project's whole chain, as auvmag report does, and writes the PDF"));
  needs_dive_ << report;
  needs_grid_ << tif;
  needs_processed_ << gpkg << csv;
  needs_calibration_ << params;
  QAction* png = exports->addAction(tr("&Image of the View…"), this, [this] {
    QWidget* view = map_tabs_->currentWidget();
    if (QApplication::focusWidget() == series_) view = series_;
    QString path = QFileDialog::getSaveFileName(this, tr("Image of the View"), QString(), tr("PNG (*.png)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".png");
    exportViewImage(view, path);
  });
  needs_dive_ << png;
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_action_ = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo_action_->setShortcut(QKeySequence::Undo);
  redo_action_ = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo_action_->setShortcut(QKeySequence::Redo);
  edit->addAction(undo_action_);
  edit->addAction(redo_action_);

  QMenu* survey = menuBar()->addMenu(tr("&Survey"));
  QAction* detect = survey->addAction(tr("&Detect FoMs"), this, &MainWindow::detectFoms);
  detect->setStatusTip(tr("Find the calibration manoeuvres in the dive"));
  lasso_action_ = survey->addAction(tr("&Lasso FoM on the Map"));
  lasso_action_->setCheckable(true);
  lasso_action_->setStatusTip(tr("Draw round a manoeuvre on the map to add it as a FoM"));
  connect(lasso_action_, &QAction::toggled, map_, &widgets::TrackMapView::setLassoMode);
  survey->addSeparator();
  fit_action_ = survey->addAction(tr("&Fit Calibration"), this, &MainWindow::fitCalibration);
  fit_action_->setShortcut(Qt::Key_F5);
  process_action_ = survey->addAction(tr("&Process Survey"), this, &MainWindow::processSurvey);
  process_action_->setShortcut(Qt::Key_F6);
  grid_action_ = survey->addAction(tr("&Grid"), this, &MainWindow::computeGrid);
  grid_action_->setShortcut(Qt::Key_F7);
  needs_dive_ << detect << lasso_action_;

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* fit_views = view->addAction(tr("&Fit All Views"), this, [this] {
    map_->resetCamera();
    raw_map_->resetCamera();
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
      statusBar()->showMessage(tr("The language changes at the next start of the workstation"), 8000);
    });
  }
  language_menu->addSeparator();
  language_menu->addAction(tr("Applies at the next start"))->setEnabled(false);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About auvmag workstation"), this, [this] {
    QMessageBox::about(this, tr("About auvmag workstation"),
                       tr("<b>auvmag workstation</b> %1<br>AUV magnetometer calibration and "
                          "magnetic anomaly mapping.<br><br>Time series: drag pans, the wheel "
                          "zooms, drag on the time axis adds a FoM. Map: drag pans, the wheel "
                          "zooms, 'r' or Home fits.")
                           .arg(QStringLiteral(AUVMAG_VERSION)));
  });

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("mainToolBar"));
  tools->setMovable(false);
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  for (QAction* a : {open, save}) tools->addAction(a);
  tools->addSeparator();
  for (QAction* a : {undo_action_, redo_action_}) tools->addAction(a);
  tools->addSeparator();
  for (QAction* a : {detect, lasso_action_, fit_action_, process_action_, grid_action_}) tools->addAction(a);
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
  saturation_->setValue(0.0);
  saturation_->setToolTip(tr("Share of the values clipped at each end of the colour scales"));
  tools->addWidget(saturation_);
  connect(saturation_, &QDoubleSpinBox::valueChanged, this, [this](double pct) {
    for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) m->setSaturationPercentiles(pct, 100 - pct);
  });
}

void MainWindow::connectViews() {
  connect(document_, &SurveyDocument::diveChanged, this, &MainWindow::showDive);
  connect(document_, &SurveyDocument::fomsChanged, this, &MainWindow::showFoms);
  connect(document_, &SurveyDocument::calibrationChanged, this, &MainWindow::showCalibration);
  connect(document_, &SurveyDocument::processedChanged, this, &MainWindow::showProcessed);
  connect(document_, &SurveyDocument::gridChanged, this, &MainWindow::showGrid);
  connect(document_, &SurveyDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);

  connect(series_, &widgets::TimeSeriesView::rangeSelected, this, &MainWindow::onRangeSelected);
  connect(series_, &widgets::TimeSeriesView::intervalClicked, fom_list_, &widgets::FomListWidget::setCurrentFom);
  connect(series_, &widgets::TimeSeriesView::cursorMoved, this, &MainWindow::onCursorTime);
  connect(series_, &widgets::TimeSeriesView::timeRangeChanged, this, [this] { preview_timer_->start(); });
  connect(map_, &widgets::TrackMapView::lassoSelected, this, &MainWindow::onLasso);

  connect(fom_list_, &widgets::FomListWidget::useToggled, document_, &SurveyDocument::setFomUsed);
  connect(fom_list_, &widgets::FomListWidget::removeRequested, document_, &SurveyDocument::removeFom);
  connect(fom_list_, &widgets::FomListWidget::currentFomChanged, this, [this](int index) {
    const auto& foms = document_->foms();
    if (index < 0 || index >= static_cast<int>(foms.size()) || !foms[index].has_quality) {
      fom_quality_->clear();
    } else {
      fom_quality_->setQuality(foms[index].quality);
      const auto& iv = foms[index].interval;
      const double margin = std::max(10.0, 0.15 * (iv.end_s - iv.start_s));
      series_->setTimeRange(iv.start_s - margin, iv.end_s + margin);
    }
    showFoms();
  });

  connect(process_options_, &widgets::ProcessOptionsWidget::optionsChanged, this, [this] {
    pushSettings();
    preview_timer_->start();
  });
  connect(strategy_combo_, &QComboBox::currentIndexChanged, this, &MainWindow::pushSettings);

  connect(crossover_view_, &widgets::CrossoverReviewWidget::crossoverActivated, this,
          [this](const crossovers::Crossing& c) { onCrossoverActivated(c.time_a_s, c.lat_deg, c.lon_deg); });

  connect(map_, &widgets::TrackMapView::colourChannelChanged, this, [this](const QString& name) {
    const int index = colour_combo_->findData(name);
    if (index >= 0 && index != colour_combo_->currentIndex()) colour_combo_->setCurrentIndex(index);
  });
  for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) {
    connect(m, &widgets::TrackMapView::cursorMoved, this,
            [this](double, double, double lat_deg, double lon_deg) {
              status_cursor_->setText(widgets::TrackMapView::coordinateText(lat_deg, lon_deg));
            });
    connect(m, &widgets::TrackMapView::cursorLeft, status_cursor_, &QLabel::clear);
  }
}

// ----------------------------------------------------------------------------------------------
// Jobs

void MainWindow::startJob(const QString& description, widgets::Job::Work work,
                          std::function<void()> on_success) {
  if (job_) {
    disconnect(job_.get(), nullptr, this, nullptr);
    job_.reset();  // cancels and waits for the worker
  }
  job_ = std::make_unique<widgets::Job>(std::move(work));
  connect(job_.get(), &widgets::Job::progress, this, [this](double fraction, const QString& text) {
    progress_bar_->setValue(static_cast<int>(fraction * 1000));
    status_stage_->setText(text);
  });
  connect(job_.get(), &widgets::Job::succeeded, this, [this, on_success = std::move(on_success)] {
    setBusy(false);
    on_success();
#ifdef __GLIBC__
    // A job's transient buffers (a 100 MB file being parsed) leave freed pages in the worker's
    // malloc arena; hand them back so the window holds only what it shows.
    malloc_trim(0);
#endif
  });
  connect(job_.get(), &widgets::Job::failed, this, [this, description](const QString& message) {
    setBusy(false);
    statusBar()->showMessage(tr("%1 failed").arg(description), 8000);
    showError(description, tr("%1 failed.").arg(description), message);
  });
  connect(job_.get(), &widgets::Job::cancelled, this, [this, description] {
    setBusy(false);
    statusBar()->showMessage(tr("%1 cancelled").arg(description), 5000);
  });
  setBusy(true);
  status_stage_->setText(tr("%1…").arg(description));
  job_->start();
}

void MainWindow::setBusy(bool busy) {
  progress_bar_->setVisible(busy);
  cancel_button_->setVisible(busy);
  cancel_button_->setEnabled(busy);
  progress_bar_->setValue(0);
  if (!busy) status_stage_->clear();
  updateActions();
}

void MainWindow::showError(const QString& title, const QString& text, const QString& details) {
  // Window-modal but not a nested event loop, so the GUI (and a test) keeps running.
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
  box->setInformativeText(details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("errorBox"));
  box->open();
}

void MainWindow::updateActions() {
  const bool idle = !(job_ && job_->isRunning());
  const bool dive = document_->dive() != nullptr;
  for (QAction* a : needs_dive_) a->setEnabled(idle && dive);
  fit_action_->setEnabled(idle && dive && !document_->usedFoms().empty());
  process_action_->setEnabled(idle && document_->calibration() != nullptr);
  grid_action_->setEnabled(idle && document_->processed() != nullptr);
  for (QAction* a : needs_calibration_) a->setEnabled(idle && document_->calibration() != nullptr);
  for (QAction* a : needs_processed_) a->setEnabled(idle && document_->processed() != nullptr);
  for (QAction* a : needs_grid_) a->setEnabled(idle && document_->grid() != nullptr);
}

// ----------------------------------------------------------------------------------------------
// Opening and saving

void MainWindow::openDialog(bool ask_for_format) {
  QSettings settings;
  const QString dir = settings.value(kLastDirKey).toString();
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open Dive Log"), dir, tr("CSV files (*.csv *.txt);;All files (*)"));
  if (paths.isEmpty()) return;
  settings.setValue(kLastDirKey, QFileInfo(paths.front()).absolutePath());
  QString format_file;
  if (ask_for_format) {
    format_file = QFileDialog::getOpenFileName(this, tr("Open Format File"),
                                               QFileInfo(paths.front()).absolutePath(),
                                               tr("Format files (*.json);;All files (*)"));
    if (format_file.isEmpty()) return;
  }
  openFiles(paths, format_file);
}

void MainWindow::openFiles(const QStringList& paths, const QString& format_file) {
  if (paths.isEmpty() || !maybeSave()) return;
  loadDive(paths, format_file, nullptr);
}

bool MainWindow::openProject(const QString& path) {
  if (!maybeSave()) return false;
  std::shared_ptr<const project::Project> project;
  try {
    project = std::make_shared<const project::Project>(project::readProject(path.toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Open Project"), tr("The project could not be read."), QString::fromUtf8(e.what()));
    return false;
  }
  QSettings().setValue(kLastDirKey, QFileInfo(path).absolutePath());
  loadDive(toQStringList(project->logs), QString::fromStdString(project->read.format_file), project);
  return true;
}

void MainWindow::loadDive(const QStringList& paths, const QString& format_file,
                          std::shared_ptr<const project::Project> project) {
  std::vector<std::string> files;
  for (const QString& p : paths) files.push_back(QFileInfo(p).absoluteFilePath().toStdString());
  io::ReadOptions options = project ? project->read : io::ReadOptions{};
  options.format_file = format_file.isEmpty() ? std::string() : QFileInfo(format_file).absoluteFilePath().toStdString();
  auto dive = std::make_shared<LoadedDive>();
  startJob(
      tr("Loading %1").arg(displayNames(paths)),
      [files, options, dive](const Progress& progress) {
        const Progress read = stageProgress(&progress, 0, 0.7);
        dive->log = io::readDiveLog(files, options, &read);
        dive->paths = files;
        dive->format_file = options.format_file;
        const io::DiveLog& log = dive->log;
        progress.update(0.7, "total field");
        auto raw = std::make_shared<std::vector<double>>(log.size());
        for (std::size_t i = 0; i < log.size(); ++i)
          (*raw)[i] = std::sqrt(log.mag_x_nT[i] * log.mag_x_nT[i] + log.mag_y_nT[i] * log.mag_y_nT[i] +
                                log.mag_z_nT[i] * log.mag_z_nT[i]);
        dive->tmi_raw_nT = raw;
        progress.update(0.75, "IGRF-14 at every sample");
        if (log.hasPosition() && !log.depth_m.empty()) {
          dive->reference_nT = std::make_shared<std::vector<double>>(processing::igrfTotal(log));
          dive->reference = calibration::Reference::Igrf;
        } else if (!log.f_ref_nT.empty()) {
          dive->reference_nT = std::make_shared<std::vector<double>>(log.f_ref_nT);
          dive->reference = calibration::Reference::Column;
        }
        if (dive->reference_nT) dive->residual_raw_nT = difference(*raw, *dive->reference_nT);
      },
      [this, paths, format_file, dive, project] {
        if (project) {
          document_->applyProject(*project);
          filling_settings_ = true;
          process_options_->setProcessOptions(project->process);
          process_options_->setGridSettings({QString::fromStdString(project->grid_field), project->cell_m,
                                             QString::fromStdString(project->grid_method),
                                             project->max_distance_m});
          strategy_combo_->setCurrentIndex(project->strategy == calibration::Strategy::Best ? 1 : 0);
          filling_settings_ = false;
        } else {
          document_->setProjectPath(QString());
          pushSettings();
        }
        document_->setDive(dive, project != nullptr);
        if (project && !project->targets.empty()) loadTargets(QString::fromStdString(project->targets));
        document_->setUnmodified();
        rememberRecent(paths, format_file);
        const std::size_t warnings = dive->log.report.warnings.size();
        statusBar()->showMessage(warnings == 0 ? tr("Loaded %1").arg(displayNames(paths))
                                               : tr("Loaded %1 with %n warning(s)", nullptr,
                                                    static_cast<int>(warnings))
                                                     .arg(displayNames(paths)),
                                 8000);
        emit logLoaded();
      });
}

bool MainWindow::saveProject(const QString& path) {
  project::Project p = document_->toProject();
  p.path = path.toStdString();
  const QString base = QFileInfo(path).absolutePath();
  if (p.out_dir.empty()) p.out_dir = QDir(base).filePath(QStringLiteral("out")).toStdString();
  try {
    project::writeProject(p, path.toStdString());
  } catch (const std::exception& e) {
    showError(tr("Save Project"), tr("The project could not be saved."), QString::fromUtf8(e.what()));
    return false;
  }
  document_->setProjectPath(QFileInfo(path).absoluteFilePath());
  document_->setUnmodified();
  QFile::remove(autosavePath());
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
  updateTitle();
  return true;
}

bool MainWindow::maybeSave() {
  if (!interactive_ || !document_->isModified() || !document_->dive()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved Changes"), tr("The project has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  QString path = document_->projectPath();
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save Project"), QString(), tr("Projects (*.json)"));
  return !path.isEmpty() && saveProject(path);
}

QString MainWindow::autosavePath() const {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
      .filePath(QStringLiteral("autosave/project.json"));
}

void MainWindow::autosaveNow() {
  if (!document_->dive()) return;
  const QString path = autosavePath();
  QDir().mkpath(QFileInfo(path).absolutePath());
  project::Project p = document_->toProject();
  p.path = path.toStdString();
  if (p.out_dir.empty()) {
    const QString base = document_->projectPath().isEmpty()
                             ? QFileInfo(QString::fromStdString(p.logs.front())).absolutePath()
                             : QFileInfo(document_->projectPath()).absolutePath();
    p.out_dir = QDir(base).filePath(QStringLiteral("out")).toStdString();
  }
  try {
    project::writeProject(p, path.toStdString());
    QSettings().setValue(kAutosaveProjectKey, document_->projectPath());
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 8000);
  }
}

bool MainWindow::hasRecoverableAutosave() const { return QFile::exists(autosavePath()); }

bool MainWindow::recoverAutosave() {
  if (!hasRecoverableAutosave()) return false;
  const QString original = QSettings().value(kAutosaveProjectKey).toString();
  const bool was_interactive = interactive_;
  interactive_ = false;
  const bool ok = openProject(autosavePath());
  interactive_ = was_interactive;
  if (!ok) return false;
  // Once loaded, the recovered state belongs to the original project, and is unsaved.
  connect(this, &MainWindow::logLoaded, this, [this, original] {
    document_->setProjectPath(original);
    document_->setSettings(document_->settings());
    updateTitle();
  }, Qt::SingleShotConnection);
  return true;
}

bool MainWindow::loadTargets(const QString& path) {
  try {
    const std::vector<io::Target> targets = io::readTargetsCsv(path.toStdString());
    targets_ = targets;
    map_->setTargets(targets);
    markSideViewsStale();
    project::Project p = document_->settings();
    if (p.targets != QFileInfo(path).absoluteFilePath().toStdString()) {
      p.targets = QFileInfo(path).absoluteFilePath().toStdString();
      document_->setSettings(p);
    }
    statusBar()->showMessage(tr("%n target(s) from %1", nullptr, static_cast<int>(targets.size()))
                                 .arg(QFileInfo(path).fileName()),
                             5000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Load Targets"), tr("The targets could not be read."), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::pushSettings() {
  if (filling_settings_) return;
  project::Project p = document_->settings();
  p.process = process_options_->processOptions();
  const widgets::GridSettings g = process_options_->gridSettings();
  p.grid_field = g.field.toStdString();
  p.cell_m = g.cell_m;
  p.grid_method = g.method.toStdString();
  p.max_distance_m = g.max_distance_m;
  p.strategy = calibration::parseStrategy(strategy_combo_->currentData().toString().toStdString());
  document_->setSettings(p);
}

// ----------------------------------------------------------------------------------------------
// Survey steps

void MainWindow::detectFoms() {
  const auto dive = document_->dive();
  if (!dive) return;
  auto found = std::make_shared<std::vector<calibration::FomQuality>>();
  startJob(tr("Detecting FoMs"),
           [dive, found](const Progress& progress) {
             *found = calibration::detectFoms(dive->log, {}, &progress);
           },
           [this, found] {
             std::vector<calibration::TimeInterval> intervals;
             for (const auto& q : *found) {
               // A candidate already listed (same start within a second) is not proposed again.
               const bool known = std::any_of(document_->foms().begin(), document_->foms().end(),
                                              [&](const FomEntry& f) {
                                                return std::abs(f.interval.start_s - q.interval.start_s) < 1.0;
                                              });
               if (!known) intervals.push_back(q.interval);
             }
             if (!intervals.empty()) document_->addFoms(intervals, tr("detected"));
             statusBar()->showMessage(tr("%n FoM candidate(s) found", nullptr, static_cast<int>(found->size())), 8000);
             emit fomsDetected(static_cast<int>(intervals.size()));
           });
}

void MainWindow::fitCalibration() {
  const auto dive = document_->dive();
  const auto intervals = document_->usedFoms();
  if (!dive || intervals.empty()) {
    statusBar()->showMessage(tr("Tick at least one FoM to fit"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  auto outcome = std::make_shared<CalibrationOutcome>();
  startJob(
      tr("Fitting the calibration"),
      [dive, intervals, settings, outcome](const Progress& progress) {
        std::vector<calibration::FitSamples> samples;
        for (std::size_t i = 0; i < intervals.size(); ++i) {
          progress.update(0, "reading FoM " + std::to_string(i + 1));
          samples.push_back(calibration::extractSamples(dive->log, intervals[i], settings.reference,
                                                        settings.fit.min_samples));
          outcome->quality.push_back(calibration::assessFom(dive->log, intervals[i]));
        }
        // The fit gets the job's own Progress: Ceres polls its cancel flag between iterations.
        outcome->result = calibration::calibrateFoms(samples, settings.fit, settings.strategy, &progress);
        if (!outcome->result.final_fit.isSolutionUsable()) {
          throw Error("the calibration failed: " + outcome->result.final_fit.message);
        }
        outcome->intervals = intervals;
        outcome->reference = settings.reference;
        outcome->params_json_text = calibration::paramsJsonText(
            outcome->result, intervals, settings.reference, dive->paths, &outcome->quality);
        progress.update(1, "applying the calibration");
        std::vector<double> raw, cal;
        processing::applyCalibration(dive->log, outcome->result.final_fit.params, raw, cal);
        outcome->tmi_cal_nT = std::make_shared<const std::vector<double>>(std::move(cal));
        if (dive->reference_nT) outcome->residual_cal_nT = difference(*outcome->tmi_cal_nT, *dive->reference_nT);
      },
      [this, outcome] {
        document_->setCalibration(outcome);
        const auto& stats = outcome->result.final_stats;
        if (!stats.empty()) {
          statusBar()->showMessage(tr("Calibrated: STD of F − reference on FoM 1 %1 → %2 nT")
                                       .arg(stats.front().std_raw_nT, 0, 'f', 2)
                                       .arg(stats.front().std_cal_nT, 0, 'f', 2),
                                   10000);
        }
        emit calibrationFinished();
      });
}

void MainWindow::processSurvey() {
  const auto dive = document_->dive();
  const auto cal = document_->calibration();
  if (!dive || !cal) {
    statusBar()->showMessage(tr("Fit the calibration first"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  auto outcome = std::make_shared<ProcessOutcome>();
  startJob(
      tr("Processing the survey"),
      [dive, cal, settings, outcome](const Progress& progress) {
        const calibration::CalibrationParams params =
            calibration::parseParamsJson(cal->params_json_text, "params.json");
        processing::ProcessOptions options = settings.process;
        processing::BaseStationSeries base;
        if (!settings.base_station.empty()) {
          base = processing::readIaga2002(settings.base_station);
          options.base_station = &base;
        }
        const Progress process = stageProgress(&progress, 0, 0.8);
        outcome->processed = processing::processLog(dive->log, params, options, &process);
        const processing::ProcessedSurvey& survey = outcome->processed.survey;
        for (std::size_t i = 0; i < settings.crossover_fields.size(); ++i) {
          const double from = 0.8 + 0.2 * double(i) / settings.crossover_fields.size();
          const Progress xo = stageProgress(&progress, from, from + 0.2 / settings.crossover_fields.size());
          outcome->crossovers.push_back(crossovers::findCrossovers(survey, settings.crossover_fields[i], &xo));
        }
        const std::vector<double>& raw = survey.field("tmi_raw");
        const std::vector<double>& igrf = survey.field("igrf_f");
        std::vector<double> residual(raw.size());
        for (std::size_t i = 0; i < raw.size(); ++i) residual[i] = raw[i] - igrf[i];
        outcome->anomaly_raw_nT = std::make_shared<const std::vector<double>>(
            processing::levelByProfile(residual, survey.line, survey.line_names.size()));
      },
      [this, outcome] {
        document_->setProcessed(outcome);
        statusBar()->showMessage(tr("Processed: %1 profiles").arg(outcome->processed.report.profiles), 8000);
        emit processingFinished();
      });
}

void MainWindow::computeGrid() {
  const auto processed = document_->processed();
  if (!processed) {
    statusBar()->showMessage(tr("Process the survey first"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  auto grid = std::make_shared<gridding::Grid>();
  startJob(
      tr("Gridding %1").arg(QString::fromStdString(settings.grid_field)),
      [processed, settings, grid](const Progress& progress) {
        gridding::GridOptions options;
        options.cell_m = settings.cell_m;
        options.method = gridding::parseMethod(settings.grid_method);
        options.max_distance_m = settings.max_distance_m;
        const auto& survey = processed->processed.survey;
        *grid = gridding::gridGeographic(survey.lat_deg, survey.lon_deg, survey.field(settings.grid_field),
                                         options, &progress);
      },
      [this, grid, field = QString::fromStdString(settings.grid_field)] {
        document_->setGrid(grid, field);
        statusBar()->showMessage(tr("Grid: %1 × %2 cells of %3 m, EPSG:%4")
                                     .arg(grid->cols)
                                     .arg(grid->rows)
                                     .arg(grid->cell_m)
                                     .arg(grid->epsg()),
                                 8000);
        emit gridFinished();
      });
}

// ----------------------------------------------------------------------------------------------
// Exports

bool MainWindow::writeProduct(const QString& title, const QString& failure, const QString& path,
                              const std::function<void()>& write) {
  try {
    write();
  } catch (const std::exception& e) {
    showError(title, failure, QString::fromUtf8(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  return true;
}

bool MainWindow::exportGeoTiff(const QString& path) {
  const auto grid = document_->grid();
  if (!grid) return false;
  return writeProduct(tr("Export GeoTIFF"), tr("The GeoTIFF could not be written."), path, [&] {
    exporting::GeoTiffOptions options;
    options.band_description = document_->gridField().toStdString();
    exporting::writeGeoTiff(path.toStdString(), *grid, options);
  });
}

bool MainWindow::exportGeoPackage(const QString& path) {
  const auto processed = document_->processed();
  if (!processed) return false;
  return writeProduct(tr("Export GeoPackage"), tr("The GeoPackage could not be written."), path, [&] {
    const std::string field = document_->settings().grid_field;
    std::vector<exporting::CrossoverRecord> records;
    for (const auto& r : processed->crossovers)
      if (r.field == field) records = project::crossoverRecords(r);
    exporting::GeoPackageOptions options;
    if (document_->grid()) options.epsg = document_->grid()->epsg();
    exporting::writeGeoPackage(path.toStdString(), processed->processed.survey, &records, options);
  });
}

bool MainWindow::exportProcessedCsv(const QString& path) {
  const auto processed = document_->processed();
  if (!processed) return false;
  return writeProduct(tr("Export Processed CSV"), tr("The CSV could not be written."), path, [&] {
    processing::writeProcessedCsv(path.toStdString(), processed->processed.survey);
  });
}

bool MainWindow::exportParams(const QString& path) {
  const auto cal = document_->calibration();
  if (!cal) return false;
  return writeProduct(tr("Export params.json"), tr("The calibration could not be written."), path, [&] {
    writeFileAtomically(path.toStdString(), [&](std::ostream& out) { out << cal->params_json_text; });
  });
}

bool MainWindow::writeReport(const QString& pdf_path) {
  // The report is of the project as saved (what `auvmag report` would read), so that the PDF
  // from the workstation and from the command line are the same document.
  if (document_->projectPath().isEmpty() || document_->isModified()) {
    statusBar()->showMessage(tr("Save the project first: the report is of the saved project"), 8000);
    return false;
  }
  std::shared_ptr<const project::Project> project;
  try {
    project = std::make_shared<const project::Project>(
        project::readProject(document_->projectPath().toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Client QA Report"), tr("The project could not be read."), QString::fromUtf8(e.what()));
    return false;
  }
  auto data = std::make_shared<report::ReportData>();
  startJob(tr("Writing the QA report"),
           [project, data](const Progress& progress) { *data = report::buildReport(*project, &progress); },
           [this, data, pdf_path] {
             if (writeProduct(tr("Client QA Report"), tr("The report could not be written."), pdf_path,
                              [&] { widgets::renderReportPdf(*data, pdf_path); }))
               emit reportFinished(pdf_path);
           });
  return true;
}

bool MainWindow::exportViewImage(QWidget* view, const QString& path) {
  QImage image;
  if (auto* map = qobject_cast<widgets::TrackMapView*>(view)) image = map->renderImage();
  else if (auto* gl = qobject_cast<QOpenGLWidget*>(view)) image = gl->grabFramebuffer();
  else if (view) image = view->grab().toImage();
  QSaveFile file(path);
  if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
    showError(tr("Export Image"), tr("The image could not be written."), path);
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  return true;
}

// ----------------------------------------------------------------------------------------------
// Showing the document

void MainWindow::showDive() {
  const auto dive = document_->dive();
  const auto log = document_->log();
  series_tmi_cal_ = series_residual_cal_ = series_preview_ = series_anomaly_ = -1;
  panel_anomaly_ = -1;
  series_->clear();
  map_->setLog(log);
  markSideViewsStale();
  summary_->setLog(log);
  refillColourCombo();
  if (!dive) {
    status_samples_->clear();
    updateTitle();
    updateActions();
    return;
  }
  const io::DiveLog& l = dive->log;
  const Series time(dive, &l.time_s);
  const QString ref_name = dive->reference == calibration::Reference::Igrf ? tr("IGRF-14") : tr("f_ref");
  panel_total_ = series_->addPanel(tr("TMI"), tr("nT"));
  series_->addSeries(panel_total_, tr("raw TMI"), time, dive->tmi_raw_nT, widgets::TimeSeriesView::defaultColour(0));
  if (dive->reference_nT) {
    series_->addSeries(panel_total_, ref_name, time, dive->reference_nT, QColor(90, 90, 90));
    panel_residual_ = series_->addPanel(tr("F − ref."), tr("nT"));
    series_->addSeries(panel_residual_, tr("raw − %1").arg(ref_name), time, dive->residual_raw_nT,
                       widgets::TimeSeriesView::defaultColour(0));
  } else {
    panel_residual_ = -1;
  }
  if (const Series heading = channel(dive, l.heading_deg)) {
    series_->addSeries(series_->addPanel(tr("Heading"), tr("°")), tr("heading"), time, heading,
                       widgets::TimeSeriesView::defaultColour(2));
  }
  if (!l.pitch_deg.empty() || !l.roll_deg.empty()) {
    const int panel = series_->addPanel(tr("Attitude"), tr("°"));
    if (const Series s = channel(dive, l.pitch_deg))
      series_->addSeries(panel, tr("pitch"), time, s, widgets::TimeSeriesView::defaultColour(3));
    if (const Series s = channel(dive, l.roll_deg))
      series_->addSeries(panel, tr("roll"), time, s, widgets::TimeSeriesView::defaultColour(4));
  }
  if (!l.depth_m.empty() || !l.altitude_m.empty()) {
    const int panel = series_->addPanel(tr("Depth"), tr("m"));
    if (const Series s = channel(dive, l.depth_m))
      series_->addSeries(panel, tr("depth"), time, s, widgets::TimeSeriesView::defaultColour(5));
    if (const Series s = channel(dive, l.altitude_m))
      series_->addSeries(panel, tr("altitude"), time, s, widgets::TimeSeriesView::defaultColour(6));
  }
  series_->resetView();
  process_options_->setSampleRate(io::summarize(l).rate_Hz);
  status_samples_->setText(tr("%1 samples").arg(QLocale().toString(static_cast<qulonglong>(l.size()))));
  updateTitle();
  updateActions();
}

void MainWindow::showFoms() {
  const auto& foms = document_->foms();
  fom_list_->setFoms(foms);
  const int current = fom_list_->currentFom();
  std::vector<widgets::TimeSeriesView::Interval> bands;
  for (std::size_t i = 0; i < foms.size(); ++i) {
    widgets::TimeSeriesView::Interval band;
    band.start_s = foms[i].interval.start_s;
    band.end_s = foms[i].interval.end_s;
    band.colour = foms[i].used ? QColor(46, 160, 67, 60) : QColor(128, 128, 128, 50);
    band.label = tr("FoM %1").arg(i + 1);
    band.selected = static_cast<int>(i) == current;
    bands.push_back(band);
  }
  series_->setIntervals(std::move(bands));
  updateActions();
}

void MainWindow::showCalibration() {
  const auto cal = document_->calibration();
  const auto dive = document_->dive();
  if (!cal || !dive) {
    calibration_view_->clear();
    if (series_tmi_cal_ >= 0) series_->setSeriesVisible(series_tmi_cal_, false);
    if (series_residual_cal_ >= 0) series_->setSeriesVisible(series_residual_cal_, false);
    if (series_preview_ >= 0) series_->setSeriesVisible(series_preview_, false);
    updateActions();
    return;
  }
  calibration_view_->setResult(cal->result, cal->intervals, cal->reference);
  const Series time(dive, &dive->log.time_s);
  if (series_tmi_cal_ < 0) {
    series_tmi_cal_ = series_->addSeries(panel_total_, tr("calibrated TMI"), time, cal->tmi_cal_nT,
                                         widgets::TimeSeriesView::defaultColour(1));
  } else {
    series_->setSeriesValues(series_tmi_cal_, cal->tmi_cal_nT);
    series_->setSeriesVisible(series_tmi_cal_, true);
  }
  if (cal->residual_cal_nT && panel_residual_ >= 0) {
    const Series& residual = cal->residual_cal_nT;
    if (series_residual_cal_ < 0) {
      series_residual_cal_ = series_->addSeries(panel_residual_, tr("calibrated"), time, residual,
                                                widgets::TimeSeriesView::defaultColour(1));
      series_preview_ = series_->addSeries(panel_residual_, tr("filtered preview"), time,
                                           std::make_shared<const std::vector<double>>(dive->log.size(), NAN),
                                           QColor(200, 40, 40));
    } else {
      series_->setSeriesValues(series_residual_cal_, residual);
      series_->setSeriesVisible(series_residual_cal_, true);
    }
  }
  markSideViewsStale();
  map_->setExtraChannel(QStringLiteral("tmi_cal"), tr("nT"), *cal->tmi_cal_nT);
  refillColourCombo();
  preview_timer_->start();
  calibration_view_->parentWidget()->raise();
  updateActions();
}

void MainWindow::updatePreview() {
  const auto cal = document_->calibration();
  const auto dive = document_->dive();
  if (series_preview_ < 0 || !cal || !dive || !dive->reference_nT) return;
  if (!process_options_->previewEnabled()) {
    series_->setSeriesVisible(series_preview_, false);
    return;
  }
  const processing::ProcessOptions options = process_options_->processOptions();
  const auto& t = dive->log.time_s;
  const auto [t0, t1] = series_->timeRange();
  // Pad the visible range so the filter's start-up transient falls outside it.
  const double pad_s = std::max(20.0, 10.0 / options.filter.cutoff_Hz);
  const std::size_t begin = std::lower_bound(t.begin(), t.end(), t0 - pad_s) - t.begin();
  const std::size_t end = std::upper_bound(t.begin(), t.end(), t1 + pad_s) - t.begin();
  auto preview = std::make_shared<std::vector<double>>(t.size(), NAN);
  if (end > begin + 16) {
    const std::vector<double> time(t.begin() + begin, t.begin() + end);
    const std::vector<double> cal_part(cal->tmi_cal_nT->begin() + begin, cal->tmi_cal_nT->begin() + end);
    try {
      const std::vector<double> filtered = processing::lowPassSegments(time, cal_part, options.filter);
      for (std::size_t i = begin; i < end; ++i) (*preview)[i] = filtered[i - begin] - (*dive->reference_nT)[i];
    } catch (const Error& e) {
      statusBar()->showMessage(tr("Preview: %1").arg(QString::fromUtf8(e.what())), 5000);
    }
  }
  series_->setSeriesValues(series_preview_, preview);
  series_->setSeriesVisible(series_preview_, true);
}

void MainWindow::showProcessed() {
  const auto processed = document_->processed();
  const auto dive = document_->dive();
  markSideViewsStale();
  if (!processed || !dive) {
    crossover_view_->setResults({});
    map_->clearCrossovers();
    updateActions();
    return;
  }
  const auto& survey = processed->processed.survey;
  crossover_view_->setResults(processed->crossovers);
  for (const char* f : {"tmi_filt", "anomaly"}) {
    map_->setExtraChannel(QString::fromLatin1(f), tr("nT"), survey.field(f));
  }
  map_->setColourChannel(QStringLiteral("anomaly"));
  for (const auto& r : processed->crossovers)
    if (r.field == "anomaly") map_->setCrossovers(r);
  const Series time(dive, &dive->log.time_s);
  const Series anomaly = std::make_shared<const std::vector<double>>(survey.field("anomaly"));
  if (panel_anomaly_ < 0) {
    panel_anomaly_ = series_->addPanel(tr("Anomaly"), tr("nT"));
    series_anomaly_ = series_->addSeries(panel_anomaly_, tr("anomaly"), time, anomaly,
                                         widgets::TimeSeriesView::defaultColour(1));
  } else {
    series_->setSeriesValues(series_anomaly_, anomaly);
  }
  refillColourCombo();
  crossover_view_->parentWidget()->raise();
  updateActions();
}

void MainWindow::markSideViewsStale() {
  compare_stale_ = view3d_stale_ = true;
  refreshSideViews();
}

// The raw | calibrated pair and the 3D view are built when their tab is shown: each holds the
// whole track in VTK, and a hydrographer opening a dive should not wait (or pay memory) for
// views not on screen.
void MainWindow::refreshSideViews() {
  QWidget* current = map_tabs_->currentWidget();
  const auto dive = document_->dive();
  if (compare_stale_ && current == raw_map_->parentWidget()->parentWidget()) {
    compare_stale_ = false;
    raw_map_->setLog(document_->log());
    cal_map_->setLog(document_->log());
    raw_map_->setTargets(targets_);
    cal_map_->setTargets(targets_);
    const auto cal = document_->calibration();
    const auto processed = document_->processed();
    if (processed) {
      raw_map_->setExtraChannel(QStringLiteral("anomaly_raw"), tr("nT"), *processed->anomaly_raw_nT);
      raw_map_->setColourChannel(QStringLiteral("anomaly_raw"));
      cal_map_->setExtraChannel(QStringLiteral("anomaly"), tr("nT"), processed->processed.survey.field("anomaly"));
      cal_map_->setColourChannel(QStringLiteral("anomaly"));
      for (const auto& r : processed->crossovers) {
        if (r.field == "tmi_raw") raw_map_->setCrossovers(r);
        if (r.field == "anomaly") cal_map_->setCrossovers(r);
      }
    } else if (dive && dive->residual_raw_nT) {
      raw_map_->setExtraChannel(QStringLiteral("residual_raw"), tr("nT"), *dive->residual_raw_nT);
      raw_map_->setColourChannel(QStringLiteral("residual_raw"));
      if (cal && cal->residual_cal_nT) {
        cal_map_->setExtraChannel(QStringLiteral("residual_cal"), tr("nT"), *cal->residual_cal_nT);
        cal_map_->setColourChannel(QStringLiteral("residual_cal"));
      }
    }
    raw_map_->resetCamera();
  }
  if (view3d_stale_ && current == view_3d_) {
    view3d_stale_ = false;
    view_3d_->setLog(document_->log());
  }
}

void MainWindow::showGrid() {
  const auto grid = document_->grid();
  map_->setGrid(grid, document_->gridField(), tr("nT"));
  if (grid) map_tabs_->setCurrentWidget(map_);
  updateActions();
}

void MainWindow::updateTitle() {
  QString name = document_->projectPath().isEmpty()
                     ? (document_->dive() ? displayNames(toQStringList(document_->dive()->paths)) : QString())
                     : QFileInfo(document_->projectPath()).fileName();
  setWindowTitle(name.isEmpty() ? tr("auvmag workstation[*]") : tr("%1[*] — auvmag workstation").arg(name));
  setWindowModified(document_->isModified());
}

void MainWindow::refillColourCombo() {
  const QString current = map_->colourChannel();
  const QSignalBlocker block(colour_combo_);
  colour_combo_->clear();
  for (const QString& name : map_->availableChannels()) colour_combo_->addItem(name, name);
  colour_combo_->setCurrentIndex(colour_combo_->findData(current));
  colour_combo_->setEnabled(colour_combo_->count() > 0);
}

// ----------------------------------------------------------------------------------------------
// Interaction

void MainWindow::onRangeSelected(double start_s, double end_s) {
  if (!document_->dive()) return;
  if (!document_->addFoms({{start_s, end_s}}, tr("picked"))) {
    statusBar()->showMessage(tr("No samples in that range"), 5000);
    return;
  }
  statusBar()->showMessage(tr("FoM added (%1 s); Ctrl+Z undoes").arg(end_s - start_s, 0, 'f', 0), 5000);
}

void MainWindow::onLasso(const std::vector<std::size_t>& samples) {
  const auto log = document_->log();
  lasso_action_->setChecked(false);
  if (!log || samples.empty()) return;
  // The manoeuvre is the longest run of consecutive samples inside the lasso (the track may
  // pass through the area again later).
  std::size_t best_first = samples.front(), best_last = samples.front(), first = samples.front();
  for (std::size_t k = 1; k <= samples.size(); ++k) {
    const bool breaks = k == samples.size() ||
                        log->time_s[samples[k]] - log->time_s[samples[k - 1]] > 2.0;
    if (!breaks) continue;
    const std::size_t last = samples[k - 1];
    if (log->time_s[last] - log->time_s[first] > log->time_s[best_last] - log->time_s[best_first]) {
      best_first = first;
      best_last = last;
    }
    if (k < samples.size()) first = samples[k];
  }
  if (document_->addFoms({{log->time_s[best_first], log->time_s[best_last]}}, tr("lasso")))
    statusBar()->showMessage(tr("FoM added from the lasso"), 5000);
}

void MainWindow::onCursorTime(double time_s) {
  const auto log = document_->log();
  if (!log || !log->hasPosition() || log->time_s.empty()) return;
  const auto it = std::lower_bound(log->time_s.begin(), log->time_s.end(), time_s);
  const std::size_t i = std::min<std::size_t>(it - log->time_s.begin(), log->size() - 1);
  for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) m->setMarker(log->lat_deg[i], log->lon_deg[i]);
}

void MainWindow::onCrossoverActivated(double time_s, double lat_deg, double lon_deg) {
  map_tabs_->setCurrentWidget(map_);
  map_->centreOn(lat_deg, lon_deg);
  map_->setMarker(lat_deg, lon_deg);
  series_->centreOn(time_s);
  series_->setCursorTime(time_s);
}

// ----------------------------------------------------------------------------------------------
// Window events and recent files

void MainWindow::rememberRecent(const QStringList& paths, const QString& format_file) {
  QStringList entry;
  for (const QString& p : paths) entry << QFileInfo(p).absoluteFilePath();
  if (!format_file.isEmpty()) entry << QStringLiteral("--format=") + QFileInfo(format_file).absoluteFilePath();
  QSettings settings;
  QVariantList recent = settings.value(kRecentKey).toList();
  recent.removeAll(QVariant(entry));
  recent.prepend(QVariant(entry));
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QVariantList recent = QSettings().value(kRecentKey).toList();
  for (const QVariant& v : recent) {
    QStringList paths = v.toStringList();
    QString format_file;
    for (auto it = paths.begin(); it != paths.end();) {
      if (it->startsWith(QStringLiteral("--format="))) {
        format_file = it->mid(9);
        it = paths.erase(it);
      } else {
        ++it;
      }
    }
    if (paths.isEmpty()) continue;
    QAction* action = recent_menu_->addAction(displayNames(paths), this,
                                              [this, paths, format_file] { openFiles(paths, format_file); });
    action->setToolTip(paths.join(QLatin1Char('\n')));
  }
  if (recent_menu_->isEmpty()) {
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  } else {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear List"), this, [this] {
      QSettings().remove(kRecentKey);
      rebuildRecentMenu();
    });
  }
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (centre_laid_out_) return;
  centre_laid_out_ = true;
  // The time series gets the larger share: it is where the analyst picks and compares.
  if (centre_sizes_.isEmpty() || !centre_->restoreState(centre_sizes_)) {
    const int width = std::max(600, centre_->width());
    centre_->setSizes({width * 58 / 100, width * 42 / 100});
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kLayoutVersion));
  settings.setValue(kSplitterKey, centre_->saveState());
  if (job_) job_->cancel();
  // A clean exit leaves nothing to recover.
  QFile::remove(autosavePath());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls())
    if (!url.isLocalFile()) return;
  event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  // A dropped project.json (with a "logs" key) opens the project; any other .json dropped with
  // CSVs is their format file.
  QStringList paths;
  QString json;
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) json = path;
    else paths << path;
  }
  if (paths.isEmpty() && json.isEmpty()) return;
  event->acceptProposedAction();
  if (paths.isEmpty()) openProject(json);
  else openFiles(paths, json);
}

}  // namespace auvmag::workstation
