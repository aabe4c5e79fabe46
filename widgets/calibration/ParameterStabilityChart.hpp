#pragma once
// Oehler et al. 2024, Fig. 11: each of the nine Olsen parameters as fitted on each
// manoeuvre on its own (±1σ), against the final solution, in a 3 × 3 grid (S1..S3, u1..u3 in
// degrees, O1..O3 in nT). A parameter that moves between manoeuvres by more than its error
// bars says the manoeuvres disagree (or one of them is bad); flagged FoMs are drawn apart.

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

#include "calibration/multi_fom.hpp"

class QPainter;

namespace auvmag::widgets {

class ParameterStabilityChart : public QWidget {
  Q_OBJECT

 public:
  explicit ParameterStabilityChart(QWidget* parent = nullptr);

  /// fom_labels: one per result.per_fom (x axis labels; "1", "2", … when shorter).
  void setData(const std::vector<QString>& fom_labels, const calibration::MultiFomResult& result);
  void clear();

  /// Plot area of parameter k (0..8, Olsen9 order) in widget coordinates, for the current size.
  QRectF plotRect(int k) const;
  /// The y range of parameter k's plot (display units: S, degrees, nT).
  std::pair<double, double> yRange(int k) const;

  static QColor pointColor();
  static QColor flaggedColor();
  static QColor finalColor();

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Point {
    double value = 0, sigma = 0;  ///< display units
    bool flagged = false, held = false;
  };
  std::vector<QString> labels_;
  std::vector<std::vector<Point>> points_;  ///< [parameter][FoM]
  std::vector<double> final_value_;         ///< per parameter
  QString final_source_;
  bool has_data_ = false;

  QRectF cellRect(int k) const;
  void drawLegend(QPainter& p) const;
  /// Parameter k's title, value ticks and grid, FoM labels and frame.
  void drawCellAxes(QPainter& p, int k) const;
  /// Parameter k's final value and per-FoM points with their error bars.
  void drawCellPoints(QPainter& p, int k) const;
};

}  // namespace auvmag::widgets
