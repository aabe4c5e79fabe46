#include "crossovers/CrossoverTableModel.hpp"

#include <QLocale>
#include <cmath>

#include "common/time.hpp"

namespace auvmag::widgets {

CrossoverTableModel::CrossoverTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void CrossoverTableModel::setResult(const crossovers::CrossoverResult& result) {
  beginResetModel();
  result_ = result;
  endResetModel();
}

const crossovers::Crossing& CrossoverTableModel::crossing(int row) const {
  return result_.crossings.at(static_cast<std::size_t>(row));
}

int CrossoverTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(result_.crossings.size());
}

int CrossoverTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QString CrossoverTableModel::lineName(std::int32_t line) const {
  if (line < 0 || static_cast<std::size_t>(line) >= result_.line_names.size()) return tr("?");
  return QString::fromStdString(result_.line_names[static_cast<std::size_t>(line)]);
}

QVariant CrossoverTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const crossovers::Crossing& c = crossing(index.row());
  const int column = index.column();
  if (role == Qt::TextAlignmentRole) {
    const bool text_column =
        column == ProfileA || column == ProfileB || column == TimeA || column == TimeB;
    return QVariant::fromValue(Qt::Alignment(text_column ? Qt::AlignLeft | Qt::AlignVCenter
                                                         : Qt::AlignRight | Qt::AlignVCenter));
  }
  if (role != Qt::DisplayRole && role != SortRole) return {};
  const bool sort = role == SortRole;
  const QLocale locale;
  auto number = [&](double v, int decimals) -> QVariant {
    if (sort) return v;
    return locale.toString(v, 'f', decimals);
  };
  switch (column) {
    case Number:
      return index.row() + 1;
    case ProfileA:
      return lineName(c.line_a);
    case ProfileB:
      return lineName(c.line_b);
    case TimeA:
      return sort ? QVariant(c.time_a_s)
                  : QVariant(QString::fromStdString(formatIsoTime(c.time_a_s, 3)));
    case TimeB:
      return sort ? QVariant(c.time_b_s)
                  : QVariant(QString::fromStdString(formatIsoTime(c.time_b_s, 3)));
    case Latitude:
      return number(c.lat_deg, 6);
    case Longitude:
      return number(c.lon_deg, 6);
    case ValueA:
      return number(c.value_a, 2);
    case ValueB:
      return number(c.value_b, 2);
    case Difference:
      return number(c.difference(), 2);
    case AbsDifference:
      return number(std::abs(c.difference()), 2);
    default:
      return {};
  }
}

QVariant CrossoverTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Number:
      return tr("#");
    case ProfileA:
      return tr("Profile A");
    case ProfileB:
      return tr("Profile B");
    case TimeA:
      return tr("Time A (UTC)");
    case TimeB:
      return tr("Time B (UTC)");
    case Latitude:
      return tr("Latitude (°)");
    case Longitude:
      return tr("Longitude (°)");
    case ValueA:
      return tr("Value A (nT)");
    case ValueB:
      return tr("Value B (nT)");
    case Difference:
      return tr("A − B (nT)");
    case AbsDifference:
      return tr("|A − B| (nT)");
    default:
      return {};
  }
}

}  // namespace auvmag::widgets
