#include "MainWindow.hpp"

#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <algorithm>

#include "ProjectSession.hpp"

namespace auvmag::workstation {
namespace {

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kSplitterKey = QStringLiteral("mainWindow/centre");
// Bumped whenever the docks move, so an older saved layout is not forced on the new one.
constexpr int kLayoutVersion = 2;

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
  createStatusBar();
  connectViews();
  setBusy(false);
  statusBar()->showMessage(tr("Ready: open a dive log (File ▸ Open) or a project"), 5000);

  session_ = new ProjectSession(document_, kAutosaveInterval_ms, this);
  connect(session_, &ProjectSession::autosaveFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 8000);
  });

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

void MainWindow::createStatusBar() {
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
}

void MainWindow::showError(const QString& title, const QString& text, const QString& details) {
  // Window-modal but not a nested event loop, so the GUI (and a test) keeps running.
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
  box->setInformativeText(details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("errorBox"));
  box->open();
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
  session_->removeAutosave();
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
    if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive))
      json = path;
    else
      paths << path;
  }
  if (paths.isEmpty() && json.isEmpty()) return;
  event->acceptProposedAction();
  if (paths.isEmpty())
    openProject(json);
  else
    openFiles(paths, json);
}

}  // namespace auvmag::workstation
