#pragma once
// A campaign's dives as a table: one row per dive with its logs, its samples and time span once
// the logs are read, where its calibration comes from, and what its products on disk say (the
// run's status, the verdict and the FoM STD before and after calibration from params.json, the
// dive's own crossover STD).

#include <QAbstractTableModel>
#include <QColor>
#include <limits>
#include <optional>
#include <vector>

#include "project/campaign.hpp"
#include "project/campaign_status.hpp"

namespace auvmag::widgets {

class DiveTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Name,
    Logs,
    Samples,
    TimeSpan,
    Calibration,
    Status,
    Verdict,
    FomStd,      ///< mean over params.json's FoMs, before → after calibration
    Crossovers,  ///< the dive's own crossover STD of its grid field
    ColumnCount
  };

  explicit DiveTableModel(QObject* parent = nullptr);

  /// The dives of `campaign`, each "not read" and "not run" until told otherwise.
  void setCampaign(const project::Campaign& campaign);
  const project::Campaign& campaign() const { return campaign_; }
  void setColour(int row, const QColor& colour);
  /// What the dive's logs hold, once read: samples and first and last time (Unix s).
  void setLogInfo(int row, std::size_t samples, double start_s, double end_s);
  void setStatus(int row, project::DiveProductStatus status);
  const project::DiveProductStatus& status(int row) const { return rows_.at(row).status; }

  /// "own FoMs (3)", "from dive D01", "params file cal.json", translated.
  QString calibrationText(int row) const;
  /// "complete", "not run", "failed", … translated.
  QString statusText(int row) const;
  /// "12.41 → 0.52" (nT), the mean over params.json's FoMs; empty without params.json.
  QString fomStdText(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  struct Row {
    QColor colour;
    std::optional<std::size_t> samples;
    double start_s = std::numeric_limits<double>::quiet_NaN();
    double end_s = std::numeric_limits<double>::quiet_NaN();
    project::DiveProductStatus status;
  };
  QString displayText(int row, int column) const;
  QString toolTip(int row, int column) const;
  void changed(int row);

  project::Campaign campaign_;
  std::vector<Row> rows_;
};

}  // namespace auvmag::widgets
