#include "calibration/FomListWidget.hpp"

#include <QAction>
#include <QHeaderView>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <iterator>

#include "common/time.hpp"
#include "render/FitWords.hpp"

namespace auvmag::widgets {
namespace {

enum Column { kFom, kStart, kDuration, kFootprint, kCoverage, kKind, kOrigin, kColumns };

constexpr int kIdRole = Qt::UserRole;

QString clock(double t_s) {
  // "YYYY-MM-DDTHH:MM:SS.sssZ" → "HH:MM:SS" keeps the table narrow; the tooltip has it all.
  const std::string iso = formatIsoTime(t_s);
  return QString::fromStdString(iso.substr(11, 8));
}

}  // namespace

QString fomOriginWord(FomOrigin origin) {
  switch (origin) {
    case FomOrigin::Picked:
      return FomListWidget::tr("picked");
    case FomOrigin::Lasso:
      return FomListWidget::tr("lasso");
    case FomOrigin::Detected:
      return FomListWidget::tr("detected");
    case FomOrigin::Project:
      return FomListWidget::tr("project");
  }
  return FomListWidget::tr("picked");
}

FomListWidget::FomListWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName(QStringLiteral("fomTable"));
  table_->setHorizontalHeaderLabels({tr("FoM"), tr("Start"), tr("Duration"), tr("Footprint"),
                                     tr("Headings"), tr("Kind"), tr("Source")});
  table_->horizontalHeaderItem(kFom)->setToolTip(tr("Ticked FoMs are used in the fit"));
  table_->horizontalHeaderItem(kStart)->setToolTip(tr("Start (UTC)"));
  table_->horizontalHeaderItem(kCoverage)->setToolTip(tr("Heading coverage"));
  // The number is the FoM's name (first column): row numbers would say something else.
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_);
  sizeColumns();

  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_ || item->column() != kFom) return;
    // Queued: the document answers with setFoms, which replaces this very item.
    const int row = item->row();
    const bool used = item->checkState() == Qt::Checked;
    QMetaObject::invokeMethod(
        this, [this, row, used] { emit useToggled(row, used); }, Qt::QueuedConnection);
  });
  // The selection, not the current cell: selecting the row the current cell is already in
  // (the first, after the list fills) is a change the detail panel must hear.
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    if (!filling_) emit currentFomChanged(currentFom());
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

void FomListWidget::fillRow(int r, const FomRow& row) {
  auto* fom = new QTableWidgetItem(tr("FoM %1").arg(row.id));
  fom->setData(kIdRole, row.id);
  fom->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  fom->setCheckState(row.used ? Qt::Checked : Qt::Unchecked);
  fom->setToolTip(row.used ? tr("Used in the fit") : tr("Left out of the fit"));
  table_->setItem(r, kFom, fom);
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
  table_->setItem(
      r, kCoverage,
      new QTableWidgetItem(
          row.has_quality ? tr("%1°").arg(row.quality.heading_coverage_deg, 0, 'f', 0) : tr("–")));
  table_->setItem(r, kKind,
                  new QTableWidgetItem(row.has_quality ? fomKindWord(row.quality.kind) : tr("–")));
  table_->setItem(r, kOrigin, new QTableWidgetItem(fomOriginWord(row.origin)));
}

// Each column as wide as its title or its widest likely value, measured once on sample rows
// (every kind and source, two-digit numbers, three-digit durations and footprints; a longer
// value is elided). The list's width is then
// known before any FoM exists: the dock is sized for it once, no column ever hides behind a
// horizontal scroll bar, and the columns do not jump as FoMs come and go.
void FomListWidget::sizeColumns() {
  const calibration::FomKind kinds[] = {calibration::FomKind::FigureEight,
                                        calibration::FomKind::Spins, calibration::FomKind::Squares,
                                        calibration::FomKind::Other};
  const int samples = static_cast<int>(std::size(kFomOrigins));
  table_->setRowCount(samples);
  for (int r = 0; r < samples; ++r) {
    FomRow row;
    row.id = 88;
    row.interval = {0, 888};
    row.origin = kFomOrigins[r];
    row.has_quality = true;
    row.quality.has_position = true;
    row.quality.footprint_m = 888;
    row.quality.heading_coverage_deg = 360;
    row.quality.kind = kinds[r % static_cast<int>(std::size(kinds))];
    fillRow(r, row);
  }
  QHeaderView* header = table_->horizontalHeader();
  const QAbstractItemView* view = table_;  // sizeHintForColumn: public here, not in QTableView
  min_width_px_ = 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width();
  for (int c = 0; c < kColumns; ++c) {
    const int width = std::max(header->sectionSizeHint(c), view->sizeHintForColumn(c));
    header->setSectionResizeMode(c, c == kOrigin ? QHeaderView::Stretch : QHeaderView::Fixed);
    header->resizeSection(c, width);
    min_width_px_ += width;
  }
  table_->setRowCount(0);
}

void FomListWidget::setFoms(const std::vector<FomRow>& rows) {
  const int current_row = currentFom();
  const int current_id = currentFomId();
  filling_ = true;
  table_->setRowCount(static_cast<int>(rows.size()));
  int select = -1;
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    fillRow(r, rows[static_cast<std::size_t>(r)]);
    if (rows[static_cast<std::size_t>(r)].id == current_id) select = r;
  }
  if (select < 0 && current_row >= 0 && table_->rowCount() > 0)
    select = std::min(current_row, table_->rowCount() - 1);
  if (select >= 0)
    table_->selectRow(select);
  else
    table_->clearSelection();
  filling_ = false;
}

QSize FomListWidget::minimumSizeHint() const {
  // Four rows at least: a day's manoeuvres stay in view when the quality sheet wants the room.
  constexpr int kMinimumRows = 4;
  const int height = table_->horizontalHeader()->sizeHint().height() +
                     kMinimumRows * table_->verticalHeader()->defaultSectionSize() +
                     2 * table_->frameWidth();
  return {min_width_px_, height};
}

int FomListWidget::currentFom() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

int FomListWidget::currentFomId() const {
  const int row = currentFom();
  const QTableWidgetItem* fom = row < 0 ? nullptr : table_->item(row, kFom);
  return fom ? fom->data(kIdRole).toInt() : 0;
}

void FomListWidget::setCurrentFom(int index) {
  if (index < 0 || index >= table_->rowCount()) {
    table_->clearSelection();
    return;
  }
  table_->selectRow(index);
}

}  // namespace auvmag::widgets
