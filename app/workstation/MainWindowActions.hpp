#pragma once
// The main window's actions that outlive the building of its menus: the toolbar's, the ones
// the window triggers or checks itself, and those that need a step's result to be enabled.

#include <QList>

class QAction;
class QMenu;

namespace auvmag::workstation {

class SurveyDocument;

struct WindowActions {
  QAction* open = nullptr;
  QAction* save = nullptr;
  QMenu* recent = nullptr;
  QAction* undo = nullptr;
  QAction* redo = nullptr;
  QAction* detect = nullptr;
  QAction* lasso = nullptr;
  QAction* fit = nullptr;
  QAction* process = nullptr;
  QAction* grid = nullptr;
  QAction* targets = nullptr;
  // Each list needs that input in the document.
  QList<QAction*> needs_dive, needs_calibration, needs_processed, needs_grid;

  /// Enables the actions whose input the document holds, and none while a job runs.
  void update(bool idle, const SurveyDocument& document) const;
};

}  // namespace auvmag::workstation
