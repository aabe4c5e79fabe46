#pragma once
// The crossings of one field (crossovers::CrossoverResult) as a table model: display text
// for the view, and the plain number (or profile name) under Qt::UserRole so that a
// QSortFilterProxyModel with that sort role sorts numerically.

#include <QAbstractTableModel>
#include <QMetaType>

#include "crossovers/crossovers.hpp"

Q_DECLARE_METATYPE(auvmag::crossovers::Crossing)

namespace auvmag::widgets {

class CrossoverTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Number,  ///< 1-based position in CrossoverResult::crossings
    ProfileA,
    ProfileB,
    TimeA,
    TimeB,
    Latitude,
    Longitude,
    ValueA,
    ValueB,
    Difference,     ///< value A − value B (nT)
    AbsDifference,  ///< |value A − value B| (nT)
    ColumnCount
  };
  static constexpr int SortRole = Qt::UserRole;

  explicit CrossoverTableModel(QObject* parent = nullptr);

  void setResult(const crossovers::CrossoverResult& result);
  const crossovers::CrossoverResult& result() const { return result_; }
  /// The crossing shown in source row `row`.
  const crossovers::Crossing& crossing(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  QString lineName(std::int32_t line) const;

  crossovers::CrossoverResult result_;
};

}  // namespace auvmag::widgets
