#include <QFontMetricsF>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <vector>

#include "display/min_max_decimator.hpp"
#include "plots/TimeSeriesView.hpp"
#include "plots/TimeSeriesViewParts.hpp"
#include "render/AxisTicks.hpp"

// TimeSeriesView's painting of the layout (TimeSeriesViewLayout.cpp): panels (grid, intervals,
// series, header, value axis), the time axis, the cursor and the selection band.

namespace auvmag::widgets {

using display::ColumnExtent;
using display::columnExtents;
using display::MinMaxDecimator;
using display::PixelColumns;
using display::samplesJoin;
namespace {

// Sparse data gets a dot per sample once samples are at least this far apart.
constexpr double kDotSpacing_px = 4;

// Screen y of a value in a series' panel: origin + (value - lo) * scale.
struct SeriesY {
  double origin, lo, scale;
  double operator()(double value) const { return origin + (value - lo) * scale; }
};

// A run of joined points, drawn as a polyline (a point when alone) when it breaks.
struct LineRun {
  QPainter& painter;
  QPolygonF points;
  void flush() {
    if (points.size() == 1) painter.drawPoint(points.front());
    if (points.size() > 1) painter.drawPolyline(points);
    points.clear();
  }
};

}  // namespace

// ---- painting --------------------------------------------------------------------------------

void TimeSeriesView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  FrameCache cache;
  cache.device_pixel_ratio = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
  const int columns =
      std::max(1, static_cast<int>(std::ceil(plotWidth() * cache.device_pixel_ratio)));
  cache.columns = {t0_s_, (t1_s_ - t0_s_) / columns, columns};
  const TimeAxisLayout axis_layout = layoutTimeAxis();
  const QRectF area = panelsArea();
  double top = axis_layout.rect.top();
  painter.setClipRect(area);
  for (int p = 0; p < panelCount(); ++p) {
    if (!isPanelVisible(p)) continue;
    const PanelLayout layout = layoutPanel(p);
    if (layout.plot.bottom() < area.top() || layout.header.top() > area.bottom()) continue;
    top = std::min(top, layout.plot.top());
    drawPanel(painter, layout, axis_layout, cache);
  }
  top = std::max(top, area.top());
  painter.setClipping(false);
  drawTimeAxis(painter, axis_layout);

  const QRectF& axis = axis_layout.rect;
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

void TimeSeriesView::drawPanel(QPainter& painter, const PanelLayout& layout,
                               const TimeAxisLayout& axis, FrameCache& cache) const {
  const QRectF& r = layout.plot;
  const QRectF area = panelsArea();
  painter.fillRect(r.intersected(area), palette().base());
  painter.setClipRect(r.intersected(area));
  drawPanelGrid(painter, layout, axis);
  drawPanelIntervals(painter, layout.panel, r);
  for (const Series& s : series_)
    if (s.panel == layout.panel && s.visible && layout.has_data)
      drawSeries(painter, s, layout, cache);
  if (layout.panel == marker_panel_) drawMarkers(painter, layout);
  painter.setClipRect(area);
  drawPanelHeader(painter, layout);
  drawPanelFrame(painter, layout);
}

void TimeSeriesView::drawPanelGrid(QPainter& painter, const PanelLayout& layout,
                                   const TimeAxisLayout& axis) const {
  const QRectF& r = layout.plot;
  QColor grid = palette().color(QPalette::Mid);
  grid.setAlpha(90);
  painter.setPen(QPen(grid, 1));
  for (const Tick& t : layout.ticks) {
    const double y = std::round(layout.y(t.value)) + 0.5;
    painter.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
  }
  for (const Tick& t : axis.ticks) {
    const double x = std::round(xForTime(t.value)) + 0.5;
    painter.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
  }
}

void TimeSeriesView::drawPanelIntervals(QPainter& painter, int panel, const QRectF& r) const {
  const QColor text = palette().color(QPalette::WindowText);
  const bool labelled = firstVisiblePanel() == panel;
  for (const Interval& iv : intervals_) {
    const double x0 = xForTime(std::min(iv.start_s, iv.end_s));
    const double x1 = xForTime(std::max(iv.start_s, iv.end_s));
    if (x1 < r.left() || x0 > r.right()) continue;
    QColor fill = iv.colour.isValid() ? iv.colour : palette().color(QPalette::Highlight);
    fill.setAlpha(iv.selected ? 85 : 50);
    const QRectF band(x0, r.top(), std::max(1.0, x1 - x0), r.height());
    painter.fillRect(band, fill);
    if (iv.hatched) {
      QColor hatch = fill;
      hatch.setAlpha(iv.selected ? 200 : 130);
      painter.fillRect(band, QBrush(hatch, Qt::BDiagPattern));
    }
    if (iv.selected) {
      QColor edge = fill;
      edge.setAlpha(255);
      painter.setPen(QPen(edge, 1));
      painter.drawLine(QPointF(x0, r.top()), QPointF(x0, r.bottom()));
      painter.drawLine(QPointF(x1, r.top()), QPointF(x1, r.bottom()));
    }
  }
  if (!labelled) return;
  painter.setPen(text);
  const std::vector<QRectF> labels = intervalLabelRects();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!labels[i].isNull())
      painter.drawText(labels[i], Qt::AlignLeft | Qt::AlignTop | Qt::TextSingleLine,
                       intervals_[i].label);
  }
}

void TimeSeriesView::drawMarkers(QPainter& painter, const PanelLayout& layout) const {
  constexpr double kRadius_px = 4.5;
  const QColor ring(220, 40, 40);
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const Marker& m : markers_) {
    const QPointF p(xForTime(m.time_s), layout.y(m.value));
    if (!std::isfinite(p.y()) || p.x() < layout.plot.left() - kRadius_px ||
        p.x() > layout.plot.right() + kRadius_px)
      continue;
    painter.setPen(QPen(ring, 1.5));
    painter.setBrush(m.filled ? QBrush(QColor(220, 40, 40, 150)) : Qt::NoBrush);
    painter.drawEllipse(p, kRadius_px, kRadius_px);
  }
  painter.restore();
}

std::vector<QRectF> TimeSeriesView::intervalLabelRects() const {
  std::vector<QRectF> out(intervals_.size());
  const int top = firstVisiblePanel();
  if (top < 0) return out;
  constexpr int kRows = 3;
  constexpr double kGap_px = 6;
  const QRectF r = panelRect(top);
  const QFontMetricsF fm(font());
  std::vector<std::size_t> order(intervals_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto left = [this](std::size_t i) {
    return std::min(intervals_[i].start_s, intervals_[i].end_s);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return left(a) < left(b); });
  // Each label at its interval's left edge, in the first row where it clears the label
  // before it: close FoMs stack their names instead of printing them over each other.
  double row_right[kRows];
  std::fill(std::begin(row_right), std::end(row_right), -HUGE_VAL);
  for (std::size_t i : order) {
    const Interval& iv = intervals_[i];
    const double x0 = xForTime(left(i));
    const double x1 = xForTime(std::max(iv.start_s, iv.end_s));
    if (iv.label.isEmpty() || x1 < r.left() || x0 > r.right()) continue;
    const double x = std::max(x0, r.left()) + 3;
    const double w = std::ceil(fm.horizontalAdvance(iv.label)) + 1;
    if (x + w > r.right()) continue;
    for (int k = 0; k < kRows; ++k) {
      if (row_right[k] + kGap_px > x) continue;
      out[i] = QRectF(x, r.top() + 2 + k * fm.height(), w, fm.height());
      row_right[k] = x + w;
      break;
    }
  }
  return out;
}

void TimeSeriesView::drawPanelHeader(QPainter& painter, const PanelLayout& layout) const {
  const QColor text = palette().color(QPalette::WindowText);
  painter.setPen(text);
  painter.drawText(layout.title.rect, Qt::AlignLeft | Qt::AlignVCenter, layout.title.text);
  for (const PanelLayout::Entry& e : layout.entries) {
    painter.fillRect(e.swatch, e.colour);
    painter.setPen(text);
    painter.drawText(e.label.rect, Qt::AlignLeft | Qt::AlignVCenter, e.label.text);
  }
}

void TimeSeriesView::drawPanelFrame(QPainter& painter, const PanelLayout& layout) const {
  const QRectF& r = layout.plot;
  const QColor text = palette().color(QPalette::WindowText);
  painter.setPen(QPen(palette().color(QPalette::Mid), 1));
  painter.drawRect(r.adjusted(-0.5, -0.5, 0.5, 0.5));
  painter.setPen(text);
  for (const Tick& t : layout.ticks) {
    const double y = layout.y(t.value);
    painter.drawLine(QPointF(r.left() - 4, y), QPointF(r.left(), y));
  }
  // On the baseline: the rects are as tall as a digit, not as a line of text.
  for (const PanelLayout::Label& l : layout.labels)
    painter.drawText(QPointF(l.rect.left(), l.rect.bottom() - 1), l.text);
  if (!layout.has_data) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(layout.message.rect, Qt::AlignCenter, layout.message.text);
  }
}

void TimeSeriesView::drawSeries(QPainter& painter, const Series& s, const PanelLayout& layout,
                                FrameCache& cache) const {
  if (s.time_s->empty()) return;
  const auto [begin, end] = s.indexRange(t0_s_, t1_s_);
  painter.setPen(QPen(s.colour, 1));
  painter.setRenderHint(QPainter::Antialiasing, false);
  if (end - begin <= static_cast<std::size_t>(cache.columns.columns))
    drawSeriesSamples(painter, s, layout, begin, end);
  else
    drawSeriesColumns(painter, s, layout, cache);
}

void TimeSeriesView::drawSeriesSamples(QPainter& painter, const Series& s,
                                       const PanelLayout& layout, std::size_t begin,
                                       std::size_t end) const {
  // Fewer samples than pixels: the real line, one sample beyond each edge so it reaches them.
  const std::vector<double>& t = *s.time_s;
  const std::vector<double>& v = *s.values;
  const QRectF& r = layout.plot;
  const SeriesY y_of{layout.yOrigin(), layout.y_range.first, layout.yScale()};
  LineRun run{painter, {}};
  const std::size_t from = begin > 0 ? begin - 1 : 0;
  const std::size_t to = std::min(t.size(), end + 1);
  std::size_t previous = MinMaxDecimator::npos;
  std::vector<QPointF> dots;
  for (std::size_t i = from; i < to; ++i) {
    if (!std::isfinite(v[i])) continue;
    if (previous == MinMaxDecimator::npos || !samplesJoin(t, previous, i, s.gap_s)) run.flush();
    const QPointF point(xForTime(t[i]), y_of(v[i]));
    run.points.append(point);
    dots.push_back(point);
    previous = i;
  }
  run.flush();
  const double spacing_px = r.width() / std::max<std::size_t>(1, end - begin);
  if (spacing_px >= kDotSpacing_px) {
    painter.setPen(Qt::NoPen);
    painter.setBrush(s.colour);
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (const QPointF& d : dots) painter.drawEllipse(d, 2.0, 2.0);
    painter.setBrush(Qt::NoBrush);
    painter.setRenderHint(QPainter::Antialiasing, false);
  }
}

void TimeSeriesView::drawSeriesColumns(QPainter& painter, const Series& s,
                                       const PanelLayout& layout, FrameCache& cache) const {
  // Min/max per device-pixel column: first → min → max → last at the column centre keeps every
  // extreme and joins neighbouring columns like the underlying line would.
  const std::vector<double>& t = *s.time_s;
  const std::vector<double>& v = *s.values;
  const QRectF& r = layout.plot;
  const SeriesY y_of{layout.yOrigin(), layout.y_range.first, layout.yScale()};
  const double device_pixel_ratio = cache.device_pixel_ratio;
  LineRun run{painter, {}};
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
        run.points.append(QPointF(xForTime(t[i - 1]), y_of(v[i - 1])));
    } else if (!e.joins_previous) {
      run.flush();
    }
    run.points.append(QPointF(x, y_of(e.first)));
    run.points.append(QPointF(x, y_of(e.min)));
    run.points.append(QPointF(x, y_of(e.max)));
    run.points.append(QPointF(x, y_of(e.last)));
    last_drawn = c;
  }
  if (last_drawn != no_sample) {
    const std::size_t i = extents[last_drawn].last_index;
    if (i + 1 < t.size() && std::isfinite(v[i + 1]) && samplesJoin(t, i, i + 1, s.gap_s))
      run.points.append(QPointF(xForTime(t[i + 1]), y_of(v[i + 1])));
  }
  run.flush();
}

void TimeSeriesView::drawTimeAxis(QPainter& painter, const TimeAxisLayout& layout) const {
  const QRectF& axis = layout.rect;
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
  for (const Tick& t : layout.ticks) {
    const double x = xForTime(t.value);
    painter.drawLine(QPointF(x, axis.top()), QPointF(x, axis.top() + 5));
  }
  for (const PanelLayout::Label& l : layout.labels)
    painter.drawText(l.rect, Qt::AlignCenter, l.text);
  painter.drawText(layout.date.rect, Qt::AlignLeft | Qt::AlignVCenter, layout.date.text);
}

}  // namespace auvmag::widgets
