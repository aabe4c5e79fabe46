#include "processing/MaskListWidget.hpp"

#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "common/time.hpp"

namespace auvmag::widgets {
namespace {

enum Column { kKind, kWhere, kReason, kSamples, kColumns };

QString clockText(double t_s) { return QString::fromStdString(formatIsoTime(t_s).substr(11, 8)); }

QString kindText(cleaning::MaskKind kind) {
  switch (kind) {
    case cleaning::MaskKind::Time:
      return MaskListWidget::tr("Time");
    case cleaning::MaskKind::Polygon:
      return MaskListWidget::tr("Area");
    case cleaning::MaskKind::Range:
      return MaskListWidget::tr("Range");
  }
  return {};
}

QString boundText(double v) {
  if (std::isfinite(v)) return QLocale().toString(v, 'g', 6);
  return v < 0 ? QStringLiteral("−∞") : QStringLiteral("∞");
}

}  // namespace

MaskListWidget::MaskListWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* hint =
      new QLabel(tr("Masked samples stay in processed.csv, flagged and left out of the "
                    "anomaly. Drag on the time series or lasso on the map to mask."));
  hint->setWordWrap(true);
  layout->addWidget(hint);
  auto* tools = new QGridLayout;
  time_tool_ = new QPushButton(tr("Mask time"));
  time_tool_->setObjectName(QStringLiteral("maskTimeTool"));
  time_tool_->setCheckable(true);
  time_tool_->setToolTip(tr("Drag on the time series to mask an interval"));
  lasso_tool_ = new QPushButton(tr("Mask area"));
  lasso_tool_->setObjectName(QStringLiteral("maskLassoTool"));
  lasso_tool_->setCheckable(true);
  lasso_tool_->setToolTip(tr("Draw round an area of the map to mask the track in it"));
  range_ = new QPushButton(tr("Mask range…"));
  range_->setObjectName(QStringLiteral("maskRangeButton"));
  remove_ = new QPushButton(tr("Remove"));
  remove_->setObjectName(QStringLiteral("removeMaskButton"));
  tools->addWidget(time_tool_, 0, 0);
  tools->addWidget(lasso_tool_, 0, 1);
  tools->addWidget(range_, 1, 0);
  tools->addWidget(remove_, 1, 1);
  layout->addLayout(tools);

  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName(QStringLiteral("maskTable"));
  table_->setHorizontalHeaderLabels({tr("Kind"), tr("Where"), tr("Reason"), tr("Samples")});
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kReason, QHeaderView::Stretch);
  layout->addWidget(table_, 1);
  spikes_ = new QLabel;
  spikes_->setObjectName(QStringLiteral("spikeSummary"));
  spikes_->setWordWrap(true);
  layout->addWidget(spikes_);

  connect(time_tool_, &QPushButton::toggled, this, [this](bool on) {
    if (on) lasso_tool_->setChecked(false);
    emit timeToolToggled(on);
  });
  connect(lasso_tool_, &QPushButton::toggled, this, [this](bool on) {
    if (on) time_tool_->setChecked(false);
    emit lassoToolToggled(on);
  });
  connect(range_, &QPushButton::clicked, this, &MaskListWidget::rangeMaskRequested);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (currentMask() >= 0) emit removeRequested(currentMask());
  });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (!filling_ && item->column() == kReason) emit reasonEdited(item->row(), item->text());
  });
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    remove_->setEnabled(row >= 0);
    if (!filling_ && row >= 0) emit maskActivated(row);
  });
  remove_->setEnabled(false);
}

QString MaskListWidget::whereText(const cleaning::Mask& mask) {
  switch (mask.kind) {
    case cleaning::MaskKind::Time:
      return tr("%1–%2 (%3 s)")
          .arg(clockText(mask.start_s), clockText(mask.end_s))
          .arg(mask.end_s - mask.start_s, 0, 'f', 1);
    case cleaning::MaskKind::Polygon:
      return tr("%n vertices", nullptr, static_cast<int>(mask.polygon_deg.size()));
    case cleaning::MaskKind::Range:
      return tr("%1 %2 … %3")
          .arg(QString::fromStdString(mask.channel), boundText(mask.min), boundText(mask.max));
  }
  return {};
}

void MaskListWidget::setMasks(const std::vector<cleaning::Mask>& masks,
                              const std::vector<std::size_t>& masked_samples) {
  filling_ = true;
  const int current = table_->currentRow();
  table_->setRowCount(static_cast<int>(masks.size()));
  for (std::size_t i = 0; i < masks.size(); ++i) {
    const int row = static_cast<int>(i);
    const auto set = [&](int column, const QString& text, bool editable) {
      auto* item = new QTableWidgetItem(text);
      Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
      if (editable) flags |= Qt::ItemIsEditable;
      item->setFlags(flags);
      table_->setItem(row, column, item);
    };
    set(kKind, kindText(masks[i].kind), false);
    set(kWhere, whereText(masks[i]), false);
    set(kReason, QString::fromStdString(masks[i].reason), true);
    set(kSamples,
        i < masked_samples.size() ? QLocale().toString(static_cast<qulonglong>(masked_samples[i]))
                                  : QStringLiteral("–"),
        false);
  }
  if (current >= 0 && current < table_->rowCount()) table_->setCurrentCell(current, kReason);
  remove_->setEnabled(table_->currentRow() >= 0);
  filling_ = false;
}

void MaskListWidget::setSpikeSummary(const QString& text) { spikes_->setText(text); }
QString MaskListWidget::spikeSummary() const { return spikes_->text(); }
int MaskListWidget::currentMask() const { return table_->currentRow(); }

void MaskListWidget::setCurrentMask(int index) {
  if (index >= 0 && index < table_->rowCount()) table_->setCurrentCell(index, kReason);
}

void MaskListWidget::editReason(int index) {
  if (index < 0 || index >= table_->rowCount()) return;
  table_->setCurrentCell(index, kReason);
  table_->editItem(table_->item(index, kReason));
}

}  // namespace auvmag::widgets
