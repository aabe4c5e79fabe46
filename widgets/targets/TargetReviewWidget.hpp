#pragma once
// The Targets dock's content: the detection's main settings and its Detect button, the table
// of the detected targets (sortable; the analyst's verdict coloured as on the map), the
// Accept / Reject / Comment actions (buttons, the keys A, R, U and C, the table's context
// menu) and the selected target's observed vs modelled anomaly along its lines. The widget
// only asks: the document makes the verdicts undoable and keeps them.

#include <QString>
#include <QWidget>
#include <vector>

#include "targets/TargetTableModel.hpp"
#include "targets/target.hpp"

class QAction;
class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace auvmag::widgets {

class TargetProfilePlot;
class TargetSettingsBox;

class TargetReviewWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TargetReviewWidget(QWidget* parent = nullptr);

  /// The targets shown; the selected one stays selected when it is still there. `summary` is
  /// the line above the table (how many, the threshold); empty for the default notice.
  void setTargets(std::vector<targets::Target> targets, const QString& summary = {});
  const std::vector<targets::Target>& targets() const { return model_->targets(); }
  /// Selects and shows the target numbered `id` (0 clears the selection).
  void selectTarget(int id);
  /// The selected target's id, 0 when none is.
  int currentTarget() const;

  QTableView* table() const { return table_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  TargetProfilePlot* plot() const { return plot_; }
  TargetSettingsBox* settingsBox() const { return settings_; }
  QPushButton* detectButton() const { return detect_; }
  QAction* acceptAction() const { return accept_; }
  QAction* rejectAction() const { return reject_; }
  QAction* clearAction() const { return clear_; }
  QAction* commentAction() const { return comment_; }
  QString summaryText() const;

 signals:
  void detectRequested();
  /// The selected target changed (0: none).
  void currentTargetChanged(int id);
  void reviewRequested(int id, targets::Review review);
  void commentRequested(int id, const QString& comment);

 private:
  void createActions();
  void askComment();
  void updateActions();

  TargetSettingsBox* settings_ = nullptr;
  QPushButton* detect_ = nullptr;
  QLabel* summary_ = nullptr;
  TargetTableModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QTableView* table_ = nullptr;
  TargetProfilePlot* plot_ = nullptr;
  QAction* accept_ = nullptr;
  QAction* reject_ = nullptr;
  QAction* clear_ = nullptr;
  QAction* comment_ = nullptr;
  int current_ = 0;
};

}  // namespace auvmag::widgets
