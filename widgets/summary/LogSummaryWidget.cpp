#include "summary/LogSummaryWidget.hpp"

#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>

#include "common/time.hpp"

namespace auvmag::widgets {
namespace {

QString isoTime(double unix_s) { return QString::fromStdString(formatIsoTime(unix_s, 3)); }

QString duration(double seconds) {
  const auto total_s = static_cast<long long>(std::llround(seconds));
  return QStringLiteral("%1:%2:%3")
      .arg(total_s / 3600)
      .arg((total_s / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(total_s % 60, 2, 10, QLatin1Char('0'));
}

QString range(double lo, double hi, int decimals, const QString& unit) {
  const QLocale c = QLocale::c();
  return QStringLiteral("%1 … %2 %3")
      .arg(c.toString(lo, 'f', decimals), c.toString(hi, 'f', decimals), unit);
}

}  // namespace

LogSummaryWidget::LogSummaryWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* box = new QGroupBox(tr("Dive log"), this);
  auto* form = new QFormLayout(box);
  form->setLabelAlignment(Qt::AlignRight);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  addField(form, QStringLiteral("files"), tr("Files:"));
  addField(form, QStringLiteral("samples"), tr("Samples:"));
  addField(form, QStringLiteral("rate"), tr("Rate:"));
  addField(form, QStringLiteral("start"), tr("Start (UTC):"));
  addField(form, QStringLiteral("end"), tr("End (UTC):"));
  addField(form, QStringLiteral("duration"), tr("Duration:"));
  addField(form, QStringLiteral("columns"), tr("Columns:"));
  addField(form, QStringLiteral("gaps"), tr("Time gaps:"));
  addField(form, QStringLiteral("latitude"), tr("Latitude:"));
  addField(form, QStringLiteral("longitude"), tr("Longitude:"));
  addField(form, QStringLiteral("depth"), tr("Depth:"));
  addField(form, QStringLiteral("skipped"), tr("Rows skipped:"));
  layout->addWidget(box);

  warnings_title_ = new QLabel(tr("Warnings"), this);
  QFont bold = warnings_title_->font();
  bold.setBold(true);
  warnings_title_->setFont(bold);
  layout->addWidget(warnings_title_);
  warnings_ = new QListWidget(this);
  warnings_->setWordWrap(true);
  warnings_->setAlternatingRowColors(true);
  layout->addWidget(warnings_, 1);
  layout->addStretch(0);
  setLog(nullptr);
}

QLabel* LogSummaryWidget::addField(QFormLayout* form, const QString& key, const QString& label) {
  auto* value = new QLabel(this);
  value->setTextInteractionFlags(Qt::TextSelectableByMouse);
  value->setWordWrap(true);
  form->addRow(label, value);
  fields_.append({key, value});
  return value;
}

QString LogSummaryWidget::fieldText(const QString& key) const {
  for (const auto& [k, label] : fields_)
    if (k == key) return label->text();
  return {};
}

QStringList LogSummaryWidget::warnings() const {
  QStringList lines;
  for (int i = 0; i < warnings_->count(); ++i) lines << warnings_->item(i)->text();
  return lines;
}

void LogSummaryWidget::setLog(std::shared_ptr<const io::DiveLog> log) {
  const QString none = tr("—");
  for (const auto& field : fields_) field.second->setText(none);
  warnings_->clear();
  warnings_->setVisible(false);
  warnings_title_->setText(tr("Warnings"));
  if (!log) return;

  const io::LogSummary summary = io::summarize(*log);
  const QLocale locale;
  auto set = [this](const QString& key, const QString& text) {
    for (const auto& [k, label] : fields_)
      if (k == key) label->setText(text);
  };
  QStringList names;
  for (const std::string& f : log->report.files)
    names << QFileInfo(QString::fromStdString(f)).fileName();
  set(QStringLiteral("files"), names.join(QStringLiteral(", ")));
  set(QStringLiteral("samples"), locale.toString(static_cast<qulonglong>(summary.samples)));
  set(QStringLiteral("rate"), tr("%1 Hz").arg(locale.toString(summary.rate_Hz, 'g', 4)));
  if (summary.samples > 0) {
    set(QStringLiteral("start"), isoTime(summary.start_s));
    set(QStringLiteral("end"), isoTime(summary.end_s));
    set(QStringLiteral("duration"), duration(summary.end_s - summary.start_s));
  }
  QStringList columns;
  for (const std::string& c : summary.columns) columns << QString::fromStdString(c);
  // Explicit line breaks: a word-wrapped label in a form layout is given one line's height.
  QStringList column_lines;
  for (int i = 0; i < columns.size(); i += 4)
    column_lines << columns.mid(i, 4).join(QStringLiteral(", "));
  set(QStringLiteral("columns"), column_lines.join(QStringLiteral(",\n")));
  double gap_total_s = 0;
  for (const auto& [start_s, end_s] : summary.gaps) gap_total_s += end_s - start_s;
  set(QStringLiteral("gaps"),
      summary.gaps.empty()
          ? tr("none")
          : tr("%n gap(s), %1 s in total", nullptr, static_cast<int>(summary.gaps.size()))
                .arg(locale.toString(gap_total_s, 'f', 1)));
  if (summary.has_bbox) {
    set(QStringLiteral("latitude"), range(summary.lat_min_deg, summary.lat_max_deg, 6, tr("°")));
    set(QStringLiteral("longitude"), range(summary.lon_min_deg, summary.lon_max_deg, 6, tr("°")));
    set(QStringLiteral("depth"), range(summary.depth_min_m, summary.depth_max_m, 1, tr("m")));
  }
  set(QStringLiteral("skipped"),
      locale.toString(static_cast<qulonglong>(log->report.rows_skipped)));

  for (const std::string& w : log->report.warnings) warnings_->addItem(QString::fromStdString(w));
  warnings_title_->setText(warnings_->count() == 0 ? tr("Warnings: none")
                                                   : tr("Warnings (%1)").arg(warnings_->count()));
  warnings_->setVisible(warnings_->count() > 0);
}

}  // namespace auvmag::widgets
