#include "calibration/FomListWidget.hpp"

#include <QAction>
#include <QHeaderView>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/time.hpp"
#include "render/FitWords.hpp"

namespace auvmag::widgets {
namespace {

enum Column { kUse, kStart, kDuration, kFootprint, kCoverage, kKind, kOrigin, kColumns };

QString clock(double t_s) {
  // "YYYY-MM-DDTHH:MM:SS.sssZ" → "HH:MM:SS" keeps the table narrow; the tooltip has it all.
  const std::string iso = formatIsoTime(t_s);
  return QString::fromStdString(iso.substr(11, 8));
}

}  // namespace

FomListWidget::FomListWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName(QStringLiteral("fomTable"));
  table_->setHorizontalHeaderLabels({tr("Use"), tr("Start (UTC)"), tr("Duration"), tr("Footprint"),
                                     tr("Headings"), tr("Kind"), tr("Source")});
  table_->verticalHeader()->setVisible(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_);

  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != kUse) return;
    // Queued: the document answers with setFoms, which replaces this very item.
    const int row = item->row();
    const bool used = item->checkState() == Qt::Checked;
    QMetaObject::invokeMethod(
        this, [this, row, used] { emit useToggled(row, used); }, Qt::QueuedConnection);
  });
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int previous, int) {
    if (!filling_ && row != previous) emit currentFomChanged(row);
  });
  // Delete removes the selected FoM (undoable in the document).
  auto* remove = new QAction(tr("Remove FoM"), table_);
  remove->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
  remove->setShortcutContext(Qt::WidgetShortcut);
  connect(remove, &QAction::triggered, this, [this] {
    if (currentFom() >= 0) emit removeRequested(currentFom());
  });
  table_->addAction(remove);
  table_->setContextMenuPolicy(Qt::ActionsContextMenu);
}

void FomListWidget::setFoms(const std::vector<FomRow>& rows) {
  const int current = currentFom();
  filling_ = true;
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const FomRow& row = rows[static_cast<std::size_t>(r)];
    auto* use = new QTableWidgetItem;
    use->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    use->setCheckState(row.used ? Qt::Checked : Qt::Unchecked);
    table_->setItem(r, kUse, use);
    auto* start = new QTableWidgetItem(clock(row.interval.start_s));
    start->setToolTip(QString::fromStdString(calibration::formatInterval(row.interval)));
    table_->setItem(r, kStart, start);
    table_->setItem(
        r, kDuration,
        new QTableWidgetItem(tr("%1 s").arg(row.interval.end_s - row.interval.start_s, 0, 'f', 0)));
    const bool footprint = row.has_quality && row.quality.has_position;
    table_->setItem(r, kFootprint,
                    new QTableWidgetItem(
                        footprint ? tr("%1 m").arg(row.quality.footprint_m, 0, 'f', 0) : tr("–")));
    table_->setItem(r, kCoverage,
                    new QTableWidgetItem(
                        row.has_quality ? tr("%1°").arg(row.quality.heading_coverage_deg, 0, 'f', 0)
                                        : tr("–")));
    table_->setItem(
        r, kKind, new QTableWidgetItem(row.has_quality ? fomKindWord(row.quality.kind) : tr("–")));
    table_->setItem(r, kOrigin, new QTableWidgetItem(row.origin));
    table_->setVerticalHeaderItem(r, new QTableWidgetItem(tr("FoM %1").arg(r + 1)));
  }
  if (current >= 0 && current < table_->rowCount()) table_->selectRow(current);
  filling_ = false;
}

int FomListWidget::currentFom() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void FomListWidget::setCurrentFom(int index) {
  if (index < 0 || index >= table_->rowCount()) {
    table_->clearSelection();
    return;
  }
  table_->selectRow(index);
}

}  // namespace auvmag::widgets
