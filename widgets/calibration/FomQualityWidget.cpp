#include "calibration/FomQualityWidget.hpp"

#include <QBoxLayout>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QResizeEvent>
#include <QVBoxLayout>
#include <cmath>

#include "calibration/HeadingRoseWidget.hpp"
#include "common/time.hpp"

namespace auvmag::widgets {
namespace {

QString hms(double seconds) {
  const auto total_s = static_cast<long long>(std::llround(seconds));
  return QStringLiteral("%1:%2:%3")
      .arg(total_s / 3600)
      .arg((total_s / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(total_s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

FomQualityWidget::FomQualityWidget(QWidget* parent) : QWidget(parent) {
  layout_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
  layout_->setContentsMargins(0, 0, 0, 0);
  QBoxLayout* layout = layout_;
  auto* box = new QGroupBox(tr("Calibration manoeuvre"), this);
  auto* form = new QFormLayout(box);
  form->setLabelAlignment(Qt::AlignRight);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  // Fifteen rows and the rose share a side dock: tight rows leave the rose its room.
  form->setVerticalSpacing(2);
  form->setContentsMargins(6, 4, 6, 4);
  addField(form, QStringLiteral("start"), tr("Start (UTC):"));
  addField(form, QStringLiteral("end"), tr("End (UTC):"));
  addField(form, QStringLiteral("duration"), tr("Duration:"));
  addField(form, QStringLiteral("samples"), tr("Samples:"));
  addField(form, QStringLiteral("footprint"), tr("Footprint:"));
  addField(form, QStringLiteral("extents"), tr("Extents:"));
  addField(form, QStringLiteral("depth"), tr("Depth:"));
  addField(form, QStringLiteral("pitch"), tr("Pitch:"));
  addField(form, QStringLiteral("roll"), tr("Roll:"));
  addField(form, QStringLiteral("igrf_range"), tr("IGRF range over footprint:"));
  addField(form, QStringLiteral("igrf_gradient"), tr("IGRF horizontal gradient:"));
  addField(form, QStringLiteral("heading_source"), tr("Heading from:"));
  addField(form, QStringLiteral("heading_coverage"), tr("Heading coverage:"));
  addField(form, QStringLiteral("sphere_coverage"), tr("Field directions (sphere):"));
  addField(form, QStringLiteral("max_angle"), tr("Max angle from mean:"));
  layout->addWidget(box, 3);

  auto* rose_box = new QGroupBox(tr("Headings"), this);
  auto* rose_layout = new QVBoxLayout(rose_box);
  rose_layout->setContentsMargins(4, 4, 4, 4);
  rose_ = new HeadingRoseWidget(rose_box);
  rose_->setObjectName(QStringLiteral("headingRose"));
  rose_layout->addWidget(rose_);
  layout->addWidget(rose_box, 2);
  clear();
}

void FomQualityWidget::resizeEvent(QResizeEvent* event) {
  // Side by side when there is room, the rose under the figures in a narrow dock; there the
  // figures keep their height and the rose takes what is left.
  const QBoxLayout::Direction direction =
      event->size().width() < 560 ? QBoxLayout::TopToBottom : QBoxLayout::LeftToRight;
  if (direction != layout_->direction()) {  // each change lays the sheet out again
    const bool stacked = direction == QBoxLayout::TopToBottom;
    layout_->setDirection(direction);
    layout_->setStretch(0, stacked ? 0 : 3);
    layout_->setStretch(1, stacked ? 1 : 2);
  }
  QWidget::resizeEvent(event);
}

void FomQualityWidget::addField(QFormLayout* form, const QString& key, const QString& label) {
  auto* value = new QLabel(this);
  value->setObjectName(key);
  value->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Long values ("horizontal field direction (no heading column)") wrap, not widen the dock.
  value->setWordWrap(true);
  form->addRow(label, value);
  fields_.append({key, value});
}

void FomQualityWidget::set(const QString& key, const QString& text) {
  for (const auto& [k, label] : fields_)
    if (k == key) label->setText(text);
}

QString FomQualityWidget::valueText(const QString& key) const {
  for (const auto& [k, label] : fields_)
    if (k == key) return label->text();
  return {};
}

void FomQualityWidget::clear() {
  for (const auto& field : fields_) field.second->setText(tr("—"));
  rose_->setHistogram({});
}

void FomQualityWidget::setQuality(const calibration::FomQuality& q) {
  clear();
  const QLocale locale;
  const QString none = tr("—");
  auto number = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
  auto range = [&](double lo, double hi, int decimals, const QString& unit) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return tr("not in the log");
    return tr("%1 … %2 %3").arg(number(lo, decimals), number(hi, decimals), unit);
  };

  set(QStringLiteral("start"), QString::fromStdString(formatIsoTime(q.interval.start_s, 3)));
  set(QStringLiteral("end"), QString::fromStdString(formatIsoTime(q.interval.end_s, 3)));
  set(QStringLiteral("duration"), tr("%1 s (%2)").arg(number(q.duration_s, 1), hms(q.duration_s)));
  set(QStringLiteral("samples"), locale.toString(static_cast<qulonglong>(q.samples)));
  if (q.has_position) {
    set(QStringLiteral("footprint"), tr("%1 m (diagonal)").arg(number(q.footprint_m, 1)));
    set(QStringLiteral("extents"),
        tr("%1 m east × %2 m north").arg(number(q.extent_east_m, 1), number(q.extent_north_m, 1)));
  } else {
    const QString no_position = tr("no position in the log");
    set(QStringLiteral("footprint"), no_position);
    set(QStringLiteral("extents"), no_position);
  }
  set(QStringLiteral("depth"), range(q.depth_min_m, q.depth_max_m, 1, tr("m")));
  set(QStringLiteral("pitch"), range(q.pitch_min_deg, q.pitch_max_deg, 1, tr("°")));
  set(QStringLiteral("roll"), range(q.roll_min_deg, q.roll_max_deg, 1, tr("°")));
  set(QStringLiteral("igrf_range"),
      std::isfinite(q.igrf_range_nT) ? tr("%1 nT").arg(number(q.igrf_range_nT, 2)) : none);
  set(QStringLiteral("igrf_gradient"), std::isfinite(q.igrf_gradient_nT_per_m)
                                           ? tr("%1 nT/m").arg(number(q.igrf_gradient_nT_per_m, 4))
                                           : none);
  const QString source = QString::fromStdString(q.heading_source);
  set(QStringLiteral("heading_source"), source == QLatin1String("heading") ? tr("heading column")
                                        : source == QLatin1String("mag_xy")
                                            ? tr("horizontal field direction (no heading column)")
                                            : (source.isEmpty() ? none : source));
  set(QStringLiteral("heading_coverage"), tr("%1° of 360°").arg(number(q.heading_coverage_deg, 0)));
  set(QStringLiteral("sphere_coverage"),
      tr("%1 % of the cells").arg(number(100.0 * q.sphere_coverage, 1)));
  set(QStringLiteral("max_angle"), tr("%1°").arg(number(q.max_angle_from_mean_deg, 1)));
  rose_->setHistogram(q.heading_histogram);
}

}  // namespace auvmag::widgets
