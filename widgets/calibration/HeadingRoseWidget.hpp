#pragma once
// Heading coverage of a calibration manoeuvre as a polar histogram (a wind rose): north up,
// headings clockwise, one wedge per 10° bin with its radius proportional to the samples in
// it, and the bins never visited marked on the rim so the gaps stand out.

#include <QColor>
#include <QWidget>
#include <array>
#include <cstddef>

namespace auvmag::widgets {

class HeadingRoseWidget : public QWidget {
  Q_OBJECT

 public:
  explicit HeadingRoseWidget(QWidget* parent = nullptr);

  /// Bin b holds the samples with heading in [10b, 10b + 10) degrees.
  void setHistogram(const std::array<std::size_t, 36>& samples_per_10deg_bin);
  const std::array<std::size_t, 36>& histogram() const { return bins_; }

  /// 10° × the number of non-empty bins.
  double coverageDeg() const;
  /// "300° of 360°", or "no heading data" for an empty histogram.
  QString coverageText() const;

  /// Fill of the wedges and of the rim marks of empty bins (distinct, for tests and legends).
  static QColor barColor();
  static QColor emptyBinColor();

  /// Diameter of the rose's disc at the widget's size, in pixels.
  double discDiameter() const;
  /// The smallest disc still read at a glance.
  static constexpr int kMinimumDiscPx = 160;

  QSize sizeHint() const override;
  /// Room for a disc of kMinimumDiscPx with its compass letters and caption.
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QSize sizeForDisc(int diameter_px) const;

  std::array<std::size_t, 36> bins_{};
};

}  // namespace auvmag::widgets
