#pragma once
// The map's layers as a compact table: for the track, the grid, the crossovers and the targets
// a visibility box, an opacity and a line or marker size in screen pixels, plus the grid's
// hill-shading. It only reports changes; the owner applies them to its views.

#include <QWidget>
#include <array>

#include "map/TrackMapView.hpp"

class QCheckBox;
class QSpinBox;
class QDoubleSpinBox;

namespace auvmag::widgets {

class MapLayerPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MapLayerPanel(QWidget* parent = nullptr);

  LayerStyle style(MapLayer layer) const;
  bool hillShading() const;
  /// Sets every layer's style and the hill-shading of `view` from the panel.
  void applyTo(TrackMapView& view) const;

 signals:
  void styleChanged(MapLayer layer, const LayerStyle& style);
  void hillShadingChanged(bool on);

 private:
  struct Row {
    QCheckBox* visible = nullptr;
    QSpinBox* opacity_pct = nullptr;
    QDoubleSpinBox* size_px = nullptr;
  };
  std::array<Row, kMapLayerCount> rows_;
  QCheckBox* hill_shading_ = nullptr;
};

}  // namespace auvmag::widgets
