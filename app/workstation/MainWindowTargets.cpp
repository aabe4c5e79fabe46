// The Targets dock: detection on a worker, the verdicts through the document's undo stack, the
// targets on the map (numbered, coloured by verdict; a click selects), and the selected
// target's observed vs modelled anomaly along its lines.

#include <QAction>
#include <QDockWidget>
#include <QPushButton>
#include <QStatusBar>
#include <QTabWidget>
#include <algorithm>
#include <cmath>

#include "MainWindow.hpp"
#include "common/progress.hpp"
#include "gridding/utm.hpp"
#include "map/TrackMapView.hpp"
#include "pipeline/targets.hpp"
#include "plots/TimeSeriesView.hpp"
#include "targets/TargetProfilePlot.hpp"
#include "targets/TargetProfiles.hpp"
#include "targets/TargetReviewWidget.hpp"
#include "targets/TargetSettingsBox.hpp"
#include "targets/TargetTableModel.hpp"

namespace auvmag::workstation {
namespace {

using widgets::TargetTableModel;

constexpr double kTargetView_m = 120;

gridding::UtmZone zoneOf(const gridding::Grid& grid) { return {grid.utm_zone, grid.northern}; }

std::array<double, 3> rgb(const QColor& c) { return {c.redF(), c.greenF(), c.blueF()}; }

QString metres(double v) {
  return std::isfinite(v) ? QString::number(v, 'f', 2) : QStringLiteral("—");
}

}  // namespace

QDockWidget* MainWindow::createTargetsDock() {
  target_view_ = new widgets::TargetReviewWidget(this);
  target_view_->setObjectName(QStringLiteral("targetReview"));
  auto* dock = new QDockWidget(tr("Targets"), this);
  dock->setObjectName(QStringLiteral("targetsDock"));
  dock->setWidget(target_view_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  return dock;
}

void MainWindow::connectTargets() {
  connect(document_, &SurveyDocument::targetsChanged, this, &MainWindow::showTargets);
  connect(target_view_, &widgets::TargetReviewWidget::detectRequested, this,
          &MainWindow::detectTargets);
  connect(target_view_->settingsBox(), &widgets::TargetSettingsBox::changed, this,
          &MainWindow::pushSettings);
  connect(target_view_, &widgets::TargetReviewWidget::currentTargetChanged, this,
          &MainWindow::onTargetSelected);
  connect(target_view_, &widgets::TargetReviewWidget::reviewRequested, document_,
          &SurveyDocument::setTargetReview);
  connect(target_view_, &widgets::TargetReviewWidget::commentRequested, document_,
          &SurveyDocument::setTargetComment);
  connect(map_, &widgets::TrackMapView::pickClicked, target_view_,
          &widgets::TargetReviewWidget::selectTarget);
  // The dock's button is the Survey menu's action: enabled with it.
  connect(actions_.targets, &QAction::changed, this,
          [this] { target_view_->detectButton()->setEnabled(actions_.targets->isEnabled()); });
  target_view_->detectButton()->setEnabled(actions_.targets->isEnabled());
}

void MainWindow::detectTargets() {
  const auto processed = document_->processed();
  if (!processed) {
    statusBar()->showMessage(tr("Process the survey first"), 5000);
    return;
  }
  pushSettings();
  // Detected here, so `auvmag run` of the saved project lists them too.
  project::Project settings = document_->settings();
  if (!settings.target_detection.enabled) {
    settings.target_detection.enabled = true;
    document_->setSettings(settings);
  }
  auto outcome = std::make_shared<TargetOutcome>();
  outcome->processed = processed;
  outcome->grid = document_->grid();
  const bool grid_first = !outcome->grid;
  const project::ProjectStamps stamps = document_->stamps();
  const std::string grid_stamp =
      grid_first && processed->stamp_sha256 == stamps.of(project::Step::Processing).sha256
          ? stamps.of(project::Step::Grid).sha256
          : std::string();
  // targets.csv is saved with the project only when detected on the current grid.
  const std::vector<project::Step> current = document_->currentSteps();
  if (grid_first ? !grid_stamp.empty()
                 : std::count(current.begin(), current.end(), project::Step::Grid) > 0) {
    outcome->stamp_sha256 = stamps.of(project::Step::Targets).sha256;
    outcome->stamped_reviews = settings.target_detection.reviews;
  }
  const std::vector<io::Target> known = targets_;
  startJob(
      grid_first ? tr("Gridding and detecting targets") : tr("Detecting targets"),
      [outcome, settings, known, grid_first](const Progress& progress) {
        if (grid_first) {
          const Progress grid = stageProgress(&progress, 0, 0.4);
          outcome->grid =
              std::make_shared<gridding::Grid>(gridOf(*outcome->processed, settings, &grid));
        }
        const Progress detect = stageProgress(&progress, grid_first ? 0.4 : 0, 1);
        outcome->detection = targets::detectTargets(
            outcome->processed->processed.survey, *outcome->grid,
            pipeline::detectionOptions(settings.target_detection, settings.processing), known,
            &detect);
      },
      [this, outcome, grid_first, grid_stamp, field = QString::fromStdString(settings.grid.field)] {
        if (grid_first) {
          document_->setGrid(outcome->grid, field, grid_stamp);
          emit gridFinished();
        }
        document_->setTargetDetection(outcome);
        const auto& d = outcome->detection;
        statusBar()->showMessage(
            tr("%n target(s) detected above %1 nT/m", nullptr, static_cast<int>(d.targets.size()))
                .arg(d.threshold_nT_per_m, 0, 'f', 2),
            8000);
        emit targetsDetected();
      });
}

void MainWindow::showTargets() {
  const auto& outcome = document_->targetDetection();
  const std::vector<targets::Target>& list = document_->targets();
  QString summary;
  if (outcome) {
    const auto& d = outcome->detection;
    const auto count = [&list](targets::Review r) {
      return static_cast<int>(std::count_if(
          list.begin(), list.end(), [r](const targets::Target& t) { return t.review == r; }));
    };
    summary = tr("%n target(s) on %1 above %2 nT/m (noise %3 nT/m): %4 accepted, %5 rejected",
                 nullptr, static_cast<int>(list.size()))
                  .arg(QString::fromStdString(d.field))
                  .arg(d.threshold_nT_per_m, 0, 'f', 2)
                  .arg(d.noise_nT_per_m, 0, 'f', 3)
                  .arg(count(targets::Review::Accepted))
                  .arg(count(targets::Review::Rejected));
    if (!document_->unmatchedReviews().empty())
      summary += QLatin1Char(' ') + tr("%n saved verdict(s) match no target now.", nullptr,
                                       static_cast<int>(document_->unmatchedReviews().size()));
    for (const std::string& w : d.warnings)
      summary += QLatin1Char('\n') + tr("Warning: %1").arg(QString::fromStdString(w));
  }
  std::vector<widgets::MapPick> picks;
  for (const targets::Target& t : list) {
    widgets::MapPick pick{
        t.id, t.lat_deg, t.lon_deg, {}, rgb(TargetTableModel::reviewColour(t.review))};
    for (const auto& p : t.trace_m) {
      double lat = 0, lon = 0;
      gridding::fromUtm(zoneOf(*outcome->grid), p[0], p[1], lat, lon);
      pick.trace_deg.emplace_back(lat, lon);
    }
    picks.push_back(std::move(pick));
  }
  map_->setPicks(std::move(picks));
  target_view_->setTargets(list, summary);
}

void MainWindow::onTargetSelected(int id) {
  map_->setSelectedPick(id);
  showTargetProfile(id);
  const targets::Target* t = document_->target(id);
  if (!t) return;
  map_tabs_->setCurrentWidget(map_);
  // Close enough to tell the target's lines and its neighbours apart.
  map_->zoomTo(t->lat_deg, t->lon_deg, kTargetView_m);
  const auto& profiles = target_view_->plot()->profiles();
  if (profiles.empty()) return;
  // The time series at the pass closest to the target.
  const auto& first = profiles.front();
  const auto closest =
      std::min_element(first.distance_m.begin(), first.distance_m.end(),
                       [](double a, double b) { return std::abs(a) < std::abs(b); });
  const std::size_t sample =
      first.samples[static_cast<std::size_t>(closest - first.distance_m.begin())];
  const double time_s = document_->targetDetection()->processed->processed.survey.time_s[sample];
  series_->centreOn(time_s);
  series_->setCursorTime(time_s);
}

void MainWindow::showTargetProfile(int id) {
  const auto& outcome = document_->targetDetection();
  const targets::Target* t = document_->target(id);
  if (!outcome || !t) {
    target_view_->plot()->setProfiles({}, tr("Select a target to see its anomaly along its lines"));
    return;
  }
  const auto& d = outcome->detection;
  const auto k = static_cast<std::size_t>(t - document_->targets().data());
  std::vector<widgets::TargetProfile> profiles;
  if (k < d.samples.size())
    profiles =
        widgets::targetProfiles(outcome->processed->processed.survey, d.field, d.samples[k],
                                k < d.modelled_nT.size() ? d.modelled_nT[k] : std::vector<double>{},
                                *t, zoneOf(*outcome->grid));
  const QString title = std::isfinite(t->fit_rms_nT)
                            ? tr("Target %1: fit RMS %2 nT, σ_h %3 m, σ_depth %4 m")
                                  .arg(id)
                                  .arg(t->fit_rms_nT, 0, 'f', 2)
                                  .arg(metres(t->sigma_h_m), metres(t->sigma_depth_m))
                            : tr("Target %1 (%2): no dipole fitted")
                                  .arg(id)
                                  .arg(TargetTableModel::statusText(t->status));
  target_view_->plot()->setProfiles(std::move(profiles), title);
}

}  // namespace auvmag::workstation
