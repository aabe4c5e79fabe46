#include "processing/LevellingSettingsBox.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>

namespace auvmag::widgets {
namespace {

// The model combo's data: levelling off, or the model's index.
constexpr int kOff = -1;

QDoubleSpinBox* metres(const QString& name) {
  auto* box = new QDoubleSpinBox;
  box->setObjectName(name);
  box->setRange(1, 1e5);
  box->setDecimals(0);
  box->setSingleStep(10);
  box->setSuffix(LevellingSettingsBox::tr(" m"));
  return box;
}

}  // namespace

LevellingSettingsBox::LevellingSettingsBox(QWidget* parent) : QGroupBox(tr("Levelling"), parent) {
  setObjectName(QStringLiteral("levellingSettings"));
  auto* form = new QFormLayout(this);
  model_ = new QComboBox;
  model_->setObjectName(QStringLiteral("levelModelBox"));
  model_->addItem(tr("Off"), kOff);
  model_->addItem(tr("Constant per profile"), static_cast<int>(levelling::LevelModel::Constant));
  model_->addItem(tr("Drift per profile"), static_cast<int>(levelling::LevelModel::Drift));
  hold_ = new QComboBox;
  hold_->setObjectName(QStringLiteral("holdProfileBox"));
  hold_->addItem(tr("mean (offsets sum to 0)"), QString());
  micro_ = new QCheckBox(tr("Micro-levelling of the grid"));
  micro_->setObjectName(QStringLiteral("microBox"));
  across_ = metres(QStringLiteral("microAcrossBox"));
  along_ = metres(QStringLiteral("microAlongBox"));
  auto* cutoffs = new QHBoxLayout;
  cutoffs->addWidget(across_);
  cutoffs->addWidget(along_);
  form->addRow(tr("Tie-line levelling"), model_);
  form->addRow(tr("Held fixed"), hold_);
  form->addRow(micro_);
  form->addRow(tr("Cutoffs across, along"), cutoffs);
  setSettings({});

  const auto edited = [this] {
    updateEnabled();
    emit changed();
  };
  connect(model_, &QComboBox::currentIndexChanged, this, edited);
  connect(hold_, &QComboBox::currentIndexChanged, this, edited);
  connect(micro_, &QCheckBox::toggled, this, edited);
  connect(across_, &QDoubleSpinBox::valueChanged, this, edited);
  connect(along_, &QDoubleSpinBox::valueChanged, this, edited);
}

pipeline::LevellingSettings LevellingSettingsBox::settings() const {
  pipeline::LevellingSettings s;
  const int model = model_->currentData().toInt();
  s.enabled = model != kOff;
  if (s.enabled) s.options.model = static_cast<levelling::LevelModel>(model);
  s.options.hold_profile = hold_->currentData().toString().toStdString();
  s.micro.enabled = micro_->isChecked();
  s.micro.cutoff_across_m = across_->value();
  s.micro.cutoff_along_m = along_->value();
  return s;
}

void LevellingSettingsBox::setSettings(const pipeline::LevellingSettings& s) {
  {
    const QSignalBlocker b1(model_), b2(hold_), b3(micro_), b4(across_), b5(along_);
    model_->setCurrentIndex(model_->findData(s.enabled ? static_cast<int>(s.options.model) : kOff));
    selectHold(QString::fromStdString(s.options.hold_profile));
    micro_->setChecked(s.micro.enabled);
    across_->setValue(s.micro.cutoff_across_m);
    along_->setValue(s.micro.cutoff_along_m);
  }
  updateEnabled();
}

void LevellingSettingsBox::setProfiles(const std::vector<std::string>& names) {
  const QString held = hold_->currentData().toString();
  {
    const QSignalBlocker block(hold_);
    while (hold_->count() > 1) hold_->removeItem(1);
    for (const std::string& name : names) {
      const QString profile = QString::fromStdString(name);
      hold_->addItem(profile, profile);
    }
    selectHold(held);
  }
}

void LevellingSettingsBox::selectHold(const QString& profile) {
  int index = hold_->findData(profile);
  if (index < 0) {
    hold_->addItem(profile, profile);
    index = hold_->count() - 1;
  }
  hold_->setCurrentIndex(index);
}

void LevellingSettingsBox::updateEnabled() {
  const bool on = model_->currentData().toInt() != kOff;
  hold_->setEnabled(on);
  micro_->setEnabled(on);
  across_->setEnabled(on && micro_->isChecked());
  along_->setEnabled(on && micro_->isChecked());
}

}  // namespace auvmag::widgets
