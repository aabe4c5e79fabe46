#pragma once
// The calibration manoeuvres of a survey as a table: each FoM's number with its "use" box,
// interval, duration, footprint, heading coverage and where it came from. Edits are requests
// (signals): the workstation's document applies them through its undo stack and calls setFoms back.

#include <QString>
#include <QWidget>
#include <vector>

#include "calibration/fom_quality.hpp"

class QTableWidget;

namespace auvmag::widgets {

/// How a FoM was added: the list's "Source".
enum class FomOrigin { Picked, Lasso, Detected, Project };
inline constexpr FomOrigin kFomOrigins[] = {FomOrigin::Picked, FomOrigin::Lasso,
                                            FomOrigin::Detected, FomOrigin::Project};
/// "picked", "lasso", "detected", "project", translated.
QString fomOriginWord(FomOrigin origin);

struct FomRow {
  int id = 0;  ///< "FoM <id>": given when the FoM is made, never changed or reused
  calibration::TimeInterval interval;
  bool used = true;
  FomOrigin origin = FomOrigin::Picked;
  bool has_quality = false;
  calibration::FomQuality quality;
};

class FomListWidget : public QWidget {
  Q_OBJECT

 public:
  explicit FomListWidget(QWidget* parent = nullptr);

  /// Refills the table. The selection stays on the same FoM (by id); when that FoM is gone it
  /// moves to the one now in its row (the next, or the last), so it never names a removed FoM.
  void setFoms(const std::vector<FomRow>& rows);
  /// Selected row, −1 for none.
  int currentFom() const;
  /// The selected FoM's id, 0 for none.
  int currentFomId() const;
  void setCurrentFom(int index);
  QTableWidget* table() const { return table_; }

  /// As wide as every column needs (the dock never hides a column behind a scroll bar), four
  /// rows high.
  QSize minimumSizeHint() const override;

 signals:
  void useToggled(int index, bool used);
  void currentFomChanged(int index);
  void removeRequested(int index);

 private:
  void fillRow(int r, const FomRow& row);
  void sizeColumns();

  QTableWidget* table_ = nullptr;
  bool filling_ = false;
  int min_width_px_ = 0;
};

}  // namespace auvmag::widgets
