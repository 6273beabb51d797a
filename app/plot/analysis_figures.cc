#include "app/plot/analysis_figures.h"

#include <QVector>

#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/nichols_plot.h"
#include "widgets/analysis/nyquist_plot.h"
#include "widgets/analysis/root_locus_plot.h"
#include "widgets/analysis/s_plane_grid.h"
#include "widgets/analysis/s_plane_plot.h"
#include "widgets/plot_export.h"
#include "widgets/time_history_plot.h"

namespace flexdyn::plot {
namespace {

namespace w = flexdyn::widgets;

template <class FreqPlot>
std::unique_ptr<QWidget> MakeFreqChart(const AnalysisData& data, const QString& title) {
  auto plot = std::make_unique<FreqPlot>();
  plot->setFigureTitle(title);
  plot->addResponse(data.response);
  if (data.margins) plot->setMargins(*data.margins);
  return plot;
}

std::unique_ptr<QWidget> MakeBode(const AnalysisData& data, const QString& title) {
  auto plot = std::make_unique<w::BodePlot>();
  plot->setTitle(title);
  plot->addResponse(data.response);
  if (data.margins) plot->setMargins(*data.margins);
  return plot;
}

void SetPlotTitle(QwtPlot* plot, const QString& title) {
  QwtText text = plot->title();
  text.setText(title);
  plot->setTitle(text);
}

// Report look of an s-plane: fewer damping rays than on screen (the labels of 0.1 .. 0.6 crowd
// at the top edge of a printed page), and the user's view if one was given.
void SetUpSPlane(w::SPlanePlot* plot, const AnalysisData& data) {
  plot->grid()->setZetaValues({0.2, 0.5, 0.7, 0.9});
  const std::vector<double>& v = data.view_rad_s;
  if (v.size() == 4) plot->setViewRect(QRectF(QPointF(v[0], v[2]), QPointF(v[1], v[3])).normalized());
}

std::unique_ptr<QWidget> MakeLocus(const AnalysisData& data, const QString& title) {
  auto plot = std::make_unique<w::RootLocusPlot>();
  SetPlotTitle(plot.get(), title);
  plot->setLocus(data.locus);
  if (data.closed_loop_poles.size() > 0) plot->setClosedLoopPoles(data.closed_loop_poles, /*exact=*/true);
  SetUpSPlane(plot.get(), data);
  return plot;
}

std::unique_ptr<QWidget> MakeSPlane(const AnalysisData& data, const QString& title) {
  auto plot = std::make_unique<w::SPlanePlot>();
  SetPlotTitle(plot.get(), title);
  Eigen::VectorXcd poles(static_cast<Eigen::Index>(data.modes.size()));
  for (size_t i = 0; i < data.modes.size(); ++i) poles(static_cast<Eigen::Index>(i)) = data.modes[i].eigenvalue;
  plot->setPoles(poles);
  plot->setZeros(data.zeros);
  plot->fitView();
  SetUpSPlane(plot.get(), data);
  return plot;
}

// The step response of the SISO channel: y over t, titled with the channel.
std::unique_ptr<QWidget> MakeStep(const AnalysisData& data, const QString& title) {
  auto plot = std::make_unique<w::TimeHistoryPlot>();
  SetPlotTitle(plot.get(), title);
  const QString channel = QString::fromStdString(data.input_names.at(0) + " → " + data.output_names.at(0));
  plot->setAxisLabels(QStringLiteral("Time t [s]"), QStringLiteral("Output [SI]"));
  const linear::TimeResponse& r = data.step;
  QVector<double> y(static_cast<int>(r.t_s.size()));
  for (int k = 0; k < y.size(); ++k) y[k] = r.y(k, 0);
  plot->setSeries(QVector<double>(r.t_s.begin(), r.t_s.end()), {{channel, y}});
  return plot;
}

}  // namespace

AnalysisFigure::AnalysisFigure(const AnalysisData& data, const QString& title) : kind_(data.kind) {
  switch (data.kind) {
    case AnalysisKind::kBode: widget_ = MakeBode(data, title); break;
    case AnalysisKind::kNichols: widget_ = MakeFreqChart<w::NicholsPlot>(data, title); break;
    case AnalysisKind::kNyquist: widget_ = MakeFreqChart<w::NyquistPlot>(data, title); break;
    case AnalysisKind::kRootLocus: widget_ = MakeLocus(data, title); break;
    case AnalysisKind::kEigenvalues: widget_ = MakeSPlane(data, title); break;
    case AnalysisKind::kStep: widget_ = MakeStep(data, title); break;
  }
}

AnalysisFigure::~AnalysisFigure() = default;

bool AnalysisFigure::exportTo(const QString& path, QSizeF size_mm, int dpi, QString* error) const {
  switch (kind_) {
    case AnalysisKind::kBode:
      return static_cast<w::BodePlot*>(widget_.get())->exportFigure(path, size_mm, dpi, error);
    case AnalysisKind::kNichols:
      return static_cast<w::NicholsPlot*>(widget_.get())->exportFigure(path, size_mm, dpi, error);
    case AnalysisKind::kNyquist:
      return static_cast<w::NyquistPlot*>(widget_.get())->exportFigure(path, size_mm, dpi, error);
    case AnalysisKind::kRootLocus:
      return static_cast<w::RootLocusPlot*>(widget_.get())->exportTo(path, size_mm, dpi, error);
    case AnalysisKind::kEigenvalues:
    case AnalysisKind::kStep:
      return w::ExportPlot(static_cast<QwtPlot*>(widget_.get()), path, size_mm, dpi, error);
  }
  return false;
}

double DefaultAnalysisHeight_mm(AnalysisKind kind) {
  switch (kind) {
    case AnalysisKind::kBode: return 124.0;
    case AnalysisKind::kStep: return 85.0;
    default: return 120.0;
  }
}

}  // namespace flexdyn::plot
