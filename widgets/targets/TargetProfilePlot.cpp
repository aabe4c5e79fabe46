#include "targets/TargetProfilePlot.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "render/AxisTicks.hpp"
#include "render/SeriesPalette.hpp"

namespace auvmag::widgets {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
  // A flat profile still gets an axis a few units wide.
  void pad(double fraction, double minimum) {
    const double margin = std::max(fraction * (hi - lo), minimum);
    lo -= margin;
    hi += margin;
  }
};

}  // namespace

TargetProfilePlot::TargetProfilePlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("targetProfilePlot"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setProfiles({}, tr("Select a target to see its anomaly along its lines"));
}

void TargetProfilePlot::setProfiles(std::vector<TargetProfile> profiles, const QString& title) {
  profiles_ = std::move(profiles);
  title_ = title;
  update();
}

QSize TargetProfilePlot::sizeHint() const { return {300, 240}; }
QSize TargetProfilePlot::minimumSizeHint() const { return {180, 150}; }

void TargetProfilePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = fontMetrics();
  const int line_h = fm.height();
  p.setPen(palette().text().color());
  // The title wraps: in a narrow dock the σ must not be elided away.
  const QRect title_rect = fm.boundingRect(QRect(4, 2, width() - 8, 3 * line_h),
                                           Qt::AlignHCenter | Qt::TextWordWrap, title_);
  p.drawText(QRect(4, 2, width() - 8, title_rect.height()), Qt::AlignHCenter | Qt::TextWordWrap,
             title_);
  Range x, y;
  for (const TargetProfile& prof : profiles_) {
    for (double d : prof.distance_m) x.add(d);
    for (double v : prof.observed_nT) y.add(v);
    for (double v : prof.modelled_nT) y.add(v);
  }
  if (!x.valid() || !y.valid()) return;
  x.pad(0.02, 0.5);
  y.pad(0.08, 0.5);
  const int left = fm.horizontalAdvance(QStringLiteral("-0000")) + 8;
  const int top = 2 + title_rect.height() + line_h + 2;  // the unit above the axis
  const QRect plot(left, top, width() - left - 10, height() - top - 3 * line_h - 8);
  if (plot.width() < 40 || plot.height() < 30) return;
  drawAxes(p, plot, x.lo, x.hi, y.lo, y.hi);
  const auto at = [&](double d, double v) {
    return QPointF(plot.left() + (d - x.lo) / (x.hi - x.lo) * plot.width(),
                   plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height());
  };
  p.save();
  p.setClipRect(plot.adjusted(1, 1, -1, -1));
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const TargetProfile& prof = profiles_[k];
    const QColor colour = okabeIto(static_cast<int>(k));
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    for (std::size_t i = 0; i < prof.distance_m.size(); ++i)
      if (std::isfinite(prof.observed_nT[i]))
        p.drawEllipse(at(prof.distance_m[i], prof.observed_nT[i]), 2.2, 2.2);
    if (prof.modelled_nT.size() != prof.distance_m.size()) continue;
    QPainterPath path;
    for (std::size_t i = 0; i < prof.distance_m.size(); ++i)
      i == 0 ? path.moveTo(at(prof.distance_m[i], prof.modelled_nT[i]))
             : path.lineTo(at(prof.distance_m[i], prof.modelled_nT[i]));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(colour, 1.8));
    p.drawPath(path);
  }
  p.restore();
  drawLegend(p, QRect(plot.left(), height() - line_h - 3, plot.width(), line_h));
}

void TargetProfilePlot::drawAxes(QPainter& p, const QRect& plot, double x_lo, double x_hi,
                                 double y_lo, double y_hi) const {
  const QFontMetrics fm = fontMetrics();
  const int line_h = fm.height();
  const QColor grid = palette().mid().color();
  const QColor text = palette().text().color();
  p.setPen(QPen(grid, 0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  for (const Tick& t : valueTicks(x_lo, x_hi, std::max(2, plot.width() / 60))) {
    const double px = plot.left() + (t.value - x_lo) / (x_hi - x_lo) * plot.width();
    p.setPen(QPen(grid, 0, Qt::DotLine));
    p.drawLine(QPointF(px, plot.top()), QPointF(px, plot.bottom()));
    p.setPen(text);
    p.drawText(QRectF(px - 40, plot.bottom() + 2, 80, line_h), Qt::AlignCenter, t.label);
  }
  for (const Tick& t : valueTicks(y_lo, y_hi, std::max(2, plot.height() / 35))) {
    const double py = plot.bottom() - (t.value - y_lo) / (y_hi - y_lo) * plot.height();
    p.setPen(QPen(grid, 0, Qt::DotLine));
    p.drawLine(QPointF(plot.left(), py), QPointF(plot.right(), py));
    p.setPen(text);
    p.drawText(QRectF(0, py - line_h / 2.0, plot.left() - 4, line_h),
               Qt::AlignRight | Qt::AlignVCenter, t.label);
  }
  p.drawText(QRect(0, plot.top() - line_h - 2, plot.left() + 40, line_h),
             Qt::AlignLeft | Qt::AlignVCenter, tr("nT"));
  p.drawText(QRect(plot.left(), plot.bottom() + line_h + 2, plot.width(), line_h), Qt::AlignCenter,
             fm.elidedText(tr("distance along the line (m)"), Qt::ElideRight, plot.width()));
}

// One colour per line, then the key to the marks drawn as they are in the plot.
void TargetProfilePlot::drawLegend(QPainter& p, const QRect& row) const {
  const QFontMetrics fm = fontMetrics();
  const int mid = row.center().y();
  int x = row.left();
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const QString name =
        profiles_[k].line.empty() ? tr("off-line") : QString::fromStdString(profiles_[k].line);
    p.setPen(Qt::NoPen);
    p.setBrush(okabeIto(static_cast<int>(k)));
    p.drawRect(x, mid - 4, 8, 8);
    p.setPen(palette().text().color());
    p.drawText(QRect(x + 11, row.top(), fm.horizontalAdvance(name) + 2, row.height()),
               Qt::AlignVCenter, name);
    x += fm.horizontalAdvance(name) + 20;
  }
  const QString observed = tr("observed"), modelled = tr("dipole");
  const int key_w = 14 + fm.horizontalAdvance(observed) + 30 + fm.horizontalAdvance(modelled);
  if (x + key_w > row.right()) return;
  x = row.right() - key_w;
  const QColor text = palette().text().color();
  p.setPen(Qt::NoPen);
  p.setBrush(text);
  p.drawEllipse(QPointF(x + 4, mid), 2.2, 2.2);
  p.setPen(text);
  p.drawText(QRect(x + 10, row.top(), fm.horizontalAdvance(observed) + 2, row.height()),
             Qt::AlignVCenter, observed);
  x += 14 + fm.horizontalAdvance(observed) + 8;
  p.setPen(QPen(text, 1.8));
  p.drawLine(x, mid, x + 16, mid);
  p.drawText(QRect(x + 20, row.top(), fm.horizontalAdvance(modelled) + 2, row.height()),
             Qt::AlignVCenter, modelled);
}

}  // namespace auvmag::widgets
