#include "calibration/CalibrationResultWidget.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QScrollBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "calibration/ParameterDisplay.hpp"
#include "calibration/ParameterStabilityChart.hpp"
#include "calibration/olsen9_units.hpp"
#include "common/time.hpp"
#include "render/FitWords.hpp"

namespace auvmag::widgets {
namespace {

QTableWidgetItem* readOnlyItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  return item;
}

QColor mix(const QColor& a, const QColor& b, double t) {
  return QColor::fromRgbF(static_cast<float>(a.redF() + (b.redF() - a.redF()) * t),
                          static_cast<float>(a.greenF() + (b.greenF() - a.greenF()) * t),
                          static_cast<float>(a.blueF() + (b.blueF() - a.blueF()) * t));
}

// Cells at least this many times the matrix's smallest STD are fully red: consistent FoMs
// differ by a few per cent, a bad one by a factor of several, and a scale stretched between
// the matrix's own extremes would paint a 3 % difference red.
constexpr double kRedRatio = 3.0;

// Good (low STD) green, through yellow, to bad red, on a log scale of the ratio to the
// smallest STD.
QColor crossColor(double v_nT, double lo_nT) {
  const QColor good(198, 239, 206), mid(255, 235, 156), bad(255, 199, 206);
  if (!(v_nT > 0) || !(lo_nT > 0)) return good;
  const double t = std::clamp(std::log(v_nT / lo_nT) / std::log(kRedRatio), 0.0, 1.0);
  return t < 0.5 ? mix(good, mid, 2 * t) : mix(mid, bad, 2 * t - 1);
}

}  // namespace

CalibrationResultWidget::CalibrationResultWidget(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  layout->addWidget(tabs_);

  auto* params_page = new QWidget(tabs_);
  auto* params_layout = new QVBoxLayout(params_page);
  parameters_ = new QTableWidget(params_page);
  parameters_->setObjectName(QStringLiteral("parametersTable"));
  parameters_->setSelectionBehavior(QAbstractItemView::SelectItems);
  parameters_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  parameters_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  parameters_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  // The statistics beside the parameters, not under them: the dock's height is the nine rows.
  // The parameters take the width their columns need (AdjustToContents), the statistics the
  // rest.
  auto* tables = new QHBoxLayout;
  tables->addWidget(parameters_, 0);
  params_layout->addLayout(tables, 1);
  solution_ = new QLabel(params_page);
  solution_->setObjectName(QStringLiteral("solutionLabel"));
  solution_->setWordWrap(true);
  solution_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  params_layout->addWidget(solution_);
  verdict_ = new QLabel(params_page);
  verdict_->setObjectName(QStringLiteral("verdictLabel"));
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  params_layout->addWidget(verdict_);
  stats_ = new QTableWidget(params_page);
  stats_->setObjectName(QStringLiteral("statisticsTable"));
  stats_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  tables->addWidget(stats_, 1);
  tabs_->addTab(params_page, tr("Parameters"));

  chart_ = new ParameterStabilityChart(tabs_);
  chart_->setObjectName(QStringLiteral("stabilityChart"));
  tabs_->addTab(chart_, tr("Stability"));

  auto* cross_page = new QWidget(tabs_);
  auto* cross_layout = new QVBoxLayout(cross_page);
  auto* caption = new QLabel(
      tr("Each cell is the STD (nT) of F_cal − F_ref on the FoM of its column, calibrated with "
         "the parameters fitted on the FoM of its row. The diagonal (bold) is each FoM's own "
         "fit, about the noise; large values off the diagonal mean the FoMs disagree. Green is "
         "the lowest value, red three times it or more."),
      cross_page);
  caption->setWordWrap(true);
  cross_layout->addWidget(caption);
  cross_ = new QTableWidget(cross_page);
  cross_->setObjectName(QStringLiteral("crossValidationTable"));
  cross_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  cross_layout->addWidget(cross_, 2);
  selection_ = new QLabel(cross_page);
  selection_->setObjectName(QStringLiteral("selectionLabel"));
  selection_->setWordWrap(true);
  cross_layout->addWidget(selection_);
  flagged_ = new QListWidget(cross_page);
  flagged_->setObjectName(QStringLiteral("flaggedList"));
  flagged_->setWordWrap(true);
  cross_layout->addWidget(flagged_, 1);
  tabs_->addTab(cross_page, tr("Cross-validation"));

  auto* warnings_page = new QWidget(tabs_);
  auto* warnings_layout = new QVBoxLayout(warnings_page);
  warnings_title_ = new QLabel(warnings_page);
  warnings_layout->addWidget(warnings_title_);
  warnings_ = new QListWidget(warnings_page);
  warnings_->setObjectName(QStringLiteral("warningsList"));
  warnings_->setWordWrap(true);
  warnings_->setAlternatingRowColors(true);
  warnings_layout->addWidget(warnings_, 1);
  tabs_->addTab(warnings_page, tr("Warnings"));
  clear();
}

QString CalibrationResultWidget::heldMarker() { return tr("(held)"); }

int CalibrationResultWidget::fomNumber(int index) const {
  const bool named = index >= 0 && index < static_cast<int>(fom_numbers_.size());
  return named ? fom_numbers_[static_cast<std::size_t>(index)] : index + 1;
}

QString CalibrationResultWidget::fomList(const std::vector<int>& indices) const {
  QStringList names;
  for (int i : indices) names << QString::number(fomNumber(i));
  return names.join(QStringLiteral(", "));
}

void CalibrationResultWidget::clear() {
  parameters_->setMinimumHeight(0);
  parameters_->clear();
  parameters_->setRowCount(0);
  parameters_->setColumnCount(0);
  stats_->clear();
  stats_->setRowCount(0);
  stats_->setColumnCount(0);
  cross_->clear();
  cross_->setRowCount(0);
  cross_->setColumnCount(0);
  solution_->setText(tr("No calibration yet."));
  verdict_->clear();
  selection_->clear();
  flagged_->clear();
  flagged_->setVisible(false);
  warnings_->clear();
  warnings_title_->setText(tr("No warnings"));
  chart_->clear();
}

void CalibrationResultWidget::setResult(const calibration::MultiFomResult& result,
                                        const std::vector<calibration::TimeInterval>& intervals,
                                        calibration::Reference reference,
                                        const std::vector<int>& fom_numbers) {
  clear();
  fom_numbers_ = fom_numbers;
  fillParameters(result);
  fillStatistics(result, intervals, reference);
  std::vector<QString> labels;
  for (std::size_t i = 0; i < result.per_fom.size(); ++i)
    labels.push_back(QString::number(fomNumber(static_cast<int>(i))));
  chart_->setData(labels, result);
  fillCrossValidation(result);
  fillWarnings(result);
}

void CalibrationResultWidget::fillParameters(const calibration::MultiFomResult& result) {
  const int n = static_cast<int>(result.per_fom.size());
  parameters_->setRowCount(calibration::Olsen9::kSize);
  parameters_->setColumnCount(1 + n);
  QStringList columns{
      tr("Final (%1)").arg(QString::fromStdString(calibration::solutionName(result)))};
  for (int i = 0; i < n; ++i) columns << tr("FoM %1").arg(fomNumber(i));
  parameters_->setHorizontalHeaderLabels(columns);
  QStringList rows;
  for (int k = 0; k < calibration::Olsen9::kSize; ++k) rows << parameterLabel(k);
  parameters_->setVerticalHeaderLabels(rows);

  const QLocale locale;
  const QColor held_background(255, 243, 205);
  auto cell = [&](const calibration::FitResult& fit, int k, bool flagged) {
    const double value = calibration::displayValue(fit.params, k);
    const double sigma = calibration::displayValue(fit.sigma, k);
    const int decimals = calibration::displayDecimals(k);
    QString text = tr("%1 ± %2").arg(locale.toString(value, 'f', decimals),
                                     locale.toString(sigma, 'f', decimals));
    const bool held = fit.observability.held[k];
    if (held) text += QLatin1Char(' ') + heldMarker();
    auto* item = readOnlyItem(text);
    item->setData(Qt::UserRole, value);
    item->setData(Qt::UserRole + 1, sigma);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    QStringList tips;
    if (held) {
      item->setBackground(held_background);
      tips << tr("Not determined by this manoeuvre: held at the prior.");
    }
    if (flagged) {
      item->setForeground(ParameterStabilityChart::flaggedColor());
      tips << tr("This FoM is flagged as inconsistent with the others.");
    }
    item->setToolTip(tips.join(QLatin1Char('\n')));
    return item;
  };
  for (int k = 0; k < calibration::Olsen9::kSize; ++k) {
    QTableWidgetItem* final_item = cell(result.final_fit, k, false);
    QFont bold = final_item->font();
    bold.setBold(true);
    final_item->setFont(bold);
    parameters_->setItem(k, 0, final_item);
    for (int i = 0; i < n; ++i)
      parameters_->setItem(k, 1 + i, cell(result.per_fom[i].fit, k, result.per_fom[i].flagged));
  }
  // Every row shown, with room for a horizontal scroll bar when many FoMs widen the table:
  // the dock grows rather than hiding O1..O3 behind a vertical one.
  parameters_->resizeRowsToContents();
  parameters_->resizeColumnsToContents();
  parameters_->updateGeometry();
  parameters_->setMinimumHeight(parameters_->horizontalHeader()->sizeHint().height() +
                                parameters_->verticalHeader()->length() +
                                2 * parameters_->frameWidth() +
                                parameters_->horizontalScrollBar()->sizeHint().height());
}

void CalibrationResultWidget::fillStatistics(
    const calibration::MultiFomResult& result,
    const std::vector<calibration::TimeInterval>& intervals, calibration::Reference reference) {
  const QLocale locale;
  const int n = static_cast<int>(result.per_fom.size());
  stats_->setRowCount(n);
  stats_->setColumnCount(7);
  stats_->setHorizontalHeaderLabels(
      {tr("Interval (UTC)"), tr("Samples"), tr("STD raw → cal (nT)\nfinal solution"),
       tr("P2P raw → cal (nT)\nfinal solution"), tr("STD cal (nT)\nown fit"),
       tr("P2P cal (nT)\nown fit"), tr("Own fit")});
  QStringList rows;
  for (int i = 0; i < n; ++i) rows << tr("FoM %1").arg(fomNumber(i));
  stats_->setVerticalHeaderLabels(rows);
  stats_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto nT = [&](double v) { return locale.toString(v, 'f', 2); };
  auto arrow = [&](double raw, double cal) { return tr("%1 → %2").arg(nT(raw), nT(cal)); };
  for (int i = 0; i < n; ++i) {
    const calibration::FomFit& f = result.per_fom[i];
    const bool have_final = i < static_cast<int>(result.final_stats.size());
    stats_->setItem(
        i, 0,
        readOnlyItem(
            i < static_cast<int>(intervals.size())
                ? tr("%1\n%2").arg(QString::fromStdString(formatIsoTime(intervals[i].start_s, 3)),
                                   QString::fromStdString(formatIsoTime(intervals[i].end_s, 3)))
                : tr("—")));
    stats_->setItem(i, 1, readOnlyItem(locale.toString(static_cast<qulonglong>(f.stats.samples))));
    stats_->setItem(i, 2,
                    readOnlyItem(have_final ? arrow(result.final_stats[i].std_raw_nT,
                                                    result.final_stats[i].std_cal_nT)
                                            : tr("—")));
    stats_->setItem(i, 3,
                    readOnlyItem(have_final ? arrow(result.final_stats[i].p2p_raw_nT,
                                                    result.final_stats[i].p2p_cal_nT)
                                            : tr("—")));
    stats_->setItem(i, 4, readOnlyItem(nT(f.stats.std_cal_nT)));
    stats_->setItem(i, 5, readOnlyItem(nT(f.stats.p2p_cal_nT)));
    stats_->setItem(
        i, 6,
        readOnlyItem(tr("%1; %2").arg(fitStatusText(f.fit), verdictWord(f.fit.quality.verdict))));
    for (int c = 1; c < 6; ++c)
      stats_->item(i, c)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }

  const calibration::FitResult& fit = result.final_fit;
  const QString source = result.solution == calibration::Solution::Joint
                             ? tr("joint fit over FoMs %1").arg(fomList(result.used_foms))
                             : tr("the fit of FoM %1").arg(fomNumber(result.selected));
  solution_->setText(
      tr("Final solution: %1 (strategy %2, reference %3): the fit %4; residual RMS %5 nT over "
         "%6 samples.")
          .arg(source, QString::fromStdString(calibration::strategyName(result.strategy)),
               QString::fromStdString(calibration::referenceName(reference)), fitStatusText(fit),
               locale.toString(fit.residual_std_nT, 'f', 2),
               locale.toString(static_cast<qulonglong>(fit.samples))));
  verdict_->setText(verdictText(fit.quality));
  verdict_->setStyleSheet(QStringLiteral("QLabel { color: %1; font-weight: bold; }")
                              .arg(verdictColour(fit.quality.verdict).name()));
}

void CalibrationResultWidget::fillCrossValidation(const calibration::MultiFomResult& result) {
  const QLocale locale;
  const Eigen::MatrixXd& m = result.cross_std_nT;
  const int n = static_cast<int>(m.rows());
  cross_->setRowCount(n);
  cross_->setColumnCount(static_cast<int>(m.cols()));
  QStringList rows, columns;
  for (int i = 0; i < n; ++i) rows << tr("fitted on FoM %1").arg(fomNumber(i));
  for (int j = 0; j < m.cols(); ++j) columns << tr("on FoM %1").arg(fomNumber(j));
  cross_->setVerticalHeaderLabels(rows);
  cross_->setHorizontalHeaderLabels(columns);
  double lo = HUGE_VAL;
  for (int i = 0; i < m.size(); ++i) {
    const double v = m.data()[i];
    if (std::isfinite(v) && v > 0) lo = std::min(lo, v);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m.cols(); ++j) {
      auto* item = readOnlyItem(locale.toString(m(i, j), 'f', 2));
      item->setData(Qt::UserRole, m(i, j));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setBackground(crossColor(m(i, j), lo));
      item->setForeground(QColor(Qt::black));
      if (i == j) {
        QFont bold = item->font();
        bold.setBold(true);
        item->setFont(bold);
        item->setToolTip(tr("FoM %1 calibrated with its own fit").arg(fomNumber(i)));
      } else {
        item->setToolTip(
            tr("FoM %1 calibrated with the fit of FoM %2").arg(fomNumber(j)).arg(fomNumber(i)));
      }
      cross_->setItem(i, j, item);
    }
  }

  QString text = tr("Selected FoM: %1 (lowest mean STD on the other FoMs). FoMs in the final "
                    "solution: %2.")
                     .arg(fomNumber(result.selected))
                     .arg(fomList(result.used_foms));
  int flagged = 0;
  for (std::size_t i = 0; i < result.per_fom.size(); ++i) {
    if (!result.per_fom[i].flagged) continue;
    ++flagged;
    flagged_->addItem(tr("FoM %1: %2")
                          .arg(fomNumber(static_cast<int>(i)))
                          .arg(QString::fromStdString(result.per_fom[i].flag_reason)));
  }
  text += QLatin1Char(' ') + (flagged == 0 ? tr("No FoM is flagged as inconsistent.")
                                           : tr("Flagged as inconsistent:"));
  selection_->setText(text);
  flagged_->setVisible(flagged > 0);
}

void CalibrationResultWidget::fillWarnings(const calibration::MultiFomResult& result) {
  for (const std::string& w : result.warnings) warnings_->addItem(QString::fromStdString(w));
  // With a single FoM's solution the final fit is that FoM's fit: its warnings are listed
  // once, under it.
  if (result.solution == calibration::Solution::Joint) {
    for (const std::string& w : result.final_fit.warnings)
      warnings_->addItem(tr("Final fit: %1").arg(QString::fromStdString(w)));
  }
  for (std::size_t i = 0; i < result.per_fom.size(); ++i) {
    for (const std::string& w : result.per_fom[i].fit.warnings)
      warnings_->addItem(
          tr("FoM %1: %2").arg(fomNumber(static_cast<int>(i))).arg(QString::fromStdString(w)));
  }
  warnings_title_->setText(warnings_->count() == 0 ? tr("No warnings")
                                                   : tr("Warnings (%1)").arg(warnings_->count()));
}

QStringList CalibrationResultWidget::warnings() const {
  QStringList lines;
  for (int i = 0; i < warnings_->count(); ++i) lines << warnings_->item(i)->text();
  return lines;
}

}  // namespace auvmag::widgets
