#pragma once
// The workstation's Dives dock: the campaign's dives (DiveTableModel) with their colour on the
// map, the merge's crossover statistics under them, and the buttons to open the selected dive
// and to run the campaign. It only reports what the analyst asks for; the window does it.

#include <QWidget>
#include <vector>

#include "campaign/DiveTableModel.hpp"
#include "project/campaign.hpp"

class QLabel;
class QPushButton;
class QTableView;

namespace auvmag::widgets {

class DiveListWidget : public QWidget {
  Q_OBJECT

 public:
  explicit DiveListWidget(QWidget* parent = nullptr);

  DiveTableModel* model() const { return model_; }
  QTableView* view() const { return view_; }
  QPushButton* openButton() const { return open_; }
  QPushButton* runButton() const { return run_; }

  /// The selected dive's row, −1 for none.
  int selectedDive() const;
  void selectDive(int row);
  /// The merge's crossovers of `field` (the mosaic's; the last table's when none is of it) all
  /// together and within and between dives, every field's in the tool tip; "not merged yet"
  /// without tables.
  void setMergeTables(const std::vector<project::CampaignCrossoverTable>& tables,
                      const QString& field);
  QString mergeText() const;
  /// Off while a job runs: Open Dive, the double-click and Run Campaign wait for it.
  void setIdle(bool idle);

 signals:
  void diveSelected(int row);
  /// Double-click or "Open Dive".
  void diveOpened(int row);
  void runRequested();

 private:
  DiveTableModel* model_ = nullptr;
  QTableView* view_ = nullptr;
  QLabel* merge_ = nullptr;
  QPushButton* open_ = nullptr;
  QPushButton* run_ = nullptr;
  bool idle_ = true;
};

}  // namespace auvmag::widgets
