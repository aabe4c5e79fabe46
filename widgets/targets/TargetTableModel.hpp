#pragma once
// The detected targets (targets::detectTargets, with the analyst's verdicts) as a table model:
// display text for the view, the plain number (or text) under SortRole so a
// QSortFilterProxyModel sorts numerically, and each row's review colour as its decoration.

#include <QAbstractTableModel>
#include <QColor>
#include <vector>

#include "targets/target.hpp"

namespace auvmag::widgets {

class TargetTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Id,
    Status,
    Verdict,    ///< the analyst's review
    Depth,      ///< depth_m, below the sea surface
    Burial,     ///< burial_m, below the seabed
    Moment,     ///< A·m²
    Amplitude,  ///< peak-to-peak, nT
    FitRms,
    SigmaH,
    SigmaDepth,
    Known,          ///< the known target matched to it
    KnownDistance,  ///< m
    Comment,
    ColumnCount
  };
  static constexpr int SortRole = Qt::UserRole;
  /// The target's id under this role in every column.
  static constexpr int IdRole = Qt::UserRole + 1;

  explicit TargetTableModel(QObject* parent = nullptr);

  void setTargets(std::vector<targets::Target> targets);
  const std::vector<targets::Target>& targets() const { return targets_; }
  /// The row of the target numbered `id`; −1 when there is none.
  int rowOf(int id) const;

  /// "unreviewed", "accepted", "rejected" and "fitted", "poor fit", … in the user's language.
  static QString reviewText(targets::Review review);
  static QString statusText(targets::TargetStatus status);
  /// The colour of a verdict on the map and in the table: amber (to look at), green, grey-red.
  static QColor reviewColour(targets::Review review);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  QVariant display(const targets::Target& t, int column) const;
  QVariant sortValue(const targets::Target& t, int column) const;

  std::vector<targets::Target> targets_;
};

}  // namespace auvmag::widgets
