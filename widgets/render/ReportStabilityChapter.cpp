// Whether the manoeuvres agree: each parameter fitted on each manoeuvre against the final
// solution (Oehler et al. 2024, Fig. 11), and each fit's residual on every other manoeuvre.

#include <QColor>
#include <QPen>
#include <algorithm>

#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

using figures::Axes;

class StabilityChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  StabilityChapter(ReportPage& page, const report::ReportData& data)
      : page_(page), d_(data), per_(data.calibration.per_fom) {}

  void draw() {
    page_.newPage(tr("Parameter stability"));
    page_.heading(tr("Parameters fitted on each manoeuvre"));
    page_.paragraph(
        tr("Each manoeuvre fitted on its own: value ± 1 σ per manoeuvre (red: flagged as "
           "inconsistent), the final solution as a dashed line (Oehler et al. 2024, Fig. 11)."),
        8);
    const auto final_list =
        reportParameters(d_.calibration.final_fit.params, d_.calibration.final_fit.sigma);
    const double top = page_.y() + mm(3);
    for (std::size_t k = 0; k < 9; ++k) drawPanel(k, final_list[k], top);
    page_.setY(top + 3 * mm(56) + mm(2));
    crossValidation();
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  // Parameter k on each manoeuvre with its error bar, in a 3 × 3 grid of panels from `top`.
  void drawPanel(std::size_t k, const ReportParameter& fin, double top) {
    const int n = static_cast<int>(per_.size());
    std::vector<double> values, lows, highs, range;
    for (const auto& f : per_) {
      const ReportParameter p = reportParameters(f.fit.params, f.fit.sigma)[k];
      values.push_back(p.value);
      lows.push_back(p.value - p.sigma);
      highs.push_back(p.value + p.sigma);
      range.push_back(p.value - p.sigma);
      range.push_back(p.value + p.sigma);
    }
    range.push_back(fin.value);
    double v0, v1;
    figures::dataRange(range, 0.1, v0, v1);
    const int col = static_cast<int>(k % 3), row = static_cast<int>(k / 3);
    Axes a{QRectF(page_.content().left() + col * mm(60) + mm(18), top + row * mm(56) + mm(5),
                  mm(40), mm(38)),
           0.5, n + 0.5, v0, v1};
    page_.caption(QPointF(a.frame.left(), a.frame.top() - mm(1.5)), fin.name, 8, true);
    QPainter& painter = page_.painter();
    painter.setFont(page_.font(6.5));
    figures::drawAxes(painter, a, tr("FoM"),
                      fin.unit.isEmpty() ? fin.name : tr("%1 (%2)").arg(fin.name, fin.unit),
                      page_.pxPerMm(), std::min(n + 1, 6), 6);
    painter.save();
    painter.setClipRect(a.frame);
    painter.setPen(QPen(Qt::black, mm(0.25), Qt::DashLine));
    painter.drawLine(a.map(0.5, fin.value), a.map(n + 0.5, fin.value));
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const QColor c = per_[u].flagged ? QColor(214, 39, 40) : QColor(31, 119, 180);
      painter.setPen(QPen(c, mm(0.3)));
      const QPointF lo = a.map(i + 1, lows[u]);
      const QPointF hi = a.map(i + 1, highs[u]);
      painter.drawLine(lo, hi);
      painter.drawLine(lo - QPointF(mm(1), 0), lo + QPointF(mm(1), 0));
      painter.drawLine(hi - QPointF(mm(1), 0), hi + QPointF(mm(1), 0));
      painter.setBrush(c);
      painter.drawEllipse(a.map(i + 1, values[u]), mm(0.8), mm(0.8));
    }
    painter.restore();
  }

  void crossValidation() {
    page_.heading(tr("Cross-validation"), 11);
    page_.paragraph(tr("STD of F_cal − F_ref (nT) on each manoeuvre (columns) with the parameters "
                       "fitted on each manoeuvre (rows). Selected: FoM %1; final solution: %2.")
                        .arg(d_.calibration.selected + 1)
                        .arg(qs(calibration::solutionName(d_.calibration))),
                    8);
    QStringList header{tr("Fitted on")};
    std::vector<double> widths{30};
    const auto& m = d_.calibration.cross_std_nT;
    const double cell = std::min(25.0, 150.0 / std::max<Eigen::Index>(m.cols(), 1));
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      header << tr("on FoM %1").arg(j + 1);
      widths.push_back(cell);
    }
    std::vector<QStringList> rows;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      QStringList row{per_[static_cast<std::size_t>(i)].flagged ? tr("FoM %1 (flagged)").arg(i + 1)
                                                                : tr("FoM %1").arg(i + 1)};
      for (Eigen::Index j = 0; j < m.cols(); ++j) row << num(m(i, j), 2);
      rows.push_back(row);
    }
    page_.table(header, rows, widths, 8);
    for (std::size_t i = 0; i < per_.size(); ++i) {
      if (per_[i].flagged) {
        page_.paragraph(tr("FoM %1 flagged: %2").arg(i + 1).arg(qs(per_[i].flag_reason)), 8);
      }
    }
  }

  ReportPage& page_;
  const report::ReportData& d_;
  const std::vector<calibration::FomFit>& per_;
};

}  // namespace

void drawStabilityChapter(ReportPage& page, const report::ReportData& data) {
  StabilityChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
