#pragma once
// The tie-line levelling's and the micro-levelling's settings (project.json "levelling",
// pipeline::LevellingSettings) in the processing settings. The profile held fixed is chosen
// among the last processing's profiles; a saved one is kept before any processing.

#include <QGroupBox>
#include <string>
#include <vector>

#include "pipeline/settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace auvmag::widgets {

class LevellingSettingsBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit LevellingSettingsBox(QWidget* parent = nullptr);

  pipeline::LevellingSettings settings() const;
  void setSettings(const pipeline::LevellingSettings& settings);
  /// The profiles the held one is chosen among (the last processing's line names).
  void setProfiles(const std::vector<std::string>& names);

  QComboBox* modelBox() const { return model_; }
  QComboBox* holdBox() const { return hold_; }
  QCheckBox* microBox() const { return micro_; }
  QDoubleSpinBox* acrossBox() const { return across_; }
  QDoubleSpinBox* alongBox() const { return along_; }

 signals:
  void changed();

 private:
  void updateEnabled();
  /// Selects `profile` ("" = the mean), adding it when it is not among the items.
  void selectHold(const QString& profile);

  QComboBox* model_ = nullptr;
  QComboBox* hold_ = nullptr;
  QCheckBox* micro_ = nullptr;
  QDoubleSpinBox* across_ = nullptr;
  QDoubleSpinBox* along_ = nullptr;
};

}  // namespace auvmag::widgets
