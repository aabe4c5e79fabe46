#include "campaign/DiveTableModel.hpp"

#include <QDateTime>
#include <QFileInfo>
#include <QLocale>
#include <QStringList>
#include <cmath>

#include "render/FitWords.hpp"

namespace auvmag::widgets {
namespace {

QString utc(double t_s, const QString& format) {
  return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::llround(t_s * 1000)), Qt::UTC)
      .toString(format);
}

QString fileNames(const std::vector<std::string>& paths) {
  QStringList names;
  for (const std::string& p : paths) names << QFileInfo(QString::fromStdString(p)).fileName();
  return names.join(QStringLiteral(", "));
}

}  // namespace

DiveTableModel::DiveTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void DiveTableModel::setCampaign(const project::Campaign& campaign) {
  beginResetModel();
  campaign_ = campaign;
  rows_.assign(campaign_.dives.size(), Row{});
  endResetModel();
}

void DiveTableModel::changed(int row) {
  emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

void DiveTableModel::setColour(int row, const QColor& colour) {
  rows_.at(row).colour = colour;
  changed(row);
}

void DiveTableModel::setLogInfo(int row, std::size_t samples, double start_s, double end_s) {
  Row& r = rows_.at(row);
  r.samples = samples;
  r.start_s = start_s;
  r.end_s = end_s;
  changed(row);
}

void DiveTableModel::setStatus(int row, project::DiveProductStatus status) {
  rows_.at(row).status = std::move(status);
  changed(row);
}

QString DiveTableModel::calibrationText(int row) const {
  const project::Dive& d = campaign_.dives.at(row);
  switch (d.calibration_source) {
    case project::CalibrationSource::Own:
      if (d.project.calibration.foms.empty() && d.project.calibration.detect_foms)
        return tr("own FoMs (detected)");
      return tr("own FoMs (%n)", nullptr, static_cast<int>(d.project.calibration.foms.size()));
    case project::CalibrationSource::FromDive:
      return tr("from dive %1").arg(QString::fromStdString(d.calibration_dive));
    case project::CalibrationSource::Params:
      return tr("params file %1")
          .arg(QFileInfo(QString::fromStdString(d.calibration_params)).fileName());
  }
  return {};
}

QString DiveTableModel::statusText(int row) const {
  const std::string& s = rows_.at(row).status.run_status;
  if (s.empty()) return tr("not run");
  if (s == "complete") return tr("complete");
  if (s == "running") return tr("running");
  if (s == "cancelled") return tr("cancelled");
  if (s == "failed") return tr("failed");
  return QString::fromStdString(s);
}

QString DiveTableModel::fomStdText(int row) const {
  const project::DiveProductStatus& s = rows_.at(row).status;
  if (s.foms.empty()) return {};
  return tr("%1 → %2").arg(QLocale().toString(s.mean_fom_std_raw_nT, 'f', 2),
                           QLocale().toString(s.mean_fom_std_cal_nT, 'f', 2));
}

int DiveTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int DiveTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QString DiveTableModel::displayText(int row, int column) const {
  const project::Dive& d = campaign_.dives.at(row);
  const Row& r = rows_.at(row);
  switch (column) {
    case Name:
      return QString::fromStdString(d.name);
    case Logs:
      return fileNames(d.project.logs);
    case Samples:
      return r.samples ? QLocale().toString(static_cast<qulonglong>(*r.samples)) : tr("…");
    case TimeSpan:
      if (!std::isfinite(r.start_s)) return {};
      // The end's date too when the dive runs past midnight (UTC).
      return tr("%1 – %2 (%3 h)")
          .arg(utc(r.start_s, QStringLiteral("yyyy-MM-dd HH:mm")),
               utc(r.end_s, utc(r.end_s, QStringLiteral("yyyy-MM-dd")) ==
                                    utc(r.start_s, QStringLiteral("yyyy-MM-dd"))
                                ? QStringLiteral("HH:mm")
                                : QStringLiteral("MM-dd HH:mm")),
               QLocale().toString((r.end_s - r.start_s) / 3600, 'f', 1));
    case Calibration:
      return calibrationText(row);
    case Status:
      return statusText(row);
    case Verdict:
      return r.status.quality ? verdictWord(r.status.quality->verdict) : QString();
    case FomStd:
      return fomStdText(row);
    case Crossovers:
      if (!r.status.crossovers || !std::isfinite(r.status.crossovers->std_nT)) return {};
      return tr("%1 (%2)")
          .arg(QLocale().toString(r.status.crossovers->std_nT, 'f', 2))
          .arg(r.status.crossovers->count);
  }
  return {};
}

QString DiveTableModel::toolTip(int row, int column) const {
  const project::Dive& d = campaign_.dives.at(row);
  const project::DiveProductStatus& s = rows_.at(row).status;
  if (column == Logs) {
    QStringList paths;
    for (const std::string& p : d.project.logs) paths << QString::fromStdString(p);
    return paths.join(QLatin1Char('\n'));
  }
  if (column == Status) {
    QString tip = tr("Products in %1").arg(QString::fromStdString(d.project.outputs.dir));
    if (!s.run_error.empty()) tip += QLatin1Char('\n') + QString::fromStdString(s.run_error);
    if (!s.problem.empty()) tip += QLatin1Char('\n') + QString::fromStdString(s.problem);
    return tip;
  }
  if (column == Verdict && s.quality) return verdictText(*s.quality);
  if (column == Crossovers && s.crossovers)
    return tr("%1: %n crossing(s) within the dive", nullptr, static_cast<int>(s.crossovers->count))
        .arg(QString::fromStdString(s.crossovers->field));
  if (column == FomStd && !s.foms.empty()) {
    QStringList lines;
    for (std::size_t i = 0; i < s.foms.size(); ++i)
      lines << tr("FoM %1: STD %2 → %3 nT")
                   .arg(i + 1)
                   .arg(QLocale().toString(s.foms[i].std_raw_nT, 'f', 2),
                        QLocale().toString(s.foms[i].std_cal_nT, 'f', 2));
    return lines.join(QLatin1Char('\n'));
  }
  return {};
}

QVariant DiveTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const int row = index.row(), column = index.column();
  if (role == Qt::DisplayRole) return displayText(row, column);
  if (role == Qt::ToolTipRole) return toolTip(row, column);
  if (role == Qt::DecorationRole && column == Name && rows_[row].colour.isValid())
    return rows_[row].colour;
  if (role == Qt::ForegroundRole && column == Verdict && rows_[row].status.quality)
    return verdictColour(rows_[row].status.quality->verdict);
  if (role == Qt::TextAlignmentRole && (column == Samples || column == Crossovers))
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant DiveTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Name:
      return tr("Dive");
    case Logs:
      return tr("Logs");
    case Samples:
      return tr("Samples");
    case TimeSpan:
      return tr("Time (UTC)");
    case Calibration:
      return tr("Calibration");
    case Status:
      return tr("Status");
    case Verdict:
      return tr("Verdict");
    case FomStd:
      return tr("FoM STD (nT)");
    case Crossovers:
      return tr("Crossover STD (nT)");
  }
  return {};
}

}  // namespace auvmag::widgets
