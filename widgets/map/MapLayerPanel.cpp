#include "map/MapLayerPanel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSpinBox>

namespace auvmag::widgets {

MapLayerPanel::MapLayerPanel(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(6, 4, 6, 4);
  grid->setVerticalSpacing(2);
  grid->addWidget(new QLabel(tr("Layer"), this), 0, 0);
  grid->addWidget(new QLabel(tr("Opacity"), this), 0, 1);
  grid->addWidget(new QLabel(tr("Size"), this), 0, 2);
  const std::array<QString, kMapLayerCount> names = {tr("Track"), tr("Grid"), tr("Crossovers"),
                                                     tr("Targets")};
  for (int k = 0; k < kMapLayerCount; ++k) {
    const auto layer = static_cast<MapLayer>(k);
    const LayerStyle defaults = TrackMapView::defaultLayerStyle(layer);
    Row& row = rows_[k];
    row.visible = new QCheckBox(names[k], this);
    row.visible->setChecked(defaults.visible);
    row.opacity_pct = new QSpinBox(this);
    row.opacity_pct->setRange(0, 100);
    row.opacity_pct->setSingleStep(10);
    row.opacity_pct->setSuffix(tr(" %"));
    row.opacity_pct->setValue(static_cast<int>(defaults.opacity * 100));
    grid->addWidget(row.visible, k + 1, 0);
    grid->addWidget(row.opacity_pct, k + 1, 1);
    if (layer == MapLayer::Grid) {
      hill_shading_ = new QCheckBox(tr("Hill-shade"), this);
      hill_shading_->setToolTip(tr("Shade the grid as relief lit from the north-west"));
      grid->addWidget(hill_shading_, k + 1, 2);
      connect(hill_shading_, &QCheckBox::toggled, this, &MapLayerPanel::hillShadingChanged);
    } else {
      row.size_px = new QDoubleSpinBox(this);
      row.size_px->setRange(1, 30);
      row.size_px->setDecimals(0);
      row.size_px->setSuffix(tr(" px"));
      row.size_px->setValue(defaults.size_px);
      row.size_px->setToolTip(tr("Line width or marker size on screen, at any zoom"));
      grid->addWidget(row.size_px, k + 1, 2);
      connect(row.size_px, &QDoubleSpinBox::valueChanged, this,
              [this, layer] { emit styleChanged(layer, style(layer)); });
    }
    connect(row.visible, &QCheckBox::toggled, this,
            [this, layer] { emit styleChanged(layer, style(layer)); });
    connect(row.opacity_pct, &QSpinBox::valueChanged, this,
            [this, layer] { emit styleChanged(layer, style(layer)); });
  }
  // The controls stay beside the names however wide the dock.
  grid->setRowStretch(kMapLayerCount + 1, 1);
  grid->setColumnStretch(3, 1);
}

LayerStyle MapLayerPanel::style(MapLayer layer) const {
  const Row& row = rows_[static_cast<int>(layer)];
  LayerStyle s = TrackMapView::defaultLayerStyle(layer);
  s.visible = row.visible->isChecked();
  s.opacity = row.opacity_pct->value() / 100.0;
  if (row.size_px) s.size_px = row.size_px->value();
  return s;
}

bool MapLayerPanel::hillShading() const { return hill_shading_->isChecked(); }

void MapLayerPanel::applyTo(TrackMapView& view) const {
  for (int k = 0; k < kMapLayerCount; ++k)
    view.setLayerStyle(static_cast<MapLayer>(k), style(static_cast<MapLayer>(k)));
  view.setHillShading(hillShading());
}

}  // namespace auvmag::widgets
