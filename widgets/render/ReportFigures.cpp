#include "render/ReportFigures.hpp"

#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>

#include "render/AxisTicks.hpp"

namespace auvmag::widgets::figures {

QPointF Axes::map(double x, double y) const {
  const double fx = (x - x0) / (x1 - x0);
  const double fy = (y - y0) / (y1 - y0);
  return {frame.left() + fx * frame.width(), frame.bottom() - fy * frame.height()};
}

void dataRange(const std::vector<double>& values, double pad, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) {
    lo = 0;
    hi = 1;
    return;
  }
  if (hi - lo <= 0) {
    lo -= 1;
    hi += 1;
    return;
  }
  const double margin = (hi - lo) * pad;
  lo -= margin;
  hi += margin;
}

void drawAxes(QPainter& painter, const Axes& axes, const QString& x_title, const QString& y_title,
              double px_per_mm, int max_x_ticks, int max_y_ticks) {
  painter.save();
  const QRectF& f = axes.frame;
  const QFontMetricsF metrics(painter.font());
  const double tick = 1.2 * px_per_mm;
  const QPen grid_pen(QColor(225, 225, 225), 0.15 * px_per_mm);
  const QPen axis_pen(Qt::black, 0.25 * px_per_mm);

  const auto x_ticks = valueTicks(axes.x0, axes.x1, max_x_ticks);
  const auto y_ticks = valueTicks(axes.y0, axes.y1, max_y_ticks);
  painter.setPen(grid_pen);
  for (const Tick& t : x_ticks) {
    const double x = axes.map(t.value, axes.y0).x();
    painter.drawLine(QPointF(x, f.top()), QPointF(x, f.bottom()));
  }
  for (const Tick& t : y_ticks) {
    const double y = axes.map(axes.x0, t.value).y();
    painter.drawLine(QPointF(f.left(), y), QPointF(f.right(), y));
  }
  painter.setPen(axis_pen);
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(f);
  double widest_y_label = 0;
  for (const Tick& t : x_ticks) {
    const double x = axes.map(t.value, axes.y0).x();
    painter.drawLine(QPointF(x, f.bottom()), QPointF(x, f.bottom() + tick));
    const double w = metrics.horizontalAdvance(t.label);
    painter.drawText(QPointF(x - w / 2, f.bottom() + tick + metrics.ascent()), t.label);
  }
  for (const Tick& t : y_ticks) {
    const double y = axes.map(axes.x0, t.value).y();
    painter.drawLine(QPointF(f.left() - tick, y), QPointF(f.left(), y));
    const double w = metrics.horizontalAdvance(t.label);
    widest_y_label = std::max(widest_y_label, w);
    painter.drawText(QPointF(f.left() - tick - 0.5 * px_per_mm - w, y + metrics.ascent() / 2.5),
                     t.label);
  }
  const double xw = metrics.horizontalAdvance(x_title);
  painter.drawText(
      QPointF(f.center().x() - xw / 2, f.bottom() + tick + metrics.height() + metrics.ascent()),
      x_title);
  painter.translate(f.left() - tick - 1.5 * px_per_mm - widest_y_label - metrics.descent(),
                    f.center().y());
  painter.rotate(-90);
  const double yw = metrics.horizontalAdvance(y_title);
  painter.drawText(QPointF(-yw / 2, 0), y_title);
  painter.restore();
}

void drawSeries(QPainter& painter, const Axes& axes, const std::vector<double>& x,
                const std::vector<double>& y, const QPen& pen, double wrap_jump) {
  painter.save();
  painter.setClipRect(axes.frame);
  painter.setPen(pen);
  painter.setBrush(Qt::NoBrush);
  QPainterPath path;
  bool open = false;
  double last_y = NAN;
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      open = false;
      continue;
    }
    const QPointF p = axes.map(x[i], y[i]);
    const bool jump = wrap_jump > 0 && std::isfinite(last_y) && std::abs(y[i] - last_y) > wrap_jump;
    if (!open || jump) {
      path.moveTo(p);
      open = true;
    } else {
      path.lineTo(p);
    }
    last_y = y[i];
  }
  painter.drawPath(path);
  painter.restore();
}

QColor rampColour(double v, double lo, double hi) {
  // ColorBrewer RdYlBu reversed: blue lows, pale yellow middle, red highs (colour-blind safe).
  static constexpr std::array<std::array<int, 3>, 7> kStops{{{49, 54, 149},
                                                             {69, 117, 180},
                                                             {145, 191, 219},
                                                             {255, 255, 191},
                                                             {252, 141, 89},
                                                             {215, 48, 39},
                                                             {165, 0, 38}}};
  double f = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  if (std::isnan(f)) f = 0.5;
  f = std::clamp(f, 0.0, 1.0) * (kStops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(f), kStops.size() - 2);
  const double t = f - static_cast<double>(i);
  auto mix = [&](int c) {
    return static_cast<int>(std::lround(kStops[i][c] + t * (kStops[i + 1][c] - kStops[i][c])));
  };
  return QColor(mix(0), mix(1), mix(2));
}

QImage gridImage(const gridding::Grid& grid, double lo_nT, double hi_nT) {
  QImage image(std::max(grid.cols, 1), std::max(grid.rows, 1), QImage::Format_ARGB32);
  image.fill(Qt::transparent);
  for (int row = 0; row < grid.rows; ++row) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(row));
    for (int col = 0; col < grid.cols; ++col) {
      const double v = grid.at(col, row);
      if (std::isfinite(v)) line[col] = rampColour(v, lo_nT, hi_nT).rgba();
    }
  }
  return image;
}

double niceLength(double max_m) {
  if (!(max_m > 0) || !std::isfinite(max_m)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= max_m) return m * decade;
  }
  return decade;
}

std::vector<int> histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  std::vector<int> counts(static_cast<std::size_t>(std::max(bins, 1)), 0);
  if (!(hi > lo)) return counts;
  for (const double v : values) {
    if (!std::isfinite(v) || v < lo || v > hi) continue;
    const int b = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
    ++counts[static_cast<std::size_t>(b)];
  }
  return counts;
}

}  // namespace auvmag::widgets::figures
