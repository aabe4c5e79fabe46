#pragma once
// The page toolkit the QA report's chapters (ReportChapters.hpp) draw with: A4 pages at 300 dpi
// with a running header and footer, a cursor down the content box, and text blocks and tables
// that continue on a new page when the current one is full. Text goes through
// QCoreApplication::translate with the context "Report", as in the chapters.

#include <QCoreApplication>
#include <QFont>
#include <QPainter>
#include <QPdfWriter>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace auvmag::widgets::report_pdf {

constexpr double kDpi = 300;

QString qs(const std::string& s);
/// `v` with `decimals` decimals, or "—" when it is not finite.
QString num(double v, int decimals);
/// Unix seconds as ISO 8601 UTC to a tenth of a second.
QString iso(double t_s);

class ReportPage {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  /// Starts painting on `writer`; the header names the survey, the footer the software.
  ReportPage(QPdfWriter& writer, const QString& survey_name, const QString& software_version);

  QPainter& painter() { return painter_; }
  double pxPerMm() const { return kDpi / 25.4; }
  double mm(double v) const { return v * pxPerMm(); }
  /// DejaVu Sans without ligatures, so that the PDF's text searches and copies as written.
  QFont font(double points, bool bold = false) const;
  /// The page less its margins, header and footer.
  const QRectF& content() const { return content_; }
  /// Where the next block goes, down the content box.
  double y() const { return y_; }
  void setY(double y) { y_ = y; }

  /// A new page (not for the first) with its header naming `section`; the cursor at the top.
  void newPage(const QString& section);
  /// The section named in the header of pages that blocks continue on from here.
  void setSection(const QString& section) { section_ = section; }
  /// A new page when `height` does not fit below the cursor.
  void ensureSpace(double height);

  void heading(const QString& text, double points = 13);
  /// Word-wrapped over the content width.
  void paragraph(const QString& text, double points = 9);
  /// A table with wrapped cells, the header shaded; it continues on a new page (header repeated)
  /// when full.
  void table(const QStringList& header, const std::vector<QStringList>& rows,
             const std::vector<double>& widths_mm, double points = 8);
  /// One line of text at `at` (its baseline).
  void caption(const QPointF& at, const QString& text, double points = 8, bool bold = false);
  /// Bold text with a white halo, legible over a map.
  void haloText(const QPointF& at, const QString& text, double points);

 private:
  double rowHeight(const QStringList& cells, const QFont& font,
                   const std::vector<double>& widths_mm);
  void drawRow(const QStringList& cells, const QFont& font, const std::vector<double>& widths_mm,
               bool shaded);
  double totalWidth(const std::vector<double>& widths_mm) const;

  QPdfWriter& writer_;
  QPainter painter_;
  QString survey_name_, software_version_;
  QRectF content_;
  double y_ = 0;
  int pages_ = 0;
  QString section_;
};

}  // namespace auvmag::widgets::report_pdf
