#include "report/ReportPdf.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "calibration/olsen9_units.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"
#include "plots/AxisTicks.hpp"
#include "report/ReportFigures.hpp"

namespace auvmag::widgets {
namespace {

using figures::Axes;
constexpr double kDpi = 300;

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString num(double v, int decimals) { return qs(formatFixed(v, decimals, "—")); }

QString iso(double t_s) { return qs(formatIsoTime(t_s, 1)); }

// Every page of the report; tr() is QCoreApplication::translate("Report", …).
class Report {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  Report(const report::ReportData& data, QPdfWriter& writer) : d_(data), writer_(writer) {}

  void render() {
    painter_.begin(&writer_);
    painter_.setRenderHint(QPainter::Antialiasing, true);
    px_ = kDpi / 25.4;
    const double w = writer_.width(), h = writer_.height();
    content_ = QRectF(mm(15), mm(20), w - mm(30), h - mm(20) - mm(15));
    titlePage();
    for (std::size_t i = 0; i < d_.foms.size(); ++i) fomPage(i);
    parametersPage();
    stabilityPage();
    tablesPage();
    mapPage(d_.raw_map, tr("Raw anomaly map"),
            tr("Uncalibrated total field minus IGRF-14 (tmi_raw − igrf_f), levelled by the "
               "median of each profile."));
    mapPage(d_.calibrated_map, tr("Calibrated anomaly map"),
            tr("Calibrated, low-passed total field minus IGRF-14, levelled by the median of "
               "each profile (the processed anomaly)."));
    chainPage();
    warnings();
    painter_.end();
  }

 private:
  double mm(double v) const { return v * px_; }

  QFont font(double points, bool bold = false) const {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(points);
    f.setBold(bold);
    // No ligatures: "fi" in tmi_filt stays two letters, so the PDF's text searches and copies.
    f.setStyleStrategy(QFont::PreferNoShaping);
    return f;
  }

  // --- page flow -------------------------------------------------------------------------

  void newPage(const QString& section) {
    if (pages_ > 0) writer_.newPage();
    ++pages_;
    section_ = section;
    painter_.setFont(font(7.5));
    painter_.setPen(QColor(90, 90, 90));
    const QFontMetricsF m(painter_.font());
    const double top = mm(12);
    painter_.drawText(QPointF(content_.left(), top), tr("QA report — %1").arg(qs(d_.survey_name)));
    const double sw = m.horizontalAdvance(section);
    painter_.drawText(QPointF(content_.right() - sw, top), section);
    painter_.setPen(QPen(QColor(160, 160, 160), mm(0.2)));
    painter_.drawLine(QPointF(content_.left(), top + mm(2)),
                      QPointF(content_.right(), top + mm(2)));
    const double bottom = writer_.height() - mm(8);
    painter_.setPen(QColor(90, 90, 90));
    painter_.drawText(QPointF(content_.left(), bottom),
                      tr("auvmag %1").arg(qs(d_.software_version)));
    const QString page = tr("Page %1").arg(pages_);
    painter_.drawText(QPointF(content_.right() - m.horizontalAdvance(page), bottom), page);
    painter_.setPen(Qt::black);
    y_ = content_.top();
  }

  void ensureSpace(double height) {
    if (y_ + height > content_.bottom()) newPage(section_);
  }

  void heading(const QString& text, double points = 13) {
    painter_.setFont(font(points, true));
    const QFontMetricsF m(painter_.font());
    ensureSpace(m.height() * 2);
    painter_.setPen(Qt::black);
    painter_.drawText(QPointF(content_.left(), y_ + m.ascent()), text);
    y_ += m.height() * 1.5;
  }

  void paragraph(const QString& text, double points = 9) {
    painter_.setFont(font(points));
    const QRectF box(content_.left(), y_, content_.width(), content_.bottom() - y_);
    const QRectF used = painter_.boundingRect(box, Qt::TextWordWrap, text);
    ensureSpace(used.height());
    const QRectF placed(content_.left(), y_, content_.width(), used.height());
    painter_.setPen(Qt::black);
    painter_.drawText(placed, Qt::TextWordWrap, text);
    y_ += used.height() + mm(2);
  }

  // A table with wrapped cells; it continues on a new page (header repeated) when full.
  void table(const QStringList& header, const std::vector<QStringList>& rows,
             const std::vector<double>& widths_mm, double points = 8) {
    const double pad = mm(1);
    auto rowHeight = [&](const QStringList& cells, const QFont& f) {
      painter_.setFont(f);
      double h = 0;
      for (int c = 0; c < cells.size(); ++c) {
        const QRectF box(0, 0, mm(widths_mm[c]) - 2 * pad, 1e6);
        h = std::max(h, painter_.boundingRect(box, Qt::TextWordWrap, cells[c]).height());
      }
      return h + 2 * pad;
    };
    auto drawRow = [&](const QStringList& cells, const QFont& f, bool shaded) {
      const double h = rowHeight(cells, f);
      painter_.setFont(f);
      if (shaded)
        painter_.fillRect(QRectF(content_.left(), y_, totalWidth(widths_mm), h),
                          QColor(235, 235, 235));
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
    };
    const QFont head = font(points, true), body = font(points);
    ensureSpace(rowHeight(header, head) + (rows.empty() ? 0 : rowHeight(rows.front(), body)));
    drawRow(header, head, true);
    for (const QStringList& row : rows) {
      if (y_ + rowHeight(row, body) > content_.bottom()) {
        newPage(section_);
        drawRow(header, head, true);
      }
      drawRow(row, body, false);
    }
    y_ += mm(4);
  }

  double totalWidth(const std::vector<double>& widths_mm) const {
    double w = 0;
    for (const double v : widths_mm) w += mm(v);
    return w;
  }

  void caption(const QPointF& at, const QString& text, double points = 8, bool bold = false) {
    painter_.setFont(font(points, bold));
    painter_.setPen(Qt::black);
    painter_.drawText(at, text);
  }

  // --- title page ------------------------------------------------------------------------

  void titlePage() {
    newPage(tr("Summary"));
    heading(tr("Magnetic survey QA report"), 20);
    heading(qs(d_.survey_name), 14);
    const double hours = (d_.end_s - d_.start_s) / 3600.0;
    std::vector<QStringList> rows;
    const project::SurveyInfo& survey = d_.project.survey;
    const QString not_given = tr("not given in the project");
    rows.push_back({tr("Client"), survey.client.empty() ? not_given : qs(survey.client)});
    rows.push_back({tr("Vehicle"), survey.vehicle.empty() ? not_given : qs(survey.vehicle)});
    rows.push_back({tr("Magnetometer"), survey.sensor.empty() ? not_given : qs(survey.sensor)});
    rows.push_back({tr("Project file"), qs(d_.project_path)});
    rows.push_back({tr("Survey dates (UTC)"),
                    tr("%1 to %2 (%3 h)").arg(iso(d_.start_s), iso(d_.end_s), num(hours, 2))});
    rows.push_back({tr("Area (WGS84)"), tr("latitude %1° to %2°, longitude %3° to %4°")
                                            .arg(num(d_.lat_min_deg, 6), num(d_.lat_max_deg, 6),
                                                 num(d_.lon_min_deg, 6), num(d_.lon_max_deg, 6))});
    const auto& g = d_.calibrated_map.grid;
    rows.push_back({tr("Map extent (UTM, EPSG:%1)").arg(g.epsg()),
                    tr("easting %1 to %2 m, northing %3 to %4 m")
                        .arg(num(g.west_m, 1), num(g.west_m + g.cols * g.cell_m, 1),
                             num(g.north_m - g.rows * g.cell_m, 1), num(g.north_m, 1))});
    rows.push_back({tr("Samples"), QString::number(d_.samples)});
    QStringList files;
    for (const auto& f : d_.log_files) files << qs(f);
    rows.push_back({tr("Sensor and navigation logs"), files.join(QStringLiteral("\n"))});
    rows.push_back(
        {tr("Calibration model"), tr("Olsen 9-parameter scalar calibration (S, u, O) against %1")
                                      .arg(qs(d_.params.reference))});
    rows.push_back({tr("Calibration manoeuvres"), QString::number(d_.foms.size())});
    rows.push_back({tr("Software"), tr("auvmag %1").arg(qs(d_.software_version))});
    rows.push_back(
        {tr("Report generated (UTC)"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)});
    table({tr("Item"), tr("Value")}, rows, {45, 135}, 8.5);

    heading(tr("Settings used"), 12);
    paragraph(
        tr("Every key of the project file as it was run (paths relative to the project file)."), 8);
    std::vector<QStringList> settings;
    for (const auto& [key, value] : d_.settings) settings.push_back({qs(key), qs(value)});
    table({tr("Setting"), tr("Value")}, settings, {60, 120}, 8);
  }

  // --- one page per manoeuvre ------------------------------------------------------------

  void fomPage(std::size_t index) {
    const report::FomSeries& f = d_.foms[index];
    newPage(tr("Calibration manoeuvre %1").arg(index + 1));
    heading(tr("Calibration manoeuvre %1 of %2").arg(index + 1).arg(d_.foms.size()));
    const auto& q = f.quality;
    paragraph(
        tr("%1 to %2 (%3 s), %4 samples in the fit; heading coverage %5°; footprint %6 m; "
           "pitch %7° to %8°, roll %9° to %10°.")
            .arg(iso(f.interval.start_s), iso(f.interval.end_s),
                 num(f.interval.end_s - f.interval.start_s, 1))
            .arg(f.record.samples)
            .arg(num(q.heading_coverage_deg, 0), num(q.footprint_m, 1), num(q.pitch_min_deg, 1),
                 num(q.pitch_max_deg, 1), num(q.roll_min_deg, 1), num(q.roll_max_deg, 1)),
        8.5);

    std::vector<double> elapsed_s, residual_elapsed_s;
    for (const double t : f.time_s) elapsed_s.push_back(t - f.interval.start_s);
    for (const double t : f.residual_time_s) residual_elapsed_s.push_back(t - f.interval.start_s);
    double t0 = 0, t1 = f.interval.end_s - f.interval.start_s;
    if (!(t1 > t0)) figures::dataRange(elapsed_s, 0, t0, t1);
    painter_.setFont(font(7));

    // Track (equal scales in east and north).
    const double top = y_ + mm(4);
    {
      double e0, e1, n0, n1;
      figures::dataRange(f.east_m, 0.05, e0, e1);
      figures::dataRange(f.north_m, 0.05, n0, n1);
      const double span = std::max(e1 - e0, n1 - n0);
      const double ec = (e0 + e1) / 2, nc = (n0 + n1) / 2;
      Axes a{QRectF(content_.left() + mm(14), top, mm(72), mm(72)), ec - span / 2, ec + span / 2,
             nc - span / 2, nc + span / 2};
      caption(QPointF(a.frame.left(), top - mm(1.5)), tr("Track"), 8, true);
      painter_.setFont(font(7));
      figures::drawAxes(painter_, a, tr("East (m)"), tr("North (m)"), px_);
      figures::drawSeries(painter_, a, f.east_m, f.north_m, QPen(QColor(31, 119, 180), mm(0.3)));
      const auto start =
          std::find_if(f.east_m.begin(), f.east_m.end(), [](double v) { return std::isfinite(v); });
      if (start != f.east_m.end()) {
        const auto i = static_cast<std::size_t>(start - f.east_m.begin());
        painter_.setPen(QPen(Qt::black, mm(0.25)));
        painter_.setBrush(QColor(44, 160, 44));
        painter_.drawEllipse(a.map(f.east_m[i], f.north_m[i]), mm(1.2), mm(1.2));
        caption(a.map(f.east_m[i], f.north_m[i]) + QPointF(mm(1.8), -mm(1.2)), tr("start"), 7);
      }
    }
    // Attitude.
    const struct {
      const std::vector<double>* values;
      QString title;
      double wrap;
    } attitude[] = {{&f.heading_deg, tr("Heading (°)"), 180.0},
                    {&f.pitch_deg, tr("Pitch (°)"), 0.0},
                    {&f.roll_deg, tr("Roll (°)"), 0.0}};
    for (int k = 0; k < 3; ++k) {
      double v0 = 0, v1 = 360;
      if (k > 0) figures::dataRange(*attitude[k].values, 0.1, v0, v1);
      Axes a{QRectF(content_.left() + mm(106), top + k * mm(26.5), mm(74), mm(18)), t0, t1, v0, v1};
      painter_.setFont(font(7));
      figures::drawAxes(painter_, a, k == 2 ? tr("Time since start (s)") : QString(),
                        attitude[k].title, px_, 6, 5);
      figures::drawSeries(painter_, a, elapsed_s, *attitude[k].values,
                          QPen(QColor(44, 160, 44), mm(0.25)), attitude[k].wrap);
    }
    y_ = top + mm(88);

    // Residuals against the reference, raw then calibrated (Figs 8 and 10).
    const struct {
      const std::vector<double>* values;
      QString title;
      QString label;
      double std_nT, p2p_nT;
      QColor colour;
    } residual[] = {{&f.residual_raw_nT, tr("Before calibration"), tr("F − F_ref, raw (nT)"),
                     f.record.std_raw_nT, f.record.p2p_raw_nT, QColor(214, 39, 40)},
                    {&f.residual_cal_nT, tr("After calibration"), tr("F − F_ref, calibrated (nT)"),
                     f.record.std_cal_nT, f.record.p2p_cal_nT, QColor(31, 119, 180)}};
    for (const auto& r : residual) {
      double v0, v1;
      figures::dataRange(*r.values, 0.08, v0, v1);
      Axes a{QRectF(content_.left() + mm(18), y_ + mm(5), mm(160), mm(46)), t0, t1, v0, v1};
      caption(
          QPointF(a.frame.left(), y_ + mm(3)),
          tr("%1: STD %2 nT, peak-to-peak %3 nT").arg(r.title, num(r.std_nT, 2), num(r.p2p_nT, 2)),
          8.5, true);
      painter_.setFont(font(7));
      figures::drawAxes(painter_, a, tr("Time since start (s)"), r.label, px_, 8, 5);
      figures::drawSeries(painter_, a, residual_elapsed_s, *r.values, QPen(r.colour, mm(0.2)));
      y_ = a.frame.bottom() + mm(14);
    }
    paragraph(tr("STD %1 → %2 nT, peak-to-peak %3 → %4 nT, heading effect %5 → %6 nT "
                 "(before → after calibration, final parameters).")
                  .arg(num(f.record.std_raw_nT, 2), num(f.record.std_cal_nT, 2),
                       num(f.record.p2p_raw_nT, 2), num(f.record.p2p_cal_nT, 2),
                       num(f.heading_effect_raw_nT, 2), num(f.heading_effect_cal_nT, 2)),
              8.5);
  }

  // --- parameters ------------------------------------------------------------------------

  struct Parameter {
    QString name, unit;
    int decimals;
    double value, sigma;
  };

  std::vector<Parameter> parameters(const calibration::Olsen9& p,
                                    const calibration::Olsen9& s) const {
    const QString units[] = {QString(), tr("°"), tr("nT")};
    std::vector<Parameter> out;
    for (int k = 0; k < calibration::Olsen9::kSize; ++k)
      out.push_back({QString::fromLatin1(calibration::Olsen9::kNames[k]), units[k / 3],
                     calibration::displayDecimals(k), calibration::displayValue(p, k),
                     calibration::displayValue(s, k)});
    return out;
  }

  void parametersPage() {
    newPage(tr("Calibration parameters"));
    heading(tr("Final calibration parameters"));
    const auto& fit = d_.calibration.final_fit;
    paragraph(tr("Model H_mes = S·P·H + O (Olsen et al. 2003). Reference: %1. Solution: %2 "
                 "(strategy %3). Residual STD %4 nT over %5 samples, %6 iterations (%7).")
                  .arg(qs(d_.params.reference), qs(d_.calibration.final_source),
                       qs(calibration::strategyName(d_.calibration.strategy)),
                       num(fit.residual_std_nT, 2))
                  .arg(fit.samples)
                  .arg(fit.iterations)
                  .arg(qs(calibration::toString(fit.termination))),
              8.5);
    std::vector<QStringList> rows;
    const auto list = parameters(d_.params.params, d_.params.sigma);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Parameter& p = list[k];
      const bool held = fit.observability.held[k];
      rows.push_back({p.name, num(p.value, p.decimals), num(p.sigma, p.decimals),
                      p.unit.isEmpty() ? tr("(none)") : p.unit,
                      held ? tr("not determined: held at its prior") : tr("determined")});
    }
    table({tr("Parameter"), tr("Value"), tr("σ (1 sigma)"), tr("Unit"), tr("Status")}, rows,
          {25, 35, 35, 20, 65}, 9);
    heading(tr("Calibration warnings"), 11);
    if (d_.params.warnings.empty()) paragraph(tr("None."));
    for (const auto& w : d_.params.warnings) paragraph(QStringLiteral("• ") + qs(w), 8.5);
  }

  // --- stability (Fig. 11) and cross-validation ------------------------------------------

  void stabilityPage() {
    newPage(tr("Parameter stability"));
    heading(tr("Parameters fitted on each manoeuvre"));
    paragraph(
        tr("Each manoeuvre fitted on its own: value ± 1 σ per manoeuvre (red: flagged as "
           "inconsistent), the final solution as a dashed line (Oehler et al. 2024, Fig. 11)."),
        8);
    const auto& per = d_.calibration.per_fom;
    const int n = static_cast<int>(per.size());
    const auto final_list =
        parameters(d_.calibration.final_fit.params, d_.calibration.final_fit.sigma);
    const double top = y_ + mm(3);
    for (int k = 0; k < 9; ++k) {
      std::vector<double> values, lows, highs, range;
      for (const auto& f : per) {
        const Parameter p = parameters(f.fit.params, f.fit.sigma)[static_cast<std::size_t>(k)];
        values.push_back(p.value);
        lows.push_back(p.value - p.sigma);
        highs.push_back(p.value + p.sigma);
        range.push_back(p.value - p.sigma);
        range.push_back(p.value + p.sigma);
      }
      const Parameter& fin = final_list[static_cast<std::size_t>(k)];
      range.push_back(fin.value);
      double v0, v1;
      figures::dataRange(range, 0.1, v0, v1);
      const int col = k % 3, row = k / 3;
      Axes a{QRectF(content_.left() + col * mm(60) + mm(18), top + row * mm(56) + mm(5), mm(40),
                    mm(38)),
             0.5, n + 0.5, v0, v1};
      caption(QPointF(a.frame.left(), a.frame.top() - mm(1.5)), fin.name, 8, true);
      painter_.setFont(font(6.5));
      figures::drawAxes(painter_, a, tr("FoM"),
                        fin.unit.isEmpty() ? fin.name : tr("%1 (%2)").arg(fin.name, fin.unit), px_,
                        std::min(n + 1, 6), 6);
      painter_.save();
      painter_.setClipRect(a.frame);
      painter_.setPen(QPen(Qt::black, mm(0.25), Qt::DashLine));
      painter_.drawLine(a.map(0.5, fin.value), a.map(n + 0.5, fin.value));
      for (int i = 0; i < n; ++i) {
        const QColor c =
            per[static_cast<std::size_t>(i)].flagged ? QColor(214, 39, 40) : QColor(31, 119, 180);
        painter_.setPen(QPen(c, mm(0.3)));
        const QPointF lo = a.map(i + 1, lows[static_cast<std::size_t>(i)]);
        const QPointF hi = a.map(i + 1, highs[static_cast<std::size_t>(i)]);
        painter_.drawLine(lo, hi);
        painter_.drawLine(lo - QPointF(mm(1), 0), lo + QPointF(mm(1), 0));
        painter_.drawLine(hi - QPointF(mm(1), 0), hi + QPointF(mm(1), 0));
        painter_.setBrush(c);
        painter_.drawEllipse(a.map(i + 1, values[static_cast<std::size_t>(i)]), mm(0.8), mm(0.8));
      }
      painter_.restore();
    }
    y_ = top + 3 * mm(56) + mm(2);

    heading(tr("Cross-validation"), 11);
    paragraph(tr("STD of F_cal − F_ref (nT) on each manoeuvre (columns) with the parameters "
                 "fitted on each manoeuvre (rows). Selected: FoM %1; final solution: %2.")
                  .arg(d_.calibration.selected + 1)
                  .arg(qs(d_.calibration.final_source)),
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
      QStringList row{per[static_cast<std::size_t>(i)].flagged ? tr("FoM %1 (flagged)").arg(i + 1)
                                                               : tr("FoM %1").arg(i + 1)};
      for (Eigen::Index j = 0; j < m.cols(); ++j) row << num(m(i, j), 2);
      rows.push_back(row);
    }
    table(header, rows, widths, 8);
    for (std::size_t i = 0; i < per.size(); ++i) {
      if (per[i].flagged) {
        paragraph(tr("FoM %1 flagged: %2").arg(i + 1).arg(qs(per[i].flag_reason)), 8);
      }
    }
  }

  // --- Tables 1 and 2 --------------------------------------------------------------------

  void tablesPage() {
    newPage(tr("Tables"));
    heading(tr("Table 1: calibration manoeuvres"));
    std::vector<QStringList> rows;
    for (std::size_t i = 0; i < d_.foms.size(); ++i) {
      const auto& f = d_.foms[i];
      rows.push_back(
          {QString::number(i + 1), iso(f.interval.start_s),
           num(f.interval.end_s - f.interval.start_s, 1), QString::number(f.record.samples),
           tr("%1 → %2").arg(num(f.heading_effect_raw_nT, 2), num(f.heading_effect_cal_nT, 2)),
           tr("%1 → %2").arg(num(f.record.std_raw_nT, 2), num(f.record.std_cal_nT, 2)),
           tr("%1 → %2").arg(num(f.record.p2p_raw_nT, 2), num(f.record.p2p_cal_nT, 2))});
    }
    table({tr("FoM"), tr("Start (UTC)"), tr("Duration (s)"), tr("Samples"),
           tr("Max heading effect raw → cal (nT)"), tr("STD vs reference raw → cal (nT)"),
           tr("Peak-to-peak raw → cal (nT)")},
          rows, {12, 40, 20, 18, 30, 30, 30}, 8);

    heading(tr("Table 2: crossover differences"));
    rows.clear();
    for (const auto& x : d_.crossovers) {
      rows.push_back({qs(x.field), QString::number(x.summary.count), num(x.summary.std_nT, 2),
                      num(x.summary.max_abs_nT, 2), num(x.summary.mean_nT, 2)});
    }
    table({tr("Field"), tr("Crossings"), tr("STD (nT)"), tr("Max |difference| (nT)"),
           tr("Mean (nT)")},
          rows, {40, 25, 30, 45, 30}, 8.5);

    heading(tr("Crossover differences"), 11);
    const double top = y_ + mm(4);
    const double h = std::min(mm(60), (content_.bottom() - top) / 2 - mm(16));
    for (std::size_t k = 0; k < d_.crossovers.size() && k < 4; ++k) {
      const auto& x = d_.crossovers[k];
      double extent = 0;
      for (const double v : x.differences_nT)
        if (std::isfinite(v)) extent = std::max(extent, std::abs(v));
      if (extent == 0) extent = 1;
      extent *= 1.05;
      const int bins = 15;
      const auto counts = figures::histogram(x.differences_nT, -extent, extent, bins);
      const int highest = std::max(1, *std::max_element(counts.begin(), counts.end()));
      const int col = static_cast<int>(k % 2), row = static_cast<int>(k / 2);
      Axes a{QRectF(content_.left() + col * mm(90) + mm(16), top + row * (h + mm(22)), mm(70), h),
             -extent, extent, 0, highest * 1.15};
      caption(QPointF(a.frame.left(), a.frame.top() - mm(1.5)),
              tr("%1: %2 crossings, STD %3 nT")
                  .arg(qs(x.field))
                  .arg(x.summary.count)
                  .arg(num(x.summary.std_nT, 2)),
              8, true);
      painter_.setFont(font(7));
      painter_.save();
      painter_.setPen(QPen(Qt::white, mm(0.15)));
      painter_.setBrush(QColor(31, 119, 180));
      for (int b = 0; b < bins; ++b) {
        const double b0 = -extent + 2 * extent * b / bins,
                     b1 = -extent + 2 * extent * (b + 1) / bins;
        painter_.drawRect(QRectF(a.map(b0, counts[static_cast<std::size_t>(b)]), a.map(b1, 0)));
      }
      painter_.restore();
      figures::drawAxes(painter_, a, tr("Crossover difference (nT)"), tr("Crossings"), px_, 6,
                        std::min(highest + 1, 5));
    }
  }

  // --- anomaly maps ----------------------------------------------------------------------

  void mapPage(const report::AnomalyMap& map, const QString& title, const QString& what) {
    newPage(title);
    heading(title);
    // A map without data still gets a colour bar.
    const bool has_range = std::isfinite(d_.colour_lo_nT) && d_.colour_hi_nT > d_.colour_lo_nT;
    const double lo = has_range ? d_.colour_lo_nT : -1, hi = has_range ? d_.colour_hi_nT : 1;
    paragraph(what + QLatin1Char(' ') +
                  tr("Colours saturate at the 2nd and 98th percentiles of both maps: %1 to %2 nT.")
                      .arg(num(d_.colour_lo_nT, 1), num(d_.colour_hi_nT, 1)),
              8.5);
    const auto& g = map.grid;
    if (g.cols <= 0 || g.rows <= 0) {
      paragraph(tr("No grid."));
      return;
    }
    const double w_m = g.cols * g.cell_m, h_m = g.rows * g.cell_m;
    const double avail_w = mm(138), avail_h = content_.bottom() - y_ - mm(40);
    const double scale = std::min(avail_w / w_m, avail_h / h_m);  // px per metre
    const double south_m = g.north_m - h_m;
    Axes a{QRectF(content_.left() + mm(22), y_ + mm(4), w_m * scale, h_m * scale), g.west_m,
           g.west_m + w_m, south_m, g.north_m};
    painter_.save();
    painter_.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter_.drawImage(a.frame, figures::gridImage(g, lo, hi));
    painter_.restore();
    painter_.setFont(font(7));
    figures::drawAxes(
        painter_, a,
        tr("Easting (m), UTM zone %1%2").arg(g.utm_zone).arg(QLatin1Char(g.northern ? 'N' : 'S')),
        tr("Northing (m)"), px_, 5, 6);

    // Targets.
    painter_.save();
    painter_.setClipRect(a.frame);
    for (const auto& t : d_.targets) {
      const QPointF p = a.map(t.east_m, t.north_m);
      painter_.setPen(QPen(Qt::black, mm(0.35)));
      painter_.setBrush(Qt::NoBrush);
      painter_.drawEllipse(p, mm(1.6), mm(1.6));
      painter_.drawLine(p - QPointF(mm(2.4), 0), p + QPointF(mm(2.4), 0));
      painter_.drawLine(p - QPointF(0, mm(2.4)), p + QPointF(0, mm(2.4)));
      haloText(p + QPointF(mm(2.6), -mm(1.6)), qs(t.target.name), 7.5);
    }
    painter_.restore();

    // Scale bar (bottom left) and north arrow (top right), on white boxes.
    const double bar_m = figures::niceLength(w_m / 4);
    {
      const QRectF box(a.frame.left() + mm(3), a.frame.bottom() - mm(11), bar_m * scale + mm(6),
                       mm(8));
      painter_.fillRect(box, QColor(255, 255, 255, 220));
      const double y = box.bottom() - mm(2.5);
      painter_.setPen(QPen(Qt::black, mm(0.5)));
      painter_.drawLine(QPointF(box.left() + mm(3), y),
                        QPointF(box.left() + mm(3) + bar_m * scale, y));
      painter_.drawLine(QPointF(box.left() + mm(3), y - mm(1)),
                        QPointF(box.left() + mm(3), y + mm(0.5)));
      painter_.drawLine(QPointF(box.left() + mm(3) + bar_m * scale, y - mm(1)),
                        QPointF(box.left() + mm(3) + bar_m * scale, y + mm(0.5)));
      caption(QPointF(box.left() + mm(3), y - mm(1.8)),
              tr("%1 m").arg(num(bar_m, bar_m < 1 ? 1 : 0)), 7);
    }
    {
      const QRectF box(a.frame.right() - mm(12), a.frame.top() + mm(2), mm(10), mm(14));
      painter_.fillRect(box, QColor(255, 255, 255, 220));
      const double cx = box.center().x();
      QPainterPath arrow;
      arrow.moveTo(cx, box.top() + mm(5));
      arrow.lineTo(cx - mm(2), box.bottom() - mm(1.5));
      arrow.lineTo(cx, box.bottom() - mm(3));
      arrow.lineTo(cx + mm(2), box.bottom() - mm(1.5));
      arrow.closeSubpath();
      painter_.setPen(QPen(Qt::black, mm(0.2)));
      painter_.setBrush(Qt::black);
      painter_.drawPath(arrow);
      painter_.setFont(font(8, true));
      const QFontMetricsF m(painter_.font());
      painter_.drawText(
          QPointF(cx - m.horizontalAdvance(QStringLiteral("N")) / 2, box.top() + mm(4.2)), tr("N"));
    }

    // Colour bar in nT.
    Axes bar{
        QRectF(a.frame.right() + mm(8), a.frame.top(), mm(5), std::max(a.frame.height(), mm(50))),
        0, 1, lo, hi};
    for (int i = 0; i < 200; ++i) {
      const double v0 = lo + (hi - lo) * i / 200.0, v1 = lo + (hi - lo) * (i + 1) / 200.0;
      painter_.fillRect(QRectF(bar.map(0, v1), bar.map(1, v0)),
                        figures::rampColour((v0 + v1) / 2, lo, hi));
    }
    painter_.setPen(QPen(Qt::black, mm(0.25)));
    painter_.setBrush(Qt::NoBrush);
    painter_.drawRect(bar.frame);
    painter_.setFont(font(7));
    const QFontMetricsF m(painter_.font());
    for (const Tick& t : valueTicks(lo, hi, 7)) {
      const double y = bar.map(0, t.value).y();
      painter_.drawLine(QPointF(bar.frame.right(), y), QPointF(bar.frame.right() + mm(1.2), y));
      painter_.drawText(QPointF(bar.frame.right() + mm(1.8), y + m.ascent() / 2.5), t.label);
    }
    caption(QPointF(bar.frame.left() - mm(1), bar.frame.top() - mm(2)), tr("nT"), 8, true);

    y_ = a.frame.bottom() + mm(15);
    paragraph(
        tr("%1 × %2 cells of %3 m (EPSG:%4), gridded field %5; %6 targets. Arrow: UTM grid north.")
            .arg(g.cols)
            .arg(g.rows)
            .arg(num(g.cell_m, 2))
            .arg(g.epsg())
            .arg(qs(map.field))
            .arg(d_.targets.size()),
        8);
  }

  void haloText(const QPointF& at, const QString& text, double points) {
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

  // --- processing chain and warnings -----------------------------------------------------

  void chainPage() {
    newPage(tr("Processing chain"));
    heading(tr("Processing chain"));
    const project::Project& p = d_.project;
    const auto& pr = d_.processing;
    const auto yes_no = [](bool b) { return b ? tr("yes") : tr("no"); };
    std::vector<QStringList> rows;
    rows.push_back({QStringLiteral("1"), tr("Read the logs"),
                    tr("%1 files, %2 samples; streams interpolated onto the magnetometer times, "
                       "gaps longer than %3 s left empty; strict: %4; format file: %5")
                        .arg(d_.log_files.size())
                        .arg(d_.samples)
                        .arg(num(p.read.max_gap_s, 2), yes_no(p.read.strict),
                             p.read.format_file.empty() ? tr("none") : qs(p.read.format_file))});
    rows.push_back(
        {QStringLiteral("2"), tr("Calibration manoeuvres"),
         (d_.foms.size() == 1 ? tr("1 manoeuvre (%1)")
                              : tr("%1 manoeuvres (%2)").arg(d_.foms.size()))
             .arg(p.detect_foms ? tr("detected in the log") : tr("listed in the project"))});
    rows.push_back(
        {QStringLiteral("3"), tr("Calibration fit"),
         tr("Olsen 9 parameters by least squares against %1; loss %2 (Huber scale %3 nT); "
            "strategy %4; solution %5")
             .arg(qs(d_.params.reference),
                  p.fit.loss == calibration::RobustLoss::Huber ? tr("Huber") : tr("none"),
                  num(p.fit.huber_scale_nT, 2), qs(calibration::strategyName(p.strategy)),
                  qs(d_.calibration.final_source))});
    rows.push_back(
        {QStringLiteral("4"), tr("Apply the calibration"),
         tr("H_cal = P⁻¹ S⁻¹ (H_mes − O) at every sample: tmi_raw = |H_mes|, tmi_cal = |H_cal|")});
    rows.push_back(
        {QStringLiteral("5"), tr("Reference field"),
         tr("IGRF-14 total intensity at each sample's position, depth and time (igrf_f)")});
    rows.push_back({QStringLiteral("6"), tr("Low-pass filter"),
                    tr("zero-phase Butterworth, order %1, cutoff %2 Hz, at %3 Hz sampling; %4 "
                       "segments filtered, %5 samples left unfiltered (tmi_filt)")
                        .arg(p.process.filter.order)
                        .arg(num(p.process.filter.cutoff_Hz, 3), num(pr.filter.sample_rate_Hz, 2))
                        .arg(pr.filter.filtered_segments)
                        .arg(pr.filter.unfiltered_samples)});
    rows.push_back({QStringLiteral("7"), tr("Base station"),
                    p.base_station.empty()
                        ? tr("none")
                        : tr("external variation from %1 subtracted").arg(qs(p.base_station))});
    rows.push_back(
        {QStringLiteral("8"), tr("Profiles"),
         tr("%1 profiles (%2), %3 samples on profiles")
             .arg(pr.profiles)
             .arg(pr.profiles_from_log ? tr("the log's line column") : tr("found from the track"))
             .arg(pr.samples_on_profiles)});
    rows.push_back({QStringLiteral("9"), tr("Levelling"),
                    tr("anomaly = tmi_filt − igrf_f − the median of the same over its profile")});
    QStringList fields;
    for (const auto& f : p.crossover_fields) fields << qs(f);
    rows.push_back({QStringLiteral("10"), tr("Crossovers"),
                    tr("differences at every crossing of two profiles, for %1")
                        .arg(fields.join(QStringLiteral(", ")))});
    const auto& g = d_.calibrated_map.grid;
    rows.push_back(
        {QStringLiteral("11"), tr("Grid"),
         tr("%1 of %2, cells of %3 m, no data beyond %4 m from a sample, EPSG:%5, %6 × %7 cells")
             .arg(qs(p.grid_method), qs(p.grid_field), num(p.cell_m, 2),
                  num(p.max_distance_m > 0 ? p.max_distance_m : 3 * p.cell_m, 2))
             .arg(g.epsg())
             .arg(g.cols)
             .arg(g.rows)});
    QStringList written;
    for (const auto& w : d_.written) written << qs(w);
    rows.push_back({QStringLiteral("12"), tr("Products"), written.join(QStringLiteral("\n"))});
    table({tr("Step"), tr("What"), tr("Parameters")}, rows, {12, 40, 128}, 8.5);
  }

  // On the chain's page, continued on new pages when long.
  void warnings() {
    section_ = tr("Warnings");
    heading(tr("Every warning raised"));
    if (d_.warnings.empty()) {
      paragraph(tr("No warning was raised."));
      return;
    }
    std::vector<QStringList> rows;
    for (const auto& w : d_.warnings) {
      QString source;
      switch (w.source) {
        case report::WarningSource::Log:
          source = tr("Logs");
          break;
        case report::WarningSource::Calibration:
          source = tr("Calibration");
          break;
        case report::WarningSource::Fom:
          source = tr("FoM %1").arg(w.fom);
          break;
        case report::WarningSource::Processing:
          source = tr("Processing");
          break;
        case report::WarningSource::Crossovers:
          source = tr("Crossovers");
          break;
      }
      rows.push_back({source, qs(w.text)});
    }
    table({tr("Stage"), tr("Warning")}, rows, {30, 150}, 8.5);
  }

  const report::ReportData& d_;
  QPdfWriter& writer_;
  QPainter painter_;
  double px_ = kDpi / 25.4;
  QRectF content_;
  double y_ = 0;
  int pages_ = 0;
  QString section_;
};

}  // namespace

void renderReportPdf(const report::ReportData& data, const QString& path) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    throw Error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  }
  {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
    writer.setResolution(static_cast<int>(kDpi));
    writer.setTitle(QCoreApplication::translate("Report", "Magnetic survey QA report — %1")
                        .arg(QString::fromStdString(data.survey_name)));
    writer.setCreator(QStringLiteral("auvmag " AUVMAG_VERSION));
    Report(data, writer).render();
  }
  if (!file.commit()) {
    throw Error("cannot write " + path.toStdString() + ": " + file.errorString().toStdString());
  }
}

}  // namespace auvmag::widgets
