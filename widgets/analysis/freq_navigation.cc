#include "widgets/analysis/freq_navigation.h"

#include <qwt_plot.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>

namespace flexdyn::widgets {

QwtPlotZoomer* InstallFreqNavigation(QwtPlot* plot) {
  auto* zoomer = new QwtPlotZoomer(plot->canvas());
  zoomer->setTrackerMode(QwtPicker::AlwaysOff);  // the FreqCursor shows the readout
  zoomer->setRubberBandPen(QPen(QColor(0x40, 0x40, 0x40), 1.0, Qt::DashLine));
  auto* panner = new QwtPlotPanner(plot->canvas());
  panner->setMouseButton(Qt::MiddleButton);
  auto* magnifier = new QwtPlotMagnifier(plot->canvas());
  magnifier->setMouseButton(Qt::NoButton);  // wheel only; the right button belongs to the zoomer
  return zoomer;
}

void ResetFreqZoomBase(QwtPlot* plot, QwtPlotZoomer* zoomer) {
  plot->replot();
  zoomer->setZoomBase(false);
}

}  // namespace flexdyn::widgets
