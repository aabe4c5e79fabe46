#include "targets/TargetSettingsBox.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSignalBlocker>

namespace auvmag::widgets {
namespace {

QDoubleSpinBox* spinBox(QWidget* parent, const char* name, double lo, double hi, double step,
                        int decimals, const QString& suffix) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(QString::fromLatin1(name));
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

TargetSettingsBox::TargetSettingsBox(QWidget* parent) : QGroupBox(tr("Detection"), parent) {
  setObjectName(QStringLiteral("targetSettings"));
  auto* form = new QFormLayout(this);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  threshold_ = spinBox(this, "thresholdBox", 0, 1000, 0.1, 2, tr(" nT/m"));
  threshold_->setSpecialValueText(tr("auto"));
  threshold_->setToolTip(
      tr("Analytic-signal level a pick must exceed; auto (0): the noise factor × the map's "
         "robust noise"));
  form->addRow(tr("Threshold:"), threshold_);
  noise_factor_ = spinBox(this, "noiseFactorBox", 1, 100, 0.5, 1, QString());
  noise_factor_->setToolTip(
      tr("With an auto threshold: the threshold as a multiple of the analytic signal's robust "
         "noise (1.4826 × MAD)"));
  form->addRow(tr("Noise factor:"), noise_factor_);
  separation_ = spinBox(this, "separationBox", 0.5, 500, 0.5, 1, tr(" m"));
  separation_->setToolTip(tr("Two picks closer than this are one target"));
  form->addRow(tr("Min. separation:"), separation_);
  radius_ = spinBox(this, "radiusBox", 1, 500, 1, 1, tr(" m"));
  radius_->setToolTip(tr("Along-track samples within this distance of a pick are fitted"));
  form->addRow(tr("Sample radius:"), radius_);
  euler_ = new QCheckBox(tr("Euler depth (SI 3)"), this);
  euler_->setObjectName(QStringLiteral("eulerBox"));
  euler_->setToolTip(tr("A second depth estimate by Euler deconvolution of the grid"));
  form->addRow(euler_);
  setOptions(options_);

  for (QDoubleSpinBox* box : {threshold_, noise_factor_, separation_, radius_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      updateEnabled();
      emit changed();
    });
  connect(euler_, &QCheckBox::toggled, this, &TargetSettingsBox::changed);
}

targets::DetectionOptions TargetSettingsBox::options() const {
  targets::DetectionOptions o = options_;
  o.threshold_nT_per_m = threshold_->value();
  o.noise_factor = noise_factor_->value();
  o.min_separation_m = separation_->value();
  o.sample_radius_m = radius_->value();
  o.euler = euler_->isChecked();
  return o;
}

void TargetSettingsBox::setOptions(const targets::DetectionOptions& options) {
  options_ = options;
  const QSignalBlocker b1(threshold_), b2(noise_factor_), b3(separation_), b4(radius_), b5(euler_);
  threshold_->setValue(options.threshold_nT_per_m);
  noise_factor_->setValue(options.noise_factor);
  separation_->setValue(options.min_separation_m);
  radius_->setValue(options.sample_radius_m);
  euler_->setChecked(options.euler);
  updateEnabled();
}

void TargetSettingsBox::updateEnabled() { noise_factor_->setEnabled(threshold_->value() == 0); }

}  // namespace auvmag::widgets
