#pragma once
// flexdyn-plot's linear-analysis figures, drawn with the workbench's analysis widgets
// (widgets/analysis): BodePlot, NicholsPlot, NyquistPlot, RootLocusPlot, SPlanePlot, and a
// TimeHistoryPlot for the step response. The widgets draw AnalysisData; nothing is computed here.

#include <QSizeF>
#include <QString>
#include <memory>

#include "app/plot/analysis_data.h"

class QWidget;

namespace flexdyn::plot {

/// One figure, built once and written to any number of files.
class AnalysisFigure {
 public:
  /// Draws `data` under the figure title `title`.
  AnalysisFigure(const AnalysisData& data, const QString& title);
  ~AnalysisFigure();

  /// Writes the figure to `path` (.png at `dpi`, .svg, .pdf; size in mm), through the widget's
  /// exportFigure/exportTo or widgets/plot_export.h. Returns false and sets *error on failure.
  bool exportTo(const QString& path, QSizeF size_mm, int dpi, QString* error) const;

  /// The widget drawn (BodePlot, NicholsPlot, NyquistPlot, RootLocusPlot, SPlanePlot or
  /// TimeHistoryPlot, by the data's kind).
  QWidget* widget() const { return widget_.get(); }

 private:
  AnalysisKind kind_;
  std::unique_ptr<QWidget> widget_;
};

/// Default page height: 124 mm for the two Bode panels, 85 mm for the
/// step response, 120 mm for the single-panel charts (s-plane, Nichols, Nyquist).
double DefaultAnalysisHeight_mm(AnalysisKind kind);

}  // namespace flexdyn::plot
