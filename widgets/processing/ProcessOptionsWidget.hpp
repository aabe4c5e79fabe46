#pragma once
// The processing settings of a survey (docs/spec.md §2 `process` and `grid`): low-pass cutoff and
// order, where the profiles come from, the spike filter and the lag, and the grid. The workstation
// reads them into the project and, while "live preview" is on, filters the visible range as they
// change. The levelling settings offer anomaly_lev as the grid's field while levelling is on.

#include <QString>
#include <QWidget>

#include "pipeline/settings.hpp"
#include "processing/process.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace auvmag::widgets {

class CleaningSettingsBox;
class LevellingSettingsBox;

class ProcessOptionsWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ProcessOptionsWidget(QWidget* parent = nullptr);

  processing::ProcessOptions processOptions() const;
  void setProcessOptions(const processing::ProcessOptions& options);
  pipeline::GridSettings gridSettings() const;
  void setGridSettings(const pipeline::GridSettings& settings);
  pipeline::LevellingSettings levellingSettings() const;
  void setLevellingSettings(const pipeline::LevellingSettings& settings);
  bool previewEnabled() const;
  /// The sample rate the filter response text refers to (Hz); 0 hides it.
  void setSampleRate(double rate_Hz);

  QDoubleSpinBox* cutoffBox() const { return cutoff_; }
  QSpinBox* orderBox() const { return order_; }
  CleaningSettingsBox* cleaningBox() const { return cleaning_; }
  LevellingSettingsBox* levellingBox() const { return levelling_; }
  QComboBox* gridFieldBox() const { return grid_field_; }

 signals:
  /// Any setting changed by the user or by a setter.
  void optionsChanged();

 private:
  void updateResponseText();
  /// anomaly_lev among the grid fields only while levelling is on; anomaly when it goes.
  void updateGridFields();

  QDoubleSpinBox* cutoff_ = nullptr;
  QSpinBox* order_ = nullptr;
  QLabel* response_ = nullptr;
  QCheckBox* preview_ = nullptr;
  QCheckBox* detect_profiles_ = nullptr;
  QDoubleSpinBox* min_length_ = nullptr;
  QDoubleSpinBox* max_spread_ = nullptr;
  QCheckBox* survey_axes_ = nullptr;
  CleaningSettingsBox* cleaning_ = nullptr;
  LevellingSettingsBox* levelling_ = nullptr;
  QComboBox* grid_field_ = nullptr;
  QDoubleSpinBox* cell_ = nullptr;
  QComboBox* method_ = nullptr;
  QDoubleSpinBox* max_distance_ = nullptr;
  /// The project's grid.thinning, which has no control here: kept through the round trip.
  gridding::Thinning thinning_ = gridding::Thinning::BlockMedian;
  double rate_Hz_ = 0;
};

}  // namespace auvmag::widgets
