#include "processing/RangeMaskDialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <limits>
#include <utility>

namespace auvmag::widgets {
namespace {

constexpr double kOpen = 1e9;  // the spin boxes' ends stand for an open bound

QDoubleSpinBox* boundBox(double value, const QString& open_text) {
  auto* box = new QDoubleSpinBox;
  box->setRange(-kOpen, kOpen);
  box->setDecimals(3);
  box->setValue(value);
  if (!open_text.isEmpty()) box->setSpecialValueText(open_text);
  return box;
}

}  // namespace

RangeMaskDialog::RangeMaskDialog(const QStringList& channels, const QString& default_reason,
                                 QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Mask a value range"));
  auto* form = new QFormLayout(this);
  channel_ = new QComboBox;
  channel_->addItems(channels);
  const int depth = channels.indexOf(QStringLiteral("depth"));
  if (depth >= 0) channel_->setCurrentIndex(depth);
  min_ = boundBox(-kOpen, tr("no lower bound"));
  // A spin box names only its minimum: the upper bound's open end is its maximum, 1e9.
  max_ = boundBox(0, {});
  reason_ = new QLineEdit(default_reason);
  form->addRow(tr("Channel"), channel_);
  form->addRow(tr("From"), min_);
  form->addRow(tr("To"), max_);
  form->addRow(tr("Reason"), reason_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

cleaning::Mask RangeMaskDialog::mask() const {
  cleaning::Mask m;
  m.kind = cleaning::MaskKind::Range;
  m.channel = channel_->currentText().toStdString();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  m.min = min_->value() <= -kOpen ? -kInf : min_->value();
  m.max = max_->value() >= kOpen ? kInf : max_->value();
  if (m.min > m.max) std::swap(m.min, m.max);
  m.reason = reason_->text().trimmed().toStdString();
  return m;
}

}  // namespace auvmag::widgets
