// One page per calibration manoeuvre: the track and attitude flown (Oehler et al. 2024, Fig. 4)
// and the residual against the reference before and after calibration (Figs 8 and 10).

#include <QColor>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

using figures::Axes;

class FomChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  FomChapter(ReportPage& page, const report::ReportData& data, std::size_t index)
      : page_(page), d_(data), index_(index), f_(data.foms[index]) {
    for (const double t : f_.time_s) elapsed_s_.push_back(t - f_.interval.start_s);
    for (const double t : f_.residual_time_s)
      residual_elapsed_s_.push_back(t - f_.interval.start_s);
    t1_ = f_.interval.end_s - f_.interval.start_s;
    if (!(t1_ > t0_)) figures::dataRange(elapsed_s_, 0, t0_, t1_);
  }

  void draw() {
    page_.newPage(tr("Calibration manoeuvre %1").arg(index_ + 1));
    page_.heading(tr("Calibration manoeuvre %1 of %2").arg(index_ + 1).arg(d_.foms.size()));
    const auto& q = f_.quality;
    page_.paragraph(
        tr("%1 to %2 (%3 s), %4 samples in the fit; heading coverage %5°; footprint %6 m; "
           "pitch %7° to %8°, roll %9° to %10°.")
            .arg(iso(f_.interval.start_s), iso(f_.interval.end_s),
                 num(f_.interval.end_s - f_.interval.start_s, 1))
            .arg(f_.record.samples)
            .arg(num(q.heading_coverage_deg, 0), num(q.footprint_m, 1), num(q.pitch_min_deg, 1),
                 num(q.pitch_max_deg, 1), num(q.roll_min_deg, 1), num(q.roll_max_deg, 1)),
        8.5);
    page_.painter().setFont(page_.font(7));
    const double top = page_.y() + page_.mm(4);
    drawTrack(top);
    drawAttitude(top);
    page_.setY(top + page_.mm(88));
    drawResiduals();
    page_.paragraph(tr("STD %1 → %2 nT, peak-to-peak %3 → %4 nT, heading effect %5 → %6 nT "
                       "(before → after calibration, final parameters).")
                        .arg(num(f_.record.std_raw_nT, 2), num(f_.record.std_cal_nT, 2),
                             num(f_.record.p2p_raw_nT, 2), num(f_.record.p2p_cal_nT, 2),
                             num(f_.heading_effect_raw_nT, 2), num(f_.heading_effect_cal_nT, 2)),
                    8.5);
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  // Equal scales in east and north, the first position marked.
  void drawTrack(double top) {
    QPainter& painter = page_.painter();
    double e0, e1, n0, n1;
    figures::dataRange(f_.east_m, 0.05, e0, e1);
    figures::dataRange(f_.north_m, 0.05, n0, n1);
    const double span = std::max(e1 - e0, n1 - n0);
    const double ec = (e0 + e1) / 2, nc = (n0 + n1) / 2;
    Axes a{QRectF(page_.content().left() + mm(14), top, mm(72), mm(72)), ec - span / 2,
           ec + span / 2, nc - span / 2, nc + span / 2};
    page_.caption(QPointF(a.frame.left(), top - mm(1.5)), tr("Track"), 8, true);
    painter.setFont(page_.font(7));
    figures::drawAxes(painter, a, tr("East (m)"), tr("North (m)"), page_.pxPerMm());
    figures::drawSeries(painter, a, f_.east_m, f_.north_m, QPen(QColor(31, 119, 180), mm(0.3)));
    const auto start =
        std::find_if(f_.east_m.begin(), f_.east_m.end(), [](double v) { return std::isfinite(v); });
    if (start == f_.east_m.end()) return;
    const auto i = static_cast<std::size_t>(start - f_.east_m.begin());
    painter.setPen(QPen(Qt::black, mm(0.25)));
    painter.setBrush(QColor(44, 160, 44));
    painter.drawEllipse(a.map(f_.east_m[i], f_.north_m[i]), mm(1.2), mm(1.2));
    page_.caption(a.map(f_.east_m[i], f_.north_m[i]) + QPointF(mm(1.8), -mm(1.2)), tr("start"), 7);
  }

  // Heading (wrapping at 0°/360°), pitch and roll over time, beside the track.
  void drawAttitude(double top) {
    const struct {
      const std::vector<double>* values;
      QString title;
      double wrap;
    } attitude[] = {{&f_.heading_deg, tr("Heading (°)"), 180.0},
                    {&f_.pitch_deg, tr("Pitch (°)"), 0.0},
                    {&f_.roll_deg, tr("Roll (°)"), 0.0}};
    QPainter& painter = page_.painter();
    for (int k = 0; k < 3; ++k) {
      double v0 = 0, v1 = 360;
      if (k > 0) figures::dataRange(*attitude[k].values, 0.1, v0, v1);
      Axes a{QRectF(page_.content().left() + mm(106), top + k * mm(26.5), mm(74), mm(18)), t0_, t1_,
             v0, v1};
      painter.setFont(page_.font(7));
      figures::drawAxes(painter, a, k == 2 ? tr("Time since start (s)") : QString(),
                        attitude[k].title, page_.pxPerMm(), 6, 5);
      figures::drawSeries(painter, a, elapsed_s_, *attitude[k].values,
                          QPen(QColor(44, 160, 44), mm(0.25)), attitude[k].wrap);
    }
  }

  // Raw then calibrated, across the page below the track.
  void drawResiduals() {
    const struct {
      const std::vector<double>* values;
      QString title;
      QString label;
      double std_nT, p2p_nT;
      QColor colour;
    } residual[] = {{&f_.residual_raw_nT, tr("Before calibration"), tr("F − F_ref, raw (nT)"),
                     f_.record.std_raw_nT, f_.record.p2p_raw_nT, QColor(214, 39, 40)},
                    {&f_.residual_cal_nT, tr("After calibration"), tr("F − F_ref, calibrated (nT)"),
                     f_.record.std_cal_nT, f_.record.p2p_cal_nT, QColor(31, 119, 180)}};
    QPainter& painter = page_.painter();
    for (const auto& r : residual) {
      double v0, v1;
      figures::dataRange(*r.values, 0.08, v0, v1);
      Axes a{QRectF(page_.content().left() + mm(18), page_.y() + mm(5), mm(160), mm(46)), t0_, t1_,
             v0, v1};
      page_.caption(
          QPointF(a.frame.left(), page_.y() + mm(3)),
          tr("%1: STD %2 nT, peak-to-peak %3 nT").arg(r.title, num(r.std_nT, 2), num(r.p2p_nT, 2)),
          8.5, true);
      painter.setFont(page_.font(7));
      figures::drawAxes(painter, a, tr("Time since start (s)"), r.label, page_.pxPerMm(), 8, 5);
      figures::drawSeries(painter, a, residual_elapsed_s_, *r.values, QPen(r.colour, mm(0.2)));
      page_.setY(a.frame.bottom() + mm(14));
    }
  }

  ReportPage& page_;
  const report::ReportData& d_;
  std::size_t index_;
  const report::FomSeries& f_;
  std::vector<double> elapsed_s_, residual_elapsed_s_;
  double t0_ = 0, t1_ = 0;  ///< the time axis: seconds since the manoeuvre's start
};

}  // namespace

void drawFomChapter(ReportPage& page, const report::ReportData& data, std::size_t index) {
  FomChapter(page, data, index).draw();
}

}  // namespace auvmag::widgets::report_pdf
