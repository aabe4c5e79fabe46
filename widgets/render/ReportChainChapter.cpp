// How the products were made, step by step with the parameters used, then every warning the
// run raised, so that the client can repeat the processing and knows its caveats.

#include <QFileInfo>

#include "calibration/fit.hpp"
#include "calibration/multi_fom.hpp"
#include "levelling/levelling.hpp"
#include "render/ReportChapters.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class ChainChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  ChainChapter(ReportPage& page, const report::ReportData& data) : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Processing chain"));
    page_.heading(tr("Processing chain"));
    std::vector<QStringList> rows;
    calibrationSteps(rows);
    processingSteps(rows);
    page_.table({tr("Step"), tr("What"), tr("Parameters")}, rows, {12, 40, 128}, 8.5);
    drawCleaningTables(page_, d_);
    warnings();
  }

 private:
  // Steps 1 to 3: reading the logs, finding the manoeuvres, fitting on them.
  void calibrationSteps(std::vector<QStringList>& rows) const {
    const project::Project& p = d_.project;
    const auto yes_no = [](bool b) { return b ? tr("yes") : tr("no"); };
    rows.push_back(
        {QStringLiteral("1"), tr("Read the logs"),
         tr("%1 files, %2 samples; streams interpolated onto the magnetometer times, "
            "gaps longer than %3 s left empty; strict: %4; format file: %5")
             .arg(d_.log_files.size())
             .arg(d_.samples)
             .arg(num(p.read.max_gap_s, 2), yes_no(p.read.strict),
                  p.read.format.empty() ? tr("none") : QFileInfo(qs(p.read.format)).fileName())});
    rows.push_back({QStringLiteral("2"), tr("Calibration manoeuvres"),
                    (d_.foms.size() == 1 ? tr("1 manoeuvre (%1)")
                                         : tr("%1 manoeuvres (%2)").arg(d_.foms.size()))
                        .arg(p.calibration.detect_foms ? tr("detected in the log")
                                                       : tr("listed in the project"))});
    rows.push_back(
        {QStringLiteral("3"), tr("Calibration fit"),
         tr("Olsen 9 parameters by least squares against %1; loss %2 (Huber scale %3 nT); "
            "strategy %4; solution %5")
             .arg(qs(d_.params.reference),
                  p.calibration.fit.loss == calibration::RobustLoss::Huber ? tr("Huber")
                                                                           : tr("none"),
                  num(p.calibration.fit.huber_nT, 2),
                  qs(calibration::strategyName(p.calibration.strategy)),
                  qs(calibration::solutionName(d_.calibration)))});
  }

  // Steps 4 to 12 (13 with targets): from the calibrated field to the written products.
  void processingSteps(std::vector<QStringList>& rows) const {
    const project::Project& p = d_.project;
    const auto& pr = d_.processing;
    rows.push_back(
        {QStringLiteral("4"), tr("Apply the calibration"),
         tr("H_cal = P⁻¹ S⁻¹ (H_mes − O) at every sample: tmi_raw = |H_mes|, tmi_cal = |H_cal|")});
    rows.push_back(
        {QStringLiteral("5"), tr("Reference field"),
         tr("IGRF-14 total intensity at each sample's position, depth and time (igrf_f)")});
    rows.push_back(
        {QStringLiteral("6"), tr("Low-pass filter"),
         tr("zero-phase Butterworth, order %1, cutoff %2 Hz, at %3 Hz sampling; %4 "
            "segments filtered, %5 samples left unfiltered (tmi_filt)")
             .arg(p.processing.options.filter.order)
             .arg(num(p.processing.options.filter.lowpass_Hz, 3), num(pr.filter.sample_rate_Hz, 2))
             .arg(pr.filter.filtered_segments)
             .arg(pr.filter.unfiltered_samples)});
    rows.push_back({QStringLiteral("7"), tr("Base station"),
                    p.processing.base_station.empty()
                        ? tr("none")
                        : tr("external variation from %1 subtracted")
                              .arg(QFileInfo(qs(p.processing.base_station)).fileName())});
    rows.push_back(
        {QStringLiteral("8"), tr("Profiles"),
         tr("%1 profiles (%2), %3 samples on profiles")
             .arg(pr.profiles)
             .arg(pr.profiles_from_log ? tr("the log's line column") : tr("found from the track"))
             .arg(pr.samples_on_profiles)});
    rows.push_back({QStringLiteral("9"), tr("Levelling"), levelling()});
    QStringList fields;
    for (const auto& f : p.crossovers.fields) fields << qs(f);
    rows.push_back({QStringLiteral("10"), tr("Crossovers"),
                    tr("differences at every crossing of two profiles, for %1")
                        .arg(fields.join(QStringLiteral(", ")))});
    const auto& g = d_.calibrated_map.grid;
    rows.push_back(
        {QStringLiteral("11"), tr("Grid"),
         tr("%1 of %2, cells of %3 m, no data beyond %4 m from a sample, EPSG:%5, %6 × %7 cells")
             .arg(qs(gridding::methodName(p.grid.options.method)), qs(p.grid.field),
                  num(p.grid.options.cell_m, 2), num(p.grid.options.maxDistance_m(), 2))
             .arg(g.epsg())
             .arg(g.cols)
             .arg(g.rows)});
    if (d_.target_chapter) rows.push_back({QStringLiteral("12"), tr("Targets"), targets()});
    QStringList written;
    for (const auto& w : d_.written) written << QFileInfo(qs(w)).fileName();
    rows.push_back(
        {QString::number(rows.size() + 1), tr("Products"), written.join(QStringLiteral("\n"))});
  }

  QString targets() const {
    const report::TargetChapter& c = *d_.target_chapter;
    const targets::DetectionOptions& o = d_.project.target_detection.options;
    return tr("local maxima of the grid's analytic signal above %1 nT/m (%2 × its robust noise "
              "%3 nT/m, or as set), at least %4 m apart; a point dipole and a background plane "
              "fitted to the %5 samples within %6 m of each pick; %7 targets")
        .arg(num(c.threshold_nT_per_m, 3), num(o.noise_factor, 1), num(c.noise_nT_per_m, 3),
             num(o.min_separation_m, 1), qs(c.field), num(o.sample_radius_m, 1))
        .arg(c.targets.size());
  }

  QString levelling() const {
    QString text = tr("anomaly = tmi_filt − igrf_f − the median of the same over its profile");
    const auto& l = d_.project.levelling;
    if (!l.enabled) return text;
    const QString hold = l.options.hold_profile.empty()
                             ? tr("the offsets summing to 0")
                             : tr("profile %1 held at 0").arg(qs(l.options.hold_profile));
    text += QLatin1Char('\n') +
            tr("anomaly_lev = tmi_filt − igrf_f − base_var − its profile's tie-line correction "
               "(%1 per profile, %2, least squares on the crossings)")
                .arg(qs(levelling::modelName(l.options.model)), hold);
    if (l.micro.enabled) {
      text += QLatin1Char('\n') +
              tr("grid micro-levelled: corrugation shorter than %1 m across the lines and longer "
                 "than %2 m along them removed")
                  .arg(num(l.micro.cutoff_across_m, 0), num(l.micro.cutoff_along_m, 0));
    }
    return text;
  }

  // On the chain's page, continued on new pages when long.
  void warnings() {
    page_.setSection(tr("Warnings"));
    page_.heading(tr("Every warning raised"));
    if (d_.warnings.empty()) {
      page_.paragraph(tr("No warning was raised."));
      return;
    }
    std::vector<QStringList> rows;
    for (const auto& w : d_.warnings) rows.push_back({stage(w), qs(w.text)});
    page_.table({tr("Stage"), tr("Warning")}, rows, {30, 150}, 8.5);
  }

 public:
  static QString stage(const report::Warning& w) {
    switch (w.source) {
      case report::WarningSource::Log:
        return tr("Logs");
      case report::WarningSource::Calibration:
        return tr("Calibration");
      case report::WarningSource::Fom:
        return tr("FoM %1").arg(w.fom);
      case report::WarningSource::Processing:
        return tr("Processing");
      case report::WarningSource::Crossovers:
        return tr("Crossovers");
      case report::WarningSource::Targets:
        return tr("Targets");
    }
    return QString();
  }

 private:
  ReportPage& page_;
  const report::ReportData& d_;
};

}  // namespace

QString warningStage(const report::Warning& warning) { return ChainChapter::stage(warning); }

void drawChainChapter(ReportPage& page, const report::ReportData& data) {
  ChainChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
