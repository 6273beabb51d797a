#include "widgets/analysis/locus_drag_controller.h"

#include <QCursor>
#include <QEvent>
#include <QMouseEvent>
#include <cmath>
#include <utility>

#include <qwt_scale_map.h>

#include "widgets/analysis/locus_interpolation.h"
#include "widgets/analysis/root_locus_plot.h"

namespace flexdyn::widgets {
namespace {

constexpr double kGrabRadius_px = 10.0;

}  // namespace

LocusDragController::LocusDragController(RootLocusPlot* plot) : QObject(plot), plot_(plot) {
  plot_->canvas()->installEventFilter(this);  // runs before the plot's own (selection) filter
}

void LocusDragController::setInterpolation(std::shared_ptr<const LocusInterpolation> interpolation) {
  interpolation_ = std::move(interpolation);
  branch_ = -1;
}

double LocusDragController::gainAt(const QPointF& canvas_pos) const {
  // Distances in pixels: pixels per rad/s of each axis.
  const double scale_x = std::abs(plot_->canvasMap(QwtPlot::xBottom).sDist() > 0.0
                                      ? plot_->canvasMap(QwtPlot::xBottom).pDist() / plot_->canvasMap(QwtPlot::xBottom).sDist()
                                      : 1.0);
  const double scale_y = std::abs(plot_->canvasMap(QwtPlot::yLeft).sDist() > 0.0
                                      ? plot_->canvasMap(QwtPlot::yLeft).pDist() / plot_->canvasMap(QwtPlot::yLeft).sDist()
                                      : 1.0);
  return interpolation_->NearestOnBranch(branch_, plot_->fromCanvas(canvas_pos), scale_x, scale_y).k;
}

bool LocusDragController::eventFilter(QObject* object, QEvent* event) {
  if (object != plot_->canvas() || !interpolation_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      const Eigen::VectorXcd& poles = plot_->closedLoopPoles();
      int best = -1;
      double best_px = kGrabRadius_px;
      for (Eigen::Index i = 0; i < poles.size() && i < interpolation_->numBranches(); ++i) {
        const QPointF d = plot_->toCanvas(poles(i)) - mouse->localPos();
        const double dist = std::hypot(d.x(), d.y());
        if (dist <= best_px) {
          best_px = dist;
          best = static_cast<int>(i);
        }
      }
      if (best < 0) return false;  // not on a closed-loop pole: the plot may select a pole
      branch_ = best;  // closed-loop pole i lies on branch i (the widget keeps them in branch order)
      plot_->canvas()->setCursor(Qt::ClosedHandCursor);
      emit dragStarted(branch_);
      return true;
    }
    case QEvent::MouseMove: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (branch_ < 0 || !(mouse->buttons() & Qt::LeftButton)) return false;
      last_k_ = gainAt(mouse->localPos());
      emit dragMoved(last_k_);
      return true;
    }
    case QEvent::MouseButtonRelease: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (branch_ < 0 || mouse->button() != Qt::LeftButton) return false;
      last_k_ = gainAt(mouse->localPos());
      branch_ = -1;
      plot_->canvas()->unsetCursor();
      emit dragFinished(last_k_);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace flexdyn::widgets
