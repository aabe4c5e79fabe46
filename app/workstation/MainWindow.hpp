#pragma once
// The workstation's main window: a dive log's track in the centre, its summary in a dock,
// loading on a worker thread with progress and Cancel in the status bar.

#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "io/dive_log.hpp"

class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace auvmag::widgets {
class Job;
class LogSummaryWidget;
class TrackMapView;
}  // namespace auvmag::widgets

namespace auvmag::workstation {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Starts loading `paths` as one dive log (cancelling a load in progress). Returns at once;
  /// the outcome arrives through loadJob()'s signals and logLoaded().
  void openFiles(const QStringList& paths, const QString& format_file = {});

  /// The current or last load job; nullptr before the first load.
  widgets::Job* loadJob() const;
  std::shared_ptr<const io::DiveLog> log() const;
  widgets::TrackMapView* trackView() const;
  widgets::LogSummaryWidget* summaryWidget() const;
  QComboBox* colourCombo() const;

  static constexpr int kMaxRecent = 8;

 signals:
  /// The log of the last successful load is shown.
  void logLoaded();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void openDialog(bool ask_for_format);
  void onLoadSucceeded(const QStringList& paths, const QString& format_file,
                       const std::shared_ptr<io::DiveLog>& result);
  void onLoadFailed(const QString& message);
  void onLoadCancelled();
  void setBusy(bool busy);
  void rememberRecent(const QStringList& paths, const QString& format_file);
  void rebuildRecentMenu();
  void refillColourCombo();

  widgets::TrackMapView* view_ = nullptr;
  widgets::LogSummaryWidget* summary_ = nullptr;
  QComboBox* colour_combo_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QLabel* status_samples_ = nullptr;
  QLabel* status_cursor_ = nullptr;
  QLabel* status_stage_ = nullptr;
  QProgressBar* progress_bar_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  std::unique_ptr<widgets::Job> job_;
  std::shared_ptr<const io::DiveLog> log_;
};

}  // namespace auvmag::workstation
