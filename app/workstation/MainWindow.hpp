#pragma once
// The workstation's main window. The analyst's path through it: open a dive (or a project),
// pick the calibration manoeuvres in the time series (drag on the time axis), on the map
// (lasso) or with the detector, fit and compare, process and review the crossovers, grid, and
// export. Every long step is a Job on a worker thread calling the same core function as the
// CLI; the window only wires the views in widgets/ to the SurveyDocument.

#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <memory>

#include "MainWindowActions.hpp"
#include "SurveyDocument.hpp"
#include "io/targets.hpp"
#include "jobs/Job.hpp"

class QAction;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSplitter;
class QTabWidget;
class QTimer;

namespace auvmag::project {
struct Campaign;
}

namespace auvmag::widgets {
class CalibrationResultWidget;
class DiveListWidget;
class CrossoverReviewWidget;
class FomListWidget;
class FomQualityWidget;
class LogSummaryWidget;
class MaskListWidget;
class ProcessOptionsWidget;
class TargetReviewWidget;
class TimeSeriesView;
class TrackMapView;
class TrackView3D;
}  // namespace auvmag::widgets

namespace auvmag::workstation {

class ProjectSession;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Starts loading `paths` as one dive log (cancelling a job in progress). Returns at once;
  /// the outcome arrives through currentJob()'s signals and logLoaded().
  void openFiles(const QStringList& paths, const QString& format = {});
  /// Reads project.json and loads its logs with its FoMs and settings. False (with an error
  /// dialog) when the project file is wrong.
  bool openProject(const QString& path);
  /// Reads campaign.json (project::readCampaign), lists its dives in the Dives dock with what
  /// their products on disk say, and reads every dive's track onto the map in a job
  /// (campaignTracksRead() follows). False (with an error dialog) when the file is wrong.
  bool openCampaign(const QString& path);
  /// Opens dive `index` of the open campaign as the current project (its Dive::project, with
  /// no project file: Save asks for one); logLoaded() follows.
  bool openCampaignDive(int index);
  /// project::runCampaign on every core, in a job; the statuses are read again after it.
  void runCampaign();
  /// The open campaign; nullptr when none is.
  const project::Campaign* campaign() const { return campaign_.get(); }
  widgets::DiveListWidget* diveList() const { return dive_list_; }
  /// Writes the project atomically; false (with an error dialog) on failure.
  bool saveProject(const QString& path);

  // Survey steps, each a job (no-ops with a status message when their input is missing).
  void detectFoms();
  void fitCalibration();
  void processSurvey();
  void computeGrid();
  /// Detects the targets on the processed survey and the grid (gridding first when there is
  /// none) with the project's target_detection options and the known targets; the verdicts
  /// saved in the project are applied to them. targetsDetected() follows.
  void detectTargets();

  // Exports (atomic writes through core); false with an error dialog on failure.
  bool exportGeoTiff(const QString& path);
  bool exportGeoPackage(const QString& path);
  bool exportProcessedCsv(const QString& path);
  bool exportParams(const QString& path);
  /// PNG of the view on screen in the map tabs or the time series.
  bool exportViewImage(QWidget* view, const QString& path);
  bool loadTargets(const QString& path);
  /// The client QA report of the saved project (the chain of `auvmag report`, on a worker),
  /// then its PDF; reportFinished() follows. False when the project is unsaved.
  bool writeReport(const QString& pdf_path);

  // Autosave and recovery after a crash.
  QString autosavePath() const;
  void autosaveNow();
  bool hasRecoverableAutosave() const;
  bool recoverAutosave();
  /// The recovery question: whose work the autosave holds (the project, or "the unsaved dive
  /// FILE") and when it was written.
  QString recoveryQuestion() const;
  /// What the last opened project's Open reloaded from outputs.dir and which steps are stale
  /// (SessionRestore.hpp); empty when it holds no recorded product.
  const QString& productsNotice() const { return products_notice_; }
  /// The files the last QA report wrote: the chain's products, run.json, the PDF.
  const QStringList& reportFiles() const { return report_files_; }

  /// Questions to the user (unsaved changes, recovery) are skipped when off (tests, scripts).
  void setInteractive(bool interactive) { interactive_ = interactive; }

  /// The current or last job; nullptr before the first.
  widgets::Job* currentJob() const { return job_.get(); }
  SurveyDocument* document() const { return document_; }
  std::shared_ptr<const io::DiveLog> log() const { return document_->log(); }
  widgets::TrackMapView* trackView() const { return map_; }
  widgets::TrackMapView* rawMap() const { return raw_map_; }
  widgets::TrackMapView* calibratedMap() const { return cal_map_; }
  widgets::TrackView3D* view3D() const { return view_3d_; }
  widgets::TimeSeriesView* timeSeries() const { return series_; }
  widgets::FomListWidget* fomList() const { return fom_list_; }
  widgets::FomQualityWidget* fomQuality() const { return fom_quality_; }
  widgets::CalibrationResultWidget* calibrationWidget() const { return calibration_view_; }
  widgets::CrossoverReviewWidget* crossoverWidget() const { return crossover_view_; }
  widgets::ProcessOptionsWidget* processOptions() const { return process_options_; }
  widgets::LogSummaryWidget* summaryWidget() const { return summary_; }
  widgets::MaskListWidget* maskList() const { return mask_list_; }
  widgets::TargetReviewWidget* targetWidget() const { return target_view_; }
  /// The time-series panel of tmi_cal before and after cleaning (−1 before processing).
  int cleaningPanel() const { return panel_cleaning_; }
  /// The sample each spike marker of the cleaning panel rings, in the markers' order.
  const std::vector<std::size_t>& spikeSamples() const { return spike_samples_; }
  QComboBox* colourCombo() const { return colour_combo_; }
  QTabWidget* mapTabs() const { return map_tabs_; }
  QAction* undoAction() const { return actions_.undo; }
  /// Time-series id of the filtered-residual preview (−1 before a fit).
  int previewSeries() const { return series_preview_; }
  QAction* redoAction() const { return actions_.redo; }

  static constexpr int kMaxRecent = 8;
  static constexpr int kAutosaveInterval_ms = 60'000;

 signals:
  /// The log of the last successful load is shown.
  void logLoaded();
  void calibrationFinished();
  void processingFinished();
  void gridFinished();
  void targetsDetected();
  void fomsDetected(int count);
  void reportFinished(const QString& pdf_path);
  /// An opened project's current products are back in the document (productsNotice()).
  void productsRestored();
  /// Every dive's track of the open campaign is on the map and its samples in the Dives dock.
  void campaignTracksRead();
  void campaignRunFinished();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  // Views and docks, and what the analyst does in them (MainWindowViews.cpp).
  void createViews();
  void createDocks();
  void connectViews();
  void onRangeSelected(double start_s, double end_s);
  void onLasso(const std::vector<std::size_t>& samples);
  void onCursorTime(double time_s);
  void onCrossoverActivated(double time_s, double lat_deg, double lon_deg);

  // Cleaning: masks, spikes, before/after (MainWindowCleaning.cpp).
  QDockWidget* createCleaningDock();
  void connectCleaning();
  /// With the mask tool on, the dragged range becomes a time mask (true: taken).
  bool addTimeMask(double start_s, double end_s);
  /// With the area mask tool on, the last lasso becomes a polygon mask (true: taken).
  bool addLassoMask();
  void openRangeMaskDialog();
  /// The FoMs' and the time masks' bands on the time series.
  void updateBands();
  void onIntervalClicked(int index);
  void showCleaning();
  void showSpikes();
  void showCleanedSeries();
  const std::vector<bool>& maskedSamples();

  // Targets: detection, review, the map's target layer and the profiles (MainWindowTargets.cpp).
  QDockWidget* createTargetsDock();
  void connectTargets();
  void showTargets();
  void showTargetProfile(int id);
  void onTargetSelected(int id);

  // Menus, toolbar, recent files (MainWindowActions.cpp).
  void createActions();
  void createFileMenu();
  void createExportMenu(QMenu* file);
  void createEditMenu();
  void createSurveyMenu();
  void createViewMenu();
  void createHelpMenu();
  void createToolBar();
  void updateActions();
  void rememberRecent(const QStringList& paths, const QString& format);
  void rebuildRecentMenu();
  void refillColourCombo();

  // The document in the views (MainWindowDisplay.cpp).
  void showDive();
  void showFoms();
  void showCalibration();
  void showProcessed();
  void showGrid();
  void updatePreview();
  void markSideViewsStale();
  void refreshSideViews();
  void colour3D();
  void updateTitle();

  // Jobs (MainWindowJobs.cpp).
  void startJob(const QString& description, widgets::Job::Work work,
                std::function<void()> on_success);
  void setBusy(bool busy);
  void loadDive(const QStringList& paths, const QString& format,
                std::shared_ptr<const project::Project> project);

  // Opening, saving, settings (MainWindowProject.cpp).
  void openDialog(bool ask_for_format);
  bool maybeSave();
  void pushSettings();
  /// After a project's load: reloads its current products from outputs.dir, names the stale.
  void restoreSession();
  /// A product's file in the project's outputs.dir (ProjectSession::outputs()), whose folder
  /// is made so that the save dialog opens in it.
  QString proposedProductPath(const std::string& product_path) const;

  // The open campaign (MainWindowCampaign.cpp).
  QDockWidget* createCampaignDock();
  void openCampaignDialog();
  void readCampaignTracks();
  /// The dives' run.json and params.json, and the merge's crossovers, read again.
  void refreshCampaignStatus();

  // Exports (MainWindowExports.cpp).
  /// Runs `write` (an atomic core writer); its exception becomes an error dialog.
  bool writeProduct(const QString& title, const QString& failure, const QString& path,
                    const std::function<void()>& write);

  // The window itself (MainWindow.cpp).
  void createStatusBar();
  void showError(const QString& title, const QString& text, const QString& details);

  SurveyDocument* document_ = nullptr;
  ProjectSession* session_ = nullptr;
  WindowActions actions_;

  widgets::TimeSeriesView* series_ = nullptr;
  QTabWidget* map_tabs_ = nullptr;
  QSplitter* centre_ = nullptr;
  QByteArray centre_sizes_;
  bool centre_laid_out_ = false;
  widgets::TrackMapView* map_ = nullptr;
  widgets::TrackMapView* raw_map_ = nullptr;
  widgets::TrackMapView* cal_map_ = nullptr;
  widgets::TrackView3D* view_3d_ = nullptr;
  widgets::FomListWidget* fom_list_ = nullptr;
  widgets::FomQualityWidget* fom_quality_ = nullptr;
  widgets::CalibrationResultWidget* calibration_view_ = nullptr;
  widgets::CrossoverReviewWidget* crossover_view_ = nullptr;
  widgets::ProcessOptionsWidget* process_options_ = nullptr;
  widgets::LogSummaryWidget* summary_ = nullptr;
  widgets::MaskListWidget* mask_list_ = nullptr;
  widgets::TargetReviewWidget* target_view_ = nullptr;
  widgets::DiveListWidget* dive_list_ = nullptr;
  QDockWidget* dive_dock_ = nullptr;
  std::shared_ptr<const project::Campaign> campaign_;
  std::vector<std::size_t> spike_samples_;
  std::vector<std::pair<double, double>> last_lasso_deg_;  ///< (lat, lon) of the last lasso
  // maskedSamples(): their union, and each of masked_of_ on the dive at masked_dive_.
  std::vector<bool> masked_;
  std::vector<cleaning::Mask> masked_of_;
  std::vector<std::vector<bool>> masked_each_;
  const LoadedDive* masked_dive_ = nullptr;
  QComboBox* colour_combo_ = nullptr;
  QComboBox* strategy_combo_ = nullptr;
  QDoubleSpinBox* saturation_ = nullptr;

  QLabel* status_samples_ = nullptr;
  QLabel* status_cursor_ = nullptr;
  QLabel* status_stage_ = nullptr;
  QProgressBar* progress_bar_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  std::unique_ptr<widgets::Job> job_;

  QTimer* preview_timer_ = nullptr;
  bool interactive_ = true;
  bool filling_settings_ = false;  ///< views being set from the document, not by the user
  bool compare_stale_ = true, view3d_stale_ = true;
  std::vector<io::Target> targets_;
  QString products_notice_;
  QStringList report_files_;

  // Time-series ids of the series that change after the load.
  int series_tmi_cal_ = -1, series_residual_cal_ = -1, series_preview_ = -1, series_anomaly_ = -1;
  int panel_total_ = -1, panel_residual_ = -1, panel_anomaly_ = -1;
  int panel_cleaning_ = -1, series_before_ = -1, series_after_ = -1;
};

}  // namespace auvmag::workstation
