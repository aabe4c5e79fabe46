#include "campaign/DiveListWidget.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

namespace auvmag::widgets {

DiveListWidget::DiveListWidget(QWidget* parent) : QWidget(parent) {
  model_ = new DiveTableModel(this);
  view_ = new QTableView(this);
  view_->setObjectName(QStringLiteral("diveTable"));
  view_->setModel(model_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->verticalHeader()->hide();
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view_->horizontalHeader()->setStretchLastSection(true);
  merge_ = new QLabel(this);
  merge_->setObjectName(QStringLiteral("mergeSummary"));
  merge_->setWordWrap(true);
  merge_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  open_ = new QPushButton(tr("&Open Dive"), this);
  open_->setToolTip(
      tr("Open the selected dive as the current project, to pick its FoMs, "
         "calibrate it and review it"));
  open_->setEnabled(false);
  run_ = new QPushButton(tr("&Run Campaign"), this);
  run_->setToolTip(
      tr("Run every dive's chain on all cores, then the campaign's crossovers, "
         "levelling and mosaic, as auvmag run does"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open_);
  buttons->addStretch(1);
  buttons->addWidget(run_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(view_, 1);
  layout->addWidget(merge_);
  layout->addLayout(buttons);
  setMergeTables({}, QString());

  connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    open_->setEnabled(idle_ && selectedDive() >= 0);
    emit diveSelected(selectedDive());
  });
  connect(model_, &QAbstractItemModel::modelReset, this, [this] { open_->setEnabled(false); });
  connect(view_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    if (idle_) emit diveOpened(index.row());
  });
  connect(open_, &QPushButton::clicked, this, [this] {
    if (selectedDive() >= 0) emit diveOpened(selectedDive());
  });
  connect(run_, &QPushButton::clicked, this, &DiveListWidget::runRequested);
}

int DiveListWidget::selectedDive() const {
  const QModelIndexList rows = view_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void DiveListWidget::selectDive(int row) {
  if (row < 0 || row >= model_->rowCount()) {
    view_->clearSelection();
    return;
  }
  view_->selectRow(row);
}

namespace {

// "12 crossings, STD 0.85 nT"
QString countAndStd(const crossovers::CrossoverSummary& s) {
  const QString count = DiveListWidget::tr("%n crossing(s)", nullptr, static_cast<int>(s.count));
  if (!std::isfinite(s.std_nT)) return count;
  return DiveListWidget::tr("%1, STD %2 nT").arg(count, QLocale().toString(s.std_nT, 'f', 2));
}

}  // namespace

void DiveListWidget::setMergeTables(const std::vector<project::CampaignCrossoverTable>& tables,
                                    const QString& field) {
  merge_->setToolTip(QString());
  if (tables.empty()) {
    merge_->setText(tr("Campaign crossovers: not merged yet."));
    return;
  }
  const auto line = [](const project::CampaignCrossoverTable& t) {
    return tr("%1: %2; within dives %3; between dives %4")
        .arg(QString::fromStdString(t.field), countAndStd(t.all), countAndStd(t.intra_dive),
             countAndStd(t.inter_dive));
  };
  const project::CampaignCrossoverTable* shown = &tables.back();
  QStringList all;
  for (const project::CampaignCrossoverTable& t : tables) {
    if (QString::fromStdString(t.field) == field) shown = &t;
    all << line(t);
  }
  merge_->setText(tr("Campaign crossovers, %1.").arg(line(*shown)));
  merge_->setToolTip(all.join(QLatin1Char('\n')));
}

QString DiveListWidget::mergeText() const { return merge_->text(); }

void DiveListWidget::setIdle(bool idle) {
  idle_ = idle;
  run_->setEnabled(idle && model_->rowCount() > 0);
  open_->setEnabled(idle && selectedDive() >= 0);
}

}  // namespace auvmag::widgets
