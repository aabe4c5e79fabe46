#include "targets/TargetReviewWidget.hpp"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include "targets/TargetProfilePlot.hpp"
#include "targets/TargetSettingsBox.hpp"

namespace auvmag::widgets {

TargetReviewWidget::TargetReviewWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->setChildrenCollapsible(false);
  layout->addWidget(splitter);

  auto* controls = new QWidget(splitter);
  // The settings take what they need; the table gets the room the dock has.
  controls->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Preferred);
  auto* controls_layout = new QVBoxLayout(controls);
  controls_layout->setContentsMargins(0, 0, 0, 0);
  settings_ = new TargetSettingsBox(controls);
  controls_layout->addWidget(settings_);
  detect_ = new QPushButton(tr("Detect Targets"), controls);
  detect_->setObjectName(QStringLiteral("detectTargetsButton"));
  detect_->setToolTip(
      tr("Pick the analytic signal's maxima on the grid and fit a dipole to each (grids first "
         "when there is no grid)"));
  connect(detect_, &QPushButton::clicked, this, &TargetReviewWidget::detectRequested);
  controls_layout->addWidget(detect_);
  controls_layout->addStretch(1);

  auto* centre = new QWidget(splitter);
  auto* centre_layout = new QVBoxLayout(centre);
  centre_layout->setContentsMargins(0, 0, 0, 0);
  summary_ = new QLabel(centre);
  summary_->setObjectName(QStringLiteral("targetSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  centre_layout->addWidget(summary_);
  model_ = new TargetTableModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(TargetTableModel::SortRole);
  table_ = new QTableView(centre);
  table_->setObjectName(QStringLiteral("targetTable"));
  table_->setModel(proxy_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setSortingEnabled(true);
  table_->sortByColumn(TargetTableModel::Id, Qt::AscendingOrder);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);
  table_->setContextMenuPolicy(Qt::CustomContextMenu);
  // The verdicts in a column beside the table: a row of four buttons would make the dock
  // wider than a 1280-pixel screen leaves it beside the left column.
  auto* table_row = new QHBoxLayout;
  table_row->addWidget(table_, 1);
  auto* buttons = new QVBoxLayout;
  createActions();
  for (QAction* a : {accept_, reject_, clear_, comment_}) {
    auto* b = new QToolButton(centre);
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    buttons->addWidget(b);
  }
  buttons->addStretch(1);
  table_row->addLayout(buttons);
  centre_layout->addLayout(table_row, 1);

  plot_ = new TargetProfilePlot(splitter);
  splitter->addWidget(controls);
  splitter->addWidget(centre);
  splitter->addWidget(plot_);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 2);

  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& index) {
            const int id = index.isValid() ? index.data(TargetTableModel::IdRole).toInt() : 0;
            if (id == current_) return;
            current_ = id;
            updateActions();
            emit currentTargetChanged(id);
          });
  connect(table_, &QTableView::customContextMenuRequested, this, [this](const QPoint& at) {
    if (current_ == 0) return;
    QMenu menu(this);
    menu.addActions({accept_, reject_, clear_, comment_});
    menu.exec(table_->viewport()->mapToGlobal(at));
  });
  setTargets({});
}

void TargetReviewWidget::createActions() {
  const auto make = [this](const QString& text, Qt::Key key, const QString& tip) {
    auto* a = new QAction(text, this);
    a->setShortcut(QKeySequence(key));
    // The keys act while the dock has the focus, not in the time series or a spin box.
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    a->setToolTip(tr("%1 (%2)").arg(tip, QKeySequence(key).toString(QKeySequence::NativeText)));
    addAction(a);
    return a;
  };
  accept_ = make(tr("&Accept"), Qt::Key_A, tr("Accept the selected target: a real object"));
  reject_ = make(tr("&Reject"), Qt::Key_R, tr("Reject the selected target: not an object"));
  clear_ = make(tr("&Unreviewed"), Qt::Key_U, tr("Take back the verdict on the selected target"));
  comment_ = make(tr("&Comment…"), Qt::Key_C, tr("Write a comment on the selected target"));
  connect(accept_, &QAction::triggered, this,
          [this] { emit reviewRequested(current_, targets::Review::Accepted); });
  connect(reject_, &QAction::triggered, this,
          [this] { emit reviewRequested(current_, targets::Review::Rejected); });
  connect(clear_, &QAction::triggered, this,
          [this] { emit reviewRequested(current_, targets::Review::Unreviewed); });
  connect(comment_, &QAction::triggered, this, &TargetReviewWidget::askComment);
}

void TargetReviewWidget::askComment() {
  const int row = model_->rowOf(current_);
  if (row < 0) return;
  bool ok = false;
  const QString old =
      QString::fromStdString(model_->targets()[static_cast<std::size_t>(row)].comment);
  const QString text = QInputDialog::getText(this, tr("Comment on Target %1").arg(current_),
                                             tr("Comment:"), QLineEdit::Normal, old, &ok);
  if (ok && text != old) emit commentRequested(current_, text);
}

void TargetReviewWidget::updateActions() {
  for (QAction* a : {accept_, reject_, clear_, comment_}) a->setEnabled(current_ != 0);
}

void TargetReviewWidget::setTargets(std::vector<targets::Target> targets, const QString& summary) {
  const int keep = current_;
  {
    const QSignalBlocker block(table_->selectionModel());
    model_->setTargets(std::move(targets));
  }
  summary_->setText(summary.isEmpty() ? tr("No targets detected yet: process the survey, then "
                                           "Detect Targets.")
                                      : summary);
  current_ = 0;
  selectTarget(model_->rowOf(keep) >= 0 ? keep : 0);
  if (current_ != keep) emit currentTargetChanged(current_);
  updateActions();
}

void TargetReviewWidget::selectTarget(int id) {
  const int row = model_->rowOf(id);
  if (row < 0) {
    table_->selectionModel()->clearSelection();
    table_->selectionModel()->setCurrentIndex({}, QItemSelectionModel::Clear);
    current_ = 0;
    updateActions();
    return;
  }
  const QModelIndex index = proxy_->mapFromSource(model_->index(row, 0));
  table_->selectionModel()->setCurrentIndex(
      index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(index);
}

int TargetReviewWidget::currentTarget() const { return current_; }

QString TargetReviewWidget::summaryText() const { return summary_->text(); }

}  // namespace auvmag::widgets
