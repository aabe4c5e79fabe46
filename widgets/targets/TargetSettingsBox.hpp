#pragma once
// The main options of the target detection (project.json "target_detection", docs/spec.md
// §17): the analytic-signal threshold or its noise factor, the picks' minimum separation, the
// radius of the samples fitted, and Euler deconvolution on or off. The other options are kept
// as the project gives them.

#include <QGroupBox>

#include "targets/detect.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace auvmag::widgets {

class TargetSettingsBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit TargetSettingsBox(QWidget* parent = nullptr);

  targets::DetectionOptions options() const;
  void setOptions(const targets::DetectionOptions& options);

  QDoubleSpinBox* thresholdBox() const { return threshold_; }
  QDoubleSpinBox* noiseFactorBox() const { return noise_factor_; }
  QDoubleSpinBox* separationBox() const { return separation_; }
  QDoubleSpinBox* radiusBox() const { return radius_; }
  QCheckBox* eulerBox() const { return euler_; }

 signals:
  void changed();

 private:
  void updateEnabled();

  targets::DetectionOptions options_;
  QDoubleSpinBox* threshold_ = nullptr;
  QDoubleSpinBox* noise_factor_ = nullptr;
  QDoubleSpinBox* separation_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QCheckBox* euler_ = nullptr;
};

}  // namespace auvmag::widgets
