#include "crossovers/CrossoverReviewWidget.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

namespace auvmag::widgets {
namespace {

QString nT(double v) {
  return std::isfinite(v) ? QLocale().toString(v, 'f', 2)
                          : QCoreApplication::translate("CrossoverReviewWidget", "—");
}

}  // namespace

CrossoverReviewWidget::CrossoverReviewWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  auto* field_label = new QLabel(tr("Field:"), this);
  top->addWidget(field_label);
  field_combo_ = new QComboBox(this);
  field_combo_->setObjectName(QStringLiteral("fieldCombo"));
  // The fields arrive after the first show (anomaly_lev is longer than the first ones).
  field_combo_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  field_label->setBuddy(field_combo_);
  top->addWidget(field_combo_);
  summary_label_ = new QLabel(this);
  summary_label_->setObjectName(QStringLiteral("summaryLabel"));
  summary_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  top->addWidget(summary_label_, 1);
  layout->addLayout(top);
  warnings_label_ = new QLabel(this);
  warnings_label_->setObjectName(QStringLiteral("levellingWarnings"));
  warnings_label_->setWordWrap(true);
  warnings_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warnings_label_->setStyleSheet(QStringLiteral("QLabel { color: #a04000; }"));
  warnings_label_->hide();
  layout->addWidget(warnings_label_);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  model_ = new CrossoverTableModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(CrossoverTableModel::SortRole);
  table_ = new QTableView(splitter);
  table_->setObjectName(QStringLiteral("crossingsTable"));
  table_->setModel(proxy_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setSortingEnabled(true);
  table_->sortByColumn(CrossoverTableModel::AbsDifference, Qt::DescendingOrder);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setAlternatingRowColors(true);
  splitter->addWidget(table_);

  profiles_ = new QTableWidget(splitter);
  profiles_->setObjectName(QStringLiteral("profileTable"));
  profiles_->setColumnCount(5);
  profiles_->setHorizontalHeaderLabels(
      {tr("Profile"), tr("n"), tr("Mean (nT)"), tr("STD (nT)"), tr("RMS (nT)")});
  profiles_->verticalHeader()->setVisible(false);
  profiles_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  profiles_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  profiles_->setToolTip(
      tr("Differences seen from each profile: value on the profile − value on "
         "the other (GMT x2sys_report)."));
  splitter->addWidget(profiles_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);

  connect(field_combo_, &QComboBox::currentIndexChanged, this, &CrossoverReviewWidget::showField);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (current.isValid()) emitForProxyRow(current.row());
          });
  connect(table_, &QTableView::activated, this,
          [this](const QModelIndex& index) { emitForProxyRow(index.row()); });
  setResults({});
}

void CrossoverReviewWidget::setResults(const std::vector<pipeline::CrossoverTable>& per_field) {
  tables_ = per_field;
  const QSignalBlocker block(field_combo_);
  field_combo_->clear();
  for (const auto& t : tables_) field_combo_->addItem(QString::fromStdString(t.result.field));
  field_combo_->setEnabled(!tables_.empty());
  showField(tables_.empty() ? -1 : 0);
}

QString CrossoverReviewWidget::currentField() const {
  const int i = field_combo_->currentIndex();
  return i < 0 ? QString()
               : QString::fromStdString(tables_[static_cast<std::size_t>(i)].result.field);
}

void CrossoverReviewWidget::setCurrentField(const QString& field) {
  const int i = field_combo_->findText(field);
  if (i >= 0) field_combo_->setCurrentIndex(i);
}

QString CrossoverReviewWidget::summaryText() const { return summary_label_->text(); }

void CrossoverReviewWidget::setWarnings(const QStringList& warnings) {
  QStringList lines;
  for (const QString& w : warnings) lines << tr("Warning: %1").arg(w);
  warnings_label_->setText(lines.join(QLatin1Char('\n')));
  warnings_label_->setVisible(!lines.isEmpty());
}

QString CrossoverReviewWidget::warningsText() const { return warnings_label_->text(); }

void CrossoverReviewWidget::showField(int index) {
  profiles_->setRowCount(0);
  if (index < 0 || static_cast<std::size_t>(index) >= tables_.size()) {
    model_->setResult({});
    summary_ = {};
    summary_label_->setText(tr("No crossovers computed."));
    return;
  }
  const pipeline::CrossoverTable& table = tables_[static_cast<std::size_t>(index)];
  model_->setResult(table.result);
  summary_ = table.summary;
  QString text = tr("%n crossing(s); STD %1 nT, mean %2 nT, max |diff| %3 nT", nullptr,
                    static_cast<int>(summary_.count))
                     .arg(nT(summary_.std_nT), nT(summary_.mean_nT), nT(summary_.max_abs_nT));
  if (summary_.skipped_nan > 0)
    text += QLatin1Char(' ') + tr("(%n left out where the field is NaN)", nullptr,
                                  static_cast<int>(summary_.skipped_nan));
  summary_label_->setText(text);

  const std::vector<crossovers::ProfileCrossoverStats>& stats = table.per_profile;
  profiles_->setRowCount(static_cast<int>(stats.size()));
  for (int row = 0; row < static_cast<int>(stats.size()); ++row) {
    const auto& s = stats[static_cast<std::size_t>(row)];
    auto* name = new QTableWidgetItem(QString::fromStdString(s.line));
    name->setData(Qt::UserRole, name->text());
    profiles_->setItem(row, 0, name);
    auto* n = new QTableWidgetItem(QLocale().toString(static_cast<qulonglong>(s.n)));
    n->setData(Qt::UserRole, static_cast<qulonglong>(s.n));
    profiles_->setItem(row, 1, n);
    const double values[] = {s.mean_nT, s.std_nT, s.rms_nT};
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(nT(values[c]));
      item->setData(Qt::UserRole, values[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      profiles_->setItem(row, 2 + c, item);
    }
    n->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
}

void CrossoverReviewWidget::emitForProxyRow(int proxy_row) {
  const QModelIndex source = proxy_->mapToSource(proxy_->index(proxy_row, 0));
  if (source.isValid()) emit crossoverActivated(model_->crossing(source.row()));
}

}  // namespace auvmag::widgets
