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

QSize TargetProfilePlot::sizeHint() const { return {420, 240}; }
QSize TargetProfilePlot::minimumSizeHint() const { return {240, 150}; }

void TargetProfilePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm = fontMetrics();
  const int line_h = fm.height();
  p.setPen(palette().text().color());
  const QRect title_rect(4, 2, width() - 8, line_h);
  p.drawText(title_rect, Qt::AlignHCenter | Qt::AlignVCenter,
             fm.elidedText(title_, Qt::ElideRight, title_rect.width()));
  Range x, y;
  for (const TargetProfile& prof : profiles_) {
    for (double d : prof.distance_m) x.add(d);
    for (double v : prof.observed_nT) y.add(v);
    for (double v : prof.modelled_nT) y.add(v);
  }
  if (!x.valid() || !y.valid()) return;
  x.pad(0.02, 0.5);
  y.pad(0.08, 0.5);
  const int left = fm.horizontalAdvance(QStringLiteral("-0000.0")) + 8;
  const int legend_h = line_h + 4;
  const QRect plot(left, title_rect.bottom() + 6, width() - left - 10,
                   height() - title_rect.bottom() - 6 - 2 * line_h - legend_h - 6);
  if (plot.width() < 40 || plot.height() < 30) return;
  const auto px = [&](double v) { return plot.left() + (v - x.lo) / (x.hi - x.lo) * plot.width(); };
  const auto py = [&](double v) {
    return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height();
  };
  const QColor grid = palette().mid().color();
  p.setPen(QPen(grid, 0));
  p.drawRect(plot);
  for (const Tick& t : valueTicks(x.lo, x.hi, std::max(2, plot.width() / 70))) {
    p.setPen(QPen(grid, 0, Qt::DotLine));
    p.drawLine(QPointF(px(t.value), plot.top()), QPointF(px(t.value), plot.bottom()));
    p.setPen(palette().text().color());
    p.drawText(QRectF(px(t.value) - 40, plot.bottom() + 2, 80, line_h), Qt::AlignCenter, t.label);
  }
  for (const Tick& t : valueTicks(y.lo, y.hi, std::max(2, plot.height() / 35))) {
    p.setPen(QPen(grid, 0, Qt::DotLine));
    p.drawLine(QPointF(plot.left(), py(t.value)), QPointF(plot.right(), py(t.value)));
    p.setPen(palette().text().color());
    p.drawText(QRectF(0, py(t.value) - line_h / 2.0, left - 4, line_h),
               Qt::AlignRight | Qt::AlignVCenter, t.label);
  }
  p.drawText(QRect(plot.left(), plot.bottom() + line_h + 2, plot.width(), line_h), Qt::AlignCenter,
             tr("Distance along the line from the closest approach (m); anomaly (nT)"));

  int legend_x = plot.left();
  const int legend_y = height() - legend_h + 2;
  p.save();
  p.setClipRect(plot.adjusted(1, 1, -1, -1));
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const TargetProfile& prof = profiles_[k];
    const QColor colour = okabeIto(static_cast<int>(k));
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    for (std::size_t i = 0; i < prof.distance_m.size(); ++i)
      if (std::isfinite(prof.observed_nT[i]))
        p.drawEllipse(QPointF(px(prof.distance_m[i]), py(prof.observed_nT[i])), 2.2, 2.2);
    if (prof.modelled_nT.size() != prof.distance_m.size()) continue;
    QPainterPath path;
    for (std::size_t i = 0; i < prof.distance_m.size(); ++i) {
      const QPointF q(px(prof.distance_m[i]), py(prof.modelled_nT[i]));
      i == 0 ? path.moveTo(q) : path.lineTo(q);
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(colour, 1.8));
    p.drawPath(path);
  }
  p.restore();
  // Legend: one entry per line, then the key to the marks.
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const QString name = profiles_[k].line.empty() ? tr("off-line")
                                                    : QString::fromStdString(profiles_[k].line);
    p.setPen(Qt::NoPen);
    p.setBrush(okabeIto(static_cast<int>(k)));
    p.drawRect(legend_x, legend_y + line_h / 2 - 4, 8, 8);
    p.setPen(palette().text().color());
    p.drawText(legend_x + 11, legend_y, fm.horizontalAdvance(name) + 2, line_h, Qt::AlignVCenter,
               name);
    legend_x += fm.horizontalAdvance(name) + 22;
  }
  const QString key = tr("dots: observed, lines: modelled dipole");
  p.drawText(QRect(legend_x, legend_y, std::max(0, plot.right() - legend_x), line_h),
             Qt::AlignRight | Qt::AlignVCenter, fm.elidedText(key, Qt::ElideRight, plot.right() - legend_x));
}

}  // namespace auvmag::widgets
