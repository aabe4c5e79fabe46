// The target chapter (docs/spec.md §12, §17): the list the client acts on, as targets.csv holds
// it, which known targets were found, the map of the targets, then one panel per target.

#include <algorithm>

#include "render/ReportChapters.hpp"
#include "targets/target.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class TargetChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  TargetChapter(ReportPage& page, const report::ReportData& data)
      : page_(page), d_(data), c_(*data.target_chapter) {}

  void draw() {
    page_.newPage(tr("Targets"));
    page_.heading(tr("Targets"));
    page_.paragraph(summary(), 8.5);
    list();
    known();
    drawTargetMap(page_, d_);
    drawTargetPanels(page_, d_);
  }

 private:
  QString summary() const {
    std::size_t count[4] = {0, 0, 0, 0}, accepted = 0, rejected = 0;
    for (const targets::Target& t : c_.targets) {
      ++count[static_cast<int>(t.status)];
      accepted += t.review == targets::Review::Accepted;
      rejected += t.review == targets::Review::Rejected;
    }
    return tr("%1 targets picked at the maxima of the analytic signal of the grid above %2 nT/m "
              "(robust noise %3 nT/m), each fitted with a point dipole on the samples of %4 "
              "about it: %5 fitted, %6 poor fits, %7 unresolved, %8 linear features. The analyst "
              "accepted %9 and rejected %10. Depth: of the magnetic centre below the sea "
              "surface; burial: below the seabed (the vehicle's altitude); σ: 1σ of the fit; "
              "positions in EPSG:%11.")
        .arg(c_.targets.size())
        .arg(num(c_.threshold_nT_per_m, 3), num(c_.noise_nT_per_m, 3), qs(c_.field))
        .arg(count[static_cast<int>(targets::TargetStatus::Fitted)])
        .arg(count[static_cast<int>(targets::TargetStatus::PoorFit)])
        .arg(count[static_cast<int>(targets::TargetStatus::Unresolved)])
        .arg(count[static_cast<int>(targets::TargetStatus::Linear)])
        .arg(accepted)
        .arg(rejected)
        .arg(d_.calibrated_map.grid.epsg());
  }

  static QString status(targets::TargetStatus s) {
    switch (s) {
      case targets::TargetStatus::Fitted:
        return tr("fitted");
      case targets::TargetStatus::PoorFit:
        return tr("poor fit");
      case targets::TargetStatus::Unresolved:
        return tr("unresolved");
      case targets::TargetStatus::Linear:
        return tr("linear");
    }
    return QString();
  }

  static QString review(const targets::Target& t) {
    QString text = t.review == targets::Review::Accepted   ? tr("accepted")
                   : t.review == targets::Review::Rejected ? tr("rejected")
                                                           : tr("unreviewed");
    if (!t.comment.empty()) text += QStringLiteral(": ") + qs(t.comment);
    return text;
  }

  void list() {
    page_.heading(tr("Target list"), 11);
    if (c_.targets.empty()) {
      page_.paragraph(tr("No target: no maximum of the analytic signal above the threshold."));
      return;
    }
    std::vector<QStringList> rows;
    for (const targets::Target& t : c_.targets) {
      rows.push_back({QString::number(t.id),
                      tr("%1\n%2").arg(num(t.easting_m, 1), num(t.northing_m, 1)),
                      num(t.depth_m, 2), num(t.burial_m, 2), num(t.moment_Am2, 2),
                      num(t.amplitude_nT, 1), num(t.fit_rms_nT, 2), num(t.sigma_h_m, 2),
                      num(t.sigma_depth_m, 2), status(t.status), review(t)});
    }
    page_.table({tr("Id"), tr("E / N (m)"), tr("Depth (m)"), tr("Burial (m)"), tr("Moment (A·m²)"),
                 tr("Amplitude (nT)"), tr("Fit RMS (nT)"), tr("σ_h (m)"), tr("σ_depth (m)"),
                 tr("Status"), tr("Review")},
                rows, {8, 21, 14, 15, 16, 17, 16, 12, 14, 17, 30}, 7.5);
  }

  void known() {
    page_.setSection(tr("Known targets"));
    page_.heading(tr("Known targets"), 11);
    if (c_.known.empty()) {
      page_.paragraph(tr("The project lists no known target."));
      return;
    }
    const double radius_m = d_.project.target_detection.options.match_radius_m;
    page_.paragraph(tr("Each known target of the project's list is matched to the nearest "
                       "target within %1 m.")
                        .arg(num(radius_m, 1)),
                    8.5);
    std::vector<QStringList> rows;
    for (const targets::KnownMatch& k : c_.known) {
      const QString match = k.target_id > 0 ? tr("target %1").arg(k.target_id)
                                            : tr("not found: none within %1 m (nearest %2 m)")
                                                  .arg(num(radius_m, 1), num(k.distance_m, 1));
      rows.push_back({qs(k.known.name),
                      tr("%1, %2").arg(num(k.known.lat_deg, 6), num(k.known.lon_deg, 6)),
                      tr("%1\n%2").arg(num(k.easting_m, 1), num(k.northing_m, 1)), match,
                      k.target_id > 0 ? num(k.distance_m, 2) : QStringLiteral("—")});
    }
    page_.table({tr("Known target"), tr("Lat, lon (°)"), tr("E / N (m)"), tr("Matched"),
                 tr("Distance (m)")},
                rows, {40, 40, 30, 50, 20}, 8.5);
  }

  ReportPage& page_;
  const report::ReportData& d_;
  const report::TargetChapter& c_;
};

}  // namespace

void drawTargetChapter(ReportPage& page, const report::ReportData& data) {
  if (data.target_chapter) TargetChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
