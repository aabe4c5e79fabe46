#include <QLabel>
#include <QLocale>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "calibration/FomQualityWidget.hpp"
#include "common/error.hpp"
#include "crossovers/CrossoverReviewWidget.hpp"
#include "levelling/levelling.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "plots/LogChannels.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/LevellingSettingsBox.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "processing/butterworth.hpp"
#include "render/SeriesPalette.hpp"
#include "summary/LogSummaryWidget.hpp"

namespace auvmag::workstation {
namespace {

using Series = std::shared_ptr<const std::vector<double>>;
using widgets::seriesColour;
using widgets::SeriesRole;

/// A channel of the dive sharing the dive's lifetime (no copy); null when absent.
Series channel(const std::shared_ptr<const LoadedDive>& dive, const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return Series(dive, &v);
}

/// Depth + altitude, so the depth panel shows the vehicle above the seabed; null without both.
Series seabedDepth(const io::DiveLog& l) {
  if (l.depth_m.empty() || l.altitude_m.empty()) return nullptr;
  auto seabed = std::make_shared<std::vector<double>>(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) (*seabed)[i] = l.depth_m[i] + l.altitude_m[i];
  return seabed;
}

}  // namespace

void MainWindow::showDive() {
  const auto dive = document_->dive();
  const auto log = document_->log();
  series_tmi_cal_ = series_residual_cal_ = series_preview_ = series_anomaly_ = -1;
  panel_anomaly_ = panel_cleaning_ = series_before_ = series_after_ = -1;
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
  const QString ref_name =
      dive->reference == calibration::Reference::Igrf ? tr("IGRF-14") : tr("f_ref");
  panel_total_ = series_->addPanel(tr("TMI"), tr("nT"));
  series_->addSeries(panel_total_, tr("raw TMI"), time, dive->tmi_raw_nT,
                     seriesColour(SeriesRole::Raw));
  if (dive->reference_nT) {
    series_->addSeries(panel_total_, ref_name, time, dive->reference_nT,
                       seriesColour(SeriesRole::Reference));
    panel_residual_ = series_->addPanel(tr("F − ref."), tr("nT"));
    series_->addSeries(panel_residual_, tr("raw − %1").arg(ref_name), time, dive->residual_raw_nT,
                       seriesColour(SeriesRole::Raw));
  } else {
    panel_residual_ = -1;
  }
  if (const Series heading = channel(dive, l.heading_deg)) {
    series_->addSeries(series_->addPanel(tr("Heading"), tr("°")), tr("heading"), time, heading,
                       seriesColour(SeriesRole::Heading));
  }
  if (!l.pitch_deg.empty() || !l.roll_deg.empty()) {
    const int panel = series_->addPanel(tr("Attitude"), tr("°"));
    if (const Series s = channel(dive, l.pitch_deg))
      series_->addSeries(panel, tr("pitch"), time, s, seriesColour(SeriesRole::Pitch));
    if (const Series s = channel(dive, l.roll_deg))
      series_->addSeries(panel, tr("roll"), time, s, seriesColour(SeriesRole::Roll));
  }
  if (const Series depth = channel(dive, l.depth_m)) {
    const int panel = series_->addPanel(tr("Depth"), tr("m"));
    series_->setPanelInverted(panel, true);
    series_->addSeries(panel, tr("depth"), time, depth, seriesColour(SeriesRole::Depth));
    if (const Series seabed = seabedDepth(l))
      series_->addSeries(panel, tr("seabed (depth + altitude)"), time, seabed,
                         seriesColour(SeriesRole::Seabed));
  }
  widgets::offerLogChannels(*series_, log);
  series_->resetView();
  process_options_->setSampleRate(io::summarize(l).rate_Hz);
  status_samples_->setText(
      tr("%1 samples").arg(QLocale().toString(static_cast<qulonglong>(l.size()))));
  updateTitle();
  updateActions();
}

void MainWindow::showFoms() {
  const auto& foms = document_->foms();
  fom_list_->setFoms(foms);
  // The detail follows the list's selection, which setFoms keeps on the same FoM or moves to
  // its neighbour when it was removed: never a FoM no longer listed.
  const int current = fom_list_->currentFom();
  if (current < 0 || !foms[static_cast<std::size_t>(current)].has_quality)
    fom_quality_->clear();
  else
    fom_quality_->setQuality(foms[static_cast<std::size_t>(current)].quality);
  updateBands();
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
  calibration_view_->setResult(cal->result, cal->foms, cal->reference, cal->fom_ids);
  const Series time(dive, &dive->log.time_s);
  if (series_tmi_cal_ < 0) {
    series_tmi_cal_ = series_->addSeries(panel_total_, tr("calibrated TMI"), time, cal->tmi_cal_nT,
                                         seriesColour(SeriesRole::Calibrated));
  } else {
    series_->setSeriesValues(series_tmi_cal_, cal->tmi_cal_nT);
    series_->setSeriesVisible(series_tmi_cal_, true);
  }
  if (cal->residual_cal_nT && panel_residual_ >= 0) {
    const Series& residual = cal->residual_cal_nT;
    if (series_residual_cal_ < 0) {
      series_residual_cal_ = series_->addSeries(panel_residual_, tr("calibrated"), time, residual,
                                                seriesColour(SeriesRole::Calibrated));
      series_preview_ =
          series_->addSeries(panel_residual_, tr("filtered preview"), time,
                             std::make_shared<const std::vector<double>>(dive->log.size(), NAN),
                             seriesColour(SeriesRole::FilteredPreview));
    } else {
      series_->setSeriesValues(series_residual_cal_, residual);
      series_->setSeriesVisible(series_residual_cal_, true);
    }
  }
  markSideViewsStale();
  map_->setExtraChannel(QStringLiteral("tmi_cal"), tr("nT"), cal->tmi_cal_nT);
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
  const double pad_s = std::max(20.0, 10.0 / options.filter.lowpass_Hz);
  const std::size_t begin = std::lower_bound(t.begin(), t.end(), t0 - pad_s) - t.begin();
  const std::size_t end = std::upper_bound(t.begin(), t.end(), t1 + pad_s) - t.begin();
  auto preview = std::make_shared<std::vector<double>>(t.size(), NAN);
  if (end > begin + 16) {
    const std::vector<double> time(t.begin() + begin, t.begin() + end);
    const std::vector<double> cal_part(cal->tmi_cal_nT->begin() + begin,
                                       cal->tmi_cal_nT->begin() + end);
    try {
      const std::vector<double> filtered =
          processing::lowPassSegments(time, cal_part, options.filter);
      for (std::size_t i = begin; i < end; ++i)
        (*preview)[i] = filtered[i - begin] - (*dive->reference_nT)[i];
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
    crossover_view_->setWarnings({});
    map_->clearCrossovers();
    showCleaning();
    updateActions();
    return;
  }
  const auto& survey = processed->processed.survey;
  process_options_->levellingBox()->setProfiles(survey.line_names);
  crossover_view_->setResults(processed->crossovers.tables);
  QStringList warnings;
  for (const std::string& w : processed->levelling_warnings) warnings << QString::fromStdString(w);
  crossover_view_->setWarnings(warnings);
  for (const char* f : {"tmi_filt", "anomaly", levelling::kLevelledField}) {
    const auto& names = survey.field_names;
    if (std::find(names.begin(), names.end(), f) == names.end()) continue;
    map_->setExtraChannel(QString::fromLatin1(f), tr("nT"), Series(processed, &survey.field(f)));
  }
  map_->setColourChannel(QStringLiteral("anomaly"));
  if (const auto* anomaly = processed->crossovers.find("anomaly"))
    map_->setCrossovers(anomaly->result);
  const Series time(dive, &dive->log.time_s);
  const Series anomaly(processed, &survey.field("anomaly"));
  if (panel_anomaly_ < 0) {
    panel_anomaly_ = series_->addPanel(tr("Anomaly"), tr("nT"));
    series_->setPanelEmptyText(panel_anomaly_,
                               tr("No anomaly here: only the survey lines are processed"));
    series_anomaly_ = series_->addSeries(panel_anomaly_, tr("anomaly"), time, anomaly,
                                         seriesColour(SeriesRole::Calibrated));
  } else {
    series_->setSeriesValues(series_anomaly_, anomaly);
  }
  showCleanedSeries();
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
      raw_map_->setExtraChannel(QStringLiteral("anomaly_raw"), tr("nT"),
                                Series(processed, &processed->anomaly_raw_nT));
      raw_map_->setColourChannel(QStringLiteral("anomaly_raw"));
      cal_map_->setExtraChannel(QStringLiteral("anomaly"), tr("nT"),
                                Series(processed, &processed->processed.survey.field("anomaly")));
      cal_map_->setColourChannel(QStringLiteral("anomaly"));
      if (const auto* raw = processed->crossovers.find("tmi_raw"))
        raw_map_->setCrossovers(raw->result);
      if (const auto* anomaly = processed->crossovers.find("anomaly"))
        cal_map_->setCrossovers(anomaly->result);
    } else if (dive && dive->residual_raw_nT) {
      raw_map_->setExtraChannel(QStringLiteral("residual_raw"), tr("nT"), dive->residual_raw_nT);
      raw_map_->setColourChannel(QStringLiteral("residual_raw"));
      if (cal && cal->residual_cal_nT) {
        cal_map_->setExtraChannel(QStringLiteral("residual_cal"), tr("nT"), cal->residual_cal_nT);
        cal_map_->setColourChannel(QStringLiteral("residual_cal"));
      }
    }
    // The calibrated pane is the narrower (it holds the pair's legend): fitted there, the
    // shared camera shows the whole track in both.
    cal_map_->resetCamera();
  }
  if (view3d_stale_ && current == view_3d_) {
    view3d_stale_ = false;
    view_3d_->setLog(document_->log());
    colour3D();
  }
}

// The 3D track takes the 2D map's colours: its field, scale and legend title.
void MainWindow::colour3D() {
  if (map_tabs_->currentWidget() != view_3d_ || view3d_stale_) return;
  view_3d_->setColouring(map_->colourValues(), map_->trackScale(), map_->trackLegendTitle());
}

void MainWindow::showGrid() {
  const auto grid = document_->grid();
  map_->setGrid(grid, document_->gridField(), tr("nT"));
  if (grid) map_tabs_->setCurrentWidget(map_);
  updateActions();
}

void MainWindow::updateTitle() {
  QString name =
      document_->projectPath().isEmpty()
          ? (document_->dive() ? displayNames(toQStringList(document_->dive()->paths)) : QString())
          : QFileInfo(document_->projectPath()).fileName();
  setWindowTitle(name.isEmpty() ? tr("auvmag workstation[*]")
                                : tr("%1[*] — auvmag workstation").arg(name));
  setWindowModified(document_->isModified());
}

}  // namespace auvmag::workstation
