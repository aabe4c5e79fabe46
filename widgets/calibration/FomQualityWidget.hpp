#pragma once
// A calibration manoeuvre's quality before fitting (calibration::FomQuality, Oehler et al.
// 2024 §3): how long, how small a footprint, how much the main field varies across it, and
// how well headings and attitudes were covered, with the heading rose.

#include <QWidget>

#include "calibration/fom_quality.hpp"

class QBoxLayout;
class QFormLayout;
class QLabel;

namespace auvmag::widgets {

class HeadingRoseWidget;

class FomQualityWidget : public QWidget {
  Q_OBJECT

 public:
  explicit FomQualityWidget(QWidget* parent = nullptr);

  void setQuality(const calibration::FomQuality& quality);
  void clear();

  /// The text shown for a field: "start", "end", "duration", "samples", "footprint",
  /// "extents", "depth", "pitch", "roll", "igrf_range", "igrf_gradient", "heading_source",
  /// "heading_coverage", "sphere_coverage", "max_angle"; empty for an unknown key.
  QString valueText(const QString& key) const;
  HeadingRoseWidget* headingRose() const { return rose_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void addField(QFormLayout* form, const QString& key, const QString& label);
  void set(const QString& key, const QString& text);

  QList<QPair<QString, QLabel*>> fields_;
  HeadingRoseWidget* rose_ = nullptr;
  QBoxLayout* layout_ = nullptr;
};

}  // namespace auvmag::widgets
