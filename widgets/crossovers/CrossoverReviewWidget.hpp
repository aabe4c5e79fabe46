#pragma once
// Crossover review (docs/spec.md §5) for the workstation: per field (tmi_raw, tmi_cal, tmi_filt,
// anomaly, …) the summary, every crossing in a sortable table (largest |difference| first:
// the crossings worth a look) and the per-profile statistics of x2sys_report. Selecting a
// crossing emits it so the map and plots can centre on it.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

#include "crossovers/CrossoverTableModel.hpp"
#include "pipeline/crossovers.hpp"

class QComboBox;
class QLabel;
class QSortFilterProxyModel;
class QTableView;
class QTableWidget;

namespace auvmag::widgets {

class CrossoverReviewWidget : public QWidget {
  Q_OBJECT

 public:
  explicit CrossoverReviewWidget(QWidget* parent = nullptr);

  /// One table per field (pipeline::analyseCrossovers); the first becomes current. An empty
  /// vector clears the view.
  void setResults(const std::vector<pipeline::CrossoverTable>& per_field);
  /// Levelling warnings (levelling/warnings.hpp) shown above the crossings; empty hides them.
  void setWarnings(const QStringList& warnings);
  QString warningsText() const;

  QTableView* table() const { return table_; }
  /// Per-profile statistics of the current field: profile, n, mean, STD, RMS (numbers also
  /// under Qt::UserRole).
  QTableWidget* profileTable() const { return profiles_; }
  QString summaryText() const;
  /// The field shown; empty without results.
  QString currentField() const;
  /// Shows `field` if one of the results is for it (otherwise nothing changes).
  void setCurrentField(const QString& field);
  /// Statistics of the current field, as the crossover step computed them.
  const crossovers::CrossoverSummary& currentSummary() const { return summary_; }

 signals:
  /// The user selected (or activated) a crossing.
  void crossoverActivated(const crossovers::Crossing& crossing);

 private:
  void showField(int index);
  void emitForProxyRow(int proxy_row);

  std::vector<pipeline::CrossoverTable> tables_;
  crossovers::CrossoverSummary summary_;
  QComboBox* field_combo_ = nullptr;
  QLabel* summary_label_ = nullptr;
  QLabel* warnings_label_ = nullptr;
  CrossoverTableModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QTableView* table_ = nullptr;
  QTableWidget* profiles_ = nullptr;
};

}  // namespace auvmag::widgets
