#include "calibration/HeadingRoseWidget.hpp"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace auvmag::widgets {
namespace {

// Qt angles run counter-clockwise from 3 o'clock; headings clockwise from north.
double qtAngleDeg(double heading_deg) { return 90.0 - heading_deg; }

QPointF polar(const QPointF& centre, double radius, double heading_deg) {
  const double a = degToRad(heading_deg);
  return {centre.x() + radius * std::sin(a), centre.y() - radius * std::cos(a)};
}

}  // namespace

HeadingRoseWidget::HeadingRoseWidget(QWidget* parent) : QWidget(parent) {
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeadingRoseWidget::setHistogram(const std::array<std::size_t, 36>& samples_per_10deg_bin) {
  bins_ = samples_per_10deg_bin;
  setToolTip(coverageText());
  update();
}

double HeadingRoseWidget::coverageDeg() const {
  return 10.0 * static_cast<double>(
                    std::count_if(bins_.begin(), bins_.end(), [](std::size_t n) { return n > 0; }));
}

QString HeadingRoseWidget::coverageText() const {
  const double coverage = coverageDeg();
  if (coverage == 0) return tr("no heading data");
  return tr("%1° of 360°").arg(coverage, 0, 'f', 0);
}

QColor HeadingRoseWidget::barColor() { return QColor(31, 119, 180); }
QColor HeadingRoseWidget::emptyBinColor() { return QColor(214, 39, 40); }

// Around the disc: a compass letter and its gap on each side, the caption below.
QSize HeadingRoseWidget::sizeForDisc(int diameter_px) const {
  const QFontMetrics fm(font());
  return {diameter_px + 2 * (fm.horizontalAdvance(QStringLiteral("W")) + 6),
          diameter_px + (fm.height() + 4) + 2 * (fm.height() + 2)};
}

double HeadingRoseWidget::discDiameter() const {
  const QSize frame = sizeForDisc(0);
  return std::min(width() - frame.width(), height() - frame.height());
}

QSize HeadingRoseWidget::sizeHint() const { return sizeForDisc(220); }
QSize HeadingRoseWidget::minimumSizeHint() const { return sizeForDisc(kMinimumDiscPx); }

void HeadingRoseWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm(font());
  const double label_h = fm.height();
  const double caption_h = fm.height() + 4;
  const double side = discDiameter();
  if (side < 10) return;
  const double radius = side / 2.0;
  const QPointF centre(width() / 2.0, label_h + 2 + radius);
  const QRectF disc(centre.x() - radius, centre.y() - radius, 2 * radius, 2 * radius);

  const QColor grid = palette().color(QPalette::Mid);
  p.setPen(QPen(grid, 1));
  p.setBrush(palette().color(QPalette::Base));
  p.drawEllipse(disc);
  p.setBrush(Qt::NoBrush);
  for (double f : {1.0 / 3.0, 2.0 / 3.0}) p.drawEllipse(centre, radius * f, radius * f);
  for (int h = 0; h < 360; h += 30) p.drawLine(centre, polar(centre, radius, h));

  const std::size_t max_count = *std::max_element(bins_.begin(), bins_.end());
  for (int b = 0; b < 36; ++b) {
    const double start_deg = qtAngleDeg(10.0 * b + 10.0);
    if (bins_[b] == 0) {
      // A thick rim arc: an unvisited heading is visible even where neighbours are long.
      p.setPen(QPen(emptyBinColor(), std::max(3.0, radius * 0.05), Qt::SolidLine, Qt::FlatCap));
      p.drawArc(disc.adjusted(2, 2, -2, -2), static_cast<int>(std::lround(start_deg * 16)),
                10 * 16);
      continue;
    }
    const double r = radius * static_cast<double>(bins_[b]) / static_cast<double>(max_count);
    const QRectF box(centre.x() - r, centre.y() - r, 2 * r, 2 * r);
    QPainterPath wedge(centre);
    wedge.arcTo(box, start_deg, 10.0);
    wedge.closeSubpath();
    p.setPen(QPen(barColor().darker(130), 0.5));
    p.setBrush(barColor());
    p.drawPath(wedge);
  }

  p.setPen(palette().color(QPalette::WindowText));
  const QString north = tr("N"), east = tr("E"), south = tr("S"), west = tr("W");
  p.drawText(QRectF(centre.x() - 20, centre.y() - radius - label_h - 2, 40, label_h),
             Qt::AlignCenter, north);
  p.drawText(QRectF(centre.x() - 20, centre.y() + radius + 2, 40, label_h), Qt::AlignCenter, south);
  p.drawText(QRectF(centre.x() + radius + 3, centre.y() - label_h / 2, 40, label_h),
             Qt::AlignLeft | Qt::AlignVCenter, east);
  p.drawText(QRectF(centre.x() - radius - 43, centre.y() - label_h / 2, 40, label_h),
             Qt::AlignRight | Qt::AlignVCenter, west);
  p.drawText(QRectF(0, height() - caption_h, width(), caption_h), Qt::AlignCenter,
             tr("Heading coverage: %1").arg(coverageText()));
}

}  // namespace auvmag::widgets
