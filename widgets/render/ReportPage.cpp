#include "render/ReportPage.hpp"

#include <QColor>
#include <QFontMetricsF>
#include <QPainterPath>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "common/format.hpp"
#include "common/time.hpp"

namespace auvmag::widgets::report_pdf {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString num(double v, int decimals) { return qs(formatFixed(v, decimals, "—")); }

QString iso(double t_s) { return qs(formatIsoTime(t_s, 1)); }

ReportPage::ReportPage(QPdfWriter& writer, const QString& survey_name,
                       const QString& software_version)
    : writer_(writer), survey_name_(survey_name), software_version_(software_version) {
  painter_.begin(&writer_);
  painter_.setRenderHint(QPainter::Antialiasing, true);
  const double w = writer_.width(), h = writer_.height();
  content_ = QRectF(mm(15), mm(20), w - mm(30), h - mm(20) - mm(15));
}

QFont ReportPage::font(double points, bool bold) const {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSizeF(points);
  f.setBold(bold);
  // No ligatures: "fi" in tmi_filt stays two letters, so the PDF's text searches and copies.
  f.setStyleStrategy(QFont::PreferNoShaping);
  return f;
}

void ReportPage::newPage(const QString& section) {
  if (pages_ > 0) writer_.newPage();
  ++pages_;
  section_ = section;
  painter_.setFont(font(7.5));
  painter_.setPen(QColor(90, 90, 90));
  const QFontMetricsF m(painter_.font());
  const double top = mm(12);
  painter_.drawText(QPointF(content_.left(), top), tr("QA report — %1").arg(survey_name_));
  const double sw = m.horizontalAdvance(section);
  painter_.drawText(QPointF(content_.right() - sw, top), section);
  painter_.setPen(QPen(QColor(160, 160, 160), mm(0.2)));
  painter_.drawLine(QPointF(content_.left(), top + mm(2)), QPointF(content_.right(), top + mm(2)));
  const double bottom = writer_.height() - mm(8);
  painter_.setPen(QColor(90, 90, 90));
  painter_.drawText(QPointF(content_.left(), bottom), tr("auvmag %1").arg(software_version_));
  const QString page = tr("Page %1").arg(pages_);
  painter_.drawText(QPointF(content_.right() - m.horizontalAdvance(page), bottom), page);
  painter_.setPen(Qt::black);
  y_ = content_.top();
}

void ReportPage::ensureSpace(double height) {
  if (y_ + height > content_.bottom()) newPage(section_);
}

void ReportPage::heading(const QString& text, double points) {
  painter_.setFont(font(points, true));
  const QFontMetricsF m(painter_.font());
  ensureSpace(m.height() * 2);
  painter_.setPen(Qt::black);
  painter_.drawText(QPointF(content_.left(), y_ + m.ascent()), text);
  y_ += m.height() * 1.5;
}

void ReportPage::paragraph(const QString& text, double points) {
  painter_.setFont(font(points));
  const QRectF box(content_.left(), y_, content_.width(), content_.bottom() - y_);
  const QRectF used = painter_.boundingRect(box, Qt::TextWordWrap, text);
  ensureSpace(used.height());
  const QRectF placed(content_.left(), y_, content_.width(), used.height());
  painter_.setPen(Qt::black);
  painter_.drawText(placed, Qt::TextWordWrap, text);
  y_ += used.height() + mm(2);
}

void ReportPage::table(const QStringList& header, const std::vector<QStringList>& rows,
                       const std::vector<double>& widths_mm, double points) {
  const QFont head = font(points, true), body = font(points);
  ensureSpace(rowHeight(header, head, widths_mm) +
              (rows.empty() ? 0 : rowHeight(rows.front(), body, widths_mm)));
  drawRow(header, head, widths_mm, true);
  for (const QStringList& row : rows) {
    if (y_ + rowHeight(row, body, widths_mm) > content_.bottom()) {
      newPage(section_);
      drawRow(header, head, widths_mm, true);
    }
    drawRow(row, body, widths_mm, false);
  }
  y_ += mm(4);
}

double ReportPage::rowHeight(const QStringList& cells, const QFont& font,
                             const std::vector<double>& widths_mm) {
  const double pad = mm(1);
  painter_.setFont(font);
  double h = 0;
  for (int c = 0; c < cells.size(); ++c) {
    const QRectF box(0, 0, mm(widths_mm[c]) - 2 * pad, 1e6);
    h = std::max(h, painter_.boundingRect(box, Qt::TextWordWrap, cells[c]).height());
  }
  return h + 2 * pad;
}

void ReportPage::drawRow(const QStringList& cells, const QFont& font,
                         const std::vector<double>& widths_mm, bool shaded) {
  const double pad = mm(1);
  const double h = rowHeight(cells, font, widths_mm);
  painter_.setFont(font);
  if (shaded)
    painter_.fillRect(QRectF(content_.left(), y_, totalWidth(widths_mm), h), QColor(235, 235, 235));
  double x = content_.left();
  painter_.setPen(Qt::black);
  for (int c = 0; c < cells.size(); ++c) {
    const QRectF box(x + pad, y_ + pad, mm(widths_mm[c]) - 2 * pad, h - 2 * pad);
    painter_.drawText(box, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, cells[c]);
    x += mm(widths_mm[c]);
  }
  painter_.setPen(QPen(QColor(200, 200, 200), mm(0.15)));
  painter_.drawLine(QPointF(content_.left(), y_ + h),
                    QPointF(content_.left() + totalWidth(widths_mm), y_ + h));
  y_ += h;
}

double ReportPage::totalWidth(const std::vector<double>& widths_mm) const {
  double w = 0;
  for (const double v : widths_mm) w += mm(v);
  return w;
}

void ReportPage::caption(const QPointF& at, const QString& text, double points, bool bold) {
  painter_.setFont(font(points, bold));
  painter_.setPen(Qt::black);
  painter_.drawText(at, text);
}

void ReportPage::haloText(const QPointF& at, const QString& text, double points) {
  // QPainterPath sizes text by pixels, not by the device's points.
  QFont f = font(points, true);
  f.setPixelSize(static_cast<int>(std::lround(points / 72.0 * kDpi)));
  QPainterPath path;
  path.addText(at, f, text);
  painter_.setPen(QPen(Qt::white, mm(0.8)));
  painter_.setBrush(Qt::NoBrush);
  painter_.drawPath(path);
  // The label itself as text, so the PDF can be searched for it.
  painter_.setFont(font(points, true));
  painter_.setPen(Qt::black);
  painter_.drawText(at, text);
}

}  // namespace auvmag::widgets::report_pdf
