// The paper's Tables 1 (each manoeuvre before and after calibration) and 2 (crossover
// statistics per field), with the distribution of each field's crossover differences.

#include <QColor>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

using figures::Axes;

class TablesChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  TablesChapter(ReportPage& page, const report::ReportData& data) : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Tables"));
    manoeuvreTable();
    crossoverTable();
    page_.heading(tr("Crossover differences"), 11);
    const double top = page_.y() + mm(4);
    // Two panels a row; with anomaly_lev's (levelling) a fifth field needs a third row.
    const std::size_t panels = std::min<std::size_t>(d_.crossovers.size(), 6);
    const double rows = std::max(2.0, std::ceil(double(panels) / 2));
    const double space = page_.content().bottom() - top - (rows - 1) * mm(22) - mm(10);
    const double h = std::min(mm(60), space / rows);
    for (std::size_t k = 0; k < panels; ++k) histogram(k, top, h);
  }

  // The campaign report's tables share these (drawManoeuvreTable, crossoverCells).
  static void manoeuvreTable(ReportPage& page, const std::vector<report::FomSeries>& foms) {
    std::vector<QStringList> rows;
    for (std::size_t i = 0; i < foms.size(); ++i) {
      const auto& f = foms[i];
      rows.push_back(
          {QString::number(i + 1), iso(f.interval.start_s),
           num(f.interval.end_s - f.interval.start_s, 1), QString::number(f.record.samples),
           tr("%1 → %2").arg(num(f.heading_effect_raw_nT, 2), num(f.heading_effect_cal_nT, 2)),
           tr("%1 → %2").arg(num(f.record.std_raw_nT, 2), num(f.record.std_cal_nT, 2)),
           tr("%1 → %2").arg(num(f.record.p2p_raw_nT, 2), num(f.record.p2p_cal_nT, 2))});
    }
    page.table({tr("FoM"), tr("Start (UTC)"), tr("Duration (s)"), tr("Samples"),
                tr("Max heading effect raw → cal (nT)"), tr("STD vs reference raw → cal (nT)"),
                tr("Peak-to-peak raw → cal (nT)")},
               rows, {12, 40, 20, 18, 30, 30, 30}, 8);
  }

  static QStringList crossoverHeader() {
    return {tr("Crossings"), tr("STD (nT)"), tr("Max |difference| (nT)"), tr("Mean (nT)")};
  }

  static QStringList crossoverCells(const crossovers::CrossoverSummary& s) {
    return {QString::number(s.count), num(s.std_nT, 2), num(s.max_abs_nT, 2), num(s.mean_nT, 2)};
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  void manoeuvreTable() {
    page_.heading(tr("Table 1: calibration manoeuvres"));
    manoeuvreTable(page_, d_.foms);
  }

  void crossoverTable() {
    page_.heading(tr("Table 2: crossover differences"));
    std::vector<QStringList> rows;
    for (const auto& x : d_.crossovers)
      rows.push_back(QStringList{qs(x.field)} + crossoverCells(x.summary));
    page_.table(QStringList{tr("Field")} + crossoverHeader(), rows, {40, 25, 30, 45, 30}, 8.5);
  }

  // Field k's differences in 15 bins symmetric about 0, in a grid of two panels a row, `h` high.
  void histogram(std::size_t k, double top, double h) {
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
    Axes a{
        QRectF(page_.content().left() + col * mm(90) + mm(16), top + row * (h + mm(22)), mm(70), h),
        -extent, extent, 0, highest * 1.15};
    page_.caption(QPointF(a.frame.left(), a.frame.top() - mm(1.5)),
                  tr("%1: %2 crossings, STD %3 nT")
                      .arg(qs(x.field))
                      .arg(x.summary.count)
                      .arg(num(x.summary.std_nT, 2)),
                  8, true);
    QPainter& painter = page_.painter();
    painter.setFont(page_.font(7));
    painter.save();
    painter.setPen(QPen(Qt::white, mm(0.15)));
    painter.setBrush(QColor(31, 119, 180));
    for (int b = 0; b < bins; ++b) {
      const double b0 = -extent + 2 * extent * b / bins, b1 = -extent + 2 * extent * (b + 1) / bins;
      painter.drawRect(QRectF(a.map(b0, counts[static_cast<std::size_t>(b)]), a.map(b1, 0)));
    }
    painter.restore();
    figures::drawAxes(painter, a, tr("Crossover difference (nT)"), tr("Crossings"), page_.pxPerMm(),
                      6, std::min(highest + 1, 5));
  }

  ReportPage& page_;
  const report::ReportData& d_;
};

}  // namespace

void drawManoeuvreTable(ReportPage& page, const std::vector<report::FomSeries>& foms) {
  TablesChapter::manoeuvreTable(page, foms);
}

QStringList crossoverHeader() { return TablesChapter::crossoverHeader(); }

QStringList crossoverCells(const crossovers::CrossoverSummary& summary) {
  return TablesChapter::crossoverCells(summary);
}

void drawTablesChapter(ReportPage& page, const report::ReportData& data) {
  TablesChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
