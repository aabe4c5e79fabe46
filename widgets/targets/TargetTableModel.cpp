#include "targets/TargetTableModel.hpp"

#include <QLocale>
#include <QString>
#include <cmath>

namespace auvmag::widgets {
namespace {

using targets::Review;
using targets::Target;
using targets::TargetStatus;

QString number(double value, int decimals) {
  return std::isfinite(value) ? QLocale().toString(value, 'f', decimals) : QStringLiteral("—");
}

// A missing value (NaN) as an invalid QVariant, which QSortFilterProxyModel puts after
// every number in ascending order, rather than a NaN that compares with nothing.
QVariant sortNumber(double value) { return std::isfinite(value) ? QVariant(value) : QVariant(); }

}  // namespace

TargetTableModel::TargetTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void TargetTableModel::setTargets(std::vector<targets::Target> targets) {
  beginResetModel();
  targets_ = std::move(targets);
  endResetModel();
}

int TargetTableModel::rowOf(int id) const {
  for (std::size_t i = 0; i < targets_.size(); ++i)
    if (targets_[i].id == id) return static_cast<int>(i);
  return -1;
}

QString TargetTableModel::reviewText(Review review) {
  switch (review) {
    case Review::Accepted:
      return tr("accepted");
    case Review::Rejected:
      return tr("rejected");
    case Review::Unreviewed:
      break;
  }
  return tr("unreviewed");
}

QString TargetTableModel::statusText(TargetStatus status) {
  switch (status) {
    case TargetStatus::Fitted:
      return tr("fitted");
    case TargetStatus::PoorFit:
      return tr("poor fit");
    case TargetStatus::Linear:
      return tr("linear");
    case TargetStatus::Unresolved:
      break;
  }
  return tr("unresolved");
}

QColor TargetTableModel::reviewColour(Review review) {
  switch (review) {
    case Review::Accepted:
      return {0x1f, 0xa7, 0x74};
    case Review::Rejected:
      return {0x9a, 0x9a, 0x9a};
    case Review::Unreviewed:
      break;
  }
  return {0xf0, 0xc4, 0x19};
}

int TargetTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(targets_.size());
}

int TargetTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant TargetTableModel::display(const Target& t, int column) const {
  switch (column) {
    case Id:
      return t.id;
    case Status:
      return t.status == TargetStatus::Linear ? tr("linear, %1 m").arg(number(t.length_m, 0))
                                              : statusText(t.status);
    case Verdict:
      return reviewText(t.review);
    case Depth:
      return number(t.depth_m, 2);
    case Burial:
      return number(t.burial_m, 2);
    case Moment:
      return number(t.moment_Am2, 2);
    case Amplitude:
      return number(t.amplitude_nT, 1);
    case FitRms:
      return number(t.fit_rms_nT, 2);
    case SigmaH:
      return number(t.sigma_h_m, 2);
    case SigmaDepth:
      return number(t.sigma_depth_m, 2);
    case Known:
      return QString::fromStdString(t.known_target);
    case KnownDistance:
      return t.known_target.empty() ? QString() : number(t.known_distance_m, 2);
    case Comment:
      return QString::fromStdString(t.comment);
    default:
      return {};
  }
}

QVariant TargetTableModel::sortValue(const Target& t, int column) const {
  switch (column) {
    case Id:
      return t.id;
    case Status:
      return static_cast<int>(t.status);
    case Verdict:
      return static_cast<int>(t.review);
    case Depth:
      return sortNumber(t.depth_m);
    case Burial:
      return sortNumber(t.burial_m);
    case Moment:
      return sortNumber(t.moment_Am2);
    case Amplitude:
      return sortNumber(t.amplitude_nT);
    case FitRms:
      return sortNumber(t.fit_rms_nT);
    case SigmaH:
      return sortNumber(t.sigma_h_m);
    case SigmaDepth:
      return sortNumber(t.sigma_depth_m);
    case KnownDistance:
      return t.known_target.empty() ? QVariant() : sortNumber(t.known_distance_m);
    default:
      return display(t, column);
  }
}

QVariant TargetTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Target& t = targets_[static_cast<std::size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
      return display(t, index.column());
    case SortRole:
      return sortValue(t, index.column());
    case IdRole:
      return t.id;
    case Qt::DecorationRole:
      return index.column() == Verdict ? QVariant(reviewColour(t.review)) : QVariant();
    case Qt::TextAlignmentRole:
      return index.column() == Status || index.column() == Verdict || index.column() == Known ||
                     index.column() == Comment
                 ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                 : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole:
      if (index.column() == Comment && !t.comment.empty()) return QString::fromStdString(t.comment);
      if (index.column() == Status && t.status == TargetStatus::Linear)
        return tr("%n pick(s) along a trace of %1 m, azimuth %2°", nullptr,
                  static_cast<int>(t.picks))
            .arg(number(t.length_m, 1), number(t.azimuth_deg, 0));
      return {};
    default:
      return {};
  }
}

QVariant TargetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Depth:
        return tr("Depth of the magnetic centre below the sea surface");
      case Burial:
        return tr("Depth below the seabed, from the vehicle's altitude");
      case Amplitude:
        return tr("Peak-to-peak of the observed anomaly on the target's samples");
      case SigmaH:
        return tr("1σ of the horizontal position");
      case SigmaDepth:
        return tr("1σ of the depth");
      case KnownDistance:
        return tr("Distance to the matched known target");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Id:
      return tr("#");
    case Status:
      return tr("Status");
    case Verdict:
      return tr("Review");
    case Depth:
      return tr("Depth (m)");
    case Burial:
      return tr("Burial (m)");
    case Moment:
      return tr("Moment (A·m²)");
    case Amplitude:
      return tr("Amplitude (nT)");
    case FitRms:
      return tr("Fit RMS (nT)");
    case SigmaH:
      return tr("σ_h (m)");
    case SigmaDepth:
      return tr("σ_depth (m)");
    case Known:
      return tr("Known target");
    case KnownDistance:
      return tr("Distance (m)");
    case Comment:
      return tr("Comment");
    default:
      return {};
  }
}

}  // namespace auvmag::widgets
