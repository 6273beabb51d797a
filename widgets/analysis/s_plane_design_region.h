#pragma once
// SPlaneDesignRegion: shades the part of the s-plane that a PoleDesignSpec forbids (outside the
// minimum-zeta cone, inside the minimum-wn disc, right of Re(s) = -4 / Ts).

#include <qwt_plot_item.h>

#include "widgets/analysis/pole_design_spec.h"

namespace flexdyn::widgets {

class SPlaneDesignRegion : public QwtPlotItem {
 public:
  SPlaneDesignRegion();

  void setSpec(const PoleDesignSpec& spec);
  const PoleDesignSpec& spec() const { return spec_; }

  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 22; }
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
            const QRectF& canvas_rect) const override;

 private:
  PoleDesignSpec spec_;
};

}  // namespace flexdyn::widgets
