#pragma once
// SPlanePlot: a QwtPlot of the complex s-plane (rad/s) with poles (x) and zeros (o) over a
// labelled constant-zeta / constant-wn grid. Both axes keep one scale (QwtPlotRescaler), also
// when zooming (mouse wheel) and panning (right button); double click fits the view again.
// A left click near a pole selects it (poleSelected). Used for the eigenvalue panel and, through
// RootLocusPlot, for the root locus. It draws what it is given and computes nothing.

#include <Eigen/Core>
#include <QStringList>
#include <QVector>
#include <QPointF>
#include <QRectF>
#include <QVector>
#include <complex>

#include <qwt_plot.h>

#include "widgets/analysis/pole_design_spec.h"

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotRescaler;
class QwtPlotMagnifier;
class QwtPlotPanner;

namespace flexdyn::widgets {

class SPlaneGrid;
class SPlaneDesignRegion;

class SPlanePlot : public QwtPlot {
  Q_OBJECT

 public:
  explicit SPlanePlot(QWidget* parent = nullptr);
  ~SPlanePlot() override;

  /// Poles (x) and zeros (o), rad/s. Clears the selection; fits the view unless the user zoomed.
  void setPoles(const Eigen::VectorXcd& poles);
  void setZeros(const Eigen::VectorXcd& zeros);
  const Eigen::VectorXcd& poles() const { return poles_; }
  const Eigen::VectorXcd& zeros() const { return zeros_; }

  /// Text next to each pole (index-aligned with poles(); empty strings draw nothing), e.g. the
  /// body a mode belongs to. setPoles() clears them.
  void setPoleLabels(const QStringList& labels);
  /// The labels drawn (non-empty ones, in pole order).
  int poleLabelCount() const { return pole_labels_.size(); }
  QString poleLabel(int index) const;

  /// Highlights pole `index` (0-based into poles(); -1 = none). Emits nothing.
  void setSelected(int index);
  int selected() const { return selected_; }

  /// Shades the region `spec` forbids (nothing when no requirement is set).
  void setDesignSpec(const PoleDesignSpec& spec);
  const PoleDesignSpec& designSpec() const;

  SPlaneGrid* grid() const { return grid_; }

  /// Equal-aspect view that holds `rect` (rad/s) with a margin; the user's zoom is dropped.
  void setViewRect(const QRectF& rect);
  /// Fits the view to the poles, zeros and fitExtraRect() (and the origin).
  void fitView();
  /// Re-establishes one scale on both axes for the current canvas size (the rescaler calls it).
  void keepAspect();
  /// The visible s-plane rectangle, rad/s.
  QRectF viewRect() const;

  /// Canvas pixel position of s and back.
  QPointF toCanvas(const std::complex<double>& s) const;
  std::complex<double> fromCanvas(const QPointF& canvas_pos) const;
  /// Canvas pixel position of pole `index` (for tests and pickers).
  QPoint poleCanvasPosition(int index) const;

 signals:
  /// A left click selected pole `index` of poles().
  void poleSelected(int index);

 protected:
  bool eventFilter(QObject* object, QEvent* event) override;
  /// Extra rectangle the fitted view must hold (subclasses: the locus extent).
  virtual QRectF fitExtraRect() const { return QRectF(); }

 private:
  void updateSelectionMarker();
  void applyView(const QRectF& rect);

  Eigen::VectorXcd poles_, zeros_;
  QVector<QwtPlotMarker*> pole_labels_;
  int selected_ = -1;
  bool user_view_ = false;  // the user zoomed or panned: data updates keep the view
  QRectF fit_rect_;
  SPlaneGrid* grid_ = nullptr;
  SPlaneDesignRegion* region_ = nullptr;
  QwtPlotCurve* pole_curve_ = nullptr;
  QwtPlotCurve* zero_curve_ = nullptr;
  QwtPlotCurve* selected_curve_ = nullptr;
  QwtPlotRescaler* rescaler_ = nullptr;
  QwtPlotMagnifier* magnifier_ = nullptr;
  QwtPlotPanner* panner_ = nullptr;
};

/// Samples of `values` as plot points (Re, Im), non-finite values left out.
QVector<QPointF> ToPlotPoints(const Eigen::VectorXcd& values);

}  // namespace flexdyn::widgets
