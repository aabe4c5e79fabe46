#include "MainWindow.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "common/progress.hpp"
#include "jobs/Job.hpp"
#include "map/LogChannels.hpp"
#include "map/TrackMapView.hpp"
#include "summary/LogSummaryWidget.hpp"

namespace auvmag::workstation {
namespace {

const QString kRecentKey = QStringLiteral("recentLogs");
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kLastDirKey = QStringLiteral("lastDirectory");

QString displayNames(const QStringList& paths) {
  QStringList names;
  for (const QString& p : paths) names << QFileInfo(p).fileName();
  return names.join(QStringLiteral(", "));
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("auvmag workstation"));
  setAcceptDrops(true);

  view_ = new widgets::TrackMapView(this);
  setCentralWidget(view_);

  summary_ = new widgets::LogSummaryWidget(this);
  auto* dock = new QDockWidget(tr("Summary"), this);
  dock->setObjectName(QStringLiteral("summaryDock"));
  dock->setWidget(summary_);
  dock->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  createActions();

  status_samples_ = new QLabel(this);
  status_cursor_ = new QLabel(this);
  status_cursor_->setMinimumWidth(status_cursor_->fontMetrics().horizontalAdvance(
      QStringLiteral("E -00000.0 m  N -00000.0 m   -00.000000°, -000.000000°")));
  status_stage_ = new QLabel(this);
  progress_bar_ = new QProgressBar(this);
  progress_bar_->setRange(0, 1000);
  progress_bar_->setMaximumWidth(220);
  progress_bar_->setTextVisible(true);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setObjectName(QStringLiteral("cancelLoadButton"));
  cancel_button_->setToolTip(tr("Stop loading the dive log"));
  connect(cancel_button_, &QPushButton::clicked, this, [this] {
    if (job_) job_->cancel();
    status_stage_->setText(tr("Cancelling…"));
  });
  statusBar()->addWidget(status_stage_, 1);
  statusBar()->addPermanentWidget(progress_bar_);
  statusBar()->addPermanentWidget(cancel_button_);
  statusBar()->addPermanentWidget(status_cursor_);
  statusBar()->addPermanentWidget(status_samples_);
  setBusy(false);
  statusBar()->showMessage(tr("Ready"), 3000);

  connect(view_, &widgets::TrackMapView::colourChannelChanged, this, [this](const QString& name) {
    const int index = colour_combo_->findData(name);
    if (index >= 0 && index != colour_combo_->currentIndex()) colour_combo_->setCurrentIndex(index);
  });

  connect(view_, &widgets::TrackMapView::cursorMoved, this,
          [this](double east_m, double north_m, double lat_deg, double lon_deg) {
            const QLocale c = QLocale::c();
            status_cursor_->setText(tr("E %1 m  N %2 m   %3°, %4°")
                                        .arg(c.toString(east_m, 'f', 1), c.toString(north_m, 'f', 1),
                                             c.toString(lat_deg, 'f', 6), c.toString(lon_deg, 'f', 6)));
          });
  connect(view_, &widgets::TrackMapView::cursorLeft, status_cursor_, &QLabel::clear);

  QSettings settings;
  const QRect available = screen() ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  resize(QSize(1360, 860).boundedTo(available.size() * 0.92));
  resizeDocks({dock}, {340}, Qt::Horizontal);
  restoreGeometry(settings.value(kGeometryKey).toByteArray());
  restoreState(settings.value(kStateKey).toByteArray());
  rebuildRecentMenu();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open…"), this, [this] { openDialog(false); });
  open->setShortcut(QKeySequence::Open);
  open->setStatusTip(tr("Open one or more CSV files of a dive log"));
  QAction* open_format = file->addAction(tr("Open with &Format File…"), this,
                                         [this] { openDialog(true); });
  open_format->setStatusTip(tr("Open CSV files in another layout, described by a format file"));
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* fit = view->addAction(tr("&Fit Track"), view_, &widgets::TrackMapView::resetCamera);
  fit->setShortcut(Qt::Key_Home);
  fit->setStatusTip(tr("Zoom to the whole track (also 'r' in the map)"));
  view->addSeparator();
  const auto docks = findChildren<QDockWidget*>();
  for (QDockWidget* dock : docks) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About auvmag workstation"), this, [this] {
    QMessageBox::about(this, tr("About auvmag workstation"),
                       tr("<b>auvmag workstation</b> %1<br>AUV magnetometer calibration and "
                          "magnetic anomaly mapping.<br><br>Map: left drag pans, the wheel zooms, "
                          "'r' or Home fits the track.")
                           .arg(QStringLiteral(AUVMAG_VERSION)));
  });

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("mainToolBar"));
  tools->setMovable(false);
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  tools->addAction(open);
  tools->addAction(fit);
  tools->addSeparator();
  auto* colour_label = new QLabel(tr("Colour by: "), tools);
  colour_label->setContentsMargins(6, 0, 0, 0);
  tools->addWidget(colour_label);
  colour_combo_ = new QComboBox(tools);
  colour_combo_->setMinimumContentsLength(14);
  colour_combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  colour_combo_->setToolTip(tr("Channel that colours the track"));
  colour_combo_->setEnabled(false);
  tools->addWidget(colour_combo_);
  connect(colour_combo_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) view_->setColourChannel(colour_combo_->itemData(index).toString());
  });
}

widgets::Job* MainWindow::loadJob() const { return job_.get(); }
std::shared_ptr<const io::DiveLog> MainWindow::log() const { return log_; }
widgets::TrackMapView* MainWindow::trackView() const { return view_; }
widgets::LogSummaryWidget* MainWindow::summaryWidget() const { return summary_; }
QComboBox* MainWindow::colourCombo() const { return colour_combo_; }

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
  if (paths.isEmpty()) return;
  if (job_) {
    disconnect(job_.get(), nullptr, this, nullptr);
    job_.reset();  // cancels and waits for the worker
  }
  std::vector<std::string> files;
  for (const QString& p : paths) files.push_back(QFileInfo(p).absoluteFilePath().toStdString());
  io::ReadOptions options;
  options.format_file = format_file.toStdString();
  auto result = std::make_shared<io::DiveLog>();
  job_ = std::make_unique<widgets::Job>([files, options, result](const Progress& progress) {
    *result = io::readDiveLog(files, options, &progress);
  });
  connect(job_.get(), &widgets::Job::progress, this, [this](double fraction, const QString& stage) {
    progress_bar_->setValue(static_cast<int>(fraction * 1000));
    status_stage_->setText(stage);
  });
  connect(job_.get(), &widgets::Job::succeeded, this,
          [this, paths, format_file, result] { onLoadSucceeded(paths, format_file, result); });
  connect(job_.get(), &widgets::Job::failed, this, &MainWindow::onLoadFailed);
  connect(job_.get(), &widgets::Job::cancelled, this, &MainWindow::onLoadCancelled);
  setBusy(true);
  status_stage_->setText(tr("Loading %1…").arg(displayNames(paths)));
  job_->start();
}

void MainWindow::setBusy(bool busy) {
  progress_bar_->setVisible(busy);
  cancel_button_->setVisible(busy);
  cancel_button_->setEnabled(busy);
  progress_bar_->setValue(0);
  if (!busy) status_stage_->clear();
}

void MainWindow::onLoadSucceeded(const QStringList& paths, const QString& format_file,
                                 const std::shared_ptr<io::DiveLog>& result) {
  setBusy(false);
  log_ = std::make_shared<const io::DiveLog>(std::move(*result));
  view_->setLog(log_);
  summary_->setLog(log_);
  refillColourCombo();
  rememberRecent(paths, format_file);
  setWindowTitle(tr("%1 — auvmag workstation").arg(displayNames(paths)));
  status_samples_->setText(tr("%1 samples").arg(QLocale().toString(static_cast<qulonglong>(log_->size()))));
  const std::size_t warnings = log_->report.warnings.size();
  statusBar()->showMessage(warnings == 0 ? tr("Loaded %1").arg(displayNames(paths))
                                         : tr("Loaded %1 with %n warning(s)", nullptr,
                                              static_cast<int>(warnings))
                                               .arg(displayNames(paths)),
                           8000);
  emit logLoaded();
}

void MainWindow::onLoadFailed(const QString& message) {
  setBusy(false);
  statusBar()->showMessage(tr("Loading failed"), 8000);
  // Window-modal but not a nested event loop, so the GUI (and a test) keeps running.
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Cannot Open Dive Log"),
                              tr("The dive log could not be read."), QMessageBox::Ok, this);
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("loadErrorBox"));
  box->open();
}

void MainWindow::onLoadCancelled() {
  setBusy(false);
  statusBar()->showMessage(tr("Loading cancelled"), 5000);
}

void MainWindow::refillColourCombo() {
  const QString current = view_->colourChannel();
  QSignalBlocker block(colour_combo_);
  colour_combo_->clear();
  if (log_) {
    for (const widgets::ChannelInfo& c : widgets::numericChannels(*log_)) {
      const QString name = QString::fromStdString(c.name);
      colour_combo_->addItem(tr("%1 (%2)").arg(name, QString::fromStdString(c.unit)), name);
    }
  }
  colour_combo_->setCurrentIndex(colour_combo_->findData(current));
  colour_combo_->setEnabled(colour_combo_->count() > 0);
}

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
  if (recent_menu_->isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  else {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear List"), this, [this] {
      QSettings().remove(kRecentKey);
      rebuildRecentMenu();
    });
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState());
  if (job_) job_->cancel();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls())
    if (!url.isLocalFile()) return;
  event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  // A dropped .json is taken as the format file of the CSVs dropped with it.
  QStringList paths;
  QString format_file;
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) format_file = path;
    else paths << path;
  }
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openFiles(paths, format_file);
}

}  // namespace auvmag::workstation
