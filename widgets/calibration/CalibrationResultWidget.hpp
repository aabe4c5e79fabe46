#pragma once
// The outcome of `calibrate` (calibration::MultiFomResult) for the workstation, in four tabs:
// the parameters (final and per FoM, in params.json units, docs/spec.md §3) with the residual
// statistics, their stability across FoMs (Oehler et al. 2024 Fig. 11), the cross-validation
// matrix, and every warning.

#include <QStringList>
#include <QWidget>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/multi_fom.hpp"

class QLabel;
class QListWidget;
class QTabWidget;
class QTableWidget;

namespace auvmag::widgets {

class ParameterStabilityChart;

class CalibrationResultWidget : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationResultWidget(QWidget* parent = nullptr);

  /// intervals: the FoMs given to calibrateFoms, same order (shown in the statistics table);
  /// fom_numbers: their names ("FoM 3"), same order; missing ones are numbered 1, 2, ….
  void setResult(const calibration::MultiFomResult& result,
                 const std::vector<calibration::TimeInterval>& intervals,
                 calibration::Reference reference, const std::vector<int>& fom_numbers = {});
  void clear();

  /// Rows S1 … O3; column 0 the final solution, then one per FoM. Each cell holds the value
  /// (Qt::UserRole) and sigma (Qt::UserRole + 1) exactly, u in degrees as in params.json.
  QTableWidget* parametersTable() const { return parameters_; }
  /// Rows: FoMs fitted on, columns: FoMs applied to; Qt::UserRole holds cross_std_nT(i, j).
  QTableWidget* crossValidationTable() const { return cross_; }
  /// Rows per FoM: interval, samples, STD and peak-to-peak raw → calibrated under the final
  /// solution, the FoM's own fit.
  QTableWidget* statisticsTable() const { return stats_; }
  ParameterStabilityChart* stabilityChart() const { return chart_; }
  QTabWidget* tabs() const { return tabs_; }
  /// The final solution's verdict and its reasons (docs/spec.md §3.7), coloured.
  QLabel* verdictLabel() const { return verdict_; }
  /// Every warning shown (result.warnings, then the final fit's, then each FoM fit's).
  QStringList warnings() const;

  /// Marker appended to the text of a held (unobservable) parameter.
  static QString heldMarker();

 private:
  void fillParameters(const calibration::MultiFomResult& result);
  void fillStatistics(const calibration::MultiFomResult& result,
                      const std::vector<calibration::TimeInterval>& intervals,
                      calibration::Reference reference);
  void fillCrossValidation(const calibration::MultiFomResult& result);
  void fillWarnings(const calibration::MultiFomResult& result);
  /// The number shown for the FoM at `index` of the result.
  int fomNumber(int index) const;
  QString fomList(const std::vector<int>& indices) const;

  QTabWidget* tabs_ = nullptr;
  QTableWidget* parameters_ = nullptr;
  QTableWidget* stats_ = nullptr;
  QLabel* solution_ = nullptr;
  QLabel* verdict_ = nullptr;
  ParameterStabilityChart* chart_ = nullptr;
  QTableWidget* cross_ = nullptr;
  QLabel* selection_ = nullptr;
  QListWidget* flagged_ = nullptr;
  QListWidget* warnings_ = nullptr;
  QLabel* warnings_title_ = nullptr;
  std::vector<int> fom_numbers_;
};

}  // namespace auvmag::widgets
