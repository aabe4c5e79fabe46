#pragma once
// The selected target's observed anomaly (dots) and its dipole's modelled anomaly (a line of
// the same colour) against the distance along each profile through it, with the fit's RMS and
// σ in the title: the analyst sees at a glance whether the model follows the data.

#include <QString>
#include <QWidget>
#include <vector>

#include "targets/TargetProfiles.hpp"

class QPainter;

namespace auvmag::widgets {

class TargetProfilePlot : public QWidget {
  Q_OBJECT

 public:
  explicit TargetProfilePlot(QWidget* parent = nullptr);

  /// An empty vector shows `title` as a notice ("Select a target", …).
  void setProfiles(std::vector<TargetProfile> profiles, const QString& title);
  const std::vector<TargetProfile>& profiles() const { return profiles_; }
  QString title() const { return title_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void drawAxes(QPainter& p, const QRect& plot, double x_lo, double x_hi, double y_lo,
                double y_hi) const;
  void drawLegend(QPainter& p, const QRect& row) const;

  std::vector<TargetProfile> profiles_;
  QString title_;
};

}  // namespace auvmag::widgets
