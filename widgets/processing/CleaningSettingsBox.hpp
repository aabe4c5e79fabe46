#pragma once
// The spike filter's and the lag's settings (project.json "cleaning", docs/spec.md §4.3) in the
// processing settings, with the lag the last processing estimated. The masks and the
// analyst's single-spike decisions are drawn on the views and listed in MaskListWidget.

#include <QGroupBox>

#include "cleaning/cleaning.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace auvmag::widgets {

class CleaningSettingsBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit CleaningSettingsBox(QWidget* parent = nullptr);

  /// Writes the box's despike, spike action and lag into `settings`; the masks and the
  /// spike decisions are left as they are. Despike entries beyond the first are kept.
  void fill(cleaning::CleaningSettings& settings) const;
  /// Shows the settings' first despike entry (or the defaults, unticked) and the lag.
  void setSettings(const cleaning::CleaningSettings& settings);
  /// The last processing's estimate; null clears it.
  void setLagEstimate(const cleaning::LagEstimate* estimate);
  QString lagEstimateText() const;

  QCheckBox* despikeBox() const { return despike_; }
  QDoubleSpinBox* thresholdBox() const { return threshold_; }
  QComboBox* lagModeBox() const { return lag_mode_; }
  QDoubleSpinBox* lagBox() const { return lag_; }

 signals:
  void changed();

 private:
  void updateEnabled();

  QCheckBox* despike_ = nullptr;
  QComboBox* channel_ = nullptr;
  QDoubleSpinBox* threshold_ = nullptr;
  QSpinBox* width_ = nullptr;
  QComboBox* action_ = nullptr;
  QComboBox* lag_mode_ = nullptr;
  QDoubleSpinBox* lag_ = nullptr;
  QLabel* lag_estimate_ = nullptr;
  std::vector<cleaning::DespikeSettings> more_despike_;
};

}  // namespace auvmag::widgets
