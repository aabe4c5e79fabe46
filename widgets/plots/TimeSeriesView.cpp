#include "plots/TimeSeriesView.hpp"

#include <QFontMetricsF>
#include <QMenu>
#include <QScrollBar>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "display/min_max_decimator.hpp"
#include "plots/TimeSeriesViewParts.hpp"

// The model of panels and series, the view range and the geometry; the layout of texts is in
// TimeSeriesViewLayout.cpp, painting in TimeSeriesViewPaint.cpp, mouse and keyboard in
// TimeSeriesViewInput.cpp, the channel menu in TimeSeriesViewChannels.cpp.

namespace auvmag::widgets {

using display::medianInterval;
using display::MinMax;
using display::MinMaxDecimator;
using time_series_view::kMinSpan_s;
using time_series_view::kNaN;
namespace {

constexpr double kTopMargin_px = 2;
constexpr double kRightMargin_px = 14;  // room for the panels' scroll bar
constexpr int kScrollBar_px = 12;
constexpr double kPanelGap_px = 6;
// Samples further apart than this many median intervals are not joined by a line.
constexpr double kGapIntervals = 5;

}  // namespace

TimeSeriesView::TimeSeriesView(QWidget* parent) : QWidget(parent), cursor_s_(kNaN) {
  setMouseTracking(true);
  setFocusPolicy(Qt::WheelFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  channel_menu_ = new QMenu(this);
  channel_menu_->setObjectName(QStringLiteral("timeSeriesChannelMenu"));
  connect(channel_menu_, &QMenu::aboutToShow, this,
          [this] { fillChannelMenu(*channel_menu_, -1); });
  channel_button_ = new QToolButton(this);
  channel_button_->setObjectName(QStringLiteral("timeSeriesChannelButton"));
  channel_button_->setText(tr("Channels"));
  channel_button_->setToolTip(tr("Show or hide panels, or add a panel for any channel of the log"));
  channel_button_->setPopupMode(QToolButton::InstantPopup);
  channel_button_->setMenu(channel_menu_);
  panel_scroll_ = new QScrollBar(Qt::Vertical, this);
  panel_scroll_->setObjectName(QStringLiteral("timeSeriesPanelScroll"));
  panel_scroll_->hide();
  connect(panel_scroll_, &QScrollBar::valueChanged, this, [this] { update(); });
  placeChannelButton();
}

TimeSeriesView::~TimeSeriesView() = default;

QSize TimeSeriesView::sizeHint() const { return {900, 600}; }
QSize TimeSeriesView::minimumSizeHint() const { return {300, 160}; }

void TimeSeriesView::clear() {
  series_.clear();
  panels_.clear();
  channel_choices_.clear();
  channel_time_s_.reset();
  channel_values_ = nullptr;
  markers_.clear();
  marker_panel_ = -1;
  updatePanelScroll();
  range_set_ = false;
  drag_ = Drag::None;
  update();
}

int TimeSeriesView::addPanel(const QString& title, const QString& unit) {
  Panel p;
  p.title = title;
  p.unit = unit;
  panels_.push_back(std::move(p));
  updatePanelScroll();
  update();
  return static_cast<int>(panels_.size()) - 1;
}

int TimeSeriesView::panelCount() const { return static_cast<int>(panels_.size()); }

int TimeSeriesView::firstVisiblePanel() const {
  const auto it =
      std::find_if(panels_.begin(), panels_.end(), [](const Panel& p) { return p.visible; });
  return it == panels_.end() ? -1 : static_cast<int>(it - panels_.begin());
}

int TimeSeriesView::visiblePanelCount() const {
  return static_cast<int>(
      std::count_if(panels_.begin(), panels_.end(), [](const Panel& p) { return p.visible; }));
}

void TimeSeriesView::setPanelVisible(int panel, bool visible) {
  if (panel < 0 || panel >= panelCount()) return;
  panels_[static_cast<std::size_t>(panel)].visible = visible;
  updatePanelScroll();
  update();
}

bool TimeSeriesView::isPanelVisible(int panel) const {
  return panel >= 0 && panel < panelCount() && panels_[static_cast<std::size_t>(panel)].visible;
}

void TimeSeriesView::setPanelInverted(int panel, bool inverted) {
  if (panel < 0 || panel >= panelCount()) return;
  panels_[static_cast<std::size_t>(panel)].inverted = inverted;
  update();
}

bool TimeSeriesView::isPanelInverted(int panel) const {
  return panel >= 0 && panel < panelCount() && panels_[static_cast<std::size_t>(panel)].inverted;
}

void TimeSeriesView::setPanelEmptyText(int panel, const QString& text) {
  if (panel < 0 || panel >= panelCount()) return;
  panels_[static_cast<std::size_t>(panel)].empty_text = text;
  update();
}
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

void TimeSeriesView::setMarkers(int panel, std::vector<Marker> markers) {
  marker_panel_ = panel;
  markers_ = panel >= 0 ? std::move(markers) : std::vector<Marker>{};
  update();
}

const std::vector<TimeSeriesView::Marker>& TimeSeriesView::markers() const { return markers_; }

int TimeSeriesView::markerPanel() const { return marker_panel_; }

QPointF TimeSeriesView::markerPosition(int index) const {
  if (index < 0 || index >= static_cast<int>(markers_.size()) || marker_panel_ < 0 ||
      !isPanelVisible(marker_panel_))
    return {};
  const Marker& m = markers_[static_cast<std::size_t>(index)];
  const QPointF p(xForTime(m.time_s), yForValue(marker_panel_, m.value));
  const QRectF plot = panelRect(marker_panel_);
  // Not on a panel scrolled out of view either.
  if (!std::isfinite(p.y()) || !plot.adjusted(-1, -1, 1, 1).contains(p) ||
      !panelsArea().contains(p))
    return {};
  return p;
}

void TimeSeriesView::setDragSelects(bool on) {
  drag_selects_ = on;
  setCursor(on ? Qt::IBeamCursor : Qt::ArrowCursor);
}

bool TimeSeriesView::dragSelects() const { return drag_selects_; }

void TimeSeriesView::setCursorTime(double time_s) {
  cursor_s_ = time_s;
  update();
}

double TimeSeriesView::cursorTime() const { return cursor_s_; }

// ---- geometry --------------------------------------------------------------------------------

double TimeSeriesView::plotLeft() const {
  const QFontMetricsF fm(font());
  // Room for the widest usual tick label and the tick marks (the titles are in the headers),
  // and for the Channels button below them.
  const double button_w = channel_button_ ? channel_button_->sizeHint().width() + 6 : 0;
  return std::ceil(std::max(fm.horizontalAdvance(QStringLiteral("-00000.00")) + 12, button_w));
}

double TimeSeriesView::headerHeight() const {
  return std::ceil(QFontMetricsF(font()).height() + 4);
}

double TimeSeriesView::minPlotHeight() const {
  // Room for four tick labels: an autoscaled range too short for four is widened to the next
  // labels (labelledRange), which over random ranges always gave four from this height.
  return std::ceil(4 * QFontMetricsF(font()).height());
}

QRectF TimeSeriesView::panelsArea() const {
  const double top = kTopMargin_px;
  return {0, top, static_cast<double>(width()), std::max(0.0, timeAxisRect().top() - top)};
}

int TimeSeriesView::scrollExcess() const {
  const int n = visiblePanelCount();
  const double needed = n * (headerHeight() + minPlotHeight()) + kPanelGap_px * std::max(0, n - 1);
  return std::max(0, static_cast<int>(std::ceil(needed - panelsArea().height())));
}

bool TimeSeriesView::panelsScroll() const { return scrollExcess() > 0; }

void TimeSeriesView::updatePanelScroll() {
  const QRectF area = panelsArea();
  const int excess = scrollExcess();
  panel_scroll_->setRange(0, excess);
  panel_scroll_->setPageStep(static_cast<int>(area.height()));
  panel_scroll_->setSingleStep(static_cast<int>(headerHeight() + minPlotHeight()) / 2);
  panel_scroll_->setGeometry(width() - kScrollBar_px - 1, static_cast<int>(area.top()),
                             kScrollBar_px, static_cast<int>(area.height()));
  panel_scroll_->setVisible(excess > 0);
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
  if (!isPanelVisible(panel)) return {};
  const int n = visiblePanelCount();
  const int row = static_cast<int>(std::count_if(panels_.begin(), panels_.begin() + panel,
                                                 [](const Panel& p) { return p.visible; }));
  const double header_h = headerHeight();
  const QRectF area = panelsArea();
  const double total_h = area.height() - n * header_h - kPanelGap_px * (n - 1);
  const double h = std::max(minPlotHeight(), std::floor(total_h / n));
  const double top = area.top() + header_h + row * (header_h + h + kPanelGap_px);
  // The scroll bar's range follows resizes only once shown: clamp to today's geometry.
  const int offset = std::min(panel_scroll_->value(), scrollExcess());
  return {plotLeft(), top - offset, plotWidth(), h};
}

QRectF TimeSeriesView::legendRect(int panel) const {
  const QRectF r = panelRect(panel);
  if (r.isEmpty()) return {};
  const double header_h = headerHeight();
  return {0, r.top() - header_h, static_cast<double>(width()), header_h};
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
    if (r.isEmpty()) continue;
    if (position.y() >= r.top() - headerHeight() && position.y() < r.bottom() + kPanelGap_px)
      return p;
  }
  return -1;
}

namespace {

// Min and max of a panel's visible series over [t0_s, t1_s]; lo > hi when there is none.
template <typename SeriesList>
std::pair<double, double> visibleExtent(const SeriesList& series, int panel, double t0_s,
                                        double t1_s) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto& s : series) {
    if (s.panel != panel || !s.visible) continue;
    const auto [begin, end] = s.indexRange(t0_s, t1_s);
    const MinMax mm = s.decimator->range(begin, end);
    if (mm.count == 0) continue;
    lo = std::min(lo, mm.min);
    hi = std::max(hi, mm.max);
  }
  return {lo, hi};
}

}  // namespace

bool TimeSeriesView::panelHasData(int panel) const {
  const auto [lo, hi] = visibleExtent(series_, panel, t0_s_, t1_s_);
  return lo <= hi;
}

std::pair<double, double> TimeSeriesView::autoRange(int panel) const {
  const auto [lo, hi] = visibleExtent(series_, panel, t0_s_, t1_s_);
  if (lo > hi) return {0.0, 1.0};
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo)))
    return labelledRange(panel, {lo - 0.5, hi + 0.5});
  const double margin = 0.05 * (hi - lo);
  return labelledRange(panel, {lo - margin, hi + margin});
}

std::pair<double, double> TimeSeriesView::valueRange(int panel) const {
  if (panel < 0 || panel >= panelCount()) return {kNaN, kNaN};
  const Panel& p = panels_[static_cast<std::size_t>(panel)];
  // A fixed (Ctrl+wheel) range too is widened to four labels in a short panel.
  if (std::isfinite(p.fixed_lo) && std::isfinite(p.fixed_hi))
    return labelledRange(panel, {p.fixed_lo, p.fixed_hi});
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
  const double f = (value - lo) / (hi - lo);
  return isPanelInverted(panel) ? r.top() + f * r.height() : r.bottom() - f * r.height();
}

double TimeSeriesView::valueAtY(int panel, double y) const {
  const QRectF r = panelRect(panel);
  const auto [lo, hi] = valueRange(panel);
  const double f =
      isPanelInverted(panel) ? (y - r.top()) / r.height() : (r.bottom() - y) / r.height();
  return lo + f * (hi - lo);
}

double TimeSeriesView::valueAt(int series, double time_s) const {
  if (series < 0 || series >= seriesCount() || !std::isfinite(time_s)) return kNaN;
  const Series& s = series_[static_cast<std::size_t>(series)];
  const std::vector<double>& t = *s.time_s;
  if (t.empty()) return kNaN;
  const auto after = std::lower_bound(t.begin(), t.end(), time_s);
  std::size_t i = static_cast<std::size_t>(after - t.begin());
  if (i == t.size() || (i > 0 && time_s - t[i - 1] < t[i] - time_s)) --i;
  // Within half the gap limit of a sample: beyond, the series has no value there.
  const double reach_s = std::isfinite(s.gap_s) ? 0.5 * s.gap_s : 0.0;
  if (std::abs(t[i] - time_s) > reach_s && t.size() > 1) return kNaN;
  return (*s.values)[i];
}

}  // namespace auvmag::widgets
