// One panel per target in the target chapter: the grid about it with the samples fitted and
// the pick, the observed anomaly along those samples against the fitted dipole's, and the fit's
// figures, so that the client can judge each target the list holds.

#include <QColor>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"
#include "targets/target.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

using figures::Axes;

/// Four panels a page.
constexpr double kPanelHeight_mm = 60;
constexpr double kCropSide_mm = 42;

class TargetPanels {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  TargetPanels(ReportPage& page, const report::ReportData& data)
      : page_(page), c_(*data.target_chapter) {}

  void draw() {
    page_.newPage(tr("Target panels"));
    page_.heading(tr("Target panels"));
    page_.paragraph(tr("Per target: the delivered grid about it (its own colour range, 2nd to "
                       "98th percentile) with the samples fitted (grey) and the target (cross); "
                       "the observed %1 along those samples (black, passes apart) and the "
                       "fitted dipole's anomaly there (red).")
                        .arg(qs(c_.field)),
                    8.5);
    for (std::size_t k = 0; k < c_.targets.size() && k < c_.panels.size(); ++k) {
      page_.ensureSpace(mm(kPanelHeight_mm));
      panel(c_.targets[k], c_.panels[k]);
    }
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  QString fitText(const targets::Target& t) const {
    if (t.status == targets::TargetStatus::Linear)
      return tr("linear feature of %1 picks, %2 m long, azimuth %3°")
          .arg(t.picks)
          .arg(num(t.length_m, 1), num(t.azimuth_deg, 0));
    if (t.status == targets::TargetStatus::Unresolved)
      return tr("unresolved: %1 samples, no dipole fitted").arg(t.n_samples);
    const QString status =
        t.status == targets::TargetStatus::PoorFit ? tr("poor fit") : tr("fitted");
    return tr("%1: depth %2 ± %3 m, position ± %4 m, moment %5 A·m²; fit RMS %6 nT, %7 % of "
              "the variance explained on %8 samples")
        .arg(status, num(t.depth_m, 2), num(t.sigma_depth_m, 2), num(t.sigma_h_m, 2),
             num(t.moment_Am2, 2), num(t.fit_rms_nT, 2), num(100 * t.explained, 1))
        .arg(t.n_samples);
  }

  void panel(const targets::Target& t, const report::TargetPanel& p) {
    const double top = page_.y();
    page_.caption(QPointF(page_.content().left(), top + mm(3.5)), tr("Target %1").arg(t.id), 9,
                  true);
    QPainter& painter = page_.painter();
    painter.setFont(page_.font(7));
    painter.setPen(Qt::black);
    const QRectF text(page_.content().left() + mm(22), top, page_.content().width() - mm(22),
                      mm(8));
    painter.drawText(text, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, fitText(t));
    const QRectF crop_frame(page_.content().left() + mm(10), top + mm(9), mm(kCropSide_mm),
                            mm(kCropSide_mm));
    crop(t, p, crop_frame);
    const QRectF plot_frame(crop_frame.right() + mm(24), crop_frame.top(),
                            page_.content().right() - crop_frame.right() - mm(26),
                            mm(kCropSide_mm - 8));
    profile(p, plot_frame);
    page_.setY(top + mm(kPanelHeight_mm));
  }

  // Square, about the target, in metres from it.
  void crop(const targets::Target& t, const report::TargetPanel& p, const QRectF& frame) {
    QPainter& painter = page_.painter();
    const gridding::Grid& g = p.crop;
    const double half_m = std::max(g.cols, g.rows) * g.cell_m / 2;
    const Axes a{frame, -half_m, half_m, -half_m, half_m};
    if (g.cols > 0) {
      const auto [lo, hi] = report::quantileRange({&g}, 0.02, 0.98);
      const double west = g.west_m - t.easting_m, north = g.north_m - t.northing_m;
      const QRectF cells(a.map(west, north),
                         a.map(west + g.cols * g.cell_m, north - g.rows * g.cell_m));
      painter.save();
      painter.setClipRect(frame);
      painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
      painter.drawImage(cells, figures::gridImage(g, lo, hi));
      painter.restore();
    }
    painter.save();
    painter.setClipRect(frame);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(80, 80, 80));
    for (std::size_t i = 0; i < p.east_m.size(); ++i) {
      if (!std::isfinite(p.east_m[i])) continue;
      painter.drawEllipse(a.map(p.east_m[i] - t.easting_m, p.north_m[i] - t.northing_m), mm(0.25),
                          mm(0.25));
    }
    const QPointF c = a.map(0, 0);
    painter.setPen(QPen(Qt::black, mm(0.5)));
    painter.drawLine(c - QPointF(mm(2.5), 0), c + QPointF(mm(2.5), 0));
    painter.drawLine(c - QPointF(0, mm(2.5)), c + QPointF(0, mm(2.5)));
    painter.restore();
    painter.setFont(page_.font(6.5));
    figures::drawAxes(painter, a, tr("E (m)"), tr("N (m)"), page_.pxPerMm(), 3, 3);
  }

  void profile(const report::TargetPanel& p, const QRectF& frame) {
    double lo = 0, hi = 1, x0 = 0, x1 = 1;
    std::vector<double> both = p.observed_nT;
    both.insert(both.end(), p.modelled_nT.begin(), p.modelled_nT.end());
    figures::dataRange(both, 0.05, lo, hi);
    figures::dataRange(p.along_m, 0, x0, x1);
    const Axes a{frame, x0, x1, lo, hi};
    QPainter& painter = page_.painter();
    painter.setFont(page_.font(6.5));
    figures::drawAxes(painter, a, tr("Along the samples (m)"), tr("Anomaly (nT)"), page_.pxPerMm(),
                      6, 4);
    figures::drawSeries(painter, a, p.along_m, p.observed_nT, QPen(Qt::black, mm(0.3)));
    figures::drawSeries(painter, a, p.along_m, p.modelled_nT, QPen(QColor(215, 48, 39), mm(0.3)));
    if (p.observed_nT.empty()) {
      page_.caption(frame.center() - QPointF(mm(10), 0), tr("no samples"), 7);
      return;
    }
    const bool modelled = std::any_of(p.modelled_nT.begin(), p.modelled_nT.end(),
                                      [](double v) { return std::isfinite(v); });
    legend(frame, modelled);
  }

  // Below the plot, right, clear of the curves.
  void legend(const QRectF& frame, bool modelled) {
    QPainter& painter = page_.painter();
    const double y = frame.bottom() + mm(10);
    const auto entry = [&](double x, const QColor& colour, const QString& text) {
      painter.setPen(QPen(colour, mm(0.5)));
      painter.drawLine(QPointF(x, y), QPointF(x + mm(5), y));
      page_.caption(QPointF(x + mm(6), y + mm(1)), text, 6.5);
    };
    entry(frame.right() - mm(52), Qt::black, tr("observed"));
    if (modelled) entry(frame.right() - mm(28), QColor(215, 48, 39), tr("dipole model"));
  }

  ReportPage& page_;
  const report::TargetChapter& c_;
};

}  // namespace

void drawTargetPanels(ReportPage& page, const report::ReportData& data) {
  if (data.target_chapter) TargetPanels(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
