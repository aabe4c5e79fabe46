#include "plots/TimeSeriesView.hpp"

#include <QFontMetricsF>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "display/min_max_decimator.hpp"
#include "plots/TimeSeriesViewParts.hpp"

// The model of panels and series, the view range and the geometry; painting is in
// TimeSeriesViewPaint.cpp, mouse and keyboard in TimeSeriesViewInput.cpp.

namespace auvmag::widgets {

using display::medianInterval;
using display::MinMax;
using display::MinMaxDecimator;
using time_series_view::kMinSpan_s;
using time_series_view::kNaN;
namespace {

constexpr double kTopMargin_px = 6;
constexpr double kRightMargin_px = 12;
constexpr double kPanelGap_px = 10;
// Samples further apart than this many median intervals are not joined by a line.
constexpr double kGapIntervals = 5;

}  // namespace

TimeSeriesView::TimeSeriesView(QWidget* parent) : QWidget(parent), cursor_s_(kNaN) {
  setMouseTracking(true);
  setFocusPolicy(Qt::WheelFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

TimeSeriesView::~TimeSeriesView() = default;

QSize TimeSeriesView::sizeHint() const { return {900, 600}; }
QSize TimeSeriesView::minimumSizeHint() const { return {300, 160}; }

QColor TimeSeriesView::defaultColour(int index) {
  // Tableau 10: distinct and readable on white.
  static const QColor colours[] = {{31, 119, 180},  {214, 39, 40}, {44, 160, 44},   {255, 127, 14},
                                   {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                   {188, 189, 34},  {23, 190, 207}};
  const int n = static_cast<int>(std::size(colours));
  return colours[((index % n) + n) % n];
}

void TimeSeriesView::clear() {
  series_.clear();
  panels_.clear();
  range_set_ = false;
  drag_ = Drag::None;
  update();
}

int TimeSeriesView::addPanel(const QString& title, const QString& unit) {
  panels_.push_back({title, unit});
  update();
  return static_cast<int>(panels_.size()) - 1;
}

int TimeSeriesView::panelCount() const { return static_cast<int>(panels_.size()); }
int TimeSeriesView::seriesCount() const { return static_cast<int>(series_.size()); }

int TimeSeriesView::addSeries(int panel, const QString& name,
                              std::shared_ptr<const std::vector<double>> time_s,
                              std::shared_ptr<const std::vector<double>> values,
                              const QColor& colour) {
  if (panel < 0 || panel >= panelCount())
    throw std::invalid_argument("TimeSeriesView::addSeries: no panel " + std::to_string(panel));
  if (!time_s || !values || time_s->size() != values->size())
    throw std::invalid_argument("TimeSeriesView::addSeries: series '" + name.toStdString() +
                                "' needs times and values of the same length");
  for (std::size_t i = 1; i < time_s->size(); ++i)
    if (!((*time_s)[i] > (*time_s)[i - 1]))
      throw std::invalid_argument("TimeSeriesView::addSeries: times of series '" +
                                  name.toStdString() + "' do not strictly increase at sample " +
                                  std::to_string(i));
  if (!time_s->empty() && !std::isfinite(time_s->front() + time_s->back()))
    throw std::invalid_argument("TimeSeriesView::addSeries: non-finite time in series '" +
                                name.toStdString() + "'");

  Series s;
  s.panel = panel;
  s.name = name;
  s.colour = colour;
  // Series usually share one time vector: its median interval is computed once.
  const auto same_time = std::find_if(series_.begin(), series_.end(),
                                      [&](const Series& other) { return other.time_s == time_s; });
  if (same_time != series_.end()) {
    s.gap_s = same_time->gap_s;
  } else {
    const double median_s = medianInterval(*time_s);
    if (std::isfinite(median_s)) s.gap_s = kGapIntervals * median_s;
  }
  s.time_s = std::move(time_s);
  s.values = std::move(values);
  s.decimator = std::make_unique<MinMaxDecimator>(*s.values);
  series_.push_back(std::move(s));
  if (!range_set_) {
    const auto [t0, t1] = dataTimeRange();
    if (std::isfinite(t0)) setTimeRange(t0, t1);
  }
  update();
  return static_cast<int>(series_.size()) - 1;
}

void TimeSeriesView::setSeriesValues(int series,
                                     std::shared_ptr<const std::vector<double>> values) {
  if (series < 0 || series >= seriesCount())
    throw std::invalid_argument("TimeSeriesView::setSeriesValues: no series " +
                                std::to_string(series));
  Series& s = series_[static_cast<std::size_t>(series)];
  if (!values || values->size() != s.time_s->size())
    throw std::invalid_argument("TimeSeriesView::setSeriesValues: series '" + s.name.toStdString() +
                                "' needs " + std::to_string(s.time_s->size()) + " values");
  s.decimator = std::make_unique<MinMaxDecimator>(*values);
  s.values = std::move(values);
  s.cached_extents.clear();
  update();
}

std::shared_ptr<const std::vector<double>> TimeSeriesView::seriesValues(int series) const {
  if (series < 0 || series >= seriesCount()) return nullptr;
  return series_[static_cast<std::size_t>(series)].values;
}

bool TimeSeriesView::isSeriesVisible(int series) const {
  return series >= 0 && series < seriesCount() && series_[static_cast<std::size_t>(series)].visible;
}

void TimeSeriesView::setSeriesVisible(int series, bool visible) {
  if (series < 0 || series >= seriesCount()) return;
  series_[static_cast<std::size_t>(series)].visible = visible;
  update();
}

void TimeSeriesView::setTimeRange(double start_s, double end_s) {
  if (!std::isfinite(start_s) || !std::isfinite(end_s)) return;
  if (end_s < start_s) std::swap(start_s, end_s);
  if (end_s - start_s < kMinSpan_s) {
    const double mid_s = 0.5 * (start_s + end_s);
    start_s = mid_s - 0.5 * kMinSpan_s;
    end_s = mid_s + 0.5 * kMinSpan_s;
  }
  range_set_ = true;
  if (start_s == t0_s_ && end_s == t1_s_) return;
  t0_s_ = start_s;
  t1_s_ = end_s;
  update();
  emit timeRangeChanged(t0_s_, t1_s_);
}

std::pair<double, double> TimeSeriesView::timeRange() const { return {t0_s_, t1_s_}; }

std::pair<double, double> TimeSeriesView::dataTimeRange() const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : series_) {
    if (s.time_s->empty()) continue;
    lo = std::min(lo, s.time_s->front());
    hi = std::max(hi, s.time_s->back());
  }
  if (lo > hi) return {kNaN, kNaN};
  return {lo, hi};
}

void TimeSeriesView::resetView() {
  for (Panel& p : panels_) p.fixed_lo = p.fixed_hi = kNaN;
  const auto [t0, t1] = dataTimeRange();
  if (std::isfinite(t0)) setTimeRange(t0, t1);
  update();
}

void TimeSeriesView::centreOn(double time_s) {
  const double half_s = 0.5 * (t1_s_ - t0_s_);
  setTimeRange(time_s - half_s, time_s + half_s);
}

void TimeSeriesView::setIntervals(std::vector<Interval> intervals) {
  intervals_ = std::move(intervals);
  update();
}

const std::vector<TimeSeriesView::Interval>& TimeSeriesView::intervals() const {
  return intervals_;
}

void TimeSeriesView::setCursorTime(double time_s) {
  cursor_s_ = time_s;
  update();
}

double TimeSeriesView::cursorTime() const { return cursor_s_; }

// ---- geometry --------------------------------------------------------------------------------

double TimeSeriesView::plotLeft() const {
  const QFontMetricsF fm(font());
  // Room for the rotated title, the widest usual tick label and the tick marks.
  return std::ceil(fm.height() + fm.horizontalAdvance(QStringLiteral("-00000.00")) + 14);
}

double TimeSeriesView::plotWidth() const {
  return std::max(1.0, width() - plotLeft() - kRightMargin_px);
}

QRectF TimeSeriesView::timeAxisRect() const {
  const QFontMetricsF fm(font());
  const double axis_h = std::ceil(2 * fm.height() + 10);
  return {plotLeft(), height() - axis_h, plotWidth(), axis_h};
}

QRectF TimeSeriesView::panelRect(int panel) const {
  if (panel < 0 || panel >= panelCount()) return {};
  const int n = panelCount();
  const double total_h = timeAxisRect().top() - kTopMargin_px - kPanelGap_px * (n - 1);
  const double h = std::max(1.0, std::floor(total_h / n));
  return {plotLeft(), kTopMargin_px + panel * (h + kPanelGap_px), plotWidth(), h};
}

double TimeSeriesView::xForTime(double time_s) const {
  return plotLeft() + (time_s - t0_s_) / (t1_s_ - t0_s_) * plotWidth();
}

double TimeSeriesView::timeAtX(double x) const {
  return t0_s_ + (x - plotLeft()) / plotWidth() * (t1_s_ - t0_s_);
}

int TimeSeriesView::panelAt(const QPointF& position) const {
  for (int p = 0; p < panelCount(); ++p) {
    const QRectF r = panelRect(p);
    if (position.y() >= r.top() && position.y() < r.bottom() + kPanelGap_px) return p;
  }
  return -1;
}

std::pair<double, double> TimeSeriesView::autoRange(int panel) const {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : series_) {
    if (s.panel != panel || !s.visible) continue;
    const auto [begin, end] = s.indexRange(t0_s_, t1_s_);
    const MinMax mm = s.decimator->range(begin, end);
    if (mm.count == 0) continue;
    lo = std::min(lo, mm.min);
    hi = std::max(hi, mm.max);
  }
  if (lo > hi) return {0.0, 1.0};
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) return {lo - 0.5, hi + 0.5};
  const double margin = 0.05 * (hi - lo);
  return {lo - margin, hi + margin};
}

std::pair<double, double> TimeSeriesView::valueRange(int panel) const {
  if (panel < 0 || panel >= panelCount()) return {kNaN, kNaN};
  const Panel& p = panels_[static_cast<std::size_t>(panel)];
  if (std::isfinite(p.fixed_lo) && std::isfinite(p.fixed_hi)) return {p.fixed_lo, p.fixed_hi};
  return autoRange(panel);
}

void TimeSeriesView::setValueRange(int panel, double lo, double hi) {
  if (panel < 0 || panel >= panelCount()) return;
  Panel& p = panels_[static_cast<std::size_t>(panel)];
  if (std::isfinite(lo) && std::isfinite(hi) && hi > lo) {
    p.fixed_lo = lo;
    p.fixed_hi = hi;
  } else {
    p.fixed_lo = p.fixed_hi = kNaN;
  }
  update();
}

double TimeSeriesView::yForValue(int panel, double value) const {
  const QRectF r = panelRect(panel);
  const auto [lo, hi] = valueRange(panel);
  return r.bottom() - (value - lo) / (hi - lo) * r.height();
}

}  // namespace auvmag::widgets
