#pragma once
// Mouse navigation of a frequency-response plot: rubber-band zoom (left drag; right click zooms
// out one step, Ctrl+right click back to the full view), pan (middle drag) and wheel zoom.

class QwtPlot;
class QwtPlotZoomer;

namespace flexdyn::widgets {

/// Installs zoomer, panner and magnifier on `plot`'s canvas (owned by the canvas) and returns the
/// zoomer, whose zoom base the plot resets after new data (ResetFreqZoomBase).
QwtPlotZoomer* InstallFreqNavigation(QwtPlot* plot);

/// Replots `plot` and makes its current (autoscaled) axes the zoomer's base.
void ResetFreqZoomBase(QwtPlot* plot, QwtPlotZoomer* zoomer);

}  // namespace flexdyn::widgets
