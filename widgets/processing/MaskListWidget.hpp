#pragma once
// The cleaning masks of a survey, one row each (kind, where, reason, samples left out), and
// the tools that draw them: a drag on the time series, a lasso on the map, a value range.
// The reason is edited in place; every edit is handed to the document, which undoes it.

#include <QWidget>
#include <vector>

#include "cleaning/cleaning.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace auvmag::widgets {

class MaskListWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MaskListWidget(QWidget* parent = nullptr);

  /// `masked_samples`: per mask, the samples the last processing left out (empty: unknown).
  void setMasks(const std::vector<cleaning::Mask>& masks,
                const std::vector<std::size_t>& masked_samples);
  /// The spikes' line under the list ("12 spikes flagged, 1 kept, 0 marked").
  void setSpikeSummary(const QString& text);
  QString spikeSummary() const;
  int currentMask() const;
  void setCurrentMask(int index);
  /// Opens the reason of a mask for editing (after a mask is drawn): typing replaces it, Enter
  /// keeps it, and the analyst may go on working meanwhile.
  void editReason(int index);

  QTableWidget* table() const { return table_; }
  QPushButton* timeToolButton() const { return time_tool_; }
  QPushButton* lassoToolButton() const { return lasso_tool_; }
  QPushButton* rangeButton() const { return range_; }
  QPushButton* removeButton() const { return remove_; }

  /// "12:01:05–12:03:40 (155 s)", "5 vertices", "depth 0 … 5".
  static QString whereText(const cleaning::Mask& mask);

 signals:
  void timeToolToggled(bool on);
  void lassoToolToggled(bool on);
  void rangeMaskRequested();
  void removeRequested(int index);
  void reasonEdited(int index, const QString& reason);
  void maskActivated(int index);

 private:
  QTableWidget* table_ = nullptr;
  QPushButton* time_tool_ = nullptr;
  QPushButton* lasso_tool_ = nullptr;
  QPushButton* range_ = nullptr;
  QPushButton* remove_ = nullptr;
  QLabel* spikes_ = nullptr;
  bool filling_ = false;
};

}  // namespace auvmag::widgets
