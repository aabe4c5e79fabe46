#include "processing/CleaningSettingsBox.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

namespace auvmag::widgets {
namespace {

// The magnetometer channels the spike filter runs on (DespikeSettings::channel), all in nT.
constexpr const char* kDespikeChannels[] = {"tmi_cal", "tmi_raw", "mag_x",
                                            "mag_y",   "mag_z",   "f_ref"};

}  // namespace

CleaningSettingsBox::CleaningSettingsBox(QWidget* parent)
    : QGroupBox(tr("Cleaning (spikes, lag)"), parent) {
  setObjectName(QStringLiteral("cleaningSettings"));
  auto* form = new QFormLayout(this);
  despike_ = new QCheckBox(tr("Find spikes (non-linear filter)"));
  despike_->setObjectName(QStringLiteral("despikeBox"));
  channel_ = new QComboBox;
  for (const char* c : kDespikeChannels) channel_->addItem(QString::fromLatin1(c));
  threshold_ = new QDoubleSpinBox;
  threshold_->setObjectName(QStringLiteral("thresholdBox"));
  threshold_->setRange(0.01, 1e5);
  threshold_->setDecimals(2);
  threshold_->setSuffix(tr(" nT"));
  width_ = new QSpinBox;
  width_->setRange(1, 1000);
  width_->setSuffix(tr(" samples"));
  action_ = new QComboBox;
  action_->addItem(tr("Interpolate across"), static_cast<int>(cleaning::FlagAction::Interpolate));
  action_->addItem(tr("Leave out"), static_cast<int>(cleaning::FlagAction::Exclude));
  lag_mode_ = new QComboBox;
  lag_mode_->setObjectName(QStringLiteral("lagModeBox"));
  lag_mode_->addItem(tr("None"), static_cast<int>(cleaning::LagMode::None));
  lag_mode_->addItem(tr("Fixed"), static_cast<int>(cleaning::LagMode::Fixed));
  lag_mode_->addItem(tr("Estimate from the lines"), static_cast<int>(cleaning::LagMode::Estimate));
  lag_ = new QDoubleSpinBox;
  lag_->setObjectName(QStringLiteral("lagBox"));
  lag_->setRange(-60, 60);
  lag_->setDecimals(3);
  lag_->setSingleStep(0.05);
  lag_->setSuffix(tr(" s"));
  lag_estimate_ = new QLabel;
  lag_estimate_->setObjectName(QStringLiteral("lagEstimate"));
  lag_estimate_->setWordWrap(true);
  form->addRow(despike_);
  form->addRow(tr("Channel"), channel_);
  form->addRow(tr("Threshold"), threshold_);
  form->addRow(tr("Longest spike"), width_);
  form->addRow(tr("Spikes are"), action_);
  form->addRow(tr("Lag"), lag_mode_);
  form->addRow(tr("Lag (mag. late)"), lag_);
  form->addRow(lag_estimate_);
  setSettings({});

  const auto edited = [this] {
    updateEnabled();
    emit changed();
  };
  connect(despike_, &QCheckBox::toggled, this, edited);
  connect(channel_, &QComboBox::currentIndexChanged, this, edited);
  connect(threshold_, &QDoubleSpinBox::valueChanged, this, edited);
  connect(width_, &QSpinBox::valueChanged, this, edited);
  connect(action_, &QComboBox::currentIndexChanged, this, edited);
  connect(lag_mode_, &QComboBox::currentIndexChanged, this, edited);
  connect(lag_, &QDoubleSpinBox::valueChanged, this, edited);
}

void CleaningSettingsBox::fill(cleaning::CleaningSettings& settings) const {
  settings.despike.clear();
  const auto action = static_cast<cleaning::FlagAction>(action_->currentData().toInt());
  if (despike_->isChecked()) {
    cleaning::DespikeSettings d;
    d.channel = channel_->currentText().toStdString();
    d.threshold_nT = threshold_->value();
    d.width_samples = width_->value();
    d.action = action;
    settings.despike.push_back(d);
    settings.despike.insert(settings.despike.end(), more_despike_.begin(), more_despike_.end());
  }
  settings.added_spikes_action = action;
  settings.lag.mode = static_cast<cleaning::LagMode>(lag_mode_->currentData().toInt());
  settings.lag.lag_s = lag_->value();
}

void CleaningSettingsBox::setSettings(const cleaning::CleaningSettings& settings) {
  {
    const QSignalBlocker b1(despike_), b2(channel_), b3(threshold_), b4(width_), b5(action_),
        b6(lag_mode_), b7(lag_);
    const cleaning::DespikeSettings d =
        settings.despike.empty() ? cleaning::DespikeSettings{} : settings.despike.front();
    more_despike_.assign(
        settings.despike.empty() ? settings.despike.end() : settings.despike.begin() + 1,
        settings.despike.end());
    despike_->setChecked(!settings.despike.empty());
    const QString channel = QString::fromStdString(d.channel);
    if (channel_->findText(channel) < 0) channel_->addItem(channel);
    channel_->setCurrentIndex(channel_->findText(channel));
    threshold_->setValue(d.threshold_nT);
    width_->setValue(d.width_samples);
    action_->setCurrentIndex(action_->findData(static_cast<int>(settings.added_spikes_action)));
    lag_mode_->setCurrentIndex(lag_mode_->findData(static_cast<int>(settings.lag.mode)));
    lag_->setValue(settings.lag.lag_s);
  }
  updateEnabled();
}

void CleaningSettingsBox::setLagEstimate(const cleaning::LagEstimate* estimate) {
  if (!estimate) {
    lag_estimate_->clear();
    return;
  }
  lag_estimate_->setText(estimate->pairs == 0
                             ? tr("No pair of opposite adjacent lines to estimate the lag from.")
                             : tr("Estimated lag: %1 ± %2 s (1σ, %n line pair(s))", nullptr,
                                  static_cast<int>(estimate->pairs))
                                   .arg(estimate->lag_s, 0, 'f', 3)
                                   .arg(estimate->sigma_s, 0, 'f', 3));
}

QString CleaningSettingsBox::lagEstimateText() const { return lag_estimate_->text(); }

void CleaningSettingsBox::updateEnabled() {
  const bool despike = despike_->isChecked();
  for (QWidget* w : std::initializer_list<QWidget*>{channel_, threshold_, width_})
    w->setEnabled(despike);
  lag_->setEnabled(static_cast<cleaning::LagMode>(lag_mode_->currentData().toInt()) ==
                   cleaning::LagMode::Fixed);
}

}  // namespace auvmag::widgets
