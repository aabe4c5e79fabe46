// The cleaning in the window: masks drawn on the time series (the mask tool) and on the map
// (the area lasso) or given as a value range, listed in the Cleaning dock; the spikes of the
// last processing as rings on the Cleaning panel, a click keeping one, Ctrl+click marking
// one; and that panel's before/after of tmi_cal. Every edit goes through the document's
// undo stack and stales the processing as any processing setting does.

#include <QDockWidget>
#include <QPushButton>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "MainWindow.hpp"
#include "common/error.hpp"
#include "io/log_channels.hpp"
#include "map/TrackMapView.hpp"
#include "plots/TimeSeriesView.hpp"
#include "processing/CleaningSettingsBox.hpp"
#include "processing/MaskListWidget.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "processing/RangeMaskDialog.hpp"
#include "render/SeriesPalette.hpp"

namespace auvmag::workstation {
namespace {

using Series = std::shared_ptr<const std::vector<double>>;

const QColor kMaskBand(96, 96, 104, 70);
// Grey under the cleaned trace: what cleaning took away stands out from it.
const QColor kBeforeCleaning(150, 150, 150);

/// The sample nearest to `time_s` (the log's times increase).
std::size_t nearestSample(const std::vector<double>& t, double time_s) {
  const auto it = std::lower_bound(t.begin(), t.end(), time_s);
  std::size_t i = static_cast<std::size_t>(it - t.begin());
  if (i >= t.size()) return t.size() - 1;
  if (i > 0 && time_s - t[i - 1] < t[i] - time_s) --i;
  return i;
}

/// The lasso's vertices without the repeats a drag leaves (a pause, the closing point).
std::vector<std::pair<double, double>> distinctVertices(
    const std::vector<std::pair<double, double>>& vertices) {
  constexpr double kSame_deg = 1e-10;
  const auto same = [](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    return std::abs(a.first - b.first) < kSame_deg && std::abs(a.second - b.second) < kSame_deg;
  };
  std::vector<std::pair<double, double>> out;
  for (const auto& v : vertices)
    if (out.empty() || !same(out.back(), v)) out.push_back(v);
  while (out.size() > 1 && same(out.front(), out.back())) out.pop_back();
  return out;
}

bool sameMask(const cleaning::Mask& a, const cleaning::Mask& b) {
  return a.kind == b.kind && a.start_s == b.start_s && a.end_s == b.end_s &&
         a.polygon_deg == b.polygon_deg && a.channel == b.channel && a.min == b.min &&
         a.max == b.max;
}

}  // namespace

// What the masks cover now, on the log as read (the processing applies them after the lag):
// the map greys the track as soon as a mask is drawn. Each mask's samples are kept, so an
// edit computes only the mask it adds or changes (a lasso over a day-long dive takes ~0.1 s).
const std::vector<bool>& MainWindow::maskedSamples() {
  const auto dive = document_->dive();
  const auto& masks = document_->cleaning().masks;
  if (dive.get() != masked_dive_) {
    masked_of_.clear();
    masked_each_.clear();
    masked_dive_ = dive.get();
  }
  cleaning::ChainFields chain;
  if (dive) chain.emplace_back("tmi_raw", dive->tmi_raw_nT.get());
  if (const auto cal = document_->calibration())
    chain.emplace_back("tmi_cal", cal->tmi_cal_nT.get());
  std::vector<cleaning::Mask> of;
  std::vector<std::vector<bool>> each;
  for (const cleaning::Mask& m : masks) {
    const auto known = std::find_if(masked_of_.begin(), masked_of_.end(),
                                    [&](const cleaning::Mask& k) { return sameMask(k, m); });
    std::vector<bool> inside;
    if (known != masked_of_.end()) {
      inside = std::move(masked_each_[static_cast<std::size_t>(known - masked_of_.begin())]);
    } else if (dive) {
      try {
        inside = cleaning::maskSamples(m, dive->log, chain);
      } catch (const Error& e) {
        statusBar()->showMessage(QString::fromUtf8(e.what()), 10000);
      }
    }
    of.push_back(m);
    each.push_back(std::move(inside));
  }
  masked_of_ = std::move(of);
  masked_each_ = std::move(each);
  masked_.assign(dive && !masks.empty() ? dive->log.size() : 0, false);
  for (const std::vector<bool>& inside : masked_each_)
    for (std::size_t i = 0; i < inside.size() && i < masked_.size(); ++i)
      if (inside[i]) masked_[i] = true;
  return masked_;
}

QDockWidget* MainWindow::createCleaningDock() {
  mask_list_ = new widgets::MaskListWidget(this);
  auto* dock = new QDockWidget(tr("Cleaning"), this);
  dock->setObjectName(QStringLiteral("cleaningDock"));
  dock->setWidget(mask_list_);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  return dock;
}

void MainWindow::connectCleaning() {
  connect(document_, &SurveyDocument::cleaningChanged, this, &MainWindow::showCleaning);
  connect(mask_list_, &widgets::MaskListWidget::timeToolToggled, series_,
          &widgets::TimeSeriesView::setDragSelects);
  connect(mask_list_, &widgets::MaskListWidget::lassoToolToggled, this, [this](bool on) {
    if (on) actions_.lasso->setChecked(false);
    map_->setLassoMode(on || actions_.lasso->isChecked());
    if (on) map_tabs_->setCurrentWidget(map_);
  });
  connect(actions_.lasso, &QAction::toggled, this, [this](bool on) {
    if (on) mask_list_->lassoToolButton()->setChecked(false);
  });
  connect(map_, &widgets::TrackMapView::lassoPolygon, this,
          [this](std::vector<std::pair<double, double>> vertices) {
            last_lasso_deg_ = std::move(vertices);
          });
  connect(mask_list_, &widgets::MaskListWidget::rangeMaskRequested, this,
          &MainWindow::openRangeMaskDialog);
  connect(mask_list_, &widgets::MaskListWidget::removeRequested, document_,
          &SurveyDocument::removeMask);
  // Queued: the table's item that reports the edit is rebuilt by the change it causes.
  connect(mask_list_, &widgets::MaskListWidget::reasonEdited, document_,
          &SurveyDocument::setMaskReason, Qt::QueuedConnection);
  connect(mask_list_, &widgets::MaskListWidget::maskActivated, this, [this](int index) {
    const auto& masks = document_->cleaning().masks;
    if (index < 0 || index >= static_cast<int>(masks.size())) return;
    const cleaning::Mask& m = masks[static_cast<std::size_t>(index)];
    if (m.kind == cleaning::MaskKind::Time) {
      const double margin = std::max(10.0, 0.15 * (m.end_s - m.start_s));
      series_->setTimeRange(m.start_s - margin, m.end_s + margin);
    }
    updateBands();
  });
  connect(series_, &widgets::TimeSeriesView::markerClicked, this, [this](int index) {
    const auto log = document_->log();
    if (!log || index < 0 || index >= static_cast<int>(spike_samples_.size())) return;
    document_->toggleSpike(log->time_s[spike_samples_[static_cast<std::size_t>(index)]]);
  });
  connect(series_, &widgets::TimeSeriesView::markRequested, this, [this](double time_s) {
    const auto log = document_->log();
    if (!log || log->time_s.empty()) return;
    document_->markSpike(log->time_s[nearestSample(log->time_s, time_s)]);
  });
}

bool MainWindow::addTimeMask(double start_s, double end_s) {
  if (!mask_list_->timeToolButton()->isChecked()) return false;
  cleaning::Mask mask;
  mask.kind = cleaning::MaskKind::Time;
  mask.start_s = start_s;
  mask.end_s = end_s;
  document_->addMask(mask);
  mask_list_->editReason(static_cast<int>(document_->cleaning().masks.size()) - 1);
  statusBar()->showMessage(
      tr("Time mask added (%1 s): type its reason in the Cleaning list; Ctrl+Z undoes")
          .arg(end_s - start_s, 0, 'f', 1),
      8000);
  return true;
}

bool MainWindow::addLassoMask() {
  if (!mask_list_->lassoToolButton()->isChecked()) return false;
  mask_list_->lassoToolButton()->setChecked(false);
  cleaning::Mask mask;
  mask.kind = cleaning::MaskKind::Polygon;
  mask.polygon_deg = distinctVertices(last_lasso_deg_);
  if (mask.polygon_deg.size() < 3) {
    statusBar()->showMessage(tr("An area mask needs at least three corners: not added"), 8000);
    return true;
  }
  document_->addMask(mask);
  mask_list_->editReason(static_cast<int>(document_->cleaning().masks.size()) - 1);
  statusBar()->showMessage(tr("Area mask added: type its reason in the Cleaning list"), 8000);
  return true;
}

void MainWindow::openRangeMaskDialog() {
  const auto log = document_->log();
  if (!log) return;
  QStringList channels{QStringLiteral("tmi_raw"), QStringLiteral("tmi_cal")};
  for (const io::ChannelInfo& c : io::numericChannels(*log))
    channels << QString::fromStdString(c.name);
  auto* dialog = new widgets::RangeMaskDialog(channels, SurveyDocument::defaultMaskReason(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setObjectName(QStringLiteral("rangeMaskDialog"));
  connect(dialog, &QDialog::accepted, this, [this, dialog] { document_->addMask(dialog->mask()); });
  dialog->open();
}

void MainWindow::updateBands() {
  const auto& foms = document_->foms();
  const int current = fom_list_->currentFom();
  std::vector<widgets::TimeSeriesView::Interval> bands;
  for (std::size_t i = 0; i < foms.size(); ++i) {
    widgets::TimeSeriesView::Interval band;
    band.start_s = foms[i].interval.start_s;
    band.end_s = foms[i].interval.end_s;
    band.colour = foms[i].used ? QColor(46, 160, 67, 60) : QColor(128, 128, 128, 50);
    band.label = tr("FoM %1").arg(foms[i].id);
    band.selected = static_cast<int>(i) == current;
    bands.push_back(band);
  }
  const auto& masks = document_->cleaning().masks;
  for (std::size_t k = 0; k < masks.size(); ++k) {
    if (masks[k].kind != cleaning::MaskKind::Time) continue;
    widgets::TimeSeriesView::Interval band;
    band.start_s = masks[k].start_s;
    band.end_s = masks[k].end_s;
    band.colour = kMaskBand;
    band.hatched = true;
    band.label = QString::fromStdString(masks[k].reason);
    band.selected = static_cast<int>(k) == mask_list_->currentMask();
    bands.push_back(band);
  }
  series_->setIntervals(std::move(bands));
}

void MainWindow::onIntervalClicked(int index) {
  const int foms = static_cast<int>(document_->foms().size());
  if (index < foms) {
    fom_list_->setCurrentFom(index);
    return;
  }
  // The bands after the FoMs are the time masks, in the masks' order.
  const auto& masks = document_->cleaning().masks;
  int band = foms;
  for (std::size_t k = 0; k < masks.size(); ++k) {
    if (masks[k].kind != cleaning::MaskKind::Time) continue;
    if (band++ == index) mask_list_->setCurrentMask(static_cast<int>(k));
  }
}

void MainWindow::showCleaning() {
  const cleaning::CleaningSettings& c = document_->cleaning();
  const auto processed = document_->processed();
  const cleaning::CleaningReport* report =
      processed ? &processed->processed.report.cleaning : nullptr;
  mask_list_->setMasks(c.masks, report && report->masked_samples.size() == c.masks.size()
                                    ? report->masked_samples
                                    : std::vector<std::size_t>{});
  process_options_->cleaningBox()->setLagEstimate(
      report && c.lag.mode == cleaning::LagMode::Estimate ? &report->lag_estimate : nullptr);
  updateBands();
  showSpikes();
}

// The spikes of the last processing and the analyst's decisions since: a filled ring on a
// spike that is (or will be, at the next processing) flagged, an open one on a kept spike.
void MainWindow::showSpikes() {
  const auto log = document_->log();
  const auto processed = document_->processed();
  spike_samples_.clear();
  std::vector<bool> flagged;
  if (log && processed && !log->time_s.empty()) {
    const cleaning::CleaningSettings& c = document_->cleaning();
    const auto& flag = processed->processed.survey.flag;
    const bool flags_match = flag.size() == log->size();
    std::vector<std::size_t> samples;
    if (flags_match) {
      for (std::size_t i = 0; i < flag.size(); ++i)
        if (flag[i] & cleaning::kFlagSpike) samples.push_back(i);
    }
    for (const std::vector<double>* times : {&c.kept_spikes_s, &c.added_spikes_s})
      for (const double t : *times) samples.push_back(nearestSample(log->time_s, t));
    std::sort(samples.begin(), samples.end());
    samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
    const auto kept = [&](std::size_t i) {
      return std::any_of(c.kept_spikes_s.begin(), c.kept_spikes_s.end(),
                         [&](double t) { return nearestSample(log->time_s, t) == i; });
    };
    for (const std::size_t i : samples) {
      spike_samples_.push_back(i);
      flagged.push_back(!kept(i));
    }
  }
  std::vector<widgets::TimeSeriesView::Marker> markers;
  std::vector<std::size_t> flagged_samples;
  const Series before = series_before_ >= 0 ? series_->seriesValues(series_before_) : nullptr;
  for (std::size_t k = 0; k < spike_samples_.size(); ++k) {
    const std::size_t i = spike_samples_[k];
    if (flagged[k]) flagged_samples.push_back(i);
    if (before) markers.push_back({log->time_s[i], (*before)[i], static_cast<bool>(flagged[k])});
  }
  series_->setMarkers(before ? panel_cleaning_ : -1, std::move(markers));
  std::vector<std::vector<std::pair<double, double>>> polygons;
  for (const cleaning::Mask& m : document_->cleaning().masks)
    if (m.kind == cleaning::MaskKind::Polygon) polygons.push_back(m.polygon_deg);
  map_->setCleaningOverlay(std::move(polygons), maskedSamples(), flagged_samples);
  const cleaning::CleaningSettings& c = document_->cleaning();
  mask_list_->setSpikeSummary(
      processed ? tr("Spikes: %1 flagged, %2 kept, %3 marked by the analyst. Click a ring on the "
                     "Cleaning panel to keep a spike or flag it again; Ctrl+click the trace to "
                     "mark one.")
                      .arg(flagged_samples.size())
                      .arg(c.kept_spikes_s.size())
                      .arg(c.added_spikes_s.size())
                : tr("Spikes show after processing."));
}

// tmi_cal as calibrated and as cleaned (spikes interpolated or left out, masks left out) in
// one panel, the spikes ringed on it.
void MainWindow::showCleanedSeries() {
  const auto processed = document_->processed();
  const auto dive = document_->dive();
  if (!processed || !dive) return;
  const auto& survey = processed->processed.survey;
  const Series time(dive, &dive->log.time_s);
  const Series before(processed, &survey.field("tmi_cal"));
  const Series after = processed->cleaned_nT.size() == dive->log.size()
                           ? Series(processed, &processed->cleaned_nT)
                           : Series(processed, &survey.field("tmi_cal"));
  if (panel_cleaning_ < 0) {
    panel_cleaning_ = series_->addPanel(tr("Cleaning: tmi_cal"), tr("nT"));
    series_before_ =
        series_->addSeries(panel_cleaning_, tr("as calibrated"), time, before, kBeforeCleaning);
    series_after_ = series_->addSeries(panel_cleaning_, tr("cleaned"), time, after,
                                       widgets::seriesColour(widgets::SeriesRole::Calibrated));
  } else {
    series_->setSeriesValues(series_before_, before);
    series_->setSeriesValues(series_after_, after);
  }
  showCleaning();
}

}  // namespace auvmag::workstation
