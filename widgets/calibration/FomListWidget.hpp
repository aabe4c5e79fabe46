#pragma once
// The calibration manoeuvres of a survey as a table: interval, duration, footprint, heading
// coverage and where each came from, with a "use" box per FoM. Edits are requests (signals):
// the workstation's document applies them through its undo stack and calls setFoms back.

#include <QString>
#include <QWidget>
#include <vector>

#include "calibration/fom_quality.hpp"

class QTableWidget;

namespace auvmag::widgets {

struct FomRow {
  calibration::TimeInterval interval;
  bool used = true;
  QString origin;  ///< "picked", "lasso", "detected", "project"
  bool has_quality = false;
  calibration::FomQuality quality;
};

class FomListWidget : public QWidget {
  Q_OBJECT

 public:
  explicit FomListWidget(QWidget* parent = nullptr);

  void setFoms(const std::vector<FomRow>& rows);
  /// Selected row, −1 for none.
  int currentFom() const;
  void setCurrentFom(int index);
  QTableWidget* table() const { return table_; }

 signals:
  void useToggled(int index, bool used);
  void currentFomChanged(int index);
  void removeRequested(int index);

 private:
  QTableWidget* table_ = nullptr;
  bool filling_ = false;
};

}  // namespace auvmag::widgets
