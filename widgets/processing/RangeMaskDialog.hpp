#pragma once
// A value-range mask (cleaning::MaskKind::Range): the channel, its lowest and highest value
// masked (either may be open) and the reason, e.g. depth 0 … 5 m "descent".

#include <QDialog>
#include <QStringList>

#include "cleaning/cleaning.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace auvmag::widgets {

class RangeMaskDialog : public QDialog {
  Q_OBJECT

 public:
  /// `channels`: the log's and the chain's channel names (docs/spec.md §1).
  RangeMaskDialog(const QStringList& channels, const QString& default_reason,
                  QWidget* parent = nullptr);
  cleaning::Mask mask() const;

  QComboBox* channelBox() const { return channel_; }
  QDoubleSpinBox* minBox() const { return min_; }
  QDoubleSpinBox* maxBox() const { return max_; }
  QLineEdit* reasonEdit() const { return reason_; }

 private:
  QComboBox* channel_ = nullptr;
  QDoubleSpinBox* min_ = nullptr;
  QDoubleSpinBox* max_ = nullptr;
  QLineEdit* reason_ = nullptr;
};

}  // namespace auvmag::widgets
