#include "calibration/ParameterStabilityChart.hpp"

#include <QFontMetrics>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "calibration/ParameterDisplay.hpp"
#include "calibration/olsen9_units.hpp"
#include "render/AxisTicks.hpp"

namespace auvmag::widgets {
namespace {

constexpr int kMaxYTicks = 5;

void drawMarker(QPainter& p, const QPointF& at, const QColor& color, bool hollow) {
  p.setPen(QPen(color, 1.5));
  p.setBrush(hollow ? QBrush(Qt::white) : QBrush(color));
  p.drawEllipse(at, 3.5, 3.5);
}

// Widget coordinates of a plot: FoM i at x = i (1..n), the parameter's value range in y.
struct CellScale {
  CellScale(const QRectF& plot_rect, std::pair<double, double> y_range, std::size_t n)
      : plot(plot_rect), y0(y_range.first), y1(y_range.second), x1(static_cast<double>(n) + 0.5) {}
  double sx(double x) const { return plot.left() + (x - x0) / (x1 - x0) * plot.width(); }
  double sy(double y) const { return plot.bottom() - (y - y0) / (y1 - y0) * plot.height(); }

  QRectF plot;
  double y0, y1;
  double x0 = 0.5, x1;
};

}  // namespace

ParameterStabilityChart::ParameterStabilityChart(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAutoFillBackground(true);
  setBackgroundRole(QPalette::Base);
  clear();
}

QColor ParameterStabilityChart::pointColor() { return QColor(31, 119, 180); }
QColor ParameterStabilityChart::flaggedColor() { return QColor(214, 39, 40); }
QColor ParameterStabilityChart::finalColor() { return QColor(44, 160, 44); }

QSize ParameterStabilityChart::sizeHint() const { return {900, 600}; }
QSize ParameterStabilityChart::minimumSizeHint() const { return {450, 300}; }

void ParameterStabilityChart::clear() {
  labels_.clear();
  points_.assign(calibration::Olsen9::kSize, {});
  final_value_.assign(calibration::Olsen9::kSize, std::nan(""));
  final_source_.clear();
  has_data_ = false;
  update();
}

void ParameterStabilityChart::setData(const std::vector<QString>& fom_labels,
                                      const calibration::MultiFomResult& result) {
  clear();
  const std::size_t n = result.per_fom.size();
  labels_ = fom_labels;
  for (std::size_t i = labels_.size(); i < n; ++i) labels_.push_back(QString::number(i + 1));
  for (int k = 0; k < calibration::Olsen9::kSize; ++k) {
    for (const calibration::FomFit& f : result.per_fom) {
      points_[k].push_back({calibration::displayValue(f.fit.params, k),
                            calibration::displayValue(f.fit.sigma, k), f.flagged,
                            f.fit.observability.held[k]});
    }
    final_value_[k] = calibration::displayValue(result.final_fit.params, k);
  }
  final_source_ = QString::fromStdString(calibration::solutionName(result));
  has_data_ = n > 0;
  update();
}

std::pair<double, double> ParameterStabilityChart::yRange(int k) const {
  double lo = final_value_[k], hi = final_value_[k];
  for (const Point& pt : points_[k]) {
    const double s = std::isfinite(pt.sigma) ? std::abs(pt.sigma) : 0.0;
    lo = std::min(lo, pt.value - s);
    hi = std::max(hi, pt.value + s);
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  // A flat parameter still needs a visible axis: pad by a scale that suits its unit.
  const double min_span = k < 3 ? 1e-6 : (k < 6 ? 1e-4 : 1e-2);
  const double span = std::max(hi - lo, min_span);
  const double mid = 0.5 * (lo + hi);
  return {mid - 0.55 * span, mid + 0.55 * span};
}

QRectF ParameterStabilityChart::cellRect(int k) const {
  const QFontMetrics fm(font());
  const double legend_h = fm.height() + 10;
  const double w = width() / 3.0, h = (height() - legend_h) / 3.0;
  return {(k % 3) * w, legend_h + (k / 3) * h, w, h};
}

QRectF ParameterStabilityChart::plotRect(int k) const {
  const QFontMetrics fm(font());
  const QRectF cell = cellRect(k);
  const double left = fm.horizontalAdvance(QStringLiteral("−0000.000")) + 8;
  return cell.adjusted(left, fm.height() + 6, -8, -(fm.height() + 8));
}

void ParameterStabilityChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  if (!has_data_) {
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(rect(), Qt::AlignCenter, tr("No calibration result"));
    return;
  }
  drawLegend(p);
  for (int k = 0; k < calibration::Olsen9::kSize; ++k) {
    drawCellAxes(p, k);
    drawCellPoints(p, k);
  }
}

void ParameterStabilityChart::drawLegend(QPainter& p) const {
  const QFontMetrics fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  double x = 8;
  const double y = (fm.height() + 10) / 2.0;
  auto entry = [&](const QString& label) {
    p.setPen(text);
    p.drawText(QPointF(x + 12, y + fm.ascent() / 2.0 - 1), label);
    x += 12 + fm.horizontalAdvance(label) + 18;
  };
  drawMarker(p, {x + 4, y}, pointColor(), false);
  entry(tr("FoM fit ± 1σ"));
  drawMarker(p, {x + 4, y}, flaggedColor(), false);
  entry(tr("flagged FoM"));
  drawMarker(p, {x + 4, y}, pointColor(), true);
  entry(tr("held (not determined)"));
  p.setPen(QPen(finalColor(), 2, Qt::DashLine));
  p.drawLine(QPointF(x - 4, y), QPointF(x + 10, y));
  entry(tr("final solution (%1)").arg(final_source_));
}

void ParameterStabilityChart::drawCellAxes(QPainter& p, int k) const {
  const QFontMetrics fm(font());
  const QColor text = palette().color(QPalette::WindowText);
  const QColor grid = palette().color(QPalette::Midlight);
  const std::size_t n = labels_.size();
  const QRectF cell = cellRect(k);
  const CellScale m{plotRect(k), yRange(k), n};
  const QRectF& plot = m.plot;

  p.setPen(text);
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QRectF(plot.left(), cell.top() + 2, plot.width(), fm.height()), Qt::AlignCenter,
             parameterLabel(k));
  p.setFont(font());

  // At least three labelled ticks where the height allows: a 1-2-5 step can leave only one
  // inside a narrow range.
  const int fit_ticks = static_cast<int>(plot.height() / (fm.height() + 4));
  std::vector<Tick> ticks;
  for (int max_ticks = std::max(2, std::min(kMaxYTicks, fit_ticks));
       max_ticks <= std::max(2, fit_ticks); ++max_ticks) {
    ticks = valueTicks(m.y0, m.y1, max_ticks);
    if (ticks.size() >= 3) break;
  }
  for (const Tick& t : ticks) {
    const double y = m.sy(t.value);
    p.setPen(QPen(grid, 1));
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    p.setPen(text);
    p.drawText(
        QRectF(cell.left(), y - fm.height() / 2.0, plot.left() - cell.left() - 4, fm.height()),
        Qt::AlignRight | Qt::AlignVCenter, t.label);
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.setPen(text);
    p.drawText(QRectF(m.sx(i + 1.0) - 30, plot.bottom() + 2, 60, fm.height()),
               Qt::AlignHCenter | Qt::AlignTop, labels_[i]);
  }
  p.setPen(QPen(palette().color(QPalette::Mid), 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
}

void ParameterStabilityChart::drawCellPoints(QPainter& p, int k) const {
  const std::size_t n = labels_.size();
  const CellScale m{plotRect(k), yRange(k), n};
  const QRectF& plot = m.plot;
  p.save();
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  p.setPen(QPen(finalColor(), 2, Qt::DashLine));
  p.drawLine(QPointF(plot.left(), m.sy(final_value_[k])),
             QPointF(plot.right(), m.sy(final_value_[k])));
  for (std::size_t i = 0; i < n && i < points_[k].size(); ++i) {
    const Point& pt = points_[k][i];
    const QColor color = pt.flagged ? flaggedColor() : pointColor();
    const double x = m.sx(i + 1.0);
    if (std::isfinite(pt.sigma) && pt.sigma > 0) {
      const double top = m.sy(pt.value + pt.sigma), bottom = m.sy(pt.value - pt.sigma);
      p.setPen(QPen(color, 1.5));
      p.drawLine(QPointF(x, top), QPointF(x, bottom));
      p.drawLine(QPointF(x - 4, top), QPointF(x + 4, top));
      p.drawLine(QPointF(x - 4, bottom), QPointF(x + 4, bottom));
    }
    drawMarker(p, {x, m.sy(pt.value)}, color, pt.held);
  }
  p.restore();
}

}  // namespace auvmag::widgets
