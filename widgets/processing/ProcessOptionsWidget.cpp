#include "processing/ProcessOptionsWidget.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "levelling/levelling.hpp"
#include "processing/CleaningSettingsBox.hpp"
#include "processing/LevellingSettingsBox.hpp"
#include "processing/butterworth.hpp"

namespace auvmag::widgets {
namespace {

QDoubleSpinBox* spin(double lo, double hi, double step, int decimals, const QString& suffix) {
  auto* box = new QDoubleSpinBox;
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  return box;
}

}  // namespace

ProcessOptionsWidget::ProcessOptionsWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  auto* filter = new QGroupBox(tr("Low-pass filter (Butterworth, zero phase)"));
  auto* filter_form = new QFormLayout(filter);
  cutoff_ = spin(0.01, 5.0, 0.05, 3, tr(" Hz"));
  cutoff_->setObjectName(QStringLiteral("cutoffBox"));
  order_ = new QSpinBox;
  order_->setRange(1, 10);
  order_->setObjectName(QStringLiteral("orderBox"));
  response_ = new QLabel;
  response_->setWordWrap(true);
  preview_ = new QCheckBox(tr("Live preview on the visible range"));
  preview_->setChecked(true);
  filter_form->addRow(tr("Cutoff"), cutoff_);
  filter_form->addRow(tr("Order"), order_);
  filter_form->addRow(response_);
  filter_form->addRow(preview_);
  layout->addWidget(filter);

  auto* profiles = new QGroupBox(tr("Profiles"));
  auto* profile_form = new QFormLayout(profiles);
  detect_profiles_ =
      new QCheckBox(tr("Find the profiles from the track (ignore the log's line column)"));
  min_length_ = spin(1, 1e5, 10, 0, tr(" m"));
  max_spread_ = spin(1, 45, 1, 1, tr(" °"));
  survey_axes_ = new QCheckBox(tr("Only runs along the survey's two axes"));
  profile_form->addRow(detect_profiles_);
  profile_form->addRow(tr("Shortest profile"), min_length_);
  profile_form->addRow(tr("Course spread"), max_spread_);
  profile_form->addRow(survey_axes_);
  layout->addWidget(profiles);

  cleaning_ = new CleaningSettingsBox(this);
  layout->addWidget(cleaning_);
  levelling_ = new LevellingSettingsBox(this);
  layout->addWidget(levelling_);

  auto* grid = new QGroupBox(tr("Grid"));
  auto* grid_form = new QFormLayout(grid);
  grid_field_ = new QComboBox;
  for (const char* f : {"anomaly", "tmi_filt", "tmi_cal", "tmi_raw"})
    grid_field_->addItem(QString::fromLatin1(f));
  cell_ = spin(0.1, 1000, 0.5, 2, tr(" m"));
  method_ = new QComboBox;
  method_->addItem(tr("Natural neighbour (Sibson)"),
                   static_cast<int>(gridding::Method::NaturalNeighbour));
  method_->addItem(tr("Linear (Delaunay)"), static_cast<int>(gridding::Method::Linear));
  max_distance_ = spin(0, 1e4, 0.5, 2, tr(" m"));
  max_distance_->setSpecialValueText(tr("3 × cell"));
  grid_form->addRow(tr("Field"), grid_field_);
  grid_form->addRow(tr("Cell size"), cell_);
  grid_form->addRow(tr("Method"), method_);
  grid_form->addRow(tr("No data beyond"), max_distance_);
  layout->addWidget(grid);
  layout->addStretch(1);

  setProcessOptions({});
  setGridSettings({});

  const auto changed = [this] {
    updateResponseText();
    emit optionsChanged();
  };
  connect(cutoff_, &QDoubleSpinBox::valueChanged, this, changed);
  connect(order_, &QSpinBox::valueChanged, this, changed);
  connect(preview_, &QCheckBox::toggled, this, changed);
  for (QCheckBox* box : {detect_profiles_, survey_axes_})
    connect(box, &QCheckBox::toggled, this, changed);
  for (QDoubleSpinBox* box : {min_length_, max_spread_, cell_, max_distance_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, changed);
  }
  connect(grid_field_, &QComboBox::currentIndexChanged, this, changed);
  connect(cleaning_, &CleaningSettingsBox::changed, this, changed);
  connect(levelling_, &LevellingSettingsBox::changed, this, [this, changed] {
    updateGridFields();
    changed();
  });
  connect(method_, &QComboBox::currentIndexChanged, this, changed);
}

processing::ProcessOptions ProcessOptionsWidget::processOptions() const {
  processing::ProcessOptions o;
  o.filter.lowpass_Hz = cutoff_->value();
  o.filter.order = order_->value();
  o.detect_profiles = detect_profiles_->isChecked();
  o.profiles.min_length_m = min_length_->value();
  o.profiles.max_spread_deg = max_spread_->value();
  o.profiles.survey_axes_only = survey_axes_->isChecked();
  cleaning_->fill(o.cleaning);
  return o;
}

void ProcessOptionsWidget::setProcessOptions(const processing::ProcessOptions& o) {
  {
    const QSignalBlocker b1(cutoff_), b2(order_), b3(detect_profiles_), b4(min_length_),
        b5(max_spread_), b6(survey_axes_);
    cutoff_->setValue(o.filter.lowpass_Hz);
    order_->setValue(o.filter.order);
    detect_profiles_->setChecked(o.detect_profiles);
    min_length_->setValue(o.profiles.min_length_m);
    max_spread_->setValue(o.profiles.max_spread_deg);
    survey_axes_->setChecked(o.profiles.survey_axes_only);
    const QSignalBlocker b7(cleaning_);
    cleaning_->setSettings(o.cleaning);
  }
  updateResponseText();
  emit optionsChanged();
}

pipeline::GridSettings ProcessOptionsWidget::gridSettings() const {
  pipeline::GridSettings s;
  s.field = grid_field_->currentText().toStdString();
  s.options.cell_m = cell_->value();
  s.options.method = static_cast<gridding::Method>(method_->currentData().toInt());
  s.options.max_distance_m = max_distance_->value();
  s.options.thinning = thinning_;
  return s;
}

void ProcessOptionsWidget::setGridSettings(const pipeline::GridSettings& s) {
  {
    const QSignalBlocker b1(grid_field_), b2(cell_), b3(method_), b4(max_distance_);
    const QString name = QString::fromStdString(s.field);
    int field = grid_field_->findText(name);
    if (field < 0) {
      grid_field_->addItem(name);
      field = grid_field_->count() - 1;
    }
    grid_field_->setCurrentIndex(field);
    cell_->setValue(s.options.cell_m);
    method_->setCurrentIndex(std::max(0, method_->findData(static_cast<int>(s.options.method))));
    max_distance_->setValue(s.options.max_distance_m);
  }
  thinning_ = s.options.thinning;
  emit optionsChanged();
}

pipeline::LevellingSettings ProcessOptionsWidget::levellingSettings() const {
  return levelling_->settings();
}

void ProcessOptionsWidget::setLevellingSettings(const pipeline::LevellingSettings& settings) {
  {
    const QSignalBlocker block(levelling_);
    levelling_->setSettings(settings);
  }
  updateGridFields();
  emit optionsChanged();
}

void ProcessOptionsWidget::updateGridFields() {
  const QString levelled = QString::fromLatin1(levelling::kLevelledField);
  const int index = grid_field_->findText(levelled);
  const QSignalBlocker block(grid_field_);
  if (levelling_->settings().enabled) {
    if (index < 0) grid_field_->insertItem(1, levelled);
    return;
  }
  if (index < 0) return;
  if (grid_field_->currentIndex() == index)
    grid_field_->setCurrentIndex(grid_field_->findText(QStringLiteral("anomaly")));
  grid_field_->removeItem(index);
}

bool ProcessOptionsWidget::previewEnabled() const { return preview_->isChecked(); }

void ProcessOptionsWidget::setSampleRate(double rate_Hz) {
  rate_Hz_ = rate_Hz;
  updateResponseText();
}

void ProcessOptionsWidget::updateResponseText() {
  if (!(rate_Hz_ > 0) || cutoff_->value() >= rate_Hz_ / 2) {
    response_->setText(rate_Hz_ > 0 ? tr("The cutoff must be below the Nyquist frequency (%1 Hz).")
                                          .arg(rate_Hz_ / 2, 0, 'g', 3)
                                    : QString());
    return;
  }
  // Forward-backward filtering squares the gain: report what the data actually get.
  const auto gain = [&](double f_Hz) {
    const double g = processing::butterworthGain(order_->value(), cutoff_->value(), rate_Hz_, f_Hz);
    return g * g;
  };
  response_->setText(
      tr("Gain (zero phase): %1 at 0.1 Hz, %2 at the cutoff, %3 at 1 Hz; sampled at %4 Hz.")
          .arg(gain(0.1), 0, 'f', 3)
          .arg(gain(cutoff_->value()), 0, 'f', 3)
          .arg(gain(1.0), 0, 'g', 2)
          .arg(rate_Hz_, 0, 'g', 3));
}

}  // namespace auvmag::widgets
