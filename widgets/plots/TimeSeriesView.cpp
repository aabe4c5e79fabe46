#include "plots/TimeSeriesView.hpp"

#include <QDateTime>
#include <QFontMetricsF>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "display/min_max_decimator.hpp"
#include "render/AxisTicks.hpp"

namespace auvmag::widgets {

using display::columnBoundaries;
using display::ColumnExtent;
using display::columnExtents;
using display::medianInterval;
using display::MinMax;
using display::MinMaxDecimator;
using display::PixelColumns;
using display::samplesJoin;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinSpan_s = 0.5;
constexpr double kTopMargin_px = 6;
constexpr double kRightMargin_px = 12;
constexpr double kPanelGap_px = 10;
constexpr double kMinSelection_px = 3;
// Samples further apart than this many median intervals are not joined by a line.
constexpr double kGapIntervals = 5;
// Sparse data gets a dot per sample once samples are at least this far apart.
constexpr double kDotSpacing_px = 4;
constexpr double kWheelZoomPerNotch = 0.8;

}  // namespace

struct TimeSeriesView::Panel {
  QString title;
  QString unit;
  double fixed_lo = kNaN;  // NaN: autoscale
  double fixed_hi = kNaN;
};

struct TimeSeriesView::Series {
  int panel = 0;
  QString name;
  QColor colour;
  bool visible = true;
  std::shared_ptr<const std::vector<double>> time_s;
  std::shared_ptr<const std::vector<double>> values;
  std::unique_ptr<MinMaxDecimator> decimator;  // points into *values
  double gap_s = std::numeric_limits<double>::infinity();
  // The last frame's columns: a repaint without a view change (the cursor linked from the map,
  // intervals, hover) draws them again without decimating.
  mutable PixelColumns cached_columns;
  mutable std::vector<ColumnExtent> cached_extents;

  /// Samples with time in [t0_s, t1_s].
  std::pair<std::size_t, std::size_t> indexRange(double t0_s, double t1_s) const {
    const auto begin = std::lower_bound(time_s->begin(), time_s->end(), t0_s);
    const auto end = std::upper_bound(begin, time_s->end(), t1_s);
    return {static_cast<std::size_t>(begin - time_s->begin()),
            static_cast<std::size_t>(end - time_s->begin())};
  }
};

// Per paint: the pixel columns (device pixels, shared by all panels) and their sample
// boundaries per time vector, so series sharing one time vector search it once a frame.
struct TimeSeriesView::FrameCache {
  double device_pixel_ratio = 1;
  PixelColumns columns;
  std::vector<std::pair<const std::vector<double>*, std::vector<std::size_t>>> boundaries;

  const std::vector<std::size_t>& boundariesFor(const std::vector<double>& time_s) {
    for (const auto& [t, b] : boundaries)
      if (t == &time_s) return b;
    boundaries.emplace_back(&time_s, columnBoundaries(time_s, columns));
    return boundaries.back().second;
  }
};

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

// ---- painting --------------------------------------------------------------------------------

void TimeSeriesView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  FrameCache cache;
  cache.device_pixel_ratio = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
  const int columns =
      std::max(1, static_cast<int>(std::ceil(plotWidth() * cache.device_pixel_ratio)));
  cache.columns = {t0_s_, (t1_s_ - t0_s_) / columns, columns};
  for (int p = 0; p < panelCount(); ++p) drawPanel(painter, p, cache);
  drawTimeAxis(painter);

  const QRectF axis = timeAxisRect();
  const double top = panelCount() > 0 ? panelRect(0).top() : axis.top();
  const QRectF all(axis.left(), top, axis.width(), axis.bottom() - top);
  painter.setClipRect(all);
  if (std::isfinite(cursor_s_)) {
    painter.setPen(QPen(palette().color(QPalette::WindowText), 1, Qt::DashLine));
    const double x = xForTime(cursor_s_);
    painter.drawLine(QPointF(x, top), QPointF(x, axis.top()));
  }
  if (drag_ == Drag::Select && moved_) {
    QColor band = palette().color(QPalette::Highlight);
    band.setAlpha(70);
    const double x0 = std::min(press_position_.x(), drag_x_);
    const double x1 = std::max(press_position_.x(), drag_x_);
    painter.fillRect(QRectF(x0, top, x1 - x0, all.height()), band);
  }
}

void TimeSeriesView::drawPanel(QPainter& painter, int panel, FrameCache& cache) const {
  const QRectF r = panelRect(panel);
  const Panel& p = panels_[static_cast<std::size_t>(panel)];
  const auto y_range = valueRange(panel);
  const QFontMetricsF fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  QColor grid = palette().color(QPalette::Mid);
  grid.setAlpha(90);

  painter.fillRect(r, palette().base());
  auto y_of = [&](double v) {
    return r.bottom() - (v - y_range.first) / (y_range.second - y_range.first) * r.height();
  };
  const int max_value_ticks = std::max(2, static_cast<int>(r.height() / (1.8 * fm.height())));
  const std::vector<Tick> value_ticks = valueTicks(y_range.first, y_range.second, max_value_ticks);
  const std::vector<Tick> time_ticks =
      timeTicks(t0_s_, t1_s_, std::max(2, static_cast<int>(r.width() / 110)));

  painter.setClipRect(r);
  painter.setPen(QPen(grid, 1));
  for (const Tick& t : value_ticks) {
    const double y = std::round(y_of(t.value)) + 0.5;
    painter.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
  }
  for (const Tick& t : time_ticks) {
    const double x = std::round(xForTime(t.value)) + 0.5;
    painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
  }

  for (const Interval& iv : intervals_) {
    const double x0 = xForTime(std::min(iv.start_s, iv.end_s));
    const double x1 = xForTime(std::max(iv.start_s, iv.end_s));
    if (x1 < r.left() || x0 > r.right()) continue;
    QColor fill = iv.colour.isValid() ? iv.colour : palette().color(QPalette::Highlight);
    fill.setAlpha(iv.selected ? 85 : 50);
    painter.fillRect(QRectF(x0, r.top(), std::max(1.0, x1 - x0), r.height()), fill);
    if (iv.selected) {
      QColor edge = fill;
      edge.setAlpha(255);
      painter.setPen(QPen(edge, 1));
      painter.drawLine(QPointF(x0, r.top()), QPointF(x0, r.bottom()));
      painter.drawLine(QPointF(x1, r.top()), QPointF(x1, r.bottom()));
    }
    if (panel == 0 && !iv.label.isEmpty()) {
      painter.setPen(text);
      painter.drawText(QRectF(x0 + 3, r.top() + 2, std::max(0.0, x1 - x0 - 6), fm.height()),
                       Qt::AlignLeft | Qt::AlignTop | Qt::TextSingleLine, iv.label);
    }
  }

  for (const Series& s : series_)
    if (s.panel == panel && s.visible) drawSeries(painter, s, r, y_range, cache);

  // Legend: one row, top right, over a translucent plate so the lines stay visible beneath.
  std::vector<const Series*> shown;
  for (const Series& s : series_)
    if (s.panel == panel && s.visible) shown.push_back(&s);
  if (!shown.empty()) {
    constexpr double swatch_px = 16;
    double w = 8;
    for (const Series* s : shown) w += swatch_px + 4 + fm.horizontalAdvance(s->name) + 10;
    const QRectF plate(r.right() - w - 4, r.top() + 4, w, fm.height() + 4);
    QColor base = palette().color(QPalette::Base);
    base.setAlpha(210);
    painter.setPen(QPen(grid, 1));
    painter.setBrush(base);
    painter.drawRect(plate);
    painter.setBrush(Qt::NoBrush);
    double x = plate.left() + 6;
    const double y = plate.center().y();
    for (const Series* s : shown) {
      painter.setPen(QPen(s->colour, 2));
      painter.drawLine(QPointF(x, y), QPointF(x + swatch_px, y));
      x += swatch_px + 4;
      painter.setPen(text);
      const double tw = fm.horizontalAdvance(s->name);
      painter.drawText(QRectF(x, plate.top(), tw + 2, plate.height()),
                       Qt::AlignLeft | Qt::AlignVCenter, s->name);
      x += tw + 10;
    }
  }
  painter.setClipping(false);

  painter.setPen(QPen(palette().color(QPalette::Mid), 1));
  painter.drawRect(r.adjusted(-0.5, -0.5, 0.5, 0.5));
  painter.setPen(text);
  for (const Tick& t : value_ticks) {
    const double y = y_of(t.value);
    painter.drawLine(QPointF(r.left() - 4, y), QPointF(r.left(), y));
    const QRectF label(0, y - fm.height() / 2, r.left() - 6, fm.height());
    if (label.top() >= r.top() - fm.height() / 2 && label.bottom() <= r.bottom() + fm.height() / 2)
      painter.drawText(label, Qt::AlignRight | Qt::AlignVCenter, t.label);
  }
  const QString title = p.unit.isEmpty() ? p.title : tr("%1 (%2)").arg(p.title, p.unit);
  painter.save();
  painter.translate(2, r.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-r.height() / 2, 0, r.height(), fm.height()), Qt::AlignCenter, title);
  painter.restore();
}

void TimeSeriesView::drawSeries(QPainter& painter, const Series& s, const QRectF& r,
                                std::pair<double, double> y_range, FrameCache& cache) const {
  const std::vector<double>& t = *s.time_s;
  const std::vector<double>& v = *s.values;
  if (t.empty()) return;
  const double y_scale = r.height() / (y_range.second - y_range.first);
  auto y_of = [&](double value) { return r.bottom() - (value - y_range.first) * y_scale; };
  const auto [begin, end] = s.indexRange(t0_s_, t1_s_);
  const int columns = cache.columns.columns;
  const double device_pixel_ratio = cache.device_pixel_ratio;
  painter.setPen(QPen(s.colour, 1));
  painter.setRenderHint(QPainter::Antialiasing, false);

  QPolygonF run;
  auto flush = [&] {
    if (run.size() == 1) painter.drawPoint(run.front());
    if (run.size() > 1) painter.drawPolyline(run);
    run.clear();
  };

  if (end - begin <= static_cast<std::size_t>(columns)) {
    // Fewer samples than pixels: the real line, one sample beyond each edge so it reaches them.
    const std::size_t from = begin > 0 ? begin - 1 : 0;
    const std::size_t to = std::min(t.size(), end + 1);
    std::size_t previous = MinMaxDecimator::npos;
    std::vector<QPointF> dots;
    for (std::size_t i = from; i < to; ++i) {
      if (!std::isfinite(v[i])) continue;
      if (previous == MinMaxDecimator::npos || !samplesJoin(t, previous, i, s.gap_s)) flush();
      const QPointF point(xForTime(t[i]), y_of(v[i]));
      run.append(point);
      dots.push_back(point);
      previous = i;
    }
    flush();
    const double spacing_px = r.width() / std::max<std::size_t>(1, end - begin);
    if (spacing_px >= kDotSpacing_px) {
      painter.setPen(Qt::NoPen);
      painter.setBrush(s.colour);
      painter.setRenderHint(QPainter::Antialiasing, true);
      for (const QPointF& d : dots) painter.drawEllipse(d, 2.0, 2.0);
      painter.setBrush(Qt::NoBrush);
      painter.setRenderHint(QPainter::Antialiasing, false);
    }
    return;
  }

  // Min/max per device-pixel column: first → min → max → last at the column centre keeps every
  // extreme and joins neighbouring columns like the underlying line would.
  const PixelColumns& pixels = cache.columns;
  if (s.cached_extents.empty() || s.cached_columns.t0_s != pixels.t0_s ||
      s.cached_columns.seconds_per_column != pixels.seconds_per_column ||
      s.cached_columns.columns != pixels.columns) {
    s.cached_extents = columnExtents(t, *s.decimator, cache.boundariesFor(t), s.gap_s);
    s.cached_columns = pixels;
  }
  const std::vector<ColumnExtent>& extents = s.cached_extents;
  const std::size_t no_sample = MinMaxDecimator::npos;
  std::size_t last_drawn = no_sample;
  for (std::size_t c = 0; c < extents.size(); ++c) {
    const ColumnExtent& e = extents[c];
    if (e.count == 0) continue;
    const double x = r.left() + (static_cast<double>(c) + 0.5) / device_pixel_ratio;
    if (last_drawn == no_sample) {
      const std::size_t i = e.first_index;
      if (i > 0 && std::isfinite(v[i - 1]) && samplesJoin(t, i - 1, i, s.gap_s))
        run.append(QPointF(xForTime(t[i - 1]), y_of(v[i - 1])));
    } else if (!e.joins_previous) {
      flush();
    }
    run.append(QPointF(x, y_of(e.first)));
    run.append(QPointF(x, y_of(e.min)));
    run.append(QPointF(x, y_of(e.max)));
    run.append(QPointF(x, y_of(e.last)));
    last_drawn = c;
  }
  if (last_drawn != no_sample) {
    const std::size_t i = extents[last_drawn].last_index;
    if (i + 1 < t.size() && std::isfinite(v[i + 1]) && samplesJoin(t, i, i + 1, s.gap_s))
      run.append(QPointF(xForTime(t[i + 1]), y_of(v[i + 1])));
  }
  flush();
}

void TimeSeriesView::drawTimeAxis(QPainter& painter) const {
  const QRectF axis = timeAxisRect();
  const QFontMetricsF fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  painter.setClipping(false);
  for (const Interval& iv : intervals_) {
    const double x0 = std::max(axis.left(), xForTime(std::min(iv.start_s, iv.end_s)));
    const double x1 = std::min(axis.right(), xForTime(std::max(iv.start_s, iv.end_s)));
    if (x1 <= x0) continue;
    QColor fill = iv.colour.isValid() ? iv.colour : palette().color(QPalette::Highlight);
    fill.setAlpha(iv.selected ? 160 : 90);
    painter.fillRect(QRectF(x0, axis.top(), x1 - x0, 4), fill);
  }
  painter.setPen(text);
  painter.drawLine(QPointF(axis.left(), axis.top() + 0.5), QPointF(axis.right(), axis.top() + 0.5));
  const std::vector<Tick> ticks =
      timeTicks(t0_s_, t1_s_, std::max(2, static_cast<int>(axis.width() / 110)));
  for (const Tick& t : ticks) {
    const double x = xForTime(t.value);
    painter.drawLine(QPointF(x, axis.top()), QPointF(x, axis.top() + 5));
    const double w = fm.horizontalAdvance(t.label) + 4;
    const double left = std::clamp(x - w / 2, axis.left() - 20, axis.right() + 10 - w);
    painter.drawText(QRectF(left, axis.top() + 6, w, fm.height()), Qt::AlignCenter, t.label);
  }
  const QDateTime start =
      QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::floor(t0_s_ * 1000.0)), Qt::UTC);
  painter.drawText(QRectF(axis.left(), axis.top() + 6 + fm.height(), axis.width(), fm.height()),
                   Qt::AlignLeft | Qt::AlignVCenter,
                   tr("UTC %1").arg(start.toString(QStringLiteral("yyyy-MM-dd"))));
}

// ---- interaction -----------------------------------------------------------------------------

void TimeSeriesView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) {
    QWidget::mousePressEvent(event);
    return;
  }
  press_position_ = event->position();
  drag_x_ = press_position_.x();
  press_range_ = {t0_s_, t1_s_};
  moved_ = false;
  const bool on_axis = timeAxisRect().contains(press_position_);
  drag_ = on_axis || (event->modifiers() & Qt::ShiftModifier) ? Drag::Select : Drag::Pan;
  event->accept();
}

void TimeSeriesView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (drag_ == Drag::None) {
    if (pos.x() >= plotLeft() && pos.x() <= plotLeft() + plotWidth())
      emit cursorMoved(timeAtX(pos.x()));
    return;
  }
  if (std::abs(pos.x() - press_position_.x()) >= kMinSelection_px ||
      std::abs(pos.y() - press_position_.y()) >= kMinSelection_px)
    moved_ = true;
  drag_x_ = std::clamp(pos.x(), plotLeft(), plotLeft() + plotWidth());
  if (drag_ == Drag::Pan) {
    const double dt_s =
        (pos.x() - press_position_.x()) / plotWidth() * (press_range_.second - press_range_.first);
    setTimeRange(press_range_.first - dt_s, press_range_.second - dt_s);
  } else {
    update();
  }
}

void TimeSeriesView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_ == Drag::None) {
    QWidget::mouseReleaseEvent(event);
    return;
  }
  const Drag drag = drag_;
  drag_ = Drag::None;
  const double x_release = std::clamp(event->position().x(), plotLeft(), plotLeft() + plotWidth());
  if (drag == Drag::Select && std::abs(x_release - press_position_.x()) >= kMinSelection_px) {
    const double a = timeAtX(press_position_.x());
    const double b = timeAtX(x_release);
    emit rangeSelected(std::min(a, b), std::max(a, b));
  } else if (!moved_) {
    const double t = timeAtX(press_position_.x());
    // The last interval is drawn on top, so it wins where bands overlap.
    for (int i = static_cast<int>(intervals_.size()) - 1; i >= 0; --i) {
      const Interval& iv = intervals_[static_cast<std::size_t>(i)];
      if (t >= std::min(iv.start_s, iv.end_s) && t <= std::max(iv.start_s, iv.end_s)) {
        emit intervalClicked(i);
        break;
      }
    }
  }
  update();
  event->accept();
}

void TimeSeriesView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (timeAxisRect().contains(event->position())) {
    resetView();
    return;
  }
  const int panel = panelAt(event->position());
  if (panel >= 0) setValueRange(panel, kNaN, kNaN);
}

void TimeSeriesView::zoomTimeAbout(double anchor_s, double factor) {
  const double span_s = t1_s_ - t0_s_;
  const auto [d0, d1] = dataTimeRange();
  const double max_span_s = std::isfinite(d0) ? std::max(4 * (d1 - d0), 60.0) : 86400.0;
  factor = std::clamp(factor, kMinSpan_s / span_s, std::max(1.0, max_span_s / span_s));
  setTimeRange(anchor_s - (anchor_s - t0_s_) * factor, anchor_s + (t1_s_ - anchor_s) * factor);
}

void TimeSeriesView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) return;
  const double factor = std::pow(kWheelZoomPerNotch, notches);
  const QPointF pos = event->position();
  if (event->modifiers() & Qt::ControlModifier) {
    const int panel = panelAt(pos);
    if (panel < 0) return;
    const QRectF r = panelRect(panel);
    const auto [lo, hi] = valueRange(panel);
    const double anchor = lo + (r.bottom() - pos.y()) / r.height() * (hi - lo);
    setValueRange(panel, anchor - (anchor - lo) * factor, anchor + (hi - anchor) * factor);
  } else {
    zoomTimeAbout(timeAtX(pos.x()), factor);
  }
  event->accept();
}

void TimeSeriesView::keyPressEvent(QKeyEvent* event) {
  const double span_s = t1_s_ - t0_s_;
  switch (event->key()) {
    case Qt::Key_R:
      resetView();
      break;
    case Qt::Key_Left:
      setTimeRange(t0_s_ - 0.1 * span_s, t1_s_ - 0.1 * span_s);
      break;
    case Qt::Key_Right:
      setTimeRange(t0_s_ + 0.1 * span_s, t1_s_ + 0.1 * span_s);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomTimeAbout(0.5 * (t0_s_ + t1_s_), kWheelZoomPerNotch);
      break;
    case Qt::Key_Minus:
      zoomTimeAbout(0.5 * (t0_s_ + t1_s_), 1 / kWheelZoomPerNotch);
      break;
    case Qt::Key_Escape:
      if (drag_ == Drag::Select) {
        drag_ = Drag::None;
        update();
      }
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

}  // namespace auvmag::widgets
