#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "MainWindow.hpp"
#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "calibration/FomQualityWidget.hpp"
#include "crossovers/CrossoverReviewWidget.hpp"
#include "map/MapLayerPanel.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "summary/LogSummaryWidget.hpp"

namespace auvmag::workstation {
namespace {

// QScrollArea caps its size hint at 24 lines: this one asks for all of its sheet, so the dock
// shows the sheet whole whenever the screen has the room, and scrolls only when it has not.
class WholeSheetScrollArea : public QScrollArea {
 public:
  using QScrollArea::QScrollArea;
  QSize sizeHint() const override {
    const QWidget* sheet = widget();
    if (!sheet) return QScrollArea::sizeHint();
    // At the width it has: the sheet's wrapped labels make it taller when narrower.
    const int width = std::max(viewport()->width(), sheet->minimumSizeHint().width());
    const int height =
        sheet->hasHeightForWidth() ? sheet->heightForWidth(width) : sheet->sizeHint().height();
    const int frame = 2 * frameWidth();
    return {width + frame, height + frame};
  }

 protected:
  // The sheet's size follows its text; QScrollArea does not pass that on to the dock.
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == widget() && event->type() == QEvent::LayoutRequest) updateGeometry();
    return QScrollArea::eventFilter(watched, event);
  }
};

}  // namespace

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
  // One colour scale for both panes, read on the calibrated pane's legend.
  raw_map_->shareColourScales(cal_map_);
  raw_map_->setLegendVisible(false);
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
  foms_layout->setContentsMargins(4, 4, 4, 4);
  fom_list_ = new widgets::FomListWidget(foms);
  fom_quality_ = new widgets::FomQualityWidget(foms);
  auto* hint =
      new QLabel(tr("Drag on the time axis, lasso on the map, or detect, to add a FoM."), foms);
  hint->setWordWrap(true);
  auto* fit_row = new QHBoxLayout;
  strategy_combo_ = new QComboBox(foms);
  strategy_combo_->setObjectName(QStringLiteral("strategyCombo"));
  strategy_combo_->addItem(tr("Joint fit of the FoMs used"), QStringLiteral("joint"));
  strategy_combo_->addItem(tr("Best single FoM"), QStringLiteral("best"));
  fit_row->addWidget(new QLabel(tr("Solution:"), foms));
  fit_row->addWidget(strategy_combo_, 1);
  foms_layout->addWidget(hint);
  foms_layout->addWidget(fom_list_, 1);
  foms_layout->addLayout(fit_row);
  // The quality sheet and its rose take the height they need, the list the rest; on a small
  // screen the sheet scrolls rather than widening the dock (the time series needs the room).
  auto* quality_scroll = new WholeSheetScrollArea(foms);
  quality_scroll->setObjectName(QStringLiteral("fomQualityScroll"));
  quality_scroll->setWidget(fom_quality_);
  quality_scroll->setWidgetResizable(true);
  quality_scroll->setFrameShape(QFrame::NoFrame);
  quality_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  foms_layout->addWidget(quality_scroll, 0);
  QDockWidget* fom_dock =
      dock(foms, tr("Calibration manoeuvres"), QStringLiteral("fomDock"), Qt::LeftDockWidgetArea);

  calibration_view_ = new widgets::CalibrationResultWidget(this);
  QDockWidget* cal_dock = dock(calibration_view_, tr("Calibration"),
                               QStringLiteral("calibrationDock"), Qt::BottomDockWidgetArea);

  process_options_ = new widgets::ProcessOptionsWidget(this);
  // The settings are taller than a 1280×800 screen leaves the dock: they scroll rather than
  // stretch the window past the screen.
  auto* process_scroll = new WholeSheetScrollArea(this);
  process_scroll->setObjectName(QStringLiteral("processingScroll"));
  process_scroll->setWidget(process_options_);
  process_scroll->setWidgetResizable(true);
  process_scroll->setFrameShape(QFrame::NoFrame);
  process_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  process_scroll->setMinimumWidth(process_options_->minimumSizeHint().width() +
                                  process_scroll->verticalScrollBar()->sizeHint().width());
  QDockWidget* process_dock = dock(process_scroll, tr("Processing"),
                                   QStringLiteral("processingDock"), Qt::LeftDockWidgetArea);

  crossover_view_ = new widgets::CrossoverReviewWidget(this);
  QDockWidget* xo_dock = dock(crossover_view_, tr("Crossovers"), QStringLiteral("crossoverDock"),
                              Qt::BottomDockWidgetArea);

  summary_ = new widgets::LogSummaryWidget(this);
  QDockWidget* summary_dock =
      dock(summary_, tr("Summary"), QStringLiteral("summaryDock"), Qt::LeftDockWidgetArea);
  // One column of tabs on the left (manoeuvres, processing, summary) and the result tables
  // below, so the time series and the map share the full width. The column runs the full
  // height: the FoM list, its quality sheet and the heading rose need it.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  tabifyDockWidget(fom_dock, process_dock);
  tabifyDockWidget(fom_dock, summary_dock);
  tabifyDockWidget(fom_dock, createCleaningDock());
  auto* layers = new widgets::MapLayerPanel(this);
  layers->setObjectName(QStringLiteral("mapLayerPanel"));
  QDockWidget* layer_dock =
      dock(layers, tr("Map layers"), QStringLiteral("mapLayerDock"), Qt::BottomDockWidgetArea);
  for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) {
    connect(layers, &widgets::MapLayerPanel::styleChanged, m,
            &widgets::TrackMapView::setLayerStyle);
    connect(layers, &widgets::MapLayerPanel::hillShadingChanged, m,
            &widgets::TrackMapView::setHillShading);
  }
  tabifyDockWidget(cal_dock, xo_dock);
  tabifyDockWidget(cal_dock, createTargetsDock());
  tabifyDockWidget(cal_dock, layer_dock);
  // Wide, for its columns: with the result tables below the views.
  tabifyDockWidget(cal_dock, createCampaignDock());
  fom_dock->raise();
  cal_dock->raise();
  resizeDocks({fom_dock}, {foms->minimumSizeHint().width()}, Qt::Horizontal);  // no wider
  resizeDocks({cal_dock}, {240}, Qt::Vertical);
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
  connect(series_, &widgets::TimeSeriesView::intervalClicked, this, &MainWindow::onIntervalClicked);
  connect(series_, &widgets::TimeSeriesView::cursorMoved, this, &MainWindow::onCursorTime);
  connect(series_, &widgets::TimeSeriesView::timeRangeChanged, this,
          [this] { preview_timer_->start(); });
  connect(map_, &widgets::TrackMapView::lassoSelected, this, &MainWindow::onLasso);
  connectCleaning();
  connectTargets();

  connect(fom_list_, &widgets::FomListWidget::useToggled, document_, &SurveyDocument::setFomUsed);
  connect(fom_list_, &widgets::FomListWidget::removeRequested, document_,
          &SurveyDocument::removeFom);
  connect(fom_list_, &widgets::FomListWidget::currentFomChanged, this, [this](int index) {
    const auto& foms = document_->foms();
    if (index >= 0 && index < static_cast<int>(foms.size())) {
      const auto& iv = foms[static_cast<std::size_t>(index)].interval;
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
          [this](const crossovers::Crossing& c) {
            onCrossoverActivated(c.time_a_s, c.lat_deg, c.lon_deg);
          });

  connect(map_, &widgets::TrackMapView::colourChannelChanged, this, [this](const QString& name) {
    const int index = colour_combo_->findData(name);
    if (index >= 0 && index != colour_combo_->currentIndex()) colour_combo_->setCurrentIndex(index);
    colour3D();
  });
  for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_}) {
    connect(
        m, &widgets::TrackMapView::cursorMoved, this,
        [this, m](double east_m, double north_m, double lat_deg, double lon_deg) {
          const QString values = m->valueReadout(east_m, north_m);
          const QString where = widgets::TrackMapView::coordinateText(lat_deg, lon_deg);
          status_cursor_->setText(values.isEmpty() ? where : tr("%1  |  %2").arg(where, values));
        });
    connect(m, &widgets::TrackMapView::cursorLeft, status_cursor_, &QLabel::clear);
  }
}

void MainWindow::onRangeSelected(double start_s, double end_s) {
  if (!document_->dive() || addTimeMask(start_s, end_s)) return;
  QString refusal;
  if (!document_->addFoms({{start_s, end_s}}, widgets::FomOrigin::Picked, true, &refusal)) {
    statusBar()->showMessage(refusal, 15000);
    return;
  }
  statusBar()->showMessage(tr("FoM added (%1 s); Ctrl+Z undoes").arg(end_s - start_s, 0, 'f', 0),
                           5000);
}

void MainWindow::onLasso(const std::vector<std::size_t>& samples) {
  const auto log = document_->log();
  if (addLassoMask()) return;
  actions_.lasso->setChecked(false);
  if (!log || samples.empty()) return;
  // The manoeuvre is the longest run of consecutive samples inside the lasso (the track may
  // pass through the area again later).
  std::size_t best_first = samples.front(), best_last = samples.front(), first = samples.front();
  for (std::size_t k = 1; k <= samples.size(); ++k) {
    const bool breaks =
        k == samples.size() || log->time_s[samples[k]] - log->time_s[samples[k - 1]] > 2.0;
    if (!breaks) continue;
    const std::size_t last = samples[k - 1];
    if (log->time_s[last] - log->time_s[first] > log->time_s[best_last] - log->time_s[best_first]) {
      best_first = first;
      best_last = last;
    }
    if (k < samples.size()) first = samples[k];
  }
  QString refusal;
  if (document_->addFoms({{log->time_s[best_first], log->time_s[best_last]}},
                         widgets::FomOrigin::Lasso, true, &refusal))
    statusBar()->showMessage(tr("FoM added from the lasso"), 5000);
  else
    statusBar()->showMessage(refusal, 15000);
}

void MainWindow::onCursorTime(double time_s) {
  const auto log = document_->log();
  if (!log || !log->hasPosition() || log->time_s.empty()) return;
  const auto it = std::lower_bound(log->time_s.begin(), log->time_s.end(), time_s);
  const std::size_t i = std::min<std::size_t>(it - log->time_s.begin(), log->size() - 1);
  for (widgets::TrackMapView* m : {map_, raw_map_, cal_map_})
    m->setMarker(log->lat_deg[i], log->lon_deg[i]);
}

void MainWindow::onCrossoverActivated(double time_s, double lat_deg, double lon_deg) {
  map_tabs_->setCurrentWidget(map_);
  map_->centreOn(lat_deg, lon_deg);
  map_->setMarker(lat_deg, lon_deg);
  series_->centreOn(time_s);
  series_->setCursorTime(time_s);
}

}  // namespace auvmag::workstation
